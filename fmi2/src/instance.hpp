// The FMU instance behind an fmi2Component, the FMI 2.0 CS state machine and the error mapping
// shared by the fmi2 functions (private to fmi2/src).
#pragma once

#include <cstring>
#include <exception>
#include <initializer_list>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "flexflight/errors.hpp"
#include "fmi2/fmi2Functions.h"
#include "fmi2/slave.hpp"

namespace flexflight::fmi2::detail {

namespace ff = flexflight::fmi2;

enum class State : unsigned {
  instantiated = 1u << 0,
  initializationMode = 1u << 1,
  stepComplete = 1u << 2,
  stepInProgress = 1u << 3,
  stepFailed = 1u << 4,
  stepCanceled = 1u << 5,
  terminated = 1u << 6,
  error = 1u << 7,
  fatal = 1u << 8,
};

constexpr unsigned mask(std::initializer_list<State> states) {
  unsigned m = 0;
  for (State s : states) m |= static_cast<unsigned>(s);
  return m;
}

// Where each call is allowed (FMI 2.0 CS state machine, table in section 4.2.4).
constexpr unsigned kAfterInstantiation =
    mask({State::instantiated, State::initializationMode, State::stepComplete, State::stepFailed, State::stepCanceled,
          State::terminated, State::error});
constexpr unsigned kGettable = mask({State::initializationMode, State::stepComplete, State::stepFailed,
                                     State::stepCanceled, State::terminated, State::error});
constexpr unsigned kSettable = mask({State::instantiated, State::initializationMode, State::stepComplete});
constexpr unsigned kStatusQuery =
    mask({State::stepComplete, State::stepInProgress, State::stepFailed, State::terminated});

inline const char* stateName(State s) {
  switch (s) {
    case State::instantiated: return "instantiated";
    case State::initializationMode: return "initializationMode";
    case State::stepComplete: return "stepComplete";
    case State::stepInProgress: return "stepInProgress";
    case State::stepFailed: return "stepFailed";
    case State::stepCanceled: return "stepCanceled";
    case State::terminated: return "terminated";
    case State::error: return "error";
    case State::fatal: return "fatal";
  }
  return "?";
}

// A complete snapshot: framework state, every bound variable, the model's internal state.
struct Snapshot {
  State state;
  double time;
  bool dirty;
  bool terminateRequested;
  std::vector<std::uint8_t> variables;  // bound values, in table order
  std::vector<double> inputDerivatives;
  double inputDerivativeTime;
  std::vector<std::uint8_t> model;
};

struct Instance {
  std::string name;
  fmi2CallbackLogger logger = nullptr;
  fmi2ComponentEnvironment env = nullptr;
  bool loggingOn = false;
  std::vector<bool> categoryOn;  // parallel to modelInfo().logCategories
  std::string resourceDir;
  State state = State::instantiated;
  std::unique_ptr<ff::Model> model;
  double tStart = 0.0;
  double time = 0.0;
  bool stopTimeDefined = false;
  double tStop = 0.0;
  bool dirty = true;  // inputs/parameters changed since outputs were last computed
  fmi2Status lastStepStatus = fmi2OK;
  // Variable table entry by value reference (nullptr: none): get/set look up in O(1), not by
  // scanning the table (an FMU with hundreds of variables is read every step).
  std::vector<const ff::VariableInfo*> byVr;
  bool derivativesSet = false;  // input derivatives may be non-zero (cleared after a step)

