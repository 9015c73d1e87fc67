// The flight FMU through its fmi2 functions: equals the core run directly, FMU-state round trips
// are bitwise, instances on two threads are independent, bad parameters are refused by name,
// variable step sizes, input derivatives, direct feedthrough.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "flexflight/flight/flight_core.hpp"
#include "flight_variables.hpp"
#include "fmi2/fmi2Functions.h"
#include "fmi_test_instance.hpp"
#include "fmi_test_log.hpp"

namespace vr = flexflight::fmu::flight::vr;
namespace fl = flexflight::flight;

namespace {

using flexflight::test::Log;
using flexflight::test::logger;

// Every Real output of flight.xml, in model-description order.
const std::vector<fmi2ValueReference> kOutputs = {vr::x,
                                                  vr::y,
                                                  vr::z,
                                                  vr::phi,
                                                  vr::theta,
                                                  vr::psi,
                                                  vr::quat_w,
                                                  vr::quat_x,
                                                  vr::quat_y,
                                                  vr::quat_z,
                                                  vr::u,
                                                  vr::v,
                                                  vr::w,
                                                  vr::p,
                                                  vr::q,
                                                  vr::r,
                                                  vr::u_dot,
                                                  vr::v_dot,
                                                  vr::w_dot,
                                                  vr::p_dot,
                                                  vr::q_dot,
                                                  vr::r_dot,
                                                  vr::alpha,
                                                  vr::beta,
                                                  vr::V,
                                                  vr::Mach,
                                                  vr::q_dyn,
                                                  vr::altitude,
                                                  vr::rho,
                                                  vr::T,
                                                  vr::p_atm,
                                                  vr::a_sound,
                                                  vr::g_body_x,
                                                  vr::g_body_y,
                                                  vr::g_body_z,
                                                  vr::F_constraint_x,
                                                  vr::F_constraint_y,
                                                  vr::F_constraint_z,
                                                  vr::M_constraint_x,
                                                  vr::M_constraint_y,
                                                  vr::M_constraint_z,
                                                  vr::M_drive,
                                                  vr::kinetic_energy,
                                                  vr::potential_energy,
                                                  vr::R_cg_x,
                                                  vr::R_cg_y,
                                                  vr::R_cg_z,
                                                  vr::control_delta_e,
                                                  vr::control_delta_a,
                                                  vr::control_delta_r};
const fmi2ValueReference kLoads[12] = {vr::F_aero_x, vr::F_aero_y, vr::F_aero_z, vr::M_aero_x,
                                       vr::M_aero_y, vr::M_aero_z, vr::F_el_x,   vr::F_el_y,
                                       vr::F_el_z,   vr::M_el_x,   vr::M_el_y,   vr::M_el_z};

class Flight {
 public:
  explicit Flight(const char* name = "flight1") {
    cb_ = std::make_unique<fmi2CallbackFunctions>(fmi2CallbackFunctions{logger, nullptr, nullptr, nullptr, &log});
    c = fmi2Instantiate(name, fmi2CoSimulation, vr::kGuid, "", cb_.get(), fmi2False, fmi2True);
  }
  ~Flight() {
    if (c) fmi2FreeInstance(c);
  }
  Flight(const Flight&) = delete;
  Flight& operator=(const Flight&) = delete;

  fmi2Status setReal(fmi2ValueReference r, double v) { return fmi2SetReal(c, &r, 1, &v); }
  fmi2Status setInt(fmi2ValueReference r, int v) { return fmi2SetInteger(c, &r, 1, &v); }
  double real(fmi2ValueReference r) {
    double v = NAN;
    EXPECT_EQ(fmi2GetReal(c, &r, 1, &v), fmi2OK);
    return v;
  }
  std::vector<double> outputs() {
    std::vector<double> v(kOutputs.size());
    EXPECT_EQ(fmi2GetReal(c, kOutputs.data(), kOutputs.size(), v.data()), fmi2OK);
    return v;
  }
  fmi2Status enter(double t0 = 0.0) {
    if (fmi2SetupExperiment(c, fmi2False, 0.0, t0, fmi2False, 0.0) != fmi2OK) return fmi2Error;
    if (fmi2EnterInitializationMode(c) != fmi2OK) return fmi2Error;
    return fmi2ExitInitializationMode(c);
  }
  void setLoads(const fl::Loads& L) {
    double v[12];
    for (int i = 0; i < 3; ++i) {
      v[i] = L.F_aero[i];
      v[3 + i] = L.M_aero[i];
      v[6 + i] = L.F_el[i];
      v[9 + i] = L.M_el[i];
    }
    ASSERT_EQ(fmi2SetReal(c, kLoads, 12, v), fmi2OK);
  }
  Log log;
  fmi2Component c = nullptr;

