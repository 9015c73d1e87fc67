// Fmu (dlopen + symbol table) and FmuSlave (one checked fmi2 instance).
#include "flexflight/master/fmu_slave.hpp"

#include <dlfcn.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "flexflight/master/error.hpp"
#include "flexflight/master/validate.hpp"
#include "fmi2_api.hpp"

namespace flexflight::master {

namespace fs = std::filesystem;

const char* toString(LogLevel l) {
  switch (l) {
    case LogLevel::ok: return "ok";
    case LogLevel::warning: return "warning";
    case LogLevel::discard: return "discard";
    case LogLevel::error: return "error";
    case LogLevel::fatal: return "fatal";
    case LogLevel::pending: return "pending";
  }
  return "?";
}

LogSink streamLogSink(std::ostream& os, LogLevel minLevel) {
  return [&os, minLevel](const LogRecord& r) {
    if (r.level < minLevel) return;
    os << '[' << r.instance << "] " << toString(r.level);
    if (!r.category.empty()) os << ' ' << r.category;
    os << ": " << r.message << '\n';
  };
}

namespace detail {

struct Callbacks {
  fmi2CallbackFunctions functions;
};

// A saved fmi2FMUstate; freed with its instance if the instance goes first.
struct FmuState final : SlaveState {
  FmuSlave* owner = nullptr;
  fmi2FMUstate state = nullptr;
  ~FmuState() override {
    if (owner) owner->freeState(*this);
  }
};

}  // namespace detail

namespace {

const char* statusName(int s) {
  switch (s) {
    case fmi2OK: return "fmi2OK";
    case fmi2Warning: return "fmi2Warning";
    case fmi2Discard: return "fmi2Discard";
    case fmi2Error: return "fmi2Error";
    case fmi2Fatal: return "fmi2Fatal";
    case fmi2Pending: return "fmi2Pending";
  }
  return "an invalid fmi2Status";
}

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return buf;
}

void fmuLogger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status, fmi2String category,
               fmi2String message, ...) {
  std::string text;
  if (message) {
    va_list args;
    va_start(args, message);
    va_list copy;
    va_copy(copy, args);
    int n = std::vsnprintf(nullptr, 0, message, copy);
    va_end(copy);
    if (n >= 0) {
      std::vector<char> buf(static_cast<std::size_t>(n) + 1);
      std::vsnprintf(buf.data(), buf.size(), message, args);
      text.assign(buf.data(), static_cast<std::size_t>(n));
    } else {
      text = message;
    }
    va_end(args);
  }
  if (env) {
    static_cast<FmuSlave*>(env)->log(status, category, text.c_str());
  } else {  // an FMU that does not pass our environment back: still show the message
    std::fprintf(stderr, "[%s] %s %s: %s\n", instanceName ? instanceName : "?", statusName(status),
                 category ? category : "", text.c_str());
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Fmu

Fmu::Fmu() = default;

Fmu::~Fmu() {
  if (handle_) dlclose(handle_);
}

std::size_t Fmu::functionCount() const {
  std::size_t n = 0;
#define FLEXFLIGHT_COUNT(f) ++n;
  FLEXFLIGHT_FMI2_CS_FUNCTIONS(FLEXFLIGHT_COUNT)
#undef FLEXFLIGHT_COUNT
  return n;
}

std::shared_ptr<Fmu> Fmu::open(const std::string& fmuPath) {
  auto archive = std::make_shared<const FmuArchive>(fmuPath);
  const std::string mdPath = archive->modelDescriptionPath();
  if (!fs::is_regular_file(mdPath)) throw Error(fmuPath + ": no modelDescription.xml at the root of the archive");
  std::shared_ptr<const ModelDescription> md;
  try {
    md =
        std::make_shared<const ModelDescription>(parseModelDescriptionString(readFile(mdPath), "modelDescription.xml"));
  } catch (const Error& e) {
    throw Error(fmuPath + ": " + e.what());
  }
  if (md->fmiVersion != "2.0")
    throw Error(fmuPath + ": modelDescription.xml: fmiVersion=\"" + md->fmiVersion + "\", only FMI 2.0 is supported");
  if (!md->coSimulation)
    throw Error(fmuPath +
                ": modelDescription.xml has no <CoSimulation> element; only Co-Simulation FMUs can be imported");
  if (md->guid.empty()) throw Error(fmuPath + ": modelDescription.xml: guid is empty");
  return load(std::move(archive), std::move(md));
}

std::shared_ptr<Fmu> Fmu::load(std::shared_ptr<const FmuArchive> archive, std::shared_ptr<const ModelDescription> md) {
  if (!md->coSimulation)
    throw Error(archive->fmuPath() +
                ": modelDescription.xml has no <CoSimulation> element; only Co-Simulation FMUs can be imported");
  const std::string& id = md->coSimulation->modelIdentifier;
  if (!isCIdentifier(id))  // it names the .so: keep it from pointing anywhere else
    throw Error(archive->fmuPath() + ": modelDescription.xml: modelIdentifier \"" + id +
                "\" is not a valid C identifier");
  std::shared_ptr<Fmu> fmu(new Fmu());
  fmu->archive_ = std::move(archive);
  fmu->md_ = std::move(md);
  const std::string rel = "binaries/linux64/" + id + ".so";
  fmu->libraryPath_ = fmu->archive_->directory() + "/" + rel;
  const std::string& fmuPath = fmu->archive_->fmuPath();
  if (!fs::is_regular_file(fmu->libraryPath_)) {
    std::string platforms;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fmu->archive_->directory() + "/binaries", ec))
      platforms += (platforms.empty() ? "" : ", ") + e.path().filename().string();
    throw Error(fmuPath + ": " + rel + " not found (binaries present: " + (platforms.empty() ? "none" : platforms) +
                ")");
  }
  dlerror();
  fmu->handle_ = dlopen(fmu->libraryPath_.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!fmu->handle_) {
    const char* why = dlerror();
    throw Error(fmuPath + ": cannot load " + rel + ": " + (why ? why : "dlopen failed"));
  }
  fmu->api_ = std::make_unique<detail::Fmi2Api>();
  std::string missing;
#define FLEXFLIGHT_RESOLVE(f)                                                      \
  fmu->api_->f = reinterpret_cast<fmi2##f##TYPE*>(dlsym(fmu->handle_, "fmi2" #f)); \
  if (!fmu->api_->f) missing += std::string(missing.empty() ? "" : ", ") + "fmi2" #f;
  FLEXFLIGHT_FMI2_CS_FUNCTIONS(FLEXFLIGHT_RESOLVE)
#undef FLEXFLIGHT_RESOLVE
  if (!missing.empty()) throw Error(fmuPath + ": " + rel + " does not export " + missing);
  const char* version = fmu->api_->GetVersion();
  if (!version || std::strcmp(version, "2.0") != 0)
    throw Error(fmuPath + ": " + rel + ": fmi2GetVersion() returned \"" + (version ? version : "(null)") +
                "\", expected \"2.0\"");
  const char* platform = fmu->api_->GetTypesPlatform();
  if (!platform || std::strcmp(platform, "default") != 0)
    throw Error(fmuPath + ": " + rel + ": fmi2GetTypesPlatform() returned \"" + (platform ? platform : "(null)") +
                "\", expected \"default\"");
  return fmu;
}

