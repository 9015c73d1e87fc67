// Test FMU "faulty": steps normally until a step would pass t_fail, then throws Error
// (-> fmi2Error) or, with discard = true, Discard (-> fmi2Discard).
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "faulty_variables.hpp"
#include "fmi2/slave.hpp"

namespace {

namespace vr = flexflight::fmu::faulty::vr;
using flexflight::fmi2::Context;

class Faulty final : public flexflight::fmi2::Model {
 public:
  explicit Faulty(Context ctx) : Model(std::move(ctx)) {
    bind(vr::t_fail, &tFail_);
    bind(vr::discard, &discard_);
    bind(vr::u, &u_);
    bind(vr::t_reached, &tReached_);
    bind(vr::steps, &steps_);
  }
  void initialize(double t0) override {
    tReached_ = t0;
    steps_ = 0;
  }
  void step(double t, double h) override {
    // Relative slack so that a step ending exactly at t_fail (up to rounding) still succeeds.
    if (t + h > tFail_ + 1e-9 * std::max(1.0, std::fabs(tFail_))) {
      std::ostringstream m;
      m << "deliberate failure: step from t = " << t << " s by h = " << h << " s passes t_fail = " << tFail_ << " s";
      if (discard_) throw flexflight::fmi2::Discard(m.str());
      throw flexflight::fmi2::Error(m.str());
    }
    tReached_ = t + h;
    ++steps_;
  }

 private:
  double tFail_ = 0.5, u_ = 0, tReached_ = 0;
  bool discard_ = false;
  int steps_ = 0;
};

}  // namespace

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<Faulty>(std::move(ctx));
}
