// The aero FMU through the FMI 2.0 C API: the packaged default (piston theory on the plate-like
// wing) against the closed-form piston drag, generalized forces of rigid modes, state round
// trips, independent instances, bad input, and the Euler model against the core run directly.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "aero_fmu_test.hpp"
#include "flexflight/aero/aero_model.hpp"
#include "flexflight/aero/solver.hpp"
#include "flexflight/atmosphere.hpp"

namespace vr = flexflight::fmu::aero::vr;
namespace ae = flexflight::aero;

namespace {

using fftest::Fmu;
using fftest::kRes;
using fftest::rigidModes;

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/ffa_" + name;
  std::ofstream(path) << text;
  return path;
}

// Piston Cp of normal-wash Mach number mw at flight Mach M (Van Dyke, third order).
double pistonCp(double mw, double M) {
  const double g = 1.4, k = M / std::sqrt(M * M - 1);
  return 2 / (g * M * M) * g * (k * mw + (g + 1) / 4 * mw * mw + (g + 1) / 12 * mw * mw * mw);
}

}  // namespace

// Unconfigured: piston theory (Van Dyke, third order) on the packaged 4 % diamond half wing at
// M 2, 10 km. A rectangular wing is a strip of the 2D section: faces at +-theta = atan(0.04),
// C_D = tan(theta) (Cp(M sin theta) - Cp(-M sin theta)) on S = c b, no lift at zero incidence.
TEST(AeroFmu, DefaultIsPistonOnThePackagedWing) {
  Fmu f;
  f.init();
  const double M = 2.0, th = std::atan(0.04), Mw = M * std::sin(th);
  const double CD = std::tan(th) * (pistonCp(Mw, M) - pistonCp(-Mw, M));
  EXPECT_NEAR(f.real(vr::C_D), CD, 1e-9 * CD);
  EXPECT_NEAR(f.real(vr::C_L), 0.0, 1e-12);
  const flexflight::Atmosphere isa = flexflight::isa1976(10000.0);
  const double q = 0.5 * 1.4 * isa.pressure * M * M;
  EXPECT_NEAR(f.real(vr::q_dyn), q, 1e-6 * q);
  EXPECT_NEAR(f.real(vr::Mach), M, 1e-12);
  EXPECT_NEAR(f.real(vr::F_aero_x), -CD * q * 0.3, 1e-9 * CD * q * 0.3);  // drag: -x in body axes
  for (int s = 0; s < 10; ++s) ASSERT_EQ(f.step(s * 1e-3, 1e-3), fmi2OK) << f.log.all();
  EXPECT_NEAR(f.real(vr::C_D), CD, 1e-9 * CD);
  // Bending the wing (mode 1) at a modal velocity gives a generalized damping force.
  ASSERT_EQ(f.setReal(vr::eta_dot_1, 1.0), fmi2OK);
  EXPECT_LT(f.real(vr::Q_1) * 1.0, 0.0);
  EXPECT_EQ(f.real(vr::Q_5), 0.0);  // n_modes = 4
}

// The whole chain (modal file -> transfer -> one nodal force vector -> Q): rigid modes give the
// force and moment components, to round-off. Body = (-x_geo, y_geo, -z_geo).
TEST(AeroFmu, RigidModesGiveTheForceAndMoment) {
  for (const char* transfer : {"tps", "rigid_link"}) {
    Fmu f;
    ASSERT_EQ(f.enter(), fmi2OK);
    ASSERT_EQ(f.setString(vr::transfer, transfer), fmi2OK);
    ASSERT_EQ(f.setString(vr::modal_file, rigidModes("rigid")), fmi2OK);
    ASSERT_EQ(f.setInt(vr::n_modes, 3), fmi2OK);
    ASSERT_EQ(f.setReal(vr::freestream_alpha, 3 * M_PI / 180), fmi2OK);
    ASSERT_EQ(f.exit(), fmi2OK) << f.log.all();
    ASSERT_EQ(f.setReal(vr::eta_dot_1, 2.0), fmi2OK);
    ASSERT_EQ(f.setReal(vr::q, 0.7), fmi2OK);
    const double Fz = f.real(vr::F_aero_z), Fx = f.real(vr::F_aero_x), My = f.real(vr::M_aero_y);
    EXPECT_LT(Fz, -1e3);  // lift
    EXPECT_NEAR(f.real(vr::Q_1), -Fz, 1e-12 * std::abs(Fz)) << transfer;
    EXPECT_NEAR(f.real(vr::Q_2), -Fx, 1e-12 * std::abs(Fz)) << transfer;
    EXPECT_NEAR(f.real(vr::Q_3), My, 1e-12 * std::abs(Fz)) << transfer;
  }
}