 private:
  std::unique_ptr<fmi2CallbackFunctions> cb_;
};

// A body with every coupling switched on: centre-of-mass offset, products of inertia, gravity.
struct Rig {
  double mass = 3.0, I[6] = {1.2, 2.1, 2.6, 0.05, 0.1, -0.02}, r_cg[3] = {0.3, -0.1, 0.2};
  double R0[3] = {0.0, 0.0, -1500.0}, euler0[3] = {0.1, 0.2, 0.3}, V0[3] = {120.0, 2.0, -4.0}, w0[3] = {0.5, -0.3, 0.8};
  double hinge_axis[3] = {0.0, 1.0, 0.0};
  int dof_mode = 0, integrator = 0, n_substeps = 7;

  void apply(Flight& f) const {
    f.setReal(vr::mass, mass);
    const fmi2ValueReference iv[6] = {vr::I_xx, vr::I_yy, vr::I_zz, vr::I_xy, vr::I_xz, vr::I_yz};
    for (int i = 0; i < 6; ++i) f.setReal(iv[i], I[i]);
    f.setReal(vr::r_cg_x, r_cg[0]);
    f.setReal(vr::r_cg_y, r_cg[1]);
    f.setReal(vr::r_cg_z, r_cg[2]);
    f.setReal(vr::init_x, R0[0]);
    f.setReal(vr::init_y, R0[1]);
    f.setReal(vr::init_z, R0[2]);
    f.setReal(vr::init_phi, euler0[0]);
    f.setReal(vr::init_theta, euler0[1]);
    f.setReal(vr::init_psi, euler0[2]);
    f.setReal(vr::init_u, V0[0]);
    f.setReal(vr::init_v, V0[1]);
    f.setReal(vr::init_w, V0[2]);
    f.setReal(vr::init_p, w0[0]);
    f.setReal(vr::init_q, w0[1]);
    f.setReal(vr::init_r, w0[2]);
    f.setInt(vr::dof_mode, dof_mode);
    f.setReal(vr::hinge_axis_x, hinge_axis[0]);
    f.setReal(vr::hinge_axis_y, hinge_axis[1]);
    f.setReal(vr::hinge_axis_z, hinge_axis[2]);
    f.setInt(vr::integrator, integrator);
    f.setInt(vr::n_substeps, n_substeps);
  }
  fl::FlightParameters core() const {
    fl::FlightParameters p;
    p.mass = mass;
    p.inertia = fl::inertiaTensor(I[0], I[1], I[2], I[3], I[4], I[5]);
    p.r_cg = fl::Vec3(r_cg[0], r_cg[1], r_cg[2]);
    p.R0 = fl::Vec3(R0[0], R0[1], R0[2]);
    p.phi0 = euler0[0];
    p.theta0 = euler0[1];
    p.psi0 = euler0[2];
    p.V0 = fl::Vec3(V0[0], V0[1], V0[2]);
    p.omega0 = fl::Vec3(w0[0], w0[1], w0[2]);
    p.dof_mode = static_cast<fl::DofMode>(dof_mode);
    p.hinge_axis = fl::Vec3(hinge_axis[0], hinge_axis[1], hinge_axis[2]);
    p.integrator.kind = static_cast<fl::IntegratorKind>(integrator);
    p.integrator.n_substeps = n_substeps;
    p.g = 9.80665;  // the XML start value
    return p;
  }
};

// Loads of step k (piecewise constant), different every step.
fl::Loads loadsOfStep(int k) {
  fl::Loads L;
  L.F_aero = fl::Vec3(-50.0 + k, 3.0 * std::sin(0.1 * k), -20.0);
  L.M_aero = fl::Vec3(0.5, -2.0 + 0.01 * k, 0.3);
  L.F_el = fl::Vec3(0.2, 0.0, -0.4);
  L.M_el = fl::Vec3(0.0, 0.05, 0.0);
  return L;
}

std::vector<double> coreOutputs(const fl::FlightCore& core, const fl::Loads& L) {
  const auto o = core.outputs(L);
  std::vector<double> v;
  auto add = [&](const auto& x) {
    for (int i = 0; i < x.size(); ++i) v.push_back(x[i]);
  };
  add(o.R_c);
  add(o.euler);
  add(o.quat);
  add(o.V_c);
  add(o.omega);
  add(o.V_c_dot);
  add(o.omega_dot);
  for (double x : {o.alpha, o.beta, o.airspeed, o.mach, o.q_dyn, o.altitude, o.atmosphere.density,
                   o.atmosphere.temperature, o.atmosphere.pressure, o.atmosphere.speed_of_sound})
    v.push_back(x);
  add(o.g_body);
  add(o.F_constraint);
  add(o.M_constraint);
  v.push_back(o.M_drive);
  v.push_back(o.kinetic_energy);
  v.push_back(o.potential_energy);
  add(o.R_cg);
  for (int i = 0; i < 3; ++i) v.push_back(0.0);  // controls
  return v;
}

void expectSameBits(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(std::memcmp(&a[i], &b[i], sizeof(double)), 0)
        << what << ": output " << i << " (vr " << kOutputs[i] << ") " << a[i] << " vs " << b[i];
}

}  // namespace

