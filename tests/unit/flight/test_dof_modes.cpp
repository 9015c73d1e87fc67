// Constrained dof modes: forced pitch, hinge (revolute joint: rigid pendulum, compound pendulum about
// an inclined axis), ball joint, pitch_only, longitudinal, clamped, and parameter validation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "csv.hpp"
#include "flight_helpers.hpp"

using namespace flexflight::flight;
using namespace flexflight::test;

TEST(FlightForcedPitch, ReproducesTheImposedAlphaAndTheDrivingMoment) {
  FlightParameters p;
  p.mass = 87.0;
  p.inertia = inertiaTensor(0.21, 65.0, 65.0, 0.0, 0.0, 0.0);
  p.dof_mode = DofMode::forced_pitch;
  p.alpha0 = 0.01;
  p.alpha_m = 5.0 * M_PI / 180.0;
  p.omega_f = 10.0;
  p.V0 = Vec3(600.0, 0.0, 0.0);
  p.R0 = Vec3(0.0, 0.0, -8000.0);
  p.theta0 = 0.7;  // ignored: the law sets theta
  FlightCore core(p, 0.0);
  Loads L;
  L.M_aero = Vec3(1.0, 150.0, -3.0);
  L.F_aero = Vec3(-100.0, 0.0, -2000.0);
  const double hs[] = {1e-3, 2.5e-3, 4e-4};
  const Atmosphere atm = isa1976(8000.0);
  for (int i = 0; i < 600; ++i) {
    core.step(hs[i % 3], [&](double) { return L; });
    const double t = core.time();
    const auto o = core.outputs(L);
    const double alpha = p.alpha0 + p.alpha_m * std::sin(p.omega_f * t);
    const double theta_dot = p.alpha_m * p.omega_f * std::cos(p.omega_f * t);
    const double theta_ddot = -p.alpha_m * p.omega_f * p.omega_f * std::sin(p.omega_f * t);
    ASSERT_NEAR(o.euler[1], alpha, 2e-15) << "t = " << t;
    ASSERT_NEAR(o.alpha, alpha, 2e-15);
    ASSERT_NEAR(o.beta, 0.0, 1e-15);
    ASSERT_NEAR(o.omega.y(), theta_dot, 1e-15);
    ASSERT_NEAR(o.omega_dot.y(), theta_ddot, 1e-13);
    ASSERT_NEAR(o.M_drive, 65.0 * theta_ddot - 150.0, 1e-12 * 200.0);
    ASSERT_NEAR(o.altitude, 8000.0, 1e-9);  // level flight
    ASSERT_NEAR(o.R_c.x(), 600.0 * t, 1e-9);
    ASSERT_NEAR(o.mach, 600.0 / atm.speed_of_sound, 1e-12);
    ASSERT_NEAR(o.q_dyn, 0.5 * atm.density * 600.0 * 600.0, 1e-6);
  }
}

namespace {
FlightParameters pendulumBar(double mass, double L, double g) {
  FlightParameters p;
  p.mass = mass;
  p.r_cg = Vec3(0.5 * L, 0.0, 0.0);  // bar along body x from the hinge O_b
  // Thin uniform bar about its end; I_xx of the real 3.125 cm x 0.8 cm section keeps J regular.
  const double Ixx = mass * (0.03125 * 0.03125 + 0.008 * 0.008) / 12.0;
  p.inertia = inertiaTensor(Ixx, mass * L * L / 3.0, mass * L * L / 3.0, 0.0, 0.0, 0.0);
  p.dof_mode = DofMode::hinge;
  p.g = g;
  p.integrator.n_substeps = 1;
  return p;
}
}  // namespace

