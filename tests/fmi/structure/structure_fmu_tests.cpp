// The structure FMU through the FMI 2.0 C API: free vibration, static deflection, state
// round trips, bad inputs, the packaged pendulum resource, and one-way coupling against the
// monolithic rigid-flexible oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdarg>
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "flexflight/modal/modal_model.hpp"
#include "flexflight/structure/modal_integrals.hpp"
#include "flexflight/structure/mode_import.hpp"
#include "flexflight/structure/rigid_flexible.hpp"
#include "fmi2/fmi2Functions.h"
#include "fmi_test_instance.hpp"
#include "structure_variables.hpp"

namespace vr = flexflight::fmu::structure::vr;
namespace st = flexflight::structure;

namespace {

using flexflight::test::Log;
using flexflight::test::logger;

class Fmu : public flexflight::test::Instance {
 public:
  explicit Fmu(const std::string& resources = FLEXFLIGHT_STRUCTURE_RESOURCES)
      : Instance("structure", vr::kGuid, resources) {}
  std::vector<double> outputs() {
    std::vector<fmi2ValueReference> r;
    for (unsigned v = vr::eta_1; v <= vr::monitor_4_dz; ++v) r.push_back(v);
    std::vector<double> x(r.size());
    EXPECT_EQ(fmi2GetReal(c, r.data(), r.size(), x.data()), fmi2OK);
    return x;
  }
};

// One mode of frequency f (unit modal mass) at a single node.
std::string oscillatorFile(const std::string& name, double f) {
  st::ModalModel m;
  m.node_ids = {7};
  m.nodes = {Eigen::Vector3d(1, 0, 0)};
  m.masses = {st::NodalMass{2.0, Eigen::Matrix3d::Zero()}};
  m.phi = Eigen::MatrixXd::Zero(6, 1);
  m.phi(2, 0) = 0.5;
  m.frequency_hz = Eigen::VectorXd::Constant(1, f);
  m.generalized_mass = Eigen::VectorXd::Constant(1, 1.0);
  m.generalized_stiffness = Eigen::VectorXd::Constant(1, std::pow(2 * M_PI * f, 2));
  m.damping_ratio = Eigen::VectorXd::Zero(1);
  const std::string path = ::testing::TempDir() + "/ffs_" + name + ".modal";
  st::writeModalModel(m, path);
  return path;
}
}  // namespace

TEST(StructureFmu, FreeVibrationIsCosineOver100Periods) {
  const double f = 4.0, omega = 2 * M_PI * f, eta0 = 0.01, h = 1.0 / (40 * f);
  const std::string file = oscillatorFile("osc4", f);
  for (int substeps : {1, 32}) {
    Fmu fmu;
    ASSERT_EQ(fmu.enter(), fmi2OK);
    ASSERT_EQ(fmu.setString(vr::model_file, file), fmi2OK);
    ASSERT_EQ(fmu.setInt(vr::n_modes, 1), fmi2OK);
    ASSERT_EQ(fmu.setInt(vr::n_substeps, substeps), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::eta0_1, eta0), fmi2OK);
    ASSERT_EQ(fmu.exit(), fmi2OK) << fmu.log.all();
    EXPECT_NEAR(fmu.real(vr::frequency_1), f, 1e-12 * f);
    const std::complex<double> z(0.0, omega * h / substeps);
    const std::complex<double> R1 = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
    std::complex<double> Rn = 1.0;
    double errCos = 0, errRk4 = 0;
    for (int s = 1; s <= 4000; ++s) {
      ASSERT_EQ(fmu.step((s - 1) * h, h), fmi2OK);
      for (int k = 0; k < substeps; ++k) Rn *= R1;
      const double eta = fmu.real(vr::eta_1);
      errCos = std::max(errCos, std::abs(eta - eta0 * std::cos(omega * s * h)));
      errRk4 = std::max(errRk4, std::abs(eta - eta0 * Rn.real()));
    }
    // Exactly classical RK4 at any sub-step count.
    EXPECT_LT(errRk4, 1e-10 * eta0) << substeps << " sub-steps";
    if (substeps == 1) {
      // RK4 at 40 steps per period: the phase error after 100 periods is the method's, ~3e-3.
      EXPECT_GT(errCos, 1e-3 * eta0);
    } else {
      EXPECT_LT(errCos, 1e-8 * eta0) << substeps << " sub-steps";
    }
  }
}