class FlightFmuVsCore : public ::testing::TestWithParam<int> {};

TEST_P(FlightFmuVsCore, OutputsEqualTheCoreRunDirectlyBitwise) {
  Rig s;
  s.integrator = GetParam() % 2;
  const int modes[3] = {0, 6, 4};  // free, ball joint, revolute hinge
  s.dof_mode = modes[GetParam() / 2];
  if (s.dof_mode == 4) std::copy(s.w0, s.w0 + 3, s.hinge_axis);  // the hinge turns about the initial rate
  Flight f;
  ASSERT_NE(f.c, nullptr);
  s.apply(f);
  f.setLoads(loadsOfStep(0));
  ASSERT_EQ(f.enter(), fmi2OK) << f.log.all();
  auto p = s.core();
  p.integrator.rtol = 1e-8;  // XML start values
  p.integrator.atol = 1e-10;
  fl::FlightCore core(p, 0.0);
  expectSameBits(f.outputs(), coreOutputs(core, loadsOfStep(0)), "initial");
  double t = 0.0;
  for (int k = 0; k < 50; ++k) {
    const double h = 0.01 + 0.004 * (k % 3);  // variable communication steps
    const fl::Loads L = loadsOfStep(k);
    f.setLoads(L);
    ASSERT_EQ(fmi2DoStep(f.c, t, h, fmi2True), fmi2OK) << f.log.all();
    core.step(h, [&](double) { return L; });
    t += h;
    expectSameBits(f.outputs(), coreOutputs(core, L), "step " + std::to_string(k));
  }
  EXPECT_NEAR(f.real(vr::x), core.outputs(fl::Loads{}).R_c.x(), 0.0);
}

std::string modeName(const ::testing::TestParamInfo<int>& info) {
  static const char* const names[] = {"free_rk4",      "free_adaptive", "ball_rk4",
                                      "ball_adaptive", "hinge_rk4",     "hinge_adaptive"};
  return names[info.param];
}
INSTANTIATE_TEST_SUITE_P(Modes, FlightFmuVsCore, ::testing::Values(0, 1, 2, 3, 4, 5), modeName);