std::unique_ptr<FmuSlave> Fmu::instantiate(const std::string& instanceName, LogSink sink,
                                           const FmuSlaveOptions& options) const {
  return std::make_unique<FmuSlave>(shared_from_this(), instanceName, std::move(sink), options);
}

std::unique_ptr<FmuSlave> loadFmu(const std::string& fmuPath, const std::string& instanceName, LogSink sink) {
  return Fmu::open(fmuPath)->instantiate(instanceName, std::move(sink));
}

// ---------------------------------------------------------------------------------------------
// FmuSlave

FmuSlave::FmuSlave(std::shared_ptr<const Fmu> fmu, std::string instanceName, LogSink sink,
                   const FmuSlaveOptions& options)
    : fmu_(std::move(fmu)), name_(std::move(instanceName)), sink_(std::move(sink)) {
  if (!sink_) sink_ = streamLogSink(std::cerr);
  const ModelDescription& md = fmu_->modelDescription();
  variables_.assign(md.variables.begin(), md.variables.end());
  callbacks_.reset(new detail::Callbacks{{fmuLogger, std::calloc, std::free, nullptr, this}});
  const std::string resources = fmu_->archive().resourcesUri();
  prepareCall();
  component_ = fmu_->api().Instantiate(name_.c_str(), fmi2CoSimulation, md.guid.c_str(), resources.c_str(),
                                       &callbacks_->functions, options.visible, options.loggingOn);
  if (!component_)
    throw Error(name_ + ": fmi2Instantiate(guid=\"" + md.guid + "\", resources=\"" + resources + "\") of " +
                fmu_->fmuPath() + " failed: " + (lastMessage().empty() ? "the FMU logged no message" : lastMessage()));
  if (options.loggingOn && !options.logCategories.empty()) {
    std::vector<fmi2String> cats;
    for (const auto& c : options.logCategories) cats.push_back(c.c_str());
    prepareCall();
    try {
      check(fmu_->api().SetDebugLogging(component_, fmi2True, cats.size(), cats.data()),
            [] { return std::string("fmi2SetDebugLogging"); });
    } catch (...) {  // no destructor runs for a half-built object: free the instance here
      if (phase_ != Phase::fatal) fmu_->api().FreeInstance(component_);
      throw;
    }
  }
  tolerance_ = options.tolerance;
}

