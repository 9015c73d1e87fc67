// The master's checkpoint reader (run --resume DIR) and the coupling engine's state in it,
// loaded into an engine of two slaves and one connection: a checkpoint or an Error.
#include <memory>

#include "flexflight/master/checkpoint.hpp"
#include "flexflight/master/coupling.hpp"
#include "flexflight/master/error.hpp"
#include "fuzz_input.hpp"

namespace {
namespace m = flexflight::master;

class Quiet : public m::Slave {
 public:
  explicit Quiet(std::string name) : name_(std::move(name)) {}
  const std::string& name() const override { return name_; }
  const std::vector<m::VariableDescription>& variables() const override { return vars_; }
  void setupExperiment(double, std::optional<double>) override {}
  void enterInitialization() override {}
  void exitInitialization() override {}
  m::StepOutcome doStep(double, double) override { return m::StepOutcome::ok; }
  void terminate() override {}
  void getReal(const std::vector<unsigned>& vrs, std::vector<double>& v) override { v.assign(vrs.size(), 0.0); }
  void setReal(const std::vector<unsigned>&, const std::vector<double>&) override {}
  void getInteger(const std::vector<unsigned>& vrs, std::vector<int>& v) override { v.assign(vrs.size(), 0); }
  void setInteger(const std::vector<unsigned>&, const std::vector<int>&) override {}
  void getBoolean(const std::vector<unsigned>& vrs, std::vector<bool>& v) override { v.assign(vrs.size(), false); }
  void setBoolean(const std::vector<unsigned>&, const std::vector<bool>&) override {}
  void getString(const std::vector<unsigned>& vrs, std::vector<std::string>& v) override { v.assign(vrs.size(), ""); }
  void setString(const std::vector<unsigned>&, const std::vector<std::string>&) override {}
  bool canSaveState() const override { return false; }
  std::unique_ptr<m::SlaveState> saveState() override { throw m::Error("no state"); }
  void restoreState(const m::SlaveState&) override { throw m::Error("no state"); }
  std::vector<std::uint8_t> serializeState(const m::SlaveState&) override { throw m::Error("no state"); }
  std::unique_ptr<m::SlaveState> deserializeState(const std::vector<std::uint8_t>&) override {
    throw m::Error("no state");
  }

 private:
  std::string name_;
  std::vector<m::VariableDescription> vars_;
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::MemFile f(data, size);
  try {
    const m::Checkpoint c = m::readCheckpoint(f.path());
    Quiet a("a"), b("b");
    m::System system({&a, &b}, {{0, 1, 0, 0, m::VarType::Real, "a.y -> b.u"}});
    m::CouplingSettings s;
    s.extrapolationOrder = 2;
    m::CouplingEngine engine(system, s);
    engine.loadState(c.engine);
  } catch (const m::Error&) {
  }
  return 0;
}