TEST(FlightFmu, InputDerivativesAreUsedWithinTheStep) {
  // F_aero.x(tau) = F + dF (tau - t): the FMU must match the core fed the same linear law.
  Rig s;
  s.w0[0] = s.w0[1] = s.w0[2] = 0.0;
  Flight f;
  s.apply(f);
  ASSERT_EQ(f.enter(), fmi2OK);
  fl::FlightCore core(s.core(), 0.0);
  double t = 0.0;
  const double h = 0.05;
  for (int k = 0; k < 20; ++k) {
    const double F = 10.0 * k, dF = 40.0 - 3.0 * k;
    f.setReal(vr::F_aero_x, F);
    const fmi2ValueReference r = vr::F_aero_x;
    const fmi2Integer order = 1;
    ASSERT_EQ(fmi2SetRealInputDerivatives(f.c, &r, 1, &order, &dF), fmi2OK) << f.log.all();
    ASSERT_EQ(fmi2DoStep(f.c, t, h, fmi2True), fmi2OK);
    const double t0 = t;
    core.step(h, [&](double tau) {
      fl::Loads L;
      L.F_aero.x() = F + dF * (tau - t0);
      return L;
    });
    t += h;
    EXPECT_EQ(f.real(vr::x), core.outputs(fl::Loads{}).R_c.x()) << "step " << k;
    EXPECT_EQ(f.real(vr::u), core.outputs(fl::Loads{}).V_c.x());
  }
  // Versus holding the input constant, the extrapolated input moved the body measurably.
  Flight g;
  s.apply(g);
  ASSERT_EQ(g.enter(), fmi2OK);
  t = 0.0;
  for (int k = 0; k < 20; ++k, t += h) {
    g.setReal(vr::F_aero_x, 10.0 * k);
    ASSERT_EQ(fmi2DoStep(g.c, t, h, fmi2True), fmi2OK);
  }
  EXPECT_GT(std::abs(g.real(vr::x) - f.real(vr::x)), 1e-3);
}

class FlightFmuState : public ::testing::TestWithParam<int> {};

TEST_P(FlightFmuState, GetSetAndSerializeRoundTripsBitwise) {
  Rig s;
  s.integrator = GetParam();
  Flight f;
  s.apply(f);
  ASSERT_EQ(f.enter(), fmi2OK);
  double t = 0.0;
  const double h = 0.02;
  for (int k = 0; k < 10; ++k, t += h) {
    f.setLoads(loadsOfStep(k));
    ASSERT_EQ(fmi2DoStep(f.c, t, h, fmi2True), fmi2OK);
  }
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(f.c, &state), fmi2OK);
  const std::vector<char> bytes = flexflight::test::serializeState(f.c, state);
  ASSERT_FALSE(bytes.empty());
  const double t_saved = t;
  auto runFrom = [&](double t_start) {
    std::vector<std::vector<double>> out;
    double tt = t_start;
    for (int k = 10; k < 25; ++k, tt += h) {
      f.setLoads(loadsOfStep(k));
      EXPECT_EQ(fmi2DoStep(f.c, tt, h, fmi2True), fmi2OK);
      out.push_back(f.outputs());
    }
    return out;
  };
  const auto first = runFrom(t_saved);
  ASSERT_EQ(fmi2SetFMUstate(f.c, state), fmi2OK);
  const auto again = runFrom(t_saved);
  fmi2FMUstate restored = nullptr;
  ASSERT_EQ(fmi2DeSerializeFMUstate(f.c, bytes.data(), bytes.size(), &restored), fmi2OK);
  ASSERT_EQ(fmi2SetFMUstate(f.c, restored), fmi2OK);
  const auto third = runFrom(t_saved);
  for (std::size_t i = 0; i < first.size(); ++i) {
    expectSameBits(again[i], first[i], "after fmi2SetFMUstate, step " + std::to_string(i));
    expectSameBits(third[i], first[i], "after deserialization, step " + std::to_string(i));
  }
  // The serialized state also restores into a second, freshly initialised instance.
  Flight g("flight2");
  s.apply(g);
  ASSERT_EQ(g.enter(), fmi2OK);
  fmi2FMUstate into_g = nullptr;
  ASSERT_EQ(fmi2DeSerializeFMUstate(g.c, bytes.data(), bytes.size(), &into_g), fmi2OK);
  ASSERT_EQ(fmi2SetFMUstate(g.c, into_g), fmi2OK);
  double tt = t_saved;
  for (int k = 10; k < 25; ++k, tt += h) {
    g.setLoads(loadsOfStep(k));
    ASSERT_EQ(fmi2DoStep(g.c, tt, h, fmi2True), fmi2OK);
    expectSameBits(g.outputs(), first[k - 10], "second instance, step " + std::to_string(k - 10));
  }
  fmi2FreeFMUstate(g.c, &into_g);
  fmi2FreeFMUstate(f.c, &state);
  fmi2FreeFMUstate(f.c, &restored);
}

