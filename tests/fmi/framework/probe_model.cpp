// The probe test FMU: just enough model to exercise every path of the slave framework.
#include <stdexcept>

#include "flexflight/errors.hpp"
#include "fmi2/slave.hpp"
#include "probe_variables.hpp"

namespace flexflight::fmi2 {
namespace {
namespace vr = flexflight::fmu::probe::vr;

class Probe : public Model {
 public:
  explicit Probe(Context ctx) : Model(std::move(ctx)) {
    bind(vr::k, &k_);
    bind(vr::gain, &gain_);
    bind(vr::u, &u_);
    bind(vr::x, &x_);
    bind(vr::x0, &x0_);
    bind(vr::pi, &pi_);
    bind(vr::n_steps, &nSteps_);
    bind(vr::label, &label_);
    bind(vr::active, &active_);
    bind(vr::t_terminate, &tTerminate_);
    bind(vr::t_fail, &tFail_);
    bind(vr::h_max, &hMax_);
    bind(vr::y, &y_);
    bind(vr::elapsed, &elapsed_);
  }
  void initialize(double) override {
    if (k_ <= 0) throw Error("parameter 'k' = " + std::to_string(k_) + " must be > 0");
    x_ = x0_;
    nSteps_ = 0;
    sumH_ = 0.0;
    updateOutputs();
  }
  void step(double t, double h) override {
    if (h > hMax_) throw Discard("step size " + std::to_string(h) + " > h_max");
    if (t + h >= tFail_) {
      // The label picks the error kind a core would throw (flexflight/errors.hpp).
      const std::string what = "failing on purpose at t = " + std::to_string(t);
      if (label_ == "step_failure") throw flexflight::StepFailure(what);
      if (label_ == "configuration") throw flexflight::ConfigurationError(what);
      if (label_ == "runtime") throw std::runtime_error(what);
      throw Error(what);
    }
    // Midpoint of a linear input is exact for its integral.
    if (active_) x_ += gain_ * h * inputAt(vr::u, t + 0.5 * h);
    ++nSteps_;
    sumH_ += h;
    if (t + h >= tTerminate_) requestTerminate("t_terminate reached");
    updateOutputs();
  }
  void updateOutputs() override {
    y_ = 2.0 * x_ + u_;
    elapsed_ = sumH_;
  }
  void saveState(StateWriter& w) const override { w.put(sumH_); }
  void loadState(StateReader& r) override { r.get(sumH_); }

 private:
  double k_ = 0, gain_ = 0, u_ = 0, x_ = 0, x0_ = 0, pi_ = 0, tTerminate_ = 0, tFail_ = 0, hMax_ = 0, y_ = 0,
         elapsed_ = 0;
  int nSteps_ = 0;
  std::string label_;
  bool active_ = false;
  double sumH_ = 0;  // internal state, not a variable: tests saveState/loadState
};
}  // namespace

std::unique_ptr<Model> createModel(Context ctx) {
  return std::make_unique<Probe>(std::move(ctx));
}
}  // namespace flexflight::fmi2