TEST(FlightHinge, RigidBarReproducesThe90DegreePendulumPeriod) {
  const auto csv = readCsv(dataPath("pendulum/derived_quantities.csv"));
  const auto param = readCsv(dataPath("pendulum/parameters.csv"));
  const double L = param.lookup("quantity", "length_L", "value");
  const double g = param.lookup("quantity", "gravity_g", "value");
  const double mass = csv.lookup("quantity", "total_mass", "value");
  const double period_ref = csv.lookup("quantity", "rigid_pendulum_period_90deg_amplitude", "value");
  const double quarter_ref = csv.lookup("quantity", "rigid_time_horizontal_to_vertical", "value");
  const double omega_ref = csv.lookup("quantity", "rigid_angular_velocity_at_vertical", "value");

  FlightCore core(pendulumBar(mass, L, g), 0.0);
  const double h = 1e-3;
  auto prev = core.outputs(Loads{});
  double t_vertical = -1, omega_vertical = 0, max_energy = 0;
  for (int i = 0; i < 2000 && t_vertical < 0; ++i) {
    core.step(h, noLoads());
    const auto o = core.outputs(Loads{});
    max_energy = std::max(max_energy, std::abs(o.kinetic_energy + o.potential_energy));
    EXPECT_EQ(o.R_c, Vec3::Zero());  // the hinge does not move
    // Vertical when the body z axis is horizontal: g_body.z = g C_33 crosses zero.
    if (prev.g_body.z() > 0 && o.g_body.z() <= 0) {
      const double f = prev.g_body.z() / (prev.g_body.z() - o.g_body.z());
      t_vertical = core.time() - h + f * h;
      omega_vertical = prev.omega.y() + f * (o.omega.y() - prev.omega.y());
    }
    prev = o;
  }
  ASSERT_GT(t_vertical, 0.0);
  // Released from horizontal the quarter period is the time to vertical.
  EXPECT_NEAR(4.0 * t_vertical / period_ref, 1.0, 1e-4);
  EXPECT_NEAR(t_vertical / quarter_ref, 1.0, 1e-4);
  EXPECT_NEAR(-omega_vertical / omega_ref, 1.0, 1e-4);
  // Closed form: T = 4 sqrt(2L/(3g)) K(sin 45 deg).
  const double quarter_exact = std::sqrt(2.0 * L / (3.0 * g)) * std::comp_ellint_1(std::sqrt(0.5));
  EXPECT_NEAR(t_vertical / quarter_exact, 1.0, 1e-7);
  // T + U_g = 0 (released from rest, datum at the hinge).
  EXPECT_LT(max_energy, 1e-9 * mass * g * L);
}

