// Test FMU "rigid_a": m1 x'' = F0 cos(w t) - k1 x + F, classical RK4 with n_sub sub-steps; F is
// held over a step or, with fmi2SetRealInputDerivatives, linear in time (inputAt). The output
// a is the acceleration at the current time with the current F (direct feedthrough).
#include <cmath>
#include <memory>
#include <string>

#include "fmi2/slave.hpp"
#include "rigid_a_variables.hpp"
#include "rk4.hpp"

namespace {

namespace vr = flexflight::fmu::rigid_a::vr;
using flexflight::fmi2::Context;
using flexflight::fmi2::Error;

class RigidA final : public flexflight::fmi2::Model {
 public:
  explicit RigidA(Context ctx) : Model(std::move(ctx)) {
    bind(vr::m1, &m1_);
    bind(vr::k1, &k1_);
    bind(vr::F0, &F0_);
    bind(vr::w, &w_);
    bind(vr::x0, &x0_);
    bind(vr::v0, &v0_);
    bind(vr::n_sub, &nSub_);
    bind(vr::F, &F_);
    bind(vr::x, &x_);
    bind(vr::v, &v_);
    bind(vr::a, &a_);
  }

  void initialize(double t0) override {
    if (!(m1_ > 0)) throw Error("parameter m1 = " + std::to_string(m1_) + " must be > 0");
    if (nSub_ < 1) throw Error("parameter n_sub = " + std::to_string(nSub_) + " must be >= 1");
    x_ = x0_;
    v_ = v0_;
    t_ = t0;
    updateOutputs();
  }

  void step(double t, double h) override {
    auto acc = [&](double tau, double x, double) {
      return (F0_ * std::cos(w_ * tau) - k1_ * x + inputAt(vr::F, tau)) / m1_;
    };
    flexflight::fmu::test::rk4(t, h, nSub_, x_, v_, acc);
    t_ = t + h;
    a_ = acc(t_, x_, v_);
  }

  // After the master sets F at a communication point (t_ is the current time).
  void updateOutputs() override { a_ = (F0_ * std::cos(w_ * t_) - k1_ * x_ + F_) / m1_; }

  void saveState(flexflight::fmi2::StateWriter& w) const override { w.put(t_); }
  void loadState(flexflight::fmi2::StateReader& r) override { r.get(t_); }

 private:
  double m1_ = 1, k1_ = 0, F0_ = 0, w_ = 0, x0_ = 0, v0_ = 0, F_ = 0, x_ = 0, v_ = 0, a_ = 0, t_ = 0;
  int nSub_ = 20;
};

}  // namespace

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<RigidA>(std::move(ctx));
}
