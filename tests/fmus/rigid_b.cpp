// Test FMU "rigid_b": F = -(m2 a + c2 v + k2 x), no state (direct feedthrough).
#include <memory>

#include "fmi2/slave.hpp"
#include "rigid_b_variables.hpp"

namespace {

namespace vr = flexflight::fmu::rigid_b::vr;
using flexflight::fmi2::Context;

class RigidB final : public flexflight::fmi2::Model {
 public:
  explicit RigidB(Context ctx) : Model(std::move(ctx)) {
    bind(vr::m2, &m2_);
    bind(vr::k2, &k2_);
    bind(vr::c2, &c2_);
    bind(vr::x, &x_);
    bind(vr::v, &v_);
    bind(vr::a, &a_);
    bind(vr::F, &F_);
  }
  void initialize(double) override { updateOutputs(); }
  void step(double, double) override { updateOutputs(); }
  void updateOutputs() override { F_ = -(m2_ * a_ + c2_ * v_ + k2_ * x_); }

 private:
  double m2_ = 1, k2_ = 0, c2_ = 0, x_ = 0, v_ = 0, a_ = 0, F_ = 0;
};

}  // namespace

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<RigidB>(std::move(ctx));
}
