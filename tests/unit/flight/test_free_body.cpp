// Free 6-DOF body: closed-form translations, torque-free rotation invariants, centre-of-mass
// offset, time-varying loads, state save/restore, variable step sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flight_helpers.hpp"

using namespace flexflight::flight;
using namespace flexflight::test;

namespace {

FlightParameters freeBody() {
  FlightParameters p;
  p.mass = 2.0;
  p.inertia = inertiaTensor(1.0, 2.0, 3.0, 0.0, 0.0, 0.0);
  p.dof_mode = DofMode::free;
  p.g = 9.81;
  p.integrator.kind = IntegratorKind::rk4;
  p.integrator.n_substeps = 4;
  return p;
}

// Angular momentum about the centre of mass in G, and kinetic energy, of a free body.
Vec3 angularMomentumG(const FlightCore& c, const FlightOutputs& o) {
  const auto& p = c.parameters();
  const Vec3 s = p.mass * p.r_cg;
  const Vec3 h_O = s.cross(o.V_c) + p.inertia * o.omega;  // about O_b
  const Vec3 p_lin = p.mass * o.V_c - s.cross(o.omega);
  const Mat3 C = dcmBodyToInertial(o.quat);
  // h_cg = h_O - r_cg x p (body), then to G.
  return C * (h_O - p.r_cg.cross(p_lin));
}

}  // namespace

TEST(FlightFreeBody, FreeFallMatchesClosedForm) {
  auto p = freeBody();
  p.R0 = Vec3(0.0, 0.0, -3000.0);
  FlightCore core(p, 0.0);
  const double h = 0.1;
  for (int i = 1; i <= 30; ++i) {
    core.step(h, noLoads());
    const double t = core.time();
    const auto o = core.outputs(Loads{});
    EXPECT_NEAR(o.R_c.z(), -3000.0 + 0.5 * 9.81 * t * t, 1e-10) << "t = " << t;
    EXPECT_NEAR(o.V_c.z(), 9.81 * t, 1e-11);
    EXPECT_NEAR(o.V_c_dot.z(), 9.81, 1e-13);
    EXPECT_EQ(o.R_c.x(), 0.0);
    EXPECT_NEAR(o.altitude, 3000.0 - 0.5 * 9.81 * t * t, 1e-10);
  }
}

TEST(FlightFreeBody, BallisticArcWithArbitraryAttitude) {
  auto p = freeBody();
  p.R0 = Vec3(10.0, -5.0, -2000.0);
  p.psi0 = 0.7;
  p.theta0 = 0.3;
  p.phi0 = 0.2;
  p.V0 = Vec3(50.0, 3.0, -5.0);
  FlightCore core(p, 1.5);  // non-zero start time
  const Mat3 C0 = dcmBodyToInertial(quatFromEuler321(0.7, 0.3, 0.2));
  const Vec3 V_G0 = C0 * p.V0;
  const Vec3 g(0.0, 0.0, 9.81);
  run(core, 0.05, 200, noLoads());
  const double t = core.time() - 1.5;
  const auto o = core.outputs(Loads{});
  const Vec3 R = p.R0 + V_G0 * t + 0.5 * g * t * t;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(o.R_c[i], R[i], 1e-10 * std::max(1.0, std::abs(R[i]))) << i;
  const Vec3 V = C0.transpose() * (V_G0 + g * t);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(o.V_c[i], V[i], 1e-11 * V.norm()) << i;
  EXPECT_NEAR(o.euler[0], 0.2, 1e-14);
  EXPECT_NEAR(o.euler[1], 0.3, 1e-14);
  EXPECT_NEAR(o.euler[2], 0.7, 1e-14);
  EXPECT_NEAR(o.alpha, std::atan2(V.z(), V.x()), 1e-12);
  EXPECT_NEAR(o.beta, std::asin(V.y() / V.norm()), 1e-12);
  // Gravity in body axes is C^T (0, 0, g).
  const Vec3 gb = C0.transpose() * g;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(o.g_body[i], gb[i], 1e-14);
}

TEST(FlightFreeBody, LinearlyVaryingForceIsIntegratedAtStageTimes) {
  // F(t) = F0 + F1 t: x(t) = (F0 t^2/2 + F1 t^3/6)/m, a cubic that RK4 integrates exactly only if
  // the load is evaluated at the stage times.
  auto p = freeBody();
  p.gravity = false;
  FlightCore core(p, 0.0);
  const Vec3 F0(4.0, -2.0, 1.0), F1(3.0, 1.0, -6.0);
  LoadsAt loads = [&](double tau) {
    Loads L;
    L.F_aero = F0 + F1 * tau;
    return L;
  };
  run(core, 0.25, 8, loads);
  const double t = core.time();
  const auto o = core.outputs(loads(t));
  const Vec3 x = (F0 * t * t / 2.0 + F1 * t * t * t / 6.0) / p.mass;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(o.R_c[i], x[i], 1e-13) << i;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(o.V_c_dot[i], (F0[i] + F1[i] * t) / p.mass, 1e-14);
}

