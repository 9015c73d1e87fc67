// fmi2GetFMUstate and friends: snapshots of an instance (framework state, every bound variable,
// the model's own state) and their serialized form.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "fmi2/fmi2Functions.h"
#include "fmi2/slave.hpp"
#include "instance.hpp"

namespace ff = flexflight::fmi2;
using namespace flexflight::fmi2::detail;

namespace {

void snapshotVariables(const ff::Model& model, ff::StateWriter& w) {
  const ff::ModelInfo& info = ff::modelInfo();
  const auto& b = model.bindings();
  for (std::size_t i = 0; i < info.nVariables; ++i) {
    const ff::VariableInfo& v = info.variables[i];
    const void* p = b[v.vr].ptr;
    switch (v.type) {
      case ff::Type::Real: w.put(*static_cast<const double*>(p)); break;
      case ff::Type::Integer: w.put(*static_cast<const int*>(p)); break;
      case ff::Type::Boolean: w.put(*static_cast<const bool*>(p)); break;
      case ff::Type::String: w.put(*static_cast<const std::string*>(p)); break;
    }
  }
}

void restoreVariables(ff::Model& model, ff::StateReader& r) {
  const ff::ModelInfo& info = ff::modelInfo();
  const auto& b = model.bindings();
  for (std::size_t i = 0; i < info.nVariables; ++i) {
    const ff::VariableInfo& v = info.variables[i];
    void* p = b[v.vr].ptr;
    switch (v.type) {
      case ff::Type::Real: r.get(*static_cast<double*>(p)); break;
      case ff::Type::Integer: r.get(*static_cast<int*>(p)); break;
      case ff::Type::Boolean: r.get(*static_cast<bool*>(p)); break;
      case ff::Type::String: r.get(*static_cast<std::string*>(p)); break;
    }
  }
}

Snapshot takeSnapshot(const Instance* inst) {
  Snapshot s;
  s.state = inst->state;
  s.time = inst->time;
  s.dirty = inst->dirty;
  s.terminateRequested = inst->model->terminateRequested();
  ff::StateWriter vars;
  snapshotVariables(*inst->model, vars);
  s.variables = std::move(vars.bytes());
  s.inputDerivatives = inst->model->inputDerivatives();
  s.inputDerivativeTime = inst->model->inputDerivativeTime();
  ff::StateWriter m;
  inst->model->saveState(m);
  s.model = std::move(m.bytes());
  return s;
}

void applySnapshot(Instance* inst, const Snapshot& s) {
  ff::StateReader vars(s.variables.data(), s.variables.size());
  restoreVariables(*inst->model, vars);
  ff::StateReader m(s.model.data(), s.model.size());
  inst->model->loadState(m);
  inst->model->inputDerivatives() = s.inputDerivatives;
  inst->derivativesSet = true;  // conservatively: cleared after the next step
  inst->model->inputDerivativeTime() = s.inputDerivativeTime;
  inst->model->setTerminateRequested(s.terminateRequested);
  inst->state = s.state;
  inst->time = s.time;
  inst->dirty = s.dirty;
}

// Bytes of bound values as snapshotVariables writes them for this model, else Error (checked
// when a state is deserialized, so that fmi2SetFMUstate never applies half of one).
void checkVariables(const std::vector<std::uint8_t>& bytes) {
  const ff::ModelInfo& info = ff::modelInfo();
  ff::StateReader r(bytes.data(), bytes.size());
  for (std::size_t i = 0; i < info.nVariables; ++i) {
    switch (info.variables[i].type) {
      case ff::Type::Real: r.get<double>(); break;
      case ff::Type::Integer: r.get<int>(); break;
      case ff::Type::Boolean: r.get<bool>(); break;
      case ff::Type::String: r.getString(); break;
    }
  }
  if (!r.atEnd()) throw ff::Error("FMU state: variable values do not match this model's variables");
}

// A state fmi2GetFMUstate can snapshot (never stepInProgress or fatal: an instance set to those
// refused fmi2FreeFMUstate, and the state leaked; found by tests/fuzz fmu_state).
bool isState(unsigned s) {
  for (State k : {State::instantiated, State::initializationMode, State::stepComplete, State::stepFailed,
                  State::stepCanceled, State::terminated, State::error})
    if (s == static_cast<unsigned>(k)) return true;
  return false;
}

// Serialized layout: magic, GUID, then the snapshot fields.
constexpr std::uint32_t kMagic = 0x31534646;  // "FFS1"

}  // namespace

