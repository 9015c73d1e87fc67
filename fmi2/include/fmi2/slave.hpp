// The C++ slave framework shared by every FlexFlight FMU.
//
// An FMU implements a Model: it binds storage to the value references of its model description
// (the table generated from modelDescriptions/<name>.xml), and overrides initialize/step and,
// if it has internal state beyond its variables, saveState/loadState. Everything FMI-specific
// (state machine, value-reference lookup, causality/variability checks, NaN rejection, logging,
// FMU-state snapshots and their serialization) lives in fmi2/src and nowhere else.
//
// Every model description must declare these log categories, which the framework uses:
// logEvents, logStatusWarning, logStatusDiscard, logStatusError, logStatusFatal, logAll.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "flexflight/byte_stream.hpp"

namespace flexflight::fmi2 {

enum class Type { Real, Integer, Boolean, String };
enum class Causality { parameter, calculatedParameter, input, output, local, independent };
enum class Variability { constant, fixed, tunable, discrete, continuous };
enum class Initial { none, exact, approx, calculated };

// One scalar variable, as declared in the model description (generated, never hand-written).
struct VariableInfo {
  const char* name;
  unsigned vr;
  Type type;
  Causality causality;
  Variability variability;
  Initial initial;
  const char* start;  // start attribute as written in the XML, nullptr if none
};

// Everything the framework needs to know about one FMU (generated from the XML).
struct ModelInfo {
  const char* modelIdentifier;
  const char* guid;
  const VariableInfo* variables;
  std::size_t nVariables;
  const char* const* logCategories;
  std::size_t nLogCategories;
};

// Raised by a model to refuse a call. The framework turns it into the FMI status and logs the
// message (which should name the variable, file or value at fault).
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// doStep could not complete this step (e.g. inner solver did not converge); the importer may
// retry with a smaller step after restoring a state. Maps to fmi2Discard.
struct Discard : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Byte streams for FMU-state snapshots (flexflight/byte_stream.hpp): trivially copyable values
// raw, vectors and strings with their count; snapshots are for the same binary on the same
// platform, as the standard allows. A truncated snapshot throws Error.
using StateWriter = flexflight::ByteWriter;
class StateReader : public flexflight::ByteReader<Error> {
 public:
  StateReader(const std::uint8_t* data, std::size_t size) : ByteReader(data, size, "FMU state") {}
};

// What a model is given at instantiation.
struct Context {
  std::string instanceName;
  std::string resourceDirectory;  // local path decoded from fmuResourceLocation ("" if none)
  // Logs through the importer's callback if the category is enabled. status: 0 ok, 1 warning,
  // 3 error (fmi2Status values); category must be one declared in the model description.
  std::function<void(int status, const char* category, const std::string& message)> log;
};

// Base class of every FMU model core adapter (the FMU's fmu/ folder).
class Model {
 public:
  explicit Model(Context ctx) : ctx_(std::move(ctx)) {}
  virtual ~Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  // --- binding (call in the constructor, once per variable of the model description) ---
  void bind(unsigned vr, double* storage);
  void bind(unsigned vr, int* storage);
  void bind(unsigned vr, bool* storage);
  void bind(unsigned vr, std::string* storage);

  // --- hooks, called by the framework ---
  // fmi2SetupExperiment.
  virtual void setupExperiment(double /*tStart*/, bool /*stopTimeDefined*/, double /*tStop*/) {}
  // fmi2ExitInitializationMode: parameters and initial inputs are final; build the core,
  // compute initial outputs. Throw Error with a message naming the bad parameter.
  // Also called during initialization mode when an importer reads values after setting some,
  // so it must be idempotent (rebuild from parameters, never accumulate).
  virtual void initialize(double tStart) = 0;
  // fmi2DoStep from t to t+h. Inputs were set before; update outputs at t+h.
  virtual void step(double t, double h) = 0;
  // Called after inputs change outside doStep when outputs depend directly on inputs
  // (direct feedthrough). Default: nothing.
  virtual void updateOutputs() {}
  // Internal state that is not held in bound variables (integrator state, histories).
  virtual void saveState(StateWriter&) const {}
  virtual void loadState(StateReader&) {}

  // Linear input extrapolation (fmi2SetRealInputDerivatives, order 1): the value of input vr at
  // time tau within the current step, u(t) + du/dt (tau - t). Returns the bound value if no
  // derivative was set.
  double inputAt(unsigned vr, double tau) const;

  // Ask the importer to end the simulation (e.g. ground impact): the current fmi2DoStep
  // returns fmi2Discard and fmi2GetBooleanStatus(fmi2Terminated) answers true.
  void requestTerminate(const std::string& reason) {
    terminateRequested_ = true;
    logInfo("simulation end requested: " + reason);
  }
  bool terminateRequested() const { return terminateRequested_; }

  const Context& context() const { return ctx_; }
  // The file a String parameter names: an absolute path as is; a relative one is looked up in
  // the FMU's resources folder, then the working directory. Throws Error naming the parameter.
  std::string resolveFile(const char* parameter, const std::string& file) const;
  void logInfo(const std::string& msg) const { log(0, "logEvents", msg); }
  void logWarning(const std::string& msg) const { log(1, "logStatusWarning", msg); }
  void log(int status, const char* category, const std::string& msg) const {
    if (ctx_.log) ctx_.log(status, category, msg);
  }

  // --- used by the framework ---
  struct Binding {
    Type type{};
    void* ptr = nullptr;
  };
  const std::vector<Binding>& bindings() const { return bindings_; }    // index = vr
  std::vector<double>& inputDerivatives() { return inputDerivative_; }  // index = vr
  const std::vector<double>& inputDerivatives() const { return inputDerivative_; }
  double& inputDerivativeTime() { return inputDerivativeTime_; }
  double inputDerivativeTime() const { return inputDerivativeTime_; }
  void setTerminateRequested(bool v) { terminateRequested_ = v; }

 private:
  void bindAny(unsigned vr, Type type, void* ptr);
  Context ctx_;
  std::vector<Binding> bindings_;
  std::vector<double> inputDerivative_;
  double inputDerivativeTime_ = 0.0;
  bool terminateRequested_ = false;
};

}  // namespace flexflight::fmi2

// Each FMU defines these two (in its fmu/ folder); fmi2/src/fmi2_functions.cpp calls them.
namespace flexflight::fmi2 {
const ModelInfo& modelInfo();
std::unique_ptr<Model> createModel(Context ctx);
}  // namespace flexflight::fmi2