TEST(AeroFmu, StateRoundTripIsBitwise) {
  for (const char* model : {"piston", "euler"}) {
    auto configure = [&](Fmu& f) {
      ASSERT_EQ(f.enter(), fmi2OK);
      ASSERT_EQ(f.setString(vr::model, model), fmi2OK);
      ASSERT_EQ(f.setInt(vr::numerics_steady_iterations, 50), fmi2OK);
      ASSERT_EQ(f.exit(), fmi2OK) << f.log.all();
    };
    // Inputs change every step: the wall pitches and bends (the Euler model's grid moves and
    // deforms, so the state holds a deformed mesh at three time levels).
    auto drive = [&](Fmu& f, int s) {
      ASSERT_EQ(f.setReal(vr::theta, 0.001 * s), fmi2OK);
      ASSERT_EQ(f.setReal(vr::eta_1, 0.01 * std::sin(0.3 * s)), fmi2OK);
      ASSERT_EQ(f.setReal(vr::eta_dot_2, 0.5 * std::cos(0.2 * s)), fmi2OK);
    };
    std::vector<std::vector<double>> after;
    fftest::expectStateRoundTripIsBitwise(configure, drive, 1e-3, 3, model, &after);
    ASSERT_FALSE(after.empty());
    if (std::string(model) == "euler") {
      EXPECT_NE(after.back().back(), 1.0) << "min_cell_quality: the grid deforms";
    }
  }
}

TEST(AeroFmu, TwoInstancesAreIndependent) {
  auto make = [](Fmu& f, double alpha) {
    ASSERT_EQ(f.enter(), fmi2OK);
    ASSERT_EQ(f.setReal(vr::freestream_alpha, alpha), fmi2OK);
    ASSERT_EQ(f.exit(), fmi2OK);
  };
  auto solo = [&](double alpha) {
    Fmu f;
    make(f, alpha);
    std::vector<std::vector<double>> out;
    for (int s = 0; s < 4; ++s) {
      EXPECT_EQ(f.setReal(vr::eta_1, 0.01 * s), fmi2OK);
      EXPECT_EQ(f.step(s * 0.01, 0.01), fmi2OK);
      out.push_back(f.outputs());
    }
    return out;
  };
  const auto ra = solo(0.05), rb = solo(-0.02);
  Fmu a, b;
  make(a, 0.05);
  make(b, -0.02);
  std::vector<std::vector<double>> oa, ob;
  for (int s = 0; s < 4; ++s) {
    ASSERT_EQ(a.setReal(vr::eta_1, 0.01 * s), fmi2OK);
    ASSERT_EQ(b.setReal(vr::eta_1, 0.01 * s), fmi2OK);
    ASSERT_EQ(a.step(s * 0.01, 0.01), fmi2OK);
    ASSERT_EQ(b.step(s * 0.01, 0.01), fmi2OK);
    oa.push_back(a.outputs());
    ob.push_back(b.outputs());
  }
  EXPECT_EQ(oa, ra);
  EXPECT_EQ(ob, rb);
  EXPECT_NE(ra, rb);
}

// Every bad configuration fails fmi2ExitInitializationMode with fmi2Error and a message naming
// the file, marker or value.
TEST(AeroFmu, BadInputIsAnErrorNamingTheCulprit) {
  struct Case {
    const char* what;
    std::function<void(Fmu&)> set;
    std::string expect;
  };
  const std::string garbage = writeFile("garbage.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\nxx\n");
  const std::string bad_modal = writeFile("bad.modal", "flexflight-modal 1\nnodes 2\n1 0 0 0\n");
  const std::string far = rigidModes("far", 5.0);
  const std::vector<Case> cases = {
      {"missing mesh", [](Fmu& f) { f.setString(vr::mesh_file, "no_such.msh"); }, "no_such.msh"},
      {"malformed mesh", [&](Fmu& f) { f.setString(vr::mesh_file, garbage); }, garbage},
      {"missing modal file", [](Fmu& f) { f.setString(vr::modal_file, "no_such.modal"); }, "no_such.modal"},
      {"malformed modal file", [&](Fmu& f) { f.setString(vr::modal_file, bad_modal); }, bad_modal + ":"},
      {"unknown wall marker", [](Fmu& f) { f.setString(vr::markers_wall, "wall, canard"); }, "canard"},
      {"unknown control marker", [](Fmu& f) { f.setString(vr::control_1_marker, "rudder"); }, "rudder"},
      {"modes not covering the wall",
       [&](Fmu& f) {
         f.setString(vr::modal_file, far);
         f.setInt(vr::n_modes, 3);
       },
       "do not cover the wall"},
      {"mesh in millimetres",
       [](Fmu& f) {
         f.setString(vr::mesh_file, FLEXFLIGHT_AERO_MM_MESH);
         f.setInt(vr::n_modes, 0);
       },
       "millimetres"},
      {"negative temperature",
       [](Fmu& f) {
         f.setReal(vr::freestream_p, 1e5);
         f.setReal(vr::freestream_T, -10);
       },
       "freestream.T"},
      {"altitude beyond the ISA", [](Fmu& f) { f.setReal(vr::freestream_altitude, 25000); }, "freestream.altitude"},
      {"negative Mach", [](Fmu& f) { f.setReal(vr::freestream_Mach, -2); }, "freestream.Mach"},
      {"unknown model", [](Fmu& f) { f.setString(vr::model, "navier-stokes"); }, "navier-stokes"},
      {"bad axes", [](Fmu& f) { f.setString(vr::geometry_axes, "+x +y +y"); }, "geometry.axes"},
      {"too many modes", [](Fmu& f) { f.setInt(vr::n_modes, 9); }, "n_modes"},
      {"unset far-field marker (euler)",
       [](Fmu& f) {
         f.setString(vr::model, "euler");
         f.setString(vr::markers_farfield, "");
       },
       "farfield"},
      {"unknown flux (euler)",
       [](Fmu& f) {
         f.setString(vr::model, "euler");
         f.setString(vr::numerics_flux, "hllc");
       },
       "hllc"},
  };
  for (const Case& c : cases) {
    Fmu f;
    ASSERT_EQ(f.enter(), fmi2OK);
    c.set(f);
    EXPECT_EQ(f.exit(), fmi2Error) << c.what;
    EXPECT_TRUE(f.log.contains(c.expect)) << c.what << ": expected '" << c.expect << "' in\n" << f.log.all();
  }
}