FmuSlave::~FmuSlave() {
  const auto& api = fmu_->api();
  for (detail::FmuState* s : liveStates_) {
    if (phase_ != Phase::fatal) api.FreeFMUstate(component_, &s->state);
    s->owner = nullptr;
    s->state = nullptr;
  }
  liveStates_.clear();
  if (phase_ == Phase::fatal) return;  // the standard allows no further call, not even FreeInstance
  if (phase_ == Phase::initializing || phase_ == Phase::initialized) api.Terminate(component_);
  api.FreeInstance(component_);
}

const std::string& FmuSlave::lastMessage() const {
  return lastError_.empty() ? lastAny_ : lastError_;
}

std::string FmuSlave::expandReferences(const std::string& msg) const {
  // FMI 2.0 section 2.1.5: "#r12#" names the Real with value reference 12 (i, b, s likewise);
  // "##" is a literal '#'.
  std::string out;
  for (std::size_t i = 0; i < msg.size(); ++i) {
    if (msg[i] != '#') {
      out += msg[i];
      continue;
    }
    if (i + 1 < msg.size() && msg[i + 1] == '#') {
      out += '#';
      ++i;
      continue;
    }
    std::size_t end = msg.find('#', i + 1);
    if (end != std::string::npos && end > i + 2 && std::strchr("ribs", msg[i + 1]) &&
        msg.find_first_not_of("0123456789", i + 2) == end) {
      const VarType t = msg[i + 1] == 'r'   ? VarType::Real
                        : msg[i + 1] == 'i' ? VarType::Integer
                        : msg[i + 1] == 'b' ? VarType::Boolean
                                            : VarType::String;
      const unsigned vr = static_cast<unsigned>(std::stoul(msg.substr(i + 2, end - i - 2)));
      if (const ModelVariable* v = modelDescription().byValueReference(t, vr)) {
        out += v->name;
        i = end;
        continue;
      }
    }
    out += '#';
  }
  return out;
}