TEST(FlightHinge, RevoluteJointAboutAnInclinedAxisIsACompoundPendulum) {
  // Axis a horizontal in G (body = G at t0), not a principal axis of J; the centre of mass at
  // d = 0.5 m from the axis, level with it (90 degrees from hanging), 0.3 m along it. Released
  // from rest it is a compound pendulum with I_a = a^T J a: the bottom is reached at the quarter
  // period sqrt(I_a / (m g d)) K(1/sqrt 2). The products of inertia make the joint carry a moment
  // normal to a; a ball joint from the same state leaves the axis.
  const Vec3 a(0.6, 0.8, 0.0), u(0.8, -0.6, 0.0);  // u: unit normal from the axis to the centre of mass
  const double d = 0.5;
  FlightParameters p;
  p.mass = 2.0;
  p.r_cg = d * u + 0.3 * a;
  const Mat3 J_cg = inertiaTensor(0.3, 0.5, 0.6, 0.04, 0.05, 0.03);
  p.inertia = J_cg + p.mass * (p.r_cg.squaredNorm() * Mat3::Identity() - p.r_cg * p.r_cg.transpose());
  p.dof_mode = DofMode::hinge;
  p.hinge_axis = 2.5 * a;  // any length
  p.g = 9.81;
  p.integrator.n_substeps = 4;
  const double I_a = a.dot(p.inertia * a);
  const double quarter = std::sqrt(I_a / (p.mass * p.g * d)) * std::comp_ellint_1(std::sqrt(0.5));
  const Vec3 v = a.cross(u);  // g_body . v = -g at release, 0 at the bottom
  FlightCore core(p, 0.0);
  const double h = 1e-3;
  auto prev = core.outputs(Loads{});
  double t_bottom = -1, max_dE = 0, max_off = 0, max_Ma = 0, max_Mc = 0;
  for (int i = 0; i < 3000 && t_bottom < 0; ++i) {
    core.step(h, noLoads());
    const auto o = core.outputs(Loads{});
    max_dE = std::max(max_dE, std::abs(o.kinetic_energy + o.potential_energy));
    max_off = std::max(max_off, (o.omega - a * a.dot(o.omega)).norm() / o.omega.norm());
    max_Ma = std::max(max_Ma, std::abs(o.M_constraint.dot(a)));
    max_Mc = std::max(max_Mc, o.M_constraint.norm());
    ASSERT_EQ(o.R_c, Vec3::Zero());
    if (prev.g_body.dot(v) < 0 && o.g_body.dot(v) >= 0) {
      const double f = -prev.g_body.dot(v) / (o.g_body.dot(v) - prev.g_body.dot(v));
      t_bottom = core.time() - h + f * h;
    }
    prev = o;
  }
  ASSERT_GT(t_bottom, 0.0);
  // Measured (docs/theory.md): 7.5e-10, 6.3e-15 m g d, 1.6e-15, 4.5e-16 m g d, 1.5 m g d, 0.37.
  EXPECT_NEAR(t_bottom / quarter, 1.0, 1e-8) << "quarter period " << quarter << " s";
  EXPECT_LT(max_dE, 5e-14 * p.mass * p.g * d);  // T + U_g = 0, released from rest at hinge level
  EXPECT_LT(max_off, 1e-14);                    // omega stays on the axis
  EXPECT_LT(max_Ma, 5e-15 * p.mass * p.g * d);  // the joint carries no moment about its axis...
  EXPECT_GT(max_Mc, 0.5 * p.mass * p.g * d);    // ...but a large one normal to it
  // The ball joint from the same release leaves the axis within the quarter period.
  p.dof_mode = DofMode::ball;
  FlightCore ball(p, 0.0);
  double ball_off = 0;
  for (int i = 0; i < 300; ++i) {
    ball.step(h, noLoads());
    const Vec3 w = ball.outputs(Loads{}).omega;
    ball_off = std::max(ball_off, (w - a * a.dot(w)).norm() / w.norm());
  }
  std::printf(
      "compound pendulum on an inclined hinge: t_bottom / quarter period - 1 = %.2e, max |T + U_g| %.2e J, "
      "omega off the axis %.1e, |a . M_joint| %.1e N m, |M_joint| %.3f N m; ball joint off the axis %.3f\n",
      t_bottom / quarter - 1.0, max_dE, max_off, max_Ma, max_Mc, ball_off);
  EXPECT_GT(ball_off, 0.2);
}

TEST(FlightBall, ThreeAxisRotationAboutTheJointConservesEnergy) {
  FlightParameters p;
  p.mass = 2.0;
  p.r_cg = Vec3(0.5, 0.2, -0.1);
  const Mat3 J_cg = inertiaTensor(0.3, 0.5, 0.6, 0.01, 0.02, 0.03);
  p.inertia = J_cg + p.mass * (p.r_cg.squaredNorm() * Mat3::Identity() - p.r_cg * p.r_cg.transpose());
  p.dof_mode = DofMode::ball;
  p.omega0 = Vec3(1.0, 0.5, -2.0);
  p.R0 = Vec3(1.0, 2.0, -3.0);
  p.integrator.n_substeps = 5;
  FlightCore core(p, 0.0);
  const auto o0 = core.outputs(Loads{});
  const double E0 = o0.kinetic_energy + o0.potential_energy;
  double max_dE = 0, max_M = 0;
  for (int i = 0; i < 500; ++i) {
    core.step(0.01, noLoads());
    const auto o = core.outputs(Loads{});
    max_dE = std::max(max_dE, std::abs(o.kinetic_energy + o.potential_energy - E0));
    max_M = std::max(max_M, o.M_constraint.norm());
    ASSERT_EQ(o.R_c, p.R0);
    ASSERT_EQ(o.V_c, Vec3::Zero());
    // Hinge reaction: F_c = m a_cg - m g_b, a_cg = omega_dot x r + omega x (omega x r).
    const Vec3 a_cg = o.omega_dot.cross(p.r_cg) + o.omega.cross(o.omega.cross(p.r_cg));
    ASSERT_LT((o.F_constraint - p.mass * (a_cg - o.g_body)).norm(), 1e-10);
  }
  EXPECT_LT(max_dE / (p.mass * p.g * p.r_cg.norm()), 1e-9);
  EXPECT_LT(max_M, 1e-11);  // the ball joint transmits no moment
}