// Euler through the FMU equals the core run directly (same mesh, options, free stream, motion):
// steady flow at 2 deg in a stream fixed in G, then the wing pitching by theta(t) (the flight
// FMU's attitude output), the grid placed rigidly by the core's ALE step.
TEST(AeroFmu, EulerEqualsTheCoreRunDirectly) {
  const double alpha = 2 * M_PI / 180, h = 2e-4;
  const auto theta = [](int k) { return 0.01 * std::sin(0.5 * k); };
  Fmu f;
  ASSERT_EQ(f.enter(), fmi2OK);
  ASSERT_EQ(f.setString(vr::model, "euler"), fmi2OK);
  ASSERT_EQ(f.setInt(vr::n_modes, 0), fmi2OK);
  ASSERT_EQ(f.setInt(vr::numerics_steady_iterations, 80), fmi2OK);
  ASSERT_EQ(f.setReal(vr::freestream_alpha, alpha), fmi2OK);
  ASSERT_EQ(f.exit(), fmi2OK) << f.log.all();
  for (int s = 0; s < 3; ++s) {
    ASSERT_EQ(f.setReal(vr::theta, theta(s + 1)), fmi2OK);
    ASSERT_EQ(f.step(s * h, h), fmi2OK) << f.log.all();
  }
  EXPECT_GT(f.real(vr::residual_drop), 0.0);
  int inner = 0;
  fmi2ValueReference ri = vr::inner_iterations;
  ASSERT_EQ(fmi2GetInteger(f.c, &ri, 1, &inner), fmi2OK);
  EXPECT_GE(inner, 1);

  // The core alone. G = body axes at zero attitude (O_b at the origin of G), so the grid is
  // the mesh mapped by A = diag(-1, 1, -1); the air streams at -V (cos a, 0, sin a).
  ae::AeroConfig cfg;
  cfg.freestream.alpha = alpha;
  const ae::Air air = cfg.air();
  ae::Mesh mesh = ae::readGmsh(kRes + "/plate_wing.msh");
  ae::SolverOptions opt;
  opt.ref_length = 0.3;
  ae::FreeStream inf;
  inf.rho = air.rho;
  inf.p = air.p;
  inf.V = {-air.V * std::cos(alpha), 0.0, -air.V * std::sin(alpha)};
  ae::Solver s(std::move(mesh), opt, inf);
  s.setBoundary("wall", ae::BoundaryKind::SlipWall);
  s.setBoundary("farfield", ae::BoundaryKind::FarField);
  s.setBoundary("symmetry", ae::BoundaryKind::Symmetry);
  std::vector<double> xb;
  for (const ae::Vec3& x : s.mesh().x) xb.insert(xb.end(), {-x[0], x[1], -x[2]});
  s.setNodePositions(xb);
  s.initializeFreeStream();
  s.solveSteady(80, 6);
  s.startUnsteady(0);
  for (int k = 0; k < 3; ++k) {
    s.setNextRigidTransform(ae::RigidTransform::about({0, 0, 0}, {0, 1, 0}, theta(k + 1)));
    s.step(h, 30, 3);
  }
  const ae::Loads L = s.loads({"wall"}, {0, 0, 0}, air.p);
  // G -> body: the transpose of C_gb = Ry(theta).
  const double th = theta(3), c = std::cos(th), sn = std::sin(th);
  const auto body = [&](const ae::Vec3& v) {
    return std::array<double, 3>{c * v[0] - sn * v[2], v[1], sn * v[0] + c * v[2]};
  };
  const auto F = body(L.force), M = body(L.moment);
  const double scale = std::abs(F[2]) + std::abs(F[0]);
  EXPECT_GT(scale, 10.0);
  const unsigned fv[3] = {vr::F_aero_x, vr::F_aero_y, vr::F_aero_z}, mv[3] = {vr::M_aero_x, vr::M_aero_y, vr::M_aero_z};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(f.real(fv[k]), F[k], 1e-12 * scale) << k;
    EXPECT_NEAR(f.real(mv[k]), M[k], 1e-12 * scale) << k;
  }
}