INSTANTIATE_TEST_SUITE_P(Integrators, FlightFmuState, ::testing::Values(0, 1),
                         [](const auto& info) { return std::string(info.param == 0 ? "rk4" : "adaptive"); });

TEST(FlightFmu, TwoInstancesOnTwoThreadsAreIndependent) {
  auto run = [](const Rig& s, std::vector<double>* result) {
    Flight f(s.dof_mode == 0 ? "free" : "ball");
    s.apply(f);
    if (f.enter() != fmi2OK) return;
    double t = 0.0;
    for (int k = 0; k < 3000; ++k, t += 0.001) {
      f.setLoads(loadsOfStep(k % 100));
      if (fmi2DoStep(f.c, t, 0.001, fmi2True) != fmi2OK) return;
    }
    *result = f.outputs();
  };
  Rig a, b;
  b.dof_mode = 6;
  b.integrator = 1;
  std::vector<double> ref_a, ref_b, thr_a, thr_b, thr_a2;
  run(a, &ref_a);
  run(b, &ref_b);
  {
    std::thread t1(run, a, &thr_a), t2(run, b, &thr_b);
    t1.join();
    t2.join();
  }
  ASSERT_FALSE(ref_a.empty());
  ASSERT_FALSE(ref_b.empty());
  expectSameBits(thr_a, ref_a, "thread running the free body");
  expectSameBits(thr_b, ref_b, "thread running the ball joint");
  {
    std::thread t1(run, a, &thr_a), t2(run, a, &thr_a2);
    t1.join();
    t2.join();
  }
  expectSameBits(thr_a, thr_a2, "two threads with the same setup");
}

