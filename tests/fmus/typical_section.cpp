// Test FMU "typical_section": 2-DOF airfoil (plunge h positive down, pitch alpha nose up) about
// an elastic axis a semichords aft of mid-chord, in quasi-steady incompressible flow:
//   m h'' + S_a alpha'' + m omega_h^2 h             = -L
//   S_a h'' + I_a alpha'' + I_a omega_alpha^2 alpha =  M_ea
//   L    = 2 pi rho V b (V alpha + h' + b (1/2 - a) alpha')       (lift at the quarter chord)
//   M_ea = b (1/2 + a) L - pi rho b^3 V (1/2 - a) alpha'          (about the elastic axis)
// with m = mu pi rho b^2, S_a = m x_alpha b, I_a = m r_alpha^2 b^2. Classical RK4, n_sub
// sub-steps per communication step (no inputs: the response is that of the initial state).
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "fmi2/slave.hpp"
#include "typical_section_variables.hpp"

namespace {

namespace vr = flexflight::fmu::typical_section::vr;
using flexflight::fmi2::Context;
using flexflight::fmi2::Error;
constexpr double kPi = 3.14159265358979323846;

using State = std::array<double, 4>;  // h, alpha, h_dot, alpha_dot

class TypicalSection final : public flexflight::fmi2::Model {
 public:
  explicit TypicalSection(Context ctx) : Model(std::move(ctx)) {
    bind(vr::b, &b_);
    bind(vr::mu, &mu_);
    bind(vr::x_alpha, &xAlpha_);
    bind(vr::r_alpha, &rAlpha_);
    bind(vr::omega_h, &omegaH_);
    bind(vr::omega_alpha, &omegaAlpha_);
    bind(vr::a, &a_);
    bind(vr::rho, &rho_);
    bind(vr::V, &V_);
    bind(vr::h0, &h0_);
    bind(vr::alpha0, &alpha0_);
    bind(vr::h_dot0, &hDot0_);
    bind(vr::alpha_dot0, &alphaDot0_);
    bind(vr::n_sub, &nSub_);
    bind(vr::h, &q_[0]);
    bind(vr::alpha, &q_[1]);
    bind(vr::h_dot, &q_[2]);
    bind(vr::alpha_dot, &q_[3]);
    bind(vr::L, &L_);
    bind(vr::M_ea, &M_);
  }

  void initialize(double) override {
    auto positive = [](double v, const char* name) {
      if (!(v > 0)) throw Error(std::string("parameter ") + name + " = " + std::to_string(v) + " must be > 0");
    };
    positive(b_, "b");
    positive(mu_, "mu");
    positive(rAlpha_, "r_alpha");
    positive(omegaH_, "omega_h");
    positive(omegaAlpha_, "omega_alpha");
    positive(rho_, "rho");
    if (V_ < 0) throw Error("parameter V = " + std::to_string(V_) + " must be >= 0");
    if (nSub_ < 1) throw Error("parameter n_sub = " + std::to_string(nSub_) + " must be >= 1");
    if (!(rAlpha_ * rAlpha_ > xAlpha_ * xAlpha_))
      throw Error("r_alpha^2 = " + std::to_string(rAlpha_ * rAlpha_) + " must exceed x_alpha^2 = " +
                  std::to_string(xAlpha_ * xAlpha_) + " (the mass matrix is singular otherwise)");
    m_ = mu_ * kPi * rho_ * b_ * b_;
    S_ = m_ * xAlpha_ * b_;
    I_ = m_ * rAlpha_ * rAlpha_ * b_ * b_;
    const double det = m_ * I_ - S_ * S_;
    Minv_ = {I_ / det, -S_ / det, -S_ / det, m_ / det};
    q_ = {h0_, alpha0_, hDot0_, alphaDot0_};
    updateOutputs();
  }

  void step(double, double h) override {
    const double dt = h / nSub_;
    for (int i = 0; i < nSub_; ++i) {
      const State k1 = rate(q_), k2 = rate(add(q_, k1, 0.5 * dt)), k3 = rate(add(q_, k2, 0.5 * dt)),
                  k4 = rate(add(q_, k3, dt));
      for (int j = 0; j < 4; ++j) q_[j] += dt / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    updateOutputs();
  }

  void updateOutputs() override { loads(q_, L_, M_); }

 private:
  void loads(const State& s, double& L, double& M) const {
    L = 2 * kPi * rho_ * V_ * b_ * (V_ * s[1] + s[2] + b_ * (0.5 - a_) * s[3]);
    M = b_ * (0.5 + a_) * L - kPi * rho_ * b_ * b_ * b_ * V_ * (0.5 - a_) * s[3];
  }
  State rate(const State& s) const {
    double L = 0, M = 0;
    loads(s, L, M);
    const double fh = -L - m_ * omegaH_ * omegaH_ * s[0];
    const double fa = M - I_ * omegaAlpha_ * omegaAlpha_ * s[1];
    return {s[2], s[3], Minv_[0] * fh + Minv_[1] * fa, Minv_[2] * fh + Minv_[3] * fa};
  }
  static State add(const State& s, const State& k, double f) {
    return {s[0] + f * k[0], s[1] + f * k[1], s[2] + f * k[2], s[3] + f * k[3]};
  }

  double b_ = 1, mu_ = 20, xAlpha_ = 0.2, rAlpha_ = 0.5, omegaH_ = 8, omegaAlpha_ = 20, a_ = -0.4, rho_ = 1.225,
         V_ = 30, h0_ = 0, alpha0_ = 0, hDot0_ = 0, alphaDot0_ = 0, L_ = 0, M_ = 0;
  int nSub_ = 10;
  State q_{};
  double m_ = 0, S_ = 0, I_ = 0;
  std::array<double, 4> Minv_{};
};

}  // namespace

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<TypicalSection>(std::move(ctx));
}