TEST(StructureFmu, ConstantForceGivesStaticDeflection) {
  const double f = 2.0, K = std::pow(2 * M_PI * f, 2), Q0 = 3.0;
  const std::string file = oscillatorFile("osc2", f);
  for (const char* integ : {"rk4", "bdf"}) {
    Fmu fmu;
    ASSERT_EQ(fmu.enter(), fmi2OK);
    ASSERT_EQ(fmu.setString(vr::model_file, file), fmi2OK);
    ASSERT_EQ(fmu.setInt(vr::n_modes, 1), fmi2OK);
    ASSERT_EQ(fmu.setString(vr::integrator, integ), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::damping_ratio, 0.3), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::Q_1, Q0), fmi2OK);
    ASSERT_EQ(fmu.exit(), fmi2OK) << fmu.log.all();
    for (int s = 0; s < 500; ++s) ASSERT_EQ(fmu.step(s * 0.01, 0.01), fmi2OK);  // 10 periods
    EXPECT_NEAR(fmu.real(vr::eta_1), Q0 / K, 1e-8 * Q0 / K) << integ;
    EXPECT_NEAR(fmu.real(vr::strain_energy), 0.5 * Q0 * Q0 / K, 1e-7 * 0.5 * Q0 * Q0 / K) << integ;
    EXPECT_NEAR(fmu.real(vr::eta_ddot_1), 0.0, 1e-7 * Q0) << integ;
  }
}

TEST(StructureFmu, PackagedPendulumModelIsTheDefault) {
  Fmu fmu;
  fmu.init();
  // ../shared/data/pendulum/derived_quantities.csv: 8.62182 27.9402 58.2951 99.688 Hz.
  const double f[] = {8.62182, 27.9402, 58.2951, 99.688};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(fmu.real(vr::frequency_1 + k), f[k], 2e-3 * f[k]);
  EXPECT_EQ(fmu.real(vr::frequency_5), 0.0);
  // Gravity perpendicular to the beam loads the modes: eta_ddot = S1^T g / M at rest.
  ASSERT_EQ(fmu.setReal(vr::g_body_z, 9.81), fmi2OK);
  const double a1 = fmu.real(vr::eta_ddot_1);
  EXPECT_GT(std::abs(a1), 0.1);
  // Released beam: the static sag under gravity with the hinge held (no rotation) is Q_g / K.
  const st::ModalModel m = st::readModalModel(std::string(FLEXFLIGHT_STRUCTURE_RESOURCES) + "/pendulum.modal");
  const st::ModalIntegrals I(m, 4);
  EXPECT_NEAR(a1, I.S1.col(0).dot(Eigen::Vector3d(0, 0, 9.81)) / I.Me(0), 1e-12 * std::abs(a1));
  // Elastic inertial load at rest: F_el = -S1 eta_ddot.
  const Eigen::Vector3d Fel(fmu.real(vr::F_el_x), fmu.real(vr::F_el_y), fmu.real(vr::F_el_z));
  Eigen::VectorXd a(4);
  for (int k = 0; k < 4; ++k) a(k) = fmu.real(vr::eta_ddot_1 + k);
  EXPECT_LT((Fel + I.S1 * a).norm(), 1e-12 * Fel.norm());
}

TEST(StructureFmu, StateRoundTripIsBitwise) {
  auto setup = [](Fmu& fmu) {
    ASSERT_EQ(fmu.enter(), fmi2OK);
    ASSERT_EQ(fmu.setInt(vr::n_modes, 4), fmi2OK);
    ASSERT_EQ(fmu.setInt(vr::monitor_node_1, 41), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::eta_dot0_1, 0.01), fmi2OK);
    ASSERT_EQ(fmu.exit(), fmi2OK) << fmu.log.all();
    ASSERT_EQ(fmu.setReal(vr::g_body_z, 9.81), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::q, -1.2), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::q_dot, -3.0), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::Q_2, 0.05), fmi2OK);
  };
  Fmu a;
  setup(a);
  for (int s = 0; s < 10; ++s) ASSERT_EQ(a.step(s * 1e-3, 1e-3), fmi2OK);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(a.c, &state), fmi2OK);
  const std::vector<char> bytes = flexflight::test::serializeState(a.c, state);
  ASSERT_FALSE(bytes.empty());
  auto run = [](Fmu& f) {
    std::vector<std::vector<double>> out;
    for (int s = 10; s < 30; ++s) {
      EXPECT_EQ(f.step(s * 1e-3, 1e-3), fmi2OK);
      out.push_back(f.outputs());
    }
    return out;
  };
  const auto first = run(a);
  EXPECT_NE(first.back()[0], 0.0);
  EXPECT_NE(first.back()[vr::monitor_1_dz - vr::eta_1], 0.0);
  ASSERT_EQ(fmi2SetFMUstate(a.c, state), fmi2OK);
  EXPECT_EQ(run(a), first);  // bitwise
  // Deserialized into a second instance (same parameters): the same trajectory, bitwise.
  Fmu b;
  setup(b);
  fmi2FMUstate state2 = nullptr;
  ASSERT_EQ(fmi2DeSerializeFMUstate(b.c, bytes.data(), bytes.size(), &state2), fmi2OK);
  ASSERT_EQ(fmi2SetFMUstate(b.c, state2), fmi2OK);
  EXPECT_EQ(run(b), first);
  fmi2FreeFMUstate(a.c, &state);
  fmi2FreeFMUstate(b.c, &state2);
}