TEST(FlightFmu, BadParametersAreRefusedByName) {
  struct Case {
    fmi2ValueReference r;
    bool integer;
    double value;
    const char* fragment;
  };
  const Case cases[] = {{vr::mass, false, -1.0, "parameter 'mass' = -1 must be > 0"},
                        {vr::n_substeps, true, 0, "parameter 'n_substeps' = 0 must be >= 1"},
                        {vr::dof_mode, true, 9, "parameter 'dof_mode' = 9"},
                        {vr::I_yy, false, -2.0, "positive definite"},
                        {vr::integrator, true, 3, "parameter 'integrator' = 3"}};
  for (const auto& cs : cases) {
    Flight f;
    ASSERT_EQ(fmi2SetupExperiment(f.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    if (cs.integer)
      f.setInt(cs.r, static_cast<int>(cs.value));
    else
      f.setReal(cs.r, cs.value);
    ASSERT_EQ(fmi2EnterInitializationMode(f.c), fmi2OK);
    EXPECT_EQ(fmi2ExitInitializationMode(f.c), fmi2Error) << cs.fragment;
    EXPECT_TRUE(f.log.contains(cs.fragment)) << "expected '" << cs.fragment << "' in:\n" << f.log.all();
  }
}

TEST(FlightFmu, VariableStepSizesFollowTheFreeFallClosedForm) {
  Flight f;
  const double g = 9.80665;
  f.setReal(vr::init_u, 25.0);
  f.setReal(vr::init_z, -2000.0);
  ASSERT_EQ(f.enter(), fmi2OK);
  double t = 0.0;
  const double hs[] = {0.01, 0.1, 0.003, 0.05, 0.2, 0.0011};
  for (int k = 0; k < 40; ++k) {
    ASSERT_EQ(fmi2DoStep(f.c, t, hs[k % 6], fmi2True), fmi2OK);
    t += hs[k % 6];
    EXPECT_NEAR(f.real(vr::x), 25.0 * t, 1e-10);
    EXPECT_NEAR(f.real(vr::z), -2000.0 + 0.5 * g * t * t, 1e-10);
    EXPECT_NEAR(f.real(vr::altitude), 2000.0 - 0.5 * g * t * t, 1e-10);
  }
  EXPECT_NEAR(f.real(vr::rho), fl::isa1976(2000.0 - 0.5 * g * t * t).density, 1e-15);
}

TEST(FlightFmu, ForcedPitchThroughTheFmu) {
  Flight f;
  f.setInt(vr::dof_mode, 3);
  f.setReal(vr::alpha0, 0.0);
  f.setReal(vr::alpha_m, 5.0 * M_PI / 180.0);
  f.setReal(vr::omega_f, 10.0);
  f.setReal(vr::init_u, 500.0);
  f.setReal(vr::I_yy, 65.0);
  ASSERT_EQ(f.enter(), fmi2OK);
  f.setReal(vr::M_aero_y, -40.0);
  double t = 0.0;
  for (int k = 0; k < 100; ++k, t += 0.005) {
    ASSERT_EQ(fmi2DoStep(f.c, t, 0.005, fmi2True), fmi2OK);
    const double tt = t + 0.005;
    EXPECT_NEAR(f.real(vr::theta), 5.0 * M_PI / 180.0 * std::sin(10.0 * tt), 2e-15);
    EXPECT_NEAR(f.real(vr::alpha), f.real(vr::theta), 2e-15);
    EXPECT_NEAR(f.real(vr::M_drive), 65.0 * (-5.0 * M_PI / 180.0 * 100.0 * std::sin(10.0 * tt)) + 40.0, 1e-10);
  }
}

TEST(FlightFmu, RatesAndControlsFeedThroughFromTheInputs) {
  Flight f;
  f.setReal(vr::init_u, 0.0);
  ASSERT_EQ(f.enter(), fmi2OK);
  ASSERT_EQ(fmi2DoStep(f.c, 0.0, 0.01, fmi2True), fmi2OK);
  const double w_dot0 = f.real(vr::w_dot);
  EXPECT_NEAR(w_dot0, 9.80665, 1e-12);  // mass 1, gravity only
  f.setReal(vr::F_aero_z, -9.80665);    // now the input cancels gravity, without a step
  EXPECT_NEAR(f.real(vr::w_dot), 0.0, 1e-12);
  f.setReal(vr::delta_e, 0.1);
  EXPECT_EQ(f.real(vr::control_delta_e), 0.1);
}

TEST(FlightFmu, AltitudeOutsideTheAtmosphereWarnsOnce) {
  Flight f;
  f.setReal(vr::init_z, -19990.0);
  f.setReal(vr::init_w, -20.0);  // climbing (w body up with zero attitude)
  f.setReal(vr::init_u, 0.0);
  f.setReal(vr::g, 0.0);
  ASSERT_EQ(f.enter(), fmi2OK);
  double t = 0.0;
  for (int k = 0; k < 20; ++k, t += 0.1) ASSERT_EQ(fmi2DoStep(f.c, t, 0.1, fmi2True), fmi2OK);
  int warnings = 0;
  for (const auto& m : f.log.messages) warnings += m.find("outside the ISA range") != std::string::npos;
  EXPECT_EQ(warnings, 1) << f.log.all();
  fmi2Boolean in_range = fmi2True;
  const fmi2ValueReference r = vr::atmosphere_in_range;
  ASSERT_EQ(fmi2GetBoolean(f.c, &r, 1, &in_range), fmi2OK);
  EXPECT_EQ(in_range, fmi2False);
  EXPECT_NEAR(f.real(vr::altitude), 20030.0, 1e-9);
  EXPECT_NEAR(f.real(vr::T), 216.65, 1e-9);
}
