#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "flexflight/master/algorithm.hpp"
#include "flexflight/master/error.hpp"

namespace flexflight::master {
namespace {

std::string timeStr(Ticks t) {
  std::ostringstream s;
  s.precision(12);
  s << toSeconds(t) << " s";
  return s.str();
}

template <class T, class Get>
std::vector<T> gather(const std::vector<const Coupling*>& cs, const std::vector<Slave*>& slaves, Get get) {
  std::vector<T> out(cs.size());
  std::vector<T> one;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    get(*slaves[cs[k]->from], std::vector<unsigned>{cs[k]->fromVr}, one);
    out[k] = one.at(0);
  }
  return out;
}

template <class T>
std::vector<unsigned> toVrs(const std::vector<const Coupling*>& cs) {
  std::vector<unsigned> v;
  for (auto* c : cs) v.push_back(c->toVr);
  return v;
}

}  // namespace

Ticks toTicks(double seconds, const std::string& what) {
  if (!std::isfinite(seconds)) throw Error(what + " is not finite");
  const double ticks = seconds * static_cast<double>(kTicksPerSecond);
  if (std::fabs(ticks) > 9.0e18) throw Error(what + " = " + std::to_string(seconds) + " s is out of range");
  const double rounded = std::round(ticks);
  if (std::fabs(ticks - rounded) > std::max(1e-6, 1e-12 * std::fabs(ticks)))
    throw Error(what + " = " + std::to_string(seconds) + " s is not a multiple of the 1 ns time base");
  return static_cast<Ticks>(rounded);
}

System::System(std::vector<Slave*> slavesInOrder, std::vector<Coupling> couplings)
    : slaves_(std::move(slavesInOrder)), couplings_(std::move(couplings)), inputs_(slaves_.size()) {
  for (const auto& c : couplings_) {
    if (c.from >= slaves_.size() || c.to >= slaves_.size()) throw Error("coupling " + c.label + " refers to no slave");
    auto& in = inputs_[c.to];
    switch (c.type) {
      case VarType::Real: in.real.push_back(&c); break;
      case VarType::Integer: in.integer.push_back(&c); break;
      case VarType::Boolean: in.boolean.push_back(&c); break;
      case VarType::String: in.string.push_back(&c); break;
    }
  }
}

bool System::transferInputsOf(std::size_t i) { return transfer(i, true); }

void System::transferDiscreteInputsOf(std::size_t i) { transfer(i, false); }

bool System::transfer(std::size_t i, bool reals) {
  auto& in = inputs_[i];
  Slave& dst = *slaves_[i];
  bool changed = in.first;
  try {
    if (reals && !in.real.empty()) {
      auto v = gather<double>(in.real, slaves_, [](Slave& s, const std::vector<unsigned>& r, std::vector<double>& o) { s.getReal(r, o); });
      if (v != in.lastReal) changed = true;
      dst.setReal(toVrs<double>(in.real), v);
      in.lastReal = std::move(v);
    }
    if (!in.integer.empty()) {
      auto v = gather<int>(in.integer, slaves_, [](Slave& s, const std::vector<unsigned>& r, std::vector<int>& o) { s.getInteger(r, o); });
      if (v != in.lastInteger) changed = true;
      dst.setInteger(toVrs<int>(in.integer), v);
      in.lastInteger = std::move(v);
    }
    if (!in.boolean.empty()) {
      std::vector<bool> v(in.boolean.size());
      std::vector<bool> one;
      for (std::size_t k = 0; k < in.boolean.size(); ++k) {
        slaves_[in.boolean[k]->from]->getBoolean({in.boolean[k]->fromVr}, one);
        v[k] = one.at(0);
      }
      if (v != in.lastBoolean) changed = true;
      dst.setBoolean(toVrs<bool>(in.boolean), v);
      in.lastBoolean = std::move(v);
    }
    if (!in.string.empty()) {
      auto v = gather<std::string>(in.string, slaves_,
                                   [](Slave& s, const std::vector<unsigned>& r, std::vector<std::string>& o) { s.getString(r, o); });
      if (v != in.lastString) changed = true;
      dst.setString(toVrs<std::string>(in.string), v);
      in.lastString = std::move(v);
    }
  } catch (const Error& e) {
    throw Error("transferring the inputs of component '" + dst.name() + "': " + e.what());
  }
  in.first = false;
  return changed;
}