TEST(FlightPitchOnly, RotatesAboutAFixedCentreOfMass) {
  FlightParameters p;
  p.mass = 10.0;
  p.r_cg = Vec3(0.4, 0.0, 0.1);
  const Mat3 J_cg = inertiaTensor(2.0, 5.0, 6.0, 0.0, 0.3, 0.0);
  p.inertia = J_cg + p.mass * (p.r_cg.squaredNorm() * Mat3::Identity() - p.r_cg * p.r_cg.transpose());
  p.dof_mode = DofMode::pitch_only;
  p.R0 = Vec3(0.0, 0.0, -100.0);
  p.integrator.n_substeps = 4;
  FlightCore core(p, 0.0);
  Loads L;
  L.M_aero = Vec3(7.0, 3.0, -1.0);
  L.F_aero = Vec3(10.0, 5.0, -20.0);
  const double M_cg_y = (L.M_aero - p.r_cg.cross(L.F_aero)).y();  // gravity has no moment about the cg
  const double q_dot = M_cg_y / J_cg(1, 1);
  const Vec3 R_cg0 = core.outputs(L).R_cg;
  for (int i = 0; i < 100; ++i) {
    core.step(0.01, [&](double) { return L; });
    const double t = core.time();
    const auto o = core.outputs(L);
    ASSERT_LT((o.R_cg - R_cg0).norm(), 1e-13);
    ASSERT_NEAR(o.omega.y(), q_dot * t, 1e-13);
    ASSERT_NEAR(o.euler[1], 0.5 * q_dot * t * t, 1e-10);
    ASSERT_EQ(o.omega.x(), 0.0);
    ASSERT_EQ(o.omega.z(), 0.0);
    ASSERT_NEAR(o.omega_dot.y(), q_dot, 1e-13);
  }
}

namespace {
FlightParameters planarBody(DofMode mode) {
  FlightParameters p;
  p.mass = 5.0;
  p.r_cg = Vec3(0.2, 0.0, -0.05);
  const Mat3 J_cg = inertiaTensor(1.0, 3.0, 3.5, 0.0, -0.2, 0.0);
  p.inertia = J_cg + p.mass * (p.r_cg.squaredNorm() * Mat3::Identity() - p.r_cg * p.r_cg.transpose());
  p.dof_mode = mode;
  p.V0 = Vec3(40.0, 0.0, 2.0);
  p.omega0 = Vec3(0.0, 0.3, 0.0);
  p.theta0 = 0.1;
  p.R0 = Vec3(0.0, 0.0, -500.0);
  return p;
}
}  // namespace

TEST(FlightLongitudinal, EqualsFreeFlightForPlanarLoadsAndDropsOutOfPlaneLoads) {
  FlightCore lon(planarBody(DofMode::longitudinal), 0.0);
  FlightCore fre(planarBody(DofMode::free), 0.0);
  LoadsAt planar = [](double tau) {
    Loads L;
    L.F_aero = Vec3(-5.0, 0.0, -40.0 + 3.0 * tau);
    L.M_aero = Vec3(0.0, -1.0 * std::sin(tau), 0.0);
    return L;
  };
  LoadsAt spatial = [&](double tau) {
    Loads L = planar(tau);
    L.F_aero.y() = 7.0;
    L.M_aero.x() = 2.0;
    L.M_aero.z() = -1.5;
    return L;
  };
  for (int i = 0; i < 200; ++i) {
    lon.step(0.01, spatial);
    fre.step(0.01, planar);
  }
  const auto a = lon.outputs(spatial(2.0)), b = fre.outputs(planar(2.0));
  EXPECT_LT((a.R_c - b.R_c).norm(), 1e-10);
  EXPECT_LT((a.V_c - b.V_c).norm(), 1e-11);
  EXPECT_LT((a.quat - b.quat).norm(), 1e-13);
  EXPECT_EQ(a.V_c.y(), 0.0);
  EXPECT_EQ(a.omega.x(), 0.0);
  EXPECT_EQ(a.omega.z(), 0.0);
  EXPECT_EQ(a.R_c.y(), 0.0);
  EXPECT_NE(b.R_c.x(), 0.0);
  // The constraints carry exactly the out-of-plane loads here.
  EXPECT_NEAR(a.F_constraint.y(), -7.0, 1e-9);
  EXPECT_NEAR(a.M_constraint.x(), -2.0, 1e-9);
}