void FmuSlave::log(int status, const char* category, const char* message) {
  LogRecord r;
  r.instance = name_;
  r.level = static_cast<LogLevel>(status >= fmi2OK && status <= fmi2Pending ? status : fmi2Error);
  r.category = category ? category : "";
  r.message = expandReferences(message ? message : "");
  lastAny_ = r.message;
  if (status == fmi2Error || status == fmi2Fatal) lastError_ = r.message;
  try {
    sink_(r);
  } catch (...) {
    // An exception must not unwind through the FMU's C code.
  }
}

void FmuSlave::prepareCall() {
  lastError_.clear();
  lastAny_.clear();
}

static_assert(fmi2OK == 0, "FmuSlave::check tests status != 0");

void FmuSlave::report(int status, const std::function<std::string()>& call) {
  if (status == fmi2Warning) {
    log(fmi2Warning, "flexflight",
        (call() + " returned fmi2Warning" + (lastAny_.empty() ? "" : ": " + lastAny_)).c_str());
    return;
  }
  if (status == fmi2Fatal)
    phase_ = Phase::fatal;
  else if (phase_ != Phase::fatal)
    phase_ = Phase::failed;
  const std::string& m = lastMessage();
  throw Error(name_ + ": " + call() + " returned " + statusName(status) + ": " +
              (m.empty() ? "the FMU logged no message (instantiate with loggingOn for more)" : m));
}

std::string FmuSlave::names(VarType type, const std::vector<unsigned>& vrs) const {
  std::string s = "vr=[";
  for (std::size_t i = 0; i < vrs.size(); ++i) {
    if (i == 6) {
      s += ", ... " + std::to_string(vrs.size() - i) + " more";
      break;
    }
    if (i) s += ", ";
    s += std::to_string(vrs[i]);
    if (const ModelVariable* v = modelDescription().byValueReference(type, vrs[i]))
      s += " " + v->name;
    else
      s += " (no such " + std::string(toString(type)) + " variable)";
  }
  return s + "]";
}

void FmuSlave::setupExperiment(double tStart, std::optional<double> tStop) {
  prepareCall();
  check(fmu_->api().SetupExperiment(component_, tolerance_.has_value(), tolerance_.value_or(0.0), tStart,
                                    tStop.has_value(), tStop.value_or(0.0)),
        [&] {
          return "fmi2SetupExperiment(tStart=" + num(tStart) + (tStop ? ", tStop=" + num(*tStop) : std::string()) + ")";
        });
}

void FmuSlave::enterInitialization() {
  prepareCall();
  check(fmu_->api().EnterInitializationMode(component_), [] { return std::string("fmi2EnterInitializationMode"); });
  phase_ = Phase::initializing;
}

void FmuSlave::exitInitialization() {
  prepareCall();
  check(fmu_->api().ExitInitializationMode(component_), [] { return std::string("fmi2ExitInitializationMode"); });
  phase_ = Phase::initialized;
}

StepOutcome FmuSlave::doStep(double t, double h) {
  prepareCall();
  const int s = fmu_->api().DoStep(component_, t, h, fmi2False);
  auto call = [&] { return "fmi2DoStep(t=" + num(t) + ", h=" + num(h) + ")"; };
  if (s == fmi2Discard) {
    log(fmi2Discard, "flexflight",
        (call() + " returned fmi2Discard" + (lastAny_.empty() ? "" : ": " + lastAny_)).c_str());
    return StepOutcome::discard;
  }
  if (s == fmi2Pending) {
    phase_ = Phase::failed;
    throw Error(name_ + ": " + call() + " returned fmi2Pending (asynchronous steps are not supported by this master)");
  }
  check(s, call);
  return StepOutcome::ok;
}

void FmuSlave::terminate() {
  prepareCall();
  check(fmu_->api().Terminate(component_), [] { return std::string("fmi2Terminate"); });
  phase_ = Phase::terminated;
}

void FmuSlave::reset() {
  prepareCall();
  check(fmu_->api().Reset(component_), [] { return std::string("fmi2Reset"); });
  phase_ = Phase::instantiated;
}

namespace {
void sameSize(const std::string& instance, const char* call, std::size_t nvr, std::size_t nval) {
  if (nvr != nval)
    throw Error(instance + ": " + call + ": " + std::to_string(nvr) + " value references but " + std::to_string(nval) +
                " values");
}
}  // namespace