  void log(fmi2Status status, const char* category, const std::string& msg) const {
    if (!logger) return;
    const bool always = status == fmi2Error || status == fmi2Fatal || status == fmi2Warning;
    if (!always) {
      if (!loggingOn) return;
      const ff::ModelInfo& info = ff::modelInfo();
      bool on = false;
      for (std::size_t i = 0; i < info.nLogCategories; ++i)
        if (std::strcmp(info.logCategories[i], category) == 0) on = categoryOn[i];
      if (!on) return;
    }
    // The message is a printf format for the importer: escape '%' so it prints verbatim.
    std::string escaped;
    for (char ch : msg) {
      escaped += ch;
      if (ch == '%') escaped += '%';
    }
    logger(env, name.c_str(), status, category, escaped.c_str());
  }
  void error(const std::string& msg) const { log(fmi2Error, "logStatusError", msg); }
};

inline Instance* asInstance(fmi2Component c) {
  return static_cast<Instance*>(c);
}

// Logs that `call` is not allowed in the current state; returns false. Cold and out of line so
// that the check below stays a few instructions in every call (a cheap FMU's step is ~100).
[[gnu::cold, gnu::noinline]] inline bool refuse(Instance* inst, const char* call) {
  if (inst) inst->error(std::string(call) + ": not allowed in state '" + stateName(inst->state) + "'");
  return false;
}

// Checks that `call` is allowed now; logs and returns false otherwise.
inline bool allowed(Instance* inst, const char* call, unsigned allowedMask) {
  if (inst && (static_cast<unsigned>(inst->state) & allowedMask)) return true;
  return refuse(inst, call);
}

// Logs msg() as an error and returns fmi2Error (out of line: the message is built only on failure).
template <class Msg>
[[gnu::cold, gnu::noinline]] fmi2Status fail(const Instance* inst, const Msg& msg) {
  inst->error(msg());
  return fmi2Error;
}

// The variable table by value reference. Of aliases (same vr) the one that can be set (input,
// parameter) is kept: its causality and variability decide what fmi2Set* accepts, whatever the
// table order. Value references are dense in the generated tables (generate_variables.py).
inline std::vector<const ff::VariableInfo*> indexByVr() {
  const ff::ModelInfo& info = ff::modelInfo();
  auto settable = [](const ff::VariableInfo* v) {
    return v->causality == ff::Causality::input || v->causality == ff::Causality::parameter;
  };
  std::vector<const ff::VariableInfo*> byVr;
  for (std::size_t i = 0; i < info.nVariables; ++i) {
    const std::size_t vr = info.variables[i].vr;
    if (vr >= byVr.size()) byVr.resize(vr + 1, nullptr);
    const ff::VariableInfo*& slot = byVr[vr];
    if (!slot || (!settable(slot) && settable(&info.variables[i]))) slot = &info.variables[i];
  }
  return byVr;
}

inline const ff::VariableInfo* lookup(const Instance* inst, fmi2ValueReference vr, ff::Type type) {
  const ff::VariableInfo* v = vr < inst->byVr.size() ? inst->byVr[vr] : nullptr;
  return v && v->type == type ? v : nullptr;
}

// Runs f, mapping exceptions to FMI statuses; a failure inside the model moves to `onError`.
template <class F>
fmi2Status guarded(Instance* inst, const char* call, F&& f, State onError = State::error) {
  try {
    return f();
  } catch (const ff::Discard& e) {
    inst->log(fmi2Discard, "logStatusDiscard", std::string(call) + ": " + e.what());
    return fmi2Discard;
  } catch (const flexflight::StepFailure& e) {
    // The error kinds of the cores (flexflight/errors.hpp), mapped here once for every FMU: a
    // step that failed but may be retried is fmi2Discard; anything else (ConfigurationError
    // included, below as std::exception) is fmi2Error.
    if (std::strcmp(call, "fmi2DoStep") == 0) {
      inst->log(fmi2Discard, "logStatusDiscard", std::string(call) + ": " + e.what());
      return fmi2Discard;
    }
    inst->error(std::string(call) + ": " + e.what());
    inst->state = onError;
    return fmi2Error;
  } catch (const ff::Error& e) {
    inst->error(std::string(call) + ": " + e.what());
    inst->state = onError;
    return fmi2Error;
  } catch (const std::bad_alloc&) {
    inst->log(fmi2Fatal, "logStatusFatal", std::string(call) + ": out of memory");
    inst->state = State::fatal;
    return fmi2Fatal;
  } catch (const std::exception& e) {
    inst->error(std::string(call) + ": " + e.what());
    inst->state = onError;
    return fmi2Error;
  } catch (...) {
    inst->error(std::string(call) + ": unknown exception");
    inst->state = onError;
    return fmi2Error;
  }
}

}  // namespace flexflight::fmi2::detail
