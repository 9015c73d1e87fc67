// Test FMU "spring": massless spring-damper between two points; outputs follow the inputs
// directly (direct feedthrough), no state.
#include <memory>

#include "fmi2/slave.hpp"
#include "spring_variables.hpp"

namespace {

namespace vr = flexflight::fmu::spring::vr;
using flexflight::fmi2::Context;

class Spring final : public flexflight::fmi2::Model {
 public:
  explicit Spring(Context ctx) : Model(std::move(ctx)) {
    bind(vr::k, &k_);
    bind(vr::c, &c_);
    bind(vr::L0, &L0_);
    bind(vr::x1, &x1_);
    bind(vr::x2, &x2_);
    bind(vr::v1, &v1_);
    bind(vr::v2, &v2_);
    bind(vr::F1, &F1_);
    bind(vr::F2, &F2_);
  }
  void initialize(double) override { updateOutputs(); }
  void step(double, double) override { updateOutputs(); }
  void updateOutputs() override {
    F1_ = k_ * (x2_ - x1_ - L0_) + c_ * (v2_ - v1_);
    F2_ = -F1_;
  }

 private:
  double k_ = 1, c_ = 0, L0_ = 0, x1_ = 0, x2_ = 0, v1_ = 0, v2_ = 0, F1_ = 0, F2_ = 0;
};

}  // namespace

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<Spring>(std::move(ctx));
}