void FmuSlave::getReal(const std::vector<unsigned>& vrs, std::vector<double>& values) {
  values.resize(vrs.size());
  prepareCall();
  check(fmu_->api().GetReal(component_, vrs.data(), vrs.size(), values.data()),
        [&] { return "fmi2GetReal(" + names(VarType::Real, vrs) + ")"; });
}

void FmuSlave::setReal(const std::vector<unsigned>& vrs, const std::vector<double>& values) {
  sameSize(name_, "fmi2SetReal", vrs.size(), values.size());
  prepareCall();
  check(fmu_->api().SetReal(component_, vrs.data(), vrs.size(), values.data()),
        [&] { return "fmi2SetReal(" + names(VarType::Real, vrs) + ")"; });
}

void FmuSlave::getInteger(const std::vector<unsigned>& vrs, std::vector<int>& values) {
  values.resize(vrs.size());
  prepareCall();
  check(fmu_->api().GetInteger(component_, vrs.data(), vrs.size(), values.data()),
        [&] { return "fmi2GetInteger(" + names(VarType::Integer, vrs) + ")"; });
}

void FmuSlave::setInteger(const std::vector<unsigned>& vrs, const std::vector<int>& values) {
  sameSize(name_, "fmi2SetInteger", vrs.size(), values.size());
  prepareCall();
  check(fmu_->api().SetInteger(component_, vrs.data(), vrs.size(), values.data()),
        [&] { return "fmi2SetInteger(" + names(VarType::Integer, vrs) + ")"; });
}

void FmuSlave::getBoolean(const std::vector<unsigned>& vrs, std::vector<bool>& values) {
  std::vector<fmi2Boolean> raw(vrs.size());
  prepareCall();
  check(fmu_->api().GetBoolean(component_, vrs.data(), vrs.size(), raw.data()),
        [&] { return "fmi2GetBoolean(" + names(VarType::Boolean, vrs) + ")"; });
  values.assign(raw.begin(), raw.end());
}

void FmuSlave::setBoolean(const std::vector<unsigned>& vrs, const std::vector<bool>& values) {
  sameSize(name_, "fmi2SetBoolean", vrs.size(), values.size());
  std::vector<fmi2Boolean> raw(values.begin(), values.end());
  prepareCall();
  check(fmu_->api().SetBoolean(component_, vrs.data(), vrs.size(), raw.data()),
        [&] { return "fmi2SetBoolean(" + names(VarType::Boolean, vrs) + ")"; });
}

void FmuSlave::getString(const std::vector<unsigned>& vrs, std::vector<std::string>& values) {
  std::vector<fmi2String> raw(vrs.size(), nullptr);
  prepareCall();
  check(fmu_->api().GetString(component_, vrs.data(), vrs.size(), raw.data()),
        [&] { return "fmi2GetString(" + names(VarType::String, vrs) + ")"; });
  values.resize(vrs.size());
  for (std::size_t i = 0; i < vrs.size(); ++i) values[i] = raw[i] ? raw[i] : "";  // copy: the FMU owns the buffers
}

void FmuSlave::setString(const std::vector<unsigned>& vrs, const std::vector<std::string>& values) {
  sameSize(name_, "fmi2SetString", vrs.size(), values.size());
  std::vector<fmi2String> raw;
  for (const auto& v : values) raw.push_back(v.c_str());
  prepareCall();
  check(fmu_->api().SetString(component_, vrs.data(), vrs.size(), raw.data()),
        [&] { return "fmi2SetString(" + names(VarType::String, vrs) + ")"; });
}

bool FmuSlave::canInterpolateInputs() const {
  return modelDescription().coSimulation->canInterpolateInputs;
}