TEST(StructureFmu, GeometryOriginAndAxesMapTheFileToBodyAxes) {
  // The pendulum written in a geometry frame with body x = geo z, y = geo x, z = geo y and O_b at
  // o: r_geo = A^T r_b + o, shapes A^T phi_b, inertias A^T J A. With geometry.origin = o and
  // geometry.axes = "+z +x +y" the FMU must see the packaged (body-frame) model again. (The
  // geometric stiffness is left out here: its mapping is checked in stiffening_tests.cpp.)
  const std::string res = std::string(FLEXFLIGHT_STRUCTURE_RESOURCES) + "/pendulum.modal";
  st::ModalModel geo = st::readModalModel(res);
  Eigen::Matrix3d A;
  A << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  const Eigen::Vector3d o(0.3, -1.2, 2.5);
  for (int i = 0; i < geo.nNodes(); ++i) {
    geo.nodes[i] = A.transpose() * geo.nodes[i] + o;
    for (int r = 0; r < 2; ++r)
      geo.phi.middleRows<3>(6 * i + 3 * r) = A.transpose() * geo.phi.middleRows<3>(6 * i + 3 * r);
    geo.masses[i].J = A.transpose() * geo.masses[i].J * A;
  }
  geo.geometric_stiffness.clear();
  const std::string path = ::testing::TempDir() + "/ffs_pendulum_geo.modal";
  st::writeModalModel(geo, path);
  auto run = [](Fmu& fmu) {
    ASSERT_EQ(fmu.setInt(vr::n_modes, 4), fmi2OK);
    ASSERT_EQ(fmu.setInt(vr::monitor_node_1, 41), fmi2OK);
    ASSERT_EQ(fmu.exit(), fmi2OK) << fmu.log.all();
    ASSERT_EQ(fmu.setReal(vr::g_body_z, 9.81), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::q, -1.2), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::q_dot, -3.0), fmi2OK);
    for (int s = 0; s < 50; ++s) ASSERT_EQ(fmu.step(s * 1e-3, 1e-3), fmi2OK);
  };
  Fmu body, mapped;
  ASSERT_EQ(body.enter(), fmi2OK);
  ASSERT_EQ(body.setBool(vr::geometric_stiffening, false), fmi2OK);
  run(body);
  ASSERT_EQ(mapped.enter(), fmi2OK);
  ASSERT_EQ(mapped.setString(vr::model_file, path), fmi2OK);
  ASSERT_EQ(mapped.setReal(vr::geometry_origin_x, o.x()), fmi2OK);
  ASSERT_EQ(mapped.setReal(vr::geometry_origin_y, o.y()), fmi2OK);
  ASSERT_EQ(mapped.setReal(vr::geometry_origin_z, o.z()), fmi2OK);
  ASSERT_EQ(mapped.setString(vr::geometry_axes, "+z +x +y"), fmi2OK);
  run(mapped);
  const std::vector<double> a = body.outputs(), b = mapped.outputs();
  double scale = 0;
  for (double x : a) scale = std::max(scale, std::abs(x));
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9 * scale) << "output " << i;
  EXPECT_GT(std::abs(body.real(vr::monitor_1_dz)), 1e-4);
  EXPECT_GT(std::abs(body.real(vr::M_el_y)), 1e-3);
}

namespace {
int count(const Log& log, const std::string& s) {
  int n = 0;
  for (const auto& m : log.messages) n += m.find(s) != std::string::npos;
  return n;
}
}  // namespace