extern "C" {

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  Instance* inst = asInstance(c);
  if (!allowed(inst, "fmi2GetFMUstate", kAfterInstantiation)) return fmi2Error;
  if (!state) {
    inst->error("fmi2GetFMUstate: null FMUstate pointer");
    return fmi2Error;
  }
  return guarded(
      inst, "fmi2GetFMUstate",
      [&] {
        auto snap = std::make_unique<Snapshot>(takeSnapshot(inst));
        if (*state) delete static_cast<Snapshot*>(*state);  // the standard lets the importer reuse a state
        *state = snap.release();
        return fmi2OK;
      },
      inst->state);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  Instance* inst = asInstance(c);
  if (!allowed(inst, "fmi2SetFMUstate", kAfterInstantiation)) return fmi2Error;
  if (!state) {
    inst->error("fmi2SetFMUstate: null FMUstate");
    return fmi2Error;
  }
  return guarded(inst, "fmi2SetFMUstate", [&] {
    applySnapshot(inst, *static_cast<const Snapshot*>(state));
    return fmi2OK;
  });
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  Instance* inst = asInstance(c);
  if (!allowed(inst, "fmi2FreeFMUstate", kAfterInstantiation)) return fmi2Error;
  if (state && *state) {
    delete static_cast<Snapshot*>(*state);
    *state = nullptr;
  }
  return fmi2OK;
}

namespace {
std::vector<std::uint8_t> serialize(const Snapshot& s) {
  ff::StateWriter w;
  w.put(kMagic);
  w.put(std::string(ff::modelInfo().guid));
  w.put(static_cast<unsigned>(s.state));
  w.put(s.time);
  w.put(s.dirty);
  w.put(s.terminateRequested);
  w.put(s.variables);
  w.put(s.inputDerivatives);
  w.put(s.inputDerivativeTime);
  w.put(s.model);
  return std::move(w.bytes());
}
}  // namespace

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
  Instance* inst = asInstance(c);
  if (!allowed(inst, "fmi2SerializedFMUstateSize", kAfterInstantiation)) return fmi2Error;
  if (!state || !size) {
    inst->error("fmi2SerializedFMUstateSize: null FMUstate or size pointer");
    return fmi2Error;
  }
  return guarded(
      inst, "fmi2SerializedFMUstateSize",
      [&] {
        *size = serialize(*static_cast<const Snapshot*>(state)).size();
        return fmi2OK;
      },
      inst->state);
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
  Instance* inst = asInstance(c);
  if (!allowed(inst, "fmi2SerializeFMUstate", kAfterInstantiation)) return fmi2Error;
  if (!state || !bytes) {
    inst->error("fmi2SerializeFMUstate: null FMUstate or buffer");
    return fmi2Error;
  }
  return guarded(
      inst, "fmi2SerializeFMUstate",
      [&] {
        const auto data = serialize(*static_cast<const Snapshot*>(state));
        if (size < data.size())
          throw ff::Error("buffer of " + std::to_string(size) + " bytes is smaller than the state (" +
                          std::to_string(data.size()) + " bytes, see fmi2SerializedFMUstateSize)");
        std::memcpy(bytes, data.data(), data.size());
        return fmi2OK;
      },
      inst->state);
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* state) {
  Instance* inst = asInstance(c);
  if (!allowed(inst, "fmi2DeSerializeFMUstate", kAfterInstantiation)) return fmi2Error;
  if (!state || (!bytes && size > 0)) {
    inst->error("fmi2DeSerializeFMUstate: null buffer or FMUstate pointer");
    return fmi2Error;
  }
  return guarded(
      inst, "fmi2DeSerializeFMUstate",
      [&] {
        ff::StateReader r(reinterpret_cast<const std::uint8_t*>(bytes), size);
        std::uint32_t magic = 0;
        r.get(magic);
        if (magic != kMagic) throw ff::Error("the bytes are not a serialized FlexFlight FMU state");
        std::string guid;
        r.get(guid);
        if (guid != ff::modelInfo().guid)
          throw ff::Error("the state was serialized by another FMU (GUID " + guid + ")");
        auto s = std::make_unique<Snapshot>();
        unsigned st = 0;
        r.get(st);
        if (!isState(st)) throw ff::Error("FMU state: unknown instance state " + std::to_string(st));
        s->state = static_cast<State>(st);
        r.get(s->time);
        if (!std::isfinite(s->time)) throw ff::Error("FMU state: time is not finite");
        r.get(s->dirty);
        r.get(s->terminateRequested);
        r.get(s->variables);
        checkVariables(s->variables);
        r.get(s->inputDerivatives);
        if (s->inputDerivatives.size() != inst->model->inputDerivatives().size())
          throw ff::Error("FMU state: " + std::to_string(s->inputDerivatives.size()) +
                          " input derivatives, this model has " +
                          std::to_string(inst->model->inputDerivatives().size()));
        r.get(s->inputDerivativeTime);
        r.get(s->model);
        if (!r.atEnd()) throw ff::Error("FMU state: trailing bytes after the state");
        if (*state) delete static_cast<Snapshot*>(*state);
        *state = s.release();
        return fmi2OK;
      },
      inst->state);
}

}  // extern "C"