void FmuSlave::setRealInputDerivatives(const std::vector<unsigned>& vrs, const std::vector<int>& orders,
                                       const std::vector<double>& values) {
  sameSize(name_, "fmi2SetRealInputDerivatives", vrs.size(), values.size());
  sameSize(name_, "fmi2SetRealInputDerivatives", vrs.size(), orders.size());
  if (!canInterpolateInputs())
    throw Error(name_ + ": fmi2SetRealInputDerivatives: " + fmu_->fmuPath() + " declares canInterpolateInputs=false");
  std::vector<fmi2Integer> ord(orders.begin(), orders.end());
  prepareCall();
  check(fmu_->api().SetRealInputDerivatives(component_, vrs.data(), vrs.size(), ord.data(), values.data()),
        [&] { return "fmi2SetRealInputDerivatives(" + names(VarType::Real, vrs) + ")"; });
}

bool FmuSlave::canSaveState() const {
  return modelDescription().coSimulation->canGetAndSetFMUstate;
}

std::unique_ptr<SlaveState> FmuSlave::saveState() {
  if (!canSaveState())
    throw Error(name_ + ": cannot save the FMU state: " + fmu_->fmuPath() + " declares canGetAndSetFMUstate=false");
  auto s = std::make_unique<detail::FmuState>();
  prepareCall();
  check(fmu_->api().GetFMUstate(component_, &s->state), [] { return std::string("fmi2GetFMUstate"); });
  s->owner = this;
  liveStates_.insert(s.get());
  return s;
}

namespace {
const detail::FmuState& ownState(const SlaveState& s, const FmuSlave* self, const std::string& name) {
  auto* fs = dynamic_cast<const detail::FmuState*>(&s);
  if (!fs || fs->owner != self || !fs->state)
    throw Error(name + ": this state was not saved by this FMU instance (or its instance is gone)");
  return *fs;
}
}  // namespace

void FmuSlave::restoreState(const SlaveState& state) {
  const auto& s = ownState(state, this, name_);
  prepareCall();
  check(fmu_->api().SetFMUstate(component_, s.state), [] { return std::string("fmi2SetFMUstate"); });
}

std::vector<std::uint8_t> FmuSlave::serializeState(const SlaveState& state) {
  if (!modelDescription().coSimulation->canSerializeFMUstate)
    throw Error(name_ + ": cannot serialize the FMU state: " + fmu_->fmuPath() +
                " declares canSerializeFMUstate=false");
  const auto& s = ownState(state, this, name_);
  std::size_t size = 0;
  prepareCall();
  check(fmu_->api().SerializedFMUstateSize(component_, s.state, &size),
        [] { return std::string("fmi2SerializedFMUstateSize"); });
  std::vector<std::uint8_t> bytes(size);
  prepareCall();
  check(fmu_->api().SerializeFMUstate(component_, s.state, reinterpret_cast<fmi2Byte*>(bytes.data()), size),
        [&] { return "fmi2SerializeFMUstate(size=" + std::to_string(size) + ")"; });
  return bytes;
}

std::unique_ptr<SlaveState> FmuSlave::deserializeState(const std::vector<std::uint8_t>& bytes) {
  if (!modelDescription().coSimulation->canSerializeFMUstate)
    throw Error(name_ + ": cannot deserialize an FMU state: " + fmu_->fmuPath() +
                " declares canSerializeFMUstate=false");
  auto s = std::make_unique<detail::FmuState>();
  prepareCall();
  check(fmu_->api().DeSerializeFMUstate(component_, reinterpret_cast<const fmi2Byte*>(bytes.data()), bytes.size(),
                                        &s->state),
        [&] { return "fmi2DeSerializeFMUstate(size=" + std::to_string(bytes.size()) + ")"; });
  s->owner = this;
  liveStates_.insert(s.get());
  return s;
}

void FmuSlave::freeState(detail::FmuState& s) {
  liveStates_.erase(&s);
  if (s.state && phase_ != Phase::fatal) fmu_->api().FreeFMUstate(component_, &s.state);
  s.owner = nullptr;
  s.state = nullptr;
}

}  // namespace flexflight::master