TEST(FlightClamped, HoldsTheAttitudeAndReportsTheReaction) {
  FlightParameters p;
  p.mass = 4.0;
  p.inertia = inertiaTensor(1.0, 2.0, 3.0, 0.0, 0.0, 0.0);
  p.dof_mode = DofMode::clamped;
  p.theta0 = 0.05;
  p.R0 = Vec3(0.0, 0.0, -1000.0);
  FlightCore core(p, 0.0);
  Loads L;
  L.F_aero = Vec3(1.0, 2.0, 3.0);
  L.M_aero = Vec3(-4.0, 5.0, 6.0);
  run(core, 0.1, 10, [&](double) { return L; });
  const auto o = core.outputs(L);
  EXPECT_EQ(o.R_c, p.R0);
  EXPECT_NEAR(o.euler[1], 0.05, 1e-15);
  EXPECT_EQ(o.omega, Vec3::Zero());
  EXPECT_LT((o.F_constraint + L.F_aero + p.mass * o.g_body).norm(), 1e-12);
  EXPECT_LT((o.M_constraint + L.M_aero).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(o.M_drive, -5.0);
}

TEST(FlightParameters, BadValuesAreRejectedWithTheParameterName) {
  auto expectMessage = [](FlightParameters p, const std::string& fragment) {
    try {
      FlightCore core(p, 0.0);
      ADD_FAILURE() << "accepted, expected an error containing " << fragment;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  FlightParameters p;
  p.mass = -1.0;
  expectMessage(p, "parameter 'mass' = -1 must be > 0");
  p = FlightParameters{};
  p.inertia = inertiaTensor(1.0, 1.0, -1.0, 0.0, 0.0, 0.0);
  expectMessage(p, "positive definite");
  p = FlightParameters{};
  p.integrator.n_substeps = 0;
  expectMessage(p, "'n_substeps' = 0 must be >= 1");
  p = FlightParameters{};
  p.dof_mode = static_cast<DofMode>(7);
  expectMessage(p, "'dof_mode' = 7");
  p = FlightParameters{};
  p.dof_mode = DofMode::longitudinal;
  p.V0 = Vec3(10.0, 1.0, 0.0);
  expectMessage(p, "'init.v' = 1 must be 0 in dof_mode 1 (longitudinal)");
  p = FlightParameters{};
  p.mass = 10.0;
  p.r_cg = Vec3(1.0, 0.0, 0.0);  // inertia given about the cg instead of O_b
  expectMessage(p, "inertia about the centre of mass");
  p = FlightParameters{};
  p.dof_mode = DofMode::hinge;
  p.hinge_axis = Vec3::Zero();
  expectMessage(p, "'hinge_axis.x/y/z' = (0, 0, 0)");
  p = FlightParameters{};
  p.dof_mode = DofMode::hinge;
  p.hinge_axis = Vec3(1.0, 1.0, 0.0);
  p.omega0 = Vec3(1.0, 0.0, 0.0);
  expectMessage(p, "must be along hinge_axis");
  p.omega0 = Vec3(2.0, 2.0, 0.0) * (1.0 + 1e-15);  // along the axis up to rounding: accepted
  EXPECT_NO_THROW(FlightCore(p, 0.0));
  p = FlightParameters{};
  p.integrator.kind = IntegratorKind::adaptive;
  p.integrator.rtol = 0.0;
  expectMessage(p, "'rtol' = 0 must be > 0");
}
