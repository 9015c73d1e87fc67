// An FMI 2.0 Co-Simulation FMU as a master Slave: Fmu is the unpacked, parsed and loaded FMU
// (archive + modelDescription + dlopen'ed binary with every fmi2 function resolved), shared by
// all its instances; FmuSlave is one fmi2Instantiate'd instance. Every fmi2 call is checked:
// fmi2Error/fmi2Fatal throw Error("<instance>: fmi2DoStep(t=.., h=..) returned fmi2Error: <last
// message the FMU logged>"), fmi2Warning is logged, fmi2Discard from fmi2DoStep is
// StepOutcome::discard.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "flexflight/master/fmu_archive.hpp"
#include "flexflight/master/model_description.hpp"
#include "flexflight/master/slave.hpp"

namespace flexflight::master {

namespace detail {
struct Fmi2Api;
struct FmuState;
struct Callbacks;
}  // namespace detail

// fmi2Status of a log message (same order as fmi2Status).
enum class LogLevel { ok, warning, discard, error, fatal, pending };
const char* toString(LogLevel);

struct LogRecord {
  std::string instance;
  LogLevel level = LogLevel::ok;
  std::string category;
  std::string message;  // formatted, "#r12#" references replaced by variable names
};
using LogSink = std::function<void(const LogRecord&)>;

// Writes "[instance] level category: message" lines for records at or above minLevel.
LogSink streamLogSink(std::ostream& os, LogLevel minLevel = LogLevel::ok);

class FmuSlave;

struct FmuSlaveOptions {
  bool loggingOn = false;                  // fmi2Instantiate's loggingOn
  std::vector<std::string> logCategories;  // if non-empty (and loggingOn): fmi2SetDebugLogging
  bool visible = false;
  std::optional<double> tolerance;  // passed to fmi2SetupExperiment if set
};

class Fmu : public std::enable_shared_from_this<Fmu> {
 public:
  // Unpack, parse modelDescription.xml, check it is a Co-Simulation FMU with a GUID, load the
  // binary. Throws Error naming the FMU file and what is wrong.
  static std::shared_ptr<Fmu> open(const std::string& fmuPath);
  // Load the binary of an already unpacked and parsed FMU.
  static std::shared_ptr<Fmu> load(std::shared_ptr<const FmuArchive> archive,
                                   std::shared_ptr<const ModelDescription> md);
  ~Fmu();
  Fmu(const Fmu&) = delete;
  Fmu& operator=(const Fmu&) = delete;

  const ModelDescription& modelDescription() const { return *md_; }
  const FmuArchive& archive() const { return *archive_; }
  const std::string& fmuPath() const { return archive_->fmuPath(); }
  const std::string& libraryPath() const { return libraryPath_; }
  std::size_t functionCount() const;  // fmi2 functions resolved

  std::unique_ptr<FmuSlave> instantiate(const std::string& instanceName, LogSink sink = {},
                                        const FmuSlaveOptions& options = {}) const;

  const detail::Fmi2Api& api() const { return *api_; }

 private:
  Fmu();
  std::shared_ptr<const FmuArchive> archive_;
  std::shared_ptr<const ModelDescription> md_;
  std::string libraryPath_;
  void* handle_ = nullptr;
  std::unique_ptr<detail::Fmi2Api> api_;
};

class FmuSlave final : public Slave {
 public:
  // fmi2Instantiate (Co-Simulation) with fmuResourceLocation file://<dir>/resources. An empty
  // sink logs to std::cerr.
  FmuSlave(std::shared_ptr<const Fmu> fmu, std::string instanceName, LogSink sink = {},
           const FmuSlaveOptions& options = {});
  ~FmuSlave() override;  // fmi2Terminate if initialized and not terminated, fmi2FreeInstance
  FmuSlave(const FmuSlave&) = delete;
  FmuSlave& operator=(const FmuSlave&) = delete;

  const std::string& name() const override { return name_; }
  const std::vector<VariableDescription>& variables() const override { return variables_; }
  const ModelDescription& modelDescription() const { return fmu_->modelDescription(); }
  const Fmu& fmu() const { return *fmu_; }

  void setupExperiment(double tStart, std::optional<double> tStop) override;
  void enterInitialization() override;
  void exitInitialization() override;
  StepOutcome doStep(double t, double h) override;
  void terminate() override;
  void reset();  // fmi2Reset: back to the instantiated state

  void getReal(const std::vector<unsigned>& vrs, std::vector<double>& values) override;
  void setReal(const std::vector<unsigned>& vrs, const std::vector<double>& values) override;
  void getInteger(const std::vector<unsigned>& vrs, std::vector<int>& values) override;
  void setInteger(const std::vector<unsigned>& vrs, const std::vector<int>& values) override;
  void getBoolean(const std::vector<unsigned>& vrs, std::vector<bool>& values) override;
  void setBoolean(const std::vector<unsigned>& vrs, const std::vector<bool>& values) override;
  void getString(const std::vector<unsigned>& vrs, std::vector<std::string>& values) override;
  void setString(const std::vector<unsigned>& vrs, const std::vector<std::string>& values) override;

  bool canInterpolateInputs() const override;  // the model description's canInterpolateInputs
  void setRealInputDerivatives(const std::vector<unsigned>& vrs, const std::vector<int>& orders,
                               const std::vector<double>& values) override;

  bool canSaveState() const override;
  std::unique_ptr<SlaveState> saveState() override;
  void restoreState(const SlaveState&) override;
  std::vector<std::uint8_t> serializeState(const SlaveState&) override;
  std::unique_ptr<SlaveState> deserializeState(const std::vector<std::uint8_t>&) override;

  // Last message the FMU logged with fmi2Error/fmi2Fatal (else its last message), or "".
  const std::string& lastMessage() const;

  // Used by the C logger callback.
  void log(int status, const char* category, const char* message);

 private:
  friend struct detail::FmuState;
  enum class Phase { instantiated, initializing, initialized, terminated, failed, fatal };

  void prepareCall();
  // Nothing for fmi2OK (the hot path builds no std::function); else report(): a warning is
  // logged, anything worse throws Error naming the call.
  template <class Call>
  void check(int status, const Call& call) {
    if (status != 0) report(status, call);
  }
  void report(int status, const std::function<std::string()>& call);
  std::string names(VarType type, const std::vector<unsigned>& vrs) const;
  void freeState(detail::FmuState& s);
  std::string expandReferences(const std::string& msg) const;

  std::shared_ptr<const Fmu> fmu_;
  std::string name_;
  LogSink sink_;
  std::vector<VariableDescription> variables_;
  std::unique_ptr<detail::Callbacks> callbacks_;  // must outlive the instance
  void* component_ = nullptr;
  std::optional<double> tolerance_;
  Phase phase_ = Phase::instantiated;
  std::string lastError_, lastAny_;
  std::set<detail::FmuState*> liveStates_;
};

// Unpack, parse, check and load an FMU and instantiate it once.
std::unique_ptr<FmuSlave> loadFmu(const std::string& fmuPath, const std::string& instanceName, LogSink sink = {});

}  // namespace flexflight::master
