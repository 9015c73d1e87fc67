// The model of the test FMUs faulty and crashy, which declare the same variables (t_fail,
// discard, u, t_reached, steps): it steps normally, counting the steps and the time reached, until
// a step would pass t_fail; that step calls fail(t, h) instead (faulty throws, crashy raises a
// signal). Vr: the FMU's generated value-reference enum.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include "fmi2/slave.hpp"

namespace flexflight::fmu::test {

template <class Vr>
class FailAt : public fmi2::Model {
 public:
  explicit FailAt(fmi2::Context ctx) : Model(std::move(ctx)) {
    bind(Vr::t_fail, &tFail_);
    bind(Vr::discard, &discard_);
    bind(Vr::u, &u_);
    bind(Vr::t_reached, &tReached_);
    bind(Vr::steps, &steps_);
  }
  void initialize(double t0) final {
    tReached_ = t0;
    steps_ = 0;
  }
  void step(double t, double h) final {
    // Relative slack so that a step ending exactly at t_fail (up to rounding) still succeeds.
    if (t + h > tFail_ + 1e-9 * std::max(1.0, std::fabs(tFail_))) fail(t, h);
    tReached_ = t + h;
    ++steps_;
  }

 protected:
  // The step from t by h that passes t_fail.
  virtual void fail(double t, double h) = 0;
  double tFail() const { return tFail_; }
  bool discard() const { return discard_; }

 private:
  double tFail_ = 0.5, u_ = 0, tReached_ = 0;
  bool discard_ = false;
  int steps_ = 0;
};

}  // namespace flexflight::fmu::test