class FlightTorqueFree : public ::testing::TestWithParam<IntegratorKind> {};

TEST_P(FlightTorqueFree, ConservesEnergyAndAngularMomentum) {
  // Asymmetric body, I = diag(1, 2, 3) plus a product of inertia I_xz, spun near the
  // intermediate axis y (unstable: it tumbles within 10 s).
  auto p = freeBody();
  p.gravity = false;
  p.inertia = inertiaTensor(1.0, 2.0, 3.0, 0.0, 0.1, 0.0);
  p.omega0 = Vec3(0.1, 1.0, 0.1);
  p.integrator.kind = GetParam();
  p.integrator.n_substeps = 10;
  p.integrator.rtol = 1e-12;
  p.integrator.atol = 1e-14;
  FlightCore core(p, 0.0);
  const auto o0 = core.outputs(Loads{});
  const double T0 = o0.kinetic_energy;
  const Vec3 H0 = angularMomentumG(core, o0);
  double max_dT = 0, max_dH = 0, max_dHmag = 0, max_dq = 0, min_wy = 1.0;
  for (int i = 0; i < 1000; ++i) {
    core.step(0.01, noLoads());
    const auto o = core.outputs(Loads{});
    max_dT = std::max(max_dT, std::abs(o.kinetic_energy - T0) / T0);
    const Vec3 H = angularMomentumG(core, o);
    max_dH = std::max(max_dH, (H - H0).norm() / H0.norm());
    const Vec3 h_b = p.inertia * o.omega;
    max_dHmag = std::max(max_dHmag, std::abs(h_b.norm() - H0.norm()) / H0.norm());
    max_dq = std::max(max_dq, std::abs(o.quat.norm() - 1.0));
    min_wy = std::min(min_wy, o.omega.y());
  }
  EXPECT_NEAR(core.time(), 10.0, 1e-12);
  EXPECT_LT(min_wy, -0.9) << "the body should have flipped (omega_y reverses)";
  EXPECT_LT(max_dT, 1e-9);
  EXPECT_LT(max_dHmag, 1e-9);
  EXPECT_LT(max_dH, 1e-9) << "inertial angular momentum vector (tests the attitude kinematics)";
  EXPECT_LT(max_dq, 1e-15);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3e %.3e", max_dT, max_dH);
  RecordProperty("max_rel_energy_and_momentum_error", buf);
}

INSTANTIATE_TEST_SUITE_P(Integrators, FlightTorqueFree,
                         ::testing::Values(IntegratorKind::rk4, IntegratorKind::adaptive),
                         [](const auto& info) { return info.param == IntegratorKind::rk4 ? "rk4" : "adaptive"; });

namespace {
FlightParameters offsetBody() {
  // Inertia about O_b from an inertia about the centre of mass by parallel axes.
  FlightParameters p;
  p.mass = 3.0;
  p.r_cg = Vec3(0.3, -0.1, 0.2);
  const Mat3 J_cg = inertiaTensor(1.0, 2.0, 2.5, 0.05, 0.1, -0.02);
  p.inertia = J_cg + p.mass * (p.r_cg.squaredNorm() * Mat3::Identity() - p.r_cg * p.r_cg.transpose());
  p.V0 = Vec3(2.0, 1.0, -1.0);
  p.omega0 = Vec3(0.5, -0.3, 0.8);
  p.R0 = Vec3(0.0, 0.0, -1000.0);
  p.integrator.n_substeps = 10;
  return p;
}
}  // namespace

TEST(FlightFreeBody, CentreOfMassOffsetMovesStraightWithoutForces) {
  auto p = offsetBody();
  p.gravity = false;
  FlightCore core(p, 0.0);
  const auto o0 = core.outputs(Loads{});
  const Mat3 C0 = dcmBodyToInertial(o0.quat);
  const Vec3 V_cg = C0 * (p.V0 + p.omega0.cross(p.r_cg));
  double max_err = 0;
  for (int i = 0; i < 500; ++i) {
    core.step(0.02, noLoads());
    const auto o = core.outputs(Loads{});
    max_err = std::max(max_err, (o.R_cg - (o0.R_cg + V_cg * core.time())).norm());
  }
  EXPECT_LT(max_err, 1e-9);
  // O_b itself does not move straight (it circles the centre of mass).
  const auto o = core.outputs(Loads{});
  EXPECT_GT((o.R_c - (p.R0 + V_cg * core.time())).norm(), 1e-2);
}

