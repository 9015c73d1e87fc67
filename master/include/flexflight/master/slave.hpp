// The master's view of one co-simulation participant. Coupling algorithms see only this
// interface, never FMI types or versions (as libcosim's slave abstraction): FmuSlave implements
// it for FMI 2.0 Co-Simulation FMUs; tests may implement it directly.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flexflight/master/error.hpp"

namespace flexflight::master {

enum class VarType { Real, Integer, Boolean, String };
enum class Causality { parameter, calculatedParameter, input, output, local, independent };
enum class Variability { constant, fixed, tunable, discrete, continuous };

struct VariableDescription {
  std::string name;
  unsigned vr = 0;
  VarType type = VarType::Real;
  Causality causality = Causality::local;
  Variability variability = Variability::continuous;
  std::optional<std::string> start;
  std::string unit;
  std::string description;
};

// Outcome of a step: ok, or discarded (the slave refuses this step size; the master may restore
// a saved state and retry smaller). Errors are thrown as flexflight::master::Error.
enum class StepOutcome { ok, discard };

// Opaque snapshot of a slave's state (FMU state or serialized bytes).
struct SlaveState {
  virtual ~SlaveState() = default;
};

class Slave {
 public:
  virtual ~Slave() = default;
  virtual const std::string& name() const = 0;  // instance name in the scenario
  virtual const std::vector<VariableDescription>& variables() const = 0;
  // nullptr if no such variable.
  const VariableDescription* find(const std::string& variableName) const;

  virtual void setupExperiment(double tStart, std::optional<double> tStop) = 0;
  virtual void enterInitialization() = 0;
  virtual void exitInitialization() = 0;
  virtual StepOutcome doStep(double t, double h) = 0;
  virtual void terminate() = 0;

  virtual void getReal(const std::vector<unsigned>& vrs, std::vector<double>& values) = 0;
  virtual void setReal(const std::vector<unsigned>& vrs, const std::vector<double>& values) = 0;
  virtual void getInteger(const std::vector<unsigned>& vrs, std::vector<int>& values) = 0;
  virtual void setInteger(const std::vector<unsigned>& vrs, const std::vector<int>& values) = 0;
  virtual void getBoolean(const std::vector<unsigned>& vrs, std::vector<bool>& values) = 0;
  virtual void setBoolean(const std::vector<unsigned>& vrs, const std::vector<bool>& values) = 0;
  virtual void getString(const std::vector<unsigned>& vrs, std::vector<std::string>& values) = 0;
  virtual void setString(const std::vector<unsigned>& vrs, const std::vector<std::string>& values) = 0;

  // Input interpolation over the next step (fmi2SetRealInputDerivatives): input vrs[k] then varies
  // as u + values[k] (t - t_n) within the step (orders[k] = 1 is all FlexFlight FMUs take).
  // Slaves that cannot (canInterpolateInputs() false) throw Error.
  virtual bool canInterpolateInputs() const { return false; }
  virtual void setRealInputDerivatives(const std::vector<unsigned>& /*vrs*/, const std::vector<int>& /*orders*/,
                                       const std::vector<double>& /*values*/) {
    throw Error(name() + ": cannot interpolate inputs (canInterpolateInputs is false)");
  }

  // State handling (for rollback/checkpointing); canSaveState() false -> these throw.
  virtual bool canSaveState() const = 0;
  virtual std::unique_ptr<SlaveState> saveState() = 0;
  virtual void restoreState(const SlaveState&) = 0;
  virtual std::vector<std::uint8_t> serializeState(const SlaveState&) = 0;
  virtual std::unique_ptr<SlaveState> deserializeState(const std::vector<std::uint8_t>&) = 0;
};

}  // namespace flexflight::master