TEST(StructureFmu, GeometricStiffeningSwitchAndVersionOneFiles) {
  // The packaged pendulum.modal (format 2) stiffens by default; geometric_stiffening = false is
  // the paper's linear model, and a format 1 file runs like it, saying so once.
  const std::string res = std::string(FLEXFLIGHT_STRUCTURE_RESOURCES) + "/pendulum.modal";
  st::ModalModel v1 = st::readModalModel(res);
  ASSERT_TRUE(v1.hasGeometricStiffness());
  v1.geometric_stiffness.clear();
  const std::string v1path = ::testing::TempDir() + "/ffs_pendulum_v1.modal";
  st::writeModalModel(v1, v1path);
  auto run = [](Fmu& fmu, const std::string& file, bool stiffening) {
    EXPECT_EQ(fmu.enter(), fmi2OK);
    if (!file.empty()) {
      EXPECT_EQ(fmu.setString(vr::model_file, file), fmi2OK);
    }
    EXPECT_EQ(fmu.setBool(vr::geometric_stiffening, stiffening), fmi2OK);
    EXPECT_EQ(fmu.exit(), fmi2OK) << fmu.log.all();
    EXPECT_EQ(fmu.setReal(vr::q, -4.0), fmi2OK);  // spinning about the hinge: centrifugal tension
    for (int s = 0; s < 200; ++s) EXPECT_EQ(fmu.step(s * 1e-3, 1e-3), fmi2OK);
    return fmu.outputs();
  };
  Fmu on, off, old;
  const std::vector<double> a = run(on, "", true), b = run(off, "", false), c = run(old, v1path, true);
  EXPECT_EQ(c, b);  // bitwise: the same linear model
  const std::size_t e1 = 0;
  EXPECT_GT(std::abs(a[e1] - b[e1]), 1e-3 * std::abs(b[e1]));  // stiffening changes eta_1
  EXPECT_LT(std::abs(a[e1]), std::abs(b[e1]));                 // and reduces it
  EXPECT_EQ(count(old.log, "has no geometric stiffness (format version 1)"), 1) << old.log.all();
  EXPECT_EQ(count(on.log, "has no geometric stiffness"), 0) << on.log.all();
}

TEST(StructureFmu, WarnsOnceOutsideTheRangeOfValidity) {
  // The soft bar (stiffness_scale 1e-3, first frequency 0.27 Hz = 1.71 rad/s) spun at 4 rad/s
  // about the hinge without stiffening: K + N(omega) is not positive definite (mode 1). A large
  // generalized force bends it beyond 10 % of its 1.8 m.
  {
    Fmu fmu;
    ASSERT_EQ(fmu.enter(), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::stiffness_scale, 1e-3), fmi2OK);
    ASSERT_EQ(fmu.setBool(vr::geometric_stiffening, false), fmi2OK);
    ASSERT_EQ(fmu.exit(), fmi2OK) << fmu.log.all();
    ASSERT_EQ(fmu.setReal(vr::q, 4.0), fmi2OK);
    for (int s = 0; s < 20; ++s) ASSERT_EQ(fmu.step(s * 1e-3, 1e-3), fmi2OK);
    EXPECT_EQ(count(fmu.log, "is not positive definite"), 1) << fmu.log.all();
    EXPECT_TRUE(fmu.log.contains("t = 0.001000 s: the effective modal stiffness")) << fmu.log.all();
    EXPECT_TRUE(fmu.log.contains("mostly mode 1)")) << fmu.log.all();
    EXPECT_TRUE(fmu.log.contains("(geometric stiffening is off)")) << fmu.log.all();
  }
  {
    // With stiffening the same spin is fine (net stiffening of mode 1).
    Fmu fmu;
    ASSERT_EQ(fmu.enter(), fmi2OK);
    ASSERT_EQ(fmu.setReal(vr::stiffness_scale, 1e-3), fmi2OK);
    ASSERT_EQ(fmu.exit(), fmi2OK) << fmu.log.all();
    ASSERT_EQ(fmu.setReal(vr::q, 4.0), fmi2OK);
    for (int s = 0; s < 20; ++s) ASSERT_EQ(fmu.step(s * 1e-3, 1e-3), fmi2OK);
    EXPECT_EQ(count(fmu.log, "is not positive definite"), 0) << fmu.log.all();
  }
  Fmu fmu;
  fmu.init();
  ASSERT_EQ(fmu.setReal(vr::Q_1, 600.0), fmi2OK);  // static eta_1 = Q / K_1: tip about 0.4 m
  for (int s = 0; s < 200; ++s) ASSERT_EQ(fmu.step(s * 1e-3, 1e-3), fmi2OK);
  EXPECT_EQ(count(fmu.log, "beyond the small-deformation range"), 1) << fmu.log.all();
  EXPECT_TRUE(fmu.log.contains("of the structure's size 1.800000 m")) << fmu.log.all();
}