void System::settle(int maxPasses) {
  for (int pass = 0; pass < maxPasses; ++pass) {
    bool changed = false;
    for (std::size_t i = 0; i < slaves_.size(); ++i) changed = transferInputsOf(i) || changed;
    if (!changed) return;
  }
}

void System::initialize(const std::vector<StartValue>& starts, Ticks tStart, std::optional<Ticks> tStop) {
  for (const auto& s : starts) {
    Slave& sl = *slaves_.at(s.slave);
    try {
      switch (s.type) {
        case VarType::Real: sl.setReal({s.vr}, {std::strtod(s.value.c_str(), nullptr)}); break;
        case VarType::Integer: sl.setInteger({s.vr}, {static_cast<int>(std::strtol(s.value.c_str(), nullptr, 10))}); break;
        case VarType::Boolean: sl.setBoolean({s.vr}, {s.value == "true"}); break;
        case VarType::String: sl.setString({s.vr}, {s.value}); break;
      }
    } catch (const Error& e) {
      throw Error("setting start value " + s.label + " = " + s.value + ": " + e.what());
    }
  }
  std::optional<double> stop;
  if (tStop) stop = toSeconds(*tStop);
  for (Slave* s : slaves_) {
    try {
      s->setupExperiment(toSeconds(tStart), stop);
    } catch (const Error& e) {
      throw Error("component '" + s->name() + "': fmi2SetupExperiment failed: " + e.what());
    }
  }
  for (Slave* s : slaves_) {
    try {
      s->enterInitialization();
    } catch (const Error& e) {
      throw Error("component '" + s->name() + "': fmi2EnterInitializationMode failed: " + e.what());
    }
  }
  // Values set in initialization mode reach outputs that depend on them; a few passes settle
  // chains of feedthrough (acyclic chains need at most size() passes).
  settle(static_cast<int>(slaves_.size()) + 1);
  for (Slave* s : slaves_) {
    try {
      s->exitInitialization();
    } catch (const Error& e) {
      throw Error("component '" + s->name() + "': fmi2ExitInitializationMode failed: " + e.what());
    }
  }
  // Outputs computed by exitInitialization (initialize() of the models) reach the inputs at t0.
  settle(static_cast<int>(slaves_.size()) + 1);
}

void System::terminate() {
  for (Slave* s : slaves_) {
    try {
      s->terminate();
    } catch (const Error& e) {
      throw Error("component '" + s->name() + "': fmi2Terminate failed: " + e.what());
    }
  }
}

void System::doStep(std::size_t i, Ticks t, Ticks h) {
  Slave& s = *slaves_[i];
  if (tryDoStep(i, t, h) == StepOutcome::discard)
    throw Error("component '" + s.name() + "' at t = " + timeStr(t) + ": fmi2DoStep(h = " + timeStr(h) +
                ") returned fmi2Discard (the FMU cannot complete this step; try a smaller --step)");
}

StepOutcome System::tryDoStep(std::size_t i, Ticks t, Ticks h) {
  Slave& s = *slaves_[i];
  StepOutcome r;
  if (watch_) {
    watch_->t.store(t, std::memory_order_relaxed);
    watch_->slave.store(static_cast<int>(i), std::memory_order_release);
  }
  try {
    r = s.doStep(toSeconds(t), toSeconds(h));
    if (watch_) watch_->slave.store(-1, std::memory_order_release);
  } catch (const Error& e) {
    if (watch_) watch_->slave.store(-1, std::memory_order_release);
    // FmuSlave's messages already name the call; other slaves may not.
    const std::string what = e.what();
    const std::string call = what.find("fmi2DoStep") == std::string::npos ? "fmi2DoStep(h = " + timeStr(h) + ") failed: " : "";
    throw Error("component '" + s.name() + "' at t = " + timeStr(t) + ": " + call + what);
  }
  return r;
}

}  // namespace flexflight::master