TEST(FlightFreeBody, CentreOfMassOffsetUnderGravityFollowsAParabolaAndConservesEnergy) {
  auto p = offsetBody();
  p.g = 9.81;
  FlightCore core(p, 0.0);
  const auto o0 = core.outputs(Loads{});
  const Vec3 V_cg = dcmBodyToInertial(o0.quat) * (p.V0 + p.omega0.cross(p.r_cg));
  const double E0 = o0.kinetic_energy + o0.potential_energy;
  double max_err = 0, max_dE = 0;
  for (int i = 0; i < 500; ++i) {
    core.step(0.02, noLoads());
    const double t = core.time();
    const auto o = core.outputs(Loads{});
    max_err = std::max(max_err, (o.R_cg - (o0.R_cg + V_cg * t + Vec3(0, 0, 0.5 * 9.81 * t * t))).norm());
    max_dE = std::max(max_dE, std::abs(o.kinetic_energy + o.potential_energy - E0) / o.kinetic_energy);
  }
  EXPECT_LT(max_err, 1e-8);
  EXPECT_LT(max_dE, 1e-9);
}

class FlightSaveRestore : public ::testing::TestWithParam<IntegratorKind> {};

TEST_P(FlightSaveRestore, RestoredStateReproducesOutputsBitwise) {
  auto p = offsetBody();
  p.integrator.kind = GetParam();
  p.integrator.rtol = 1e-9;
  p.integrator.atol = 1e-12;
  FlightCore core(p, 0.0);
  LoadsAt loads = [](double tau) {
    Loads L;
    L.F_aero = Vec3(10.0 * std::sin(3.0 * tau), -2.0, 5.0 * tau);
    L.M_aero = Vec3(0.1, 0.4 * std::cos(tau), -0.2);
    L.F_el = Vec3(0.3, 0.0, -0.1);
    return L;
  };
  run(core, 0.01, 20, loads);
  const FlightState saved = core.state();
  std::vector<std::vector<double>> first;
  const double hs[] = {0.01, 0.013, 0.002, 0.04, 0.01};
  for (double h : hs) {
    core.step(h, loads);
    first.push_back(flatten(core.outputs(loads(core.time()))));
  }
  const FlightState after = core.state();
  core.setState(saved);
  for (std::size_t i = 0; i < std::size(hs); ++i) {
    core.step(hs[i], loads);
    const auto again = flatten(core.outputs(loads(core.time())));
    ASSERT_EQ(again.size(), first[i].size());
    EXPECT_EQ(std::memcmp(again.data(), first[i].data(), again.size() * sizeof(double)), 0) << "step " << i;
  }
  EXPECT_TRUE(sameBits(after, core.state()));
}

INSTANTIATE_TEST_SUITE_P(Integrators, FlightSaveRestore,
                         ::testing::Values(IntegratorKind::rk4, IntegratorKind::adaptive),
                         [](const auto& info) { return info.param == IntegratorKind::rk4 ? "rk4" : "adaptive"; });

TEST(FlightFreeBody, VariableStepSizesKeepTheClosedForm) {
  auto p = freeBody();
  p.V0 = Vec3(30.0, 0.0, -10.0);
  p.R0 = Vec3(0.0, 0.0, -500.0);
  p.integrator.n_substeps = 1;
  FlightCore core(p, 0.0);
  const double hs[] = {0.01, 0.023, 0.005, 0.1, 0.0007, 0.05};
  for (int k = 0; k < 30; ++k) core.step(hs[k % 6], noLoads());
  const double t = core.time();
  const auto o = core.outputs(Loads{});
  EXPECT_NEAR(o.R_c.x(), 30.0 * t, 1e-11);
  EXPECT_NEAR(o.R_c.z(), -500.0 - 10.0 * t + 0.5 * 9.81 * t * t, 1e-10);
}

TEST(FlightFreeBody, AdaptiveIntegratorMatchesRk4OnATumblingBody) {
  auto p = offsetBody();
  p.gravity = true;
  LoadsAt loads = [](double tau) {
    Loads L;
    L.M_aero = Vec3(0.2 * std::sin(5.0 * tau), 0.1, 0.0);
    return L;
  };
  p.integrator.n_substeps = 50;
  FlightCore rk4(p, 0.0);
  p.integrator.kind = IntegratorKind::adaptive;
  p.integrator.rtol = 1e-11;
  p.integrator.atol = 1e-13;
  FlightCore ada(p, 0.0);
  run(rk4, 0.1, 20, loads);
  run(ada, 0.1, 20, loads);
  const auto a = rk4.outputs(loads(2.0)), b = ada.outputs(loads(2.0));
  EXPECT_LT((a.R_c - b.R_c).norm(), 1e-7);
  EXPECT_LT((a.omega - b.omega).norm(), 1e-8);
  EXPECT_LT((a.quat - b.quat).norm(), 1e-8);
}