TEST(StructureFmu, BadInputsGiveErrorsWithMessages) {
  {
    Fmu fmu;
    fmu.init();
    EXPECT_EQ(fmu.setReal(vr::Q_1, NAN), fmi2Error);
    EXPECT_TRUE(fmu.log.contains("Q[1]")) << fmu.log.all();
  }
  auto failsAtInit = [](const std::function<void(Fmu&)>& set, const std::string& msg) {
    Fmu fmu;
    ASSERT_EQ(fmu.enter(), fmi2OK);
    set(fmu);
    EXPECT_EQ(fmu.exit(), fmi2Error);
    EXPECT_TRUE(fmu.log.contains(msg)) << "expected '" << msg << "' in:\n" << fmu.log.all();
  };
  failsAtInit([](Fmu& f) { f.setInt(vr::n_modes, 12); }, "'n_modes' = 12 but");
  failsAtInit([](Fmu& f) { f.setInt(vr::n_modes, 17); }, "'n_modes' = 17 must be in 1..16");
  failsAtInit([](Fmu& f) { f.setString(vr::model_file, "no_such.modal"); }, "model_file 'no_such.modal' not found");
  failsAtInit([](Fmu& f) { f.setReal(vr::damping_ratio, -0.01); }, "'damping_ratio' = -0.010000 must be >= 0");
  failsAtInit([](Fmu& f) { f.setString(vr::integrator, "euler"); }, "'integrator' = 'euler' must be rk4 or bdf");
  failsAtInit([](Fmu& f) { f.setInt(vr::monitor_node_2, 999); }, "'monitor_node[2]' = 999 is not a node");
  failsAtInit([](Fmu& f) { f.setString(vr::geometry_axes, "-x +y +z"); },
              "geometry.axes = '-x +y +z': is a reflection");
  failsAtInit([](Fmu& f) { f.setString(vr::geometry_axes, "x y"); }, "geometry.axes = 'x y': expected three tokens");
  // A broken model file: the error carries file and line.
  const std::string bad = ::testing::TempDir() + "/ffs_bad.modal";
  FILE* fp = std::fopen(bad.c_str(), "w");
  std::fputs("flexflight-modal 1\nnodes 1\n1 0 0\n", fp);
  std::fclose(fp);
  failsAtInit([&](Fmu& f) { f.setString(vr::model_file, bad); }, bad + ":3:");
}

TEST(StructureFmu, OneWayCouplingReproducesTheMonolithicPendulum) {
  // Drive the FMU with the rigid motion of the monolithic oracle (linear inputs within each
  // macro step, as fmi2SetRealInputDerivatives gives): the elastic response agrees.
  const int n = 4;
  const st::ModalModel m =
      st::readModalModel(std::string(FLEXFLIGHT_STRUCTURE_RESOURCES) + "/pendulum.modal").truncated(n);
  const st::ModalIntegrals I(m, n);
  st::RigidFlexibleSolver oracle(I, st::RigidConstraint::Hinge);
  Fmu fmu;
  ASSERT_EQ(fmu.enter(), fmi2OK);
  ASSERT_EQ(fmu.setInt(vr::n_modes, n), fmi2OK);
  ASSERT_EQ(fmu.setInt(vr::n_substeps, 10), fmi2OK);
  ASSERT_EQ(fmu.exit(), fmi2OK) << fmu.log.all();
  const double H = 1e-3;
  const int inner = 10;
  double maxEta = 0, maxErr = 0;
  auto motion = [&](double out[7]) {
    Eigen::Vector3d Vd, wd;
    Eigen::VectorXd ed;
    oracle.accelerations(oracle.state, Vd, wd, ed);
    const Eigen::Vector3d gb = oracle.state.q.conjugate() * Eigen::Vector3d(0, 0, 9.81);
    out[0] = oracle.state.w.y();
    out[1] = wd.y();
    out[2] = gb.x();
    out[3] = gb.z();
  };
  const fmi2ValueReference in[4] = {vr::q, vr::q_dot, vr::g_body_x, vr::g_body_z};
  double u0[7], u1[7];
  motion(u0);
  for (int s = 0; s < 600; ++s) {
    for (int k = 0; k < inner; ++k) oracle.step(H / inner);
    motion(u1);
    double du[4];
    for (int i = 0; i < 4; ++i) du[i] = (u1[i] - u0[i]) / H;
    ASSERT_EQ(fmi2SetReal(fmu.c, in, 4, u0), fmi2OK);
    const fmi2Integer order[4] = {1, 1, 1, 1};
    ASSERT_EQ(fmi2SetRealInputDerivatives(fmu.c, in, 4, order, du), fmi2OK);
    ASSERT_EQ(fmu.step(s * H, H), fmi2OK);
    for (int k = 0; k < n; ++k) {
      const double e = fmu.real(vr::eta_1 + k);
      maxEta = std::max(maxEta, std::abs(oracle.state.eta(k)));
      maxErr = std::max(maxErr, std::abs(e - oracle.state.eta(k)));
    }
    std::copy(u1, u1 + 7, u0);
  }
  std::cout << "one-way coupling: max eta " << maxEta << ", max error " << maxErr << " (" << maxErr / maxEta
            << " of max eta)\n";
  EXPECT_GT(maxEta, 1e-4);
  // docs/theory.md: 5.3e-7 of max |eta| (the linear interpolation of the rigid inputs within a step).
  EXPECT_LT(maxErr, 3e-6 * maxEta) << "max |eta| " << maxEta;
}

