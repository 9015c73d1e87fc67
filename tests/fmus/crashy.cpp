// Test FMU "crashy": steps normally until a step would pass t_fail, then kills the process from
// inside fmi2DoStep with SIGSEGV (SIGFPE if discard = true), as a buggy FMU would.
#include <algorithm>
#include <cmath>
#include <csignal>
#include <memory>

#include "crashy_variables.hpp"
#include "fmi2/slave.hpp"

namespace {

namespace vr = flexflight::fmu::crashy::vr;
using flexflight::fmi2::Context;

class Crashy final : public flexflight::fmi2::Model {
 public:
  explicit Crashy(Context ctx) : Model(std::move(ctx)) {
    bind(vr::t_fail, &tFail_);
    bind(vr::discard, &fpe_);
    bind(vr::u, &u_);
    bind(vr::t_reached, &tReached_);
    bind(vr::steps, &steps_);
  }
  void initialize(double t0) override {
    tReached_ = t0;
    steps_ = 0;
  }
  void step(double t, double h) override {
    if (t + h > tFail_ + 1e-9 * std::max(1.0, std::fabs(tFail_))) std::raise(fpe_ ? SIGFPE : SIGSEGV);
    tReached_ = t + h;
    ++steps_;
  }

 private:
  double tFail_ = 0.5, u_ = 0, tReached_ = 0;
  bool fpe_ = false;
  int steps_ = 0;
};

}  // namespace

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<Crashy>(std::move(ctx));
}
