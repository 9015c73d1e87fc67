// Test FMU "mass": m x'' = F - k0 x - c0 x', F held constant over a communication step,
// classical RK4 with n_sub sub-steps (its error, O(h^4), stays far below the coupling error the
// master tests measure).
#include <memory>
#include <string>

#include "fmi2/slave.hpp"
#include "mass_variables.hpp"
#include "rk4.hpp"

namespace {

namespace vr = flexflight::fmu::mass::vr;
using flexflight::fmi2::Context;
using flexflight::fmi2::Error;

class Mass final : public flexflight::fmi2::Model {
 public:
  explicit Mass(Context ctx) : Model(std::move(ctx)) {
    bind(vr::m, &m_);
    bind(vr::k0, &k0_);
    bind(vr::c0, &c0_);
    bind(vr::x0, &x0_);
    bind(vr::v0, &v0_);
    bind(vr::n_sub, &nSub_);
    bind(vr::F, &F_);
    bind(vr::x, &x_);
    bind(vr::v, &v_);
  }

  void initialize(double) override {
    if (!(m_ > 0)) throw Error("parameter m = " + std::to_string(m_) + " must be > 0");
    if (nSub_ < 1) throw Error("parameter n_sub = " + std::to_string(nSub_) + " must be >= 1");
    x_ = x0_;
    v_ = v0_;
  }

  void step(double t, double h) override {
    flexflight::fmu::test::rk4(t, h, nSub_, x_, v_,
                               [&](double, double x, double v) { return (F_ - k0_ * x - c0_ * v) / m_; });
  }

 private:
  double m_ = 1, k0_ = 0, c0_ = 0, x0_ = 0, v0_ = 0, F_ = 0, x_ = 0, v_ = 0;
  int nSub_ = 20;
};

}  // namespace

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<Mass>(std::move(ctx));
}