TEST(StructureFmu, ImportedModesWithoutMassesNeedCouplingOff) {
  // AGARD 445.6 CSV modes (no node masses): refused with coupling, uncoupled dynamics without.
  const std::string dir = FLEXFLIGHT_SHARED_DATA "/agard445/";
  st::CsvModeFiles f;
  f.shapes = dir + "modes_cupydo_fe_surface_4modes.csv";
  f.modal = dir + "structural_modes.csv";
  f.frequency_column = "f_CUPyDO_FE_Hz_derived";
  f.mass_column = "CUPyDO_modal_mass";
  f.stiffness_column = "CUPyDO_modal_stiffness";
  const st::ModalModel m = st::importCsvModes(f).model;
  const std::string path = ::testing::TempDir() + "/ffs_agard.modal";
  st::writeModalModel(m, path);
  {
    Fmu fmu;
    ASSERT_EQ(fmu.enter(), fmi2OK);
    ASSERT_EQ(fmu.setString(vr::model_file, path), fmi2OK);
    EXPECT_EQ(fmu.exit(), fmi2Error);
    EXPECT_TRUE(fmu.log.contains("no node masses")) << fmu.log.all();
  }
  Fmu fmu;
  ASSERT_EQ(fmu.enter(), fmi2OK);
  ASSERT_EQ(fmu.setString(vr::model_file, path), fmi2OK);
  ASSERT_EQ(fmu.setBool(vr::coupling, false), fmi2OK);
  ASSERT_EQ(fmu.setInt(vr::monitor_node_1, 1054), fmi2OK);
  ASSERT_EQ(fmu.exit(), fmi2OK) << fmu.log.all();
  EXPECT_NEAR(fmu.real(vr::frequency_2), 40.351, 5e-3);
  // Gravity and rigid motion are ignored without coupling; a generalized force deflects mode 1.
  ASSERT_EQ(fmu.setReal(vr::g_body_z, 9.81), fmi2OK);
  ASSERT_EQ(fmu.setReal(vr::q, 3.0), fmi2OK);
  EXPECT_EQ(fmu.real(vr::eta_ddot_1), 0.0);
  ASSERT_EQ(fmu.setReal(vr::Q_1, 1e-3), fmi2OK);
  EXPECT_NEAR(fmu.real(vr::eta_ddot_1), 1e-3 / 2.9107e-04, 1e-12);
  for (int s = 0; s < 100; ++s) ASSERT_EQ(fmu.step(s * 1e-3, 1e-3), fmi2OK);
  EXPECT_GT(fmu.real(vr::eta_1), 0.0);
  EXPECT_EQ(fmu.real(vr::F_el_z), 0.0);
  // Monitored node 1054: its dZ of mode 1 times eta_1 (modes 2-4 unforced).
  EXPECT_NEAR(fmu.real(vr::monitor_1_dz), 1.998708175960928e-04 * fmu.real(vr::eta_1), 1e-15);
}
