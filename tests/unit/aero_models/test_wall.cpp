// The wall and the loads summary: generalized forces of rigid "modes" equal the force and moment
// components; the geometry -> body mapping; bad input named.
#include <gtest/gtest.h>

#include <cmath>

#include "flexflight/aero/piston.hpp"
#include "flexflight/errors.hpp"
#include "plate.hpp"

namespace ae = flexflight::aero;

// Q of the translation z, translation x and rotation-about-y modes are F_z, F_x and M_y of the
// same nodal forces, to round-off (the rigid-link transfer reproduces rigid motions exactly).
TEST(WallLoads, RigidModesGiveForceAndMoment) {
  for (const char* transfer : {"tps", "rigid_link"}) {
    ae::AeroConfig c = fftest::plateConfig(2.0, 0.1, 3, true);
    c.wall.modal_file = fftest::rigidModesFile("rigid");
    c.wall.n_modes = 3;
    c.wall.transfer = transfer;
    ae::PistonModel model(c, std::make_shared<const ae::Wall>(fftest::plateMesh(5), c.wall));
    ae::AeroInputs in = fftest::rest(3);
    // Modal velocities only: a displaced plate would move the moment arms of M (deformed positions)
    // but not of Q (mode shapes at the reference positions, the linear modal definition).
    in.eta_dot = {0.3, 0.0, 0.5};
    const ae::AeroOutputs o = model.initialize(0.0, in);
    const auto& L = o.loads;
    const double scale = std::abs(L.F[2]);
    EXPECT_GT(scale, 1e3);
    EXPECT_NEAR(L.Q[0], L.F[2], 1e-12 * scale) << transfer;
    EXPECT_NEAR(L.Q[1], L.F[0], 1e-12 * scale) << transfer;
    EXPECT_NEAR(L.Q[2], L.M[1], 1e-12 * scale) << transfer;
  }
}

TEST(WallLoads, CoefficientsUseStabilityAxesAndTheReferencePoint) {
  std::vector<ae::Vec3> x{{0.25, 0, 0}}, f{{-1.0, 0.5, -10.0}};
  ae::Reference ref;
  ref.S = 2;
  ref.c = 0.5;
  ref.b = 4;
  ref.point = {0.5, 0, 0};
  const double a = 0.1, q = 3;
  const ae::WallLoads L = ae::wallLoads(x, f, Eigen::MatrixXd::Zero(3, 0), ref, {std::cos(a), 0, std::sin(a)}, q);
  EXPECT_NEAR(L.C_L, (-f[0][0] * -std::sin(a) - f[0][2] * std::cos(a)) / (q * 2), 1e-15);
  EXPECT_NEAR(L.C_D, -(f[0][0] * std::cos(a) + f[0][2] * std::sin(a)) / (q * 2), 1e-15);
  EXPECT_NEAR(L.C_Y, 0.5 / 6, 1e-15);
  // M_y about O_b = z F_x - x F_z = 2.5; about the reference point: (x - 0.5)(-F_z) = -2.5.
  EXPECT_NEAR(L.M[1], 2.5, 1e-15);
  EXPECT_NEAR(L.C_m, -2.5 / (q * 2 * 0.5), 1e-15);
  EXPECT_NEAR(L.C_n, (0.25 - 0.5) * 0.5 / (q * 2 * 4), 1e-15);
}

// A geometry frame x tail-ward, z up ("-x +y -z") turns the same plate into body axes: lift
// still positive for a positive angle of attack, moment about O_b from the body positions.
TEST(Wall, GeometryAxesMapToBody) {
  ae::Mesh mesh = fftest::plateMesh(4);
  for (auto& x : mesh.x) x = {-x[0] + 2.0, x[1], -x[2]};  // geometry = A^T body + origin, origin (2, 0, 0)
  for (std::size_t f = 0; f + 1 < mesh.face_ptr.size(); ++f)
    std::swap(mesh.face_nodes[mesh.face_ptr[f] + 1], mesh.face_nodes[mesh.face_ptr[f] + 3]);
  ae::AeroConfig c = fftest::plateConfig(2.0, 0.05, 3, true);
  ae::PistonModel ref(c, std::make_shared<const ae::Wall>(fftest::plateMesh(4), c.wall));
  const ae::AeroOutputs o_ref = ref.initialize(0, fftest::rest());
  c.wall.axes = "-x +y -z";
  c.wall.origin = {2.0, 0.0, 0.0};
  ae::PistonModel mapped(c, std::make_shared<const ae::Wall>(mesh, c.wall));
  const ae::AeroOutputs o = mapped.initialize(0, fftest::rest());
  EXPECT_GT(o.loads.C_L, 0.1);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(o.loads.F[k], o_ref.loads.F[k], 1e-9 * std::abs(o_ref.loads.F[2]));
    EXPECT_NEAR(o.loads.M[k], o_ref.loads.M[k], 1e-9 * std::abs(o_ref.loads.F[2]));
  }
}

TEST(Wall, BadInputIsNamed) {
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const flexflight::ConfigurationError& e) {
      return std::string(e.what());
    }
    return std::string("no ConfigurationError");
  };
  ae::AeroConfig c = fftest::plateConfig(2.0, 0.0, 3, true);
  c.wall.markers = {"upper", "wing"};
  EXPECT_NE(message([&] { ae::Wall(fftest::plateMesh(2), c.wall); }).find("wing"), std::string::npos);
  c = fftest::plateConfig(2.0, 0.0, 3, true);
  c.wall.axes = "-x +x -z";
  EXPECT_NE(message([&] { ae::Wall(fftest::plateMesh(2), c.wall); }).find("geometry.axes"), std::string::npos);
  // A plate in millimetres against c_ref = 1 m.
  ae::Mesh mm = fftest::plateMesh(2);
  for (auto& x : mm.x)
    for (double& v : x) v *= 1000;
  c = fftest::plateConfig(2.0, 0.0, 3, true);
  EXPECT_NE(message([&] { ae::Wall(mm, c.wall); }).find("millimetres"), std::string::npos);
  // Structural nodes of a plate 5 m away do not cover the wall (either transfer's check).
  ae::Mesh far = fftest::plateMesh(2);
  for (auto& x : far.x) x[1] += 5.0;
  c.wall.modal_file = fftest::rigidModesFile("far");
  c.wall.n_modes = 1;
  for (const char* transfer : {"tps", "rigid_link"}) {
    c.wall.transfer = transfer;
    const std::string m = message([&] { ae::Wall(far, c.wall); });
    EXPECT_NE(m.find("do not cover the wall"), std::string::npos) << m;
  }
  c.wall.transfer = "tps";
  c.wall.n_modes = 4;
  EXPECT_NE(message([&] { ae::Wall(fftest::plateMesh(2), c.wall); }).find("n_modes"), std::string::npos);
  c.wall.modal_file = "/nonexistent.modal";
  c.wall.n_modes = 1;
  EXPECT_NE(message([&] { ae::Wall(fftest::plateMesh(2), c.wall); }).find("nonexistent.modal"), std::string::npos);
  // Non-physical free stream.
  c = fftest::plateConfig(2.0, 0.0, 3, true);
  c.freestream.T = -5;
  EXPECT_NE(message([&] { c.air(); }).find("freestream.T"), std::string::npos);
  c = fftest::plateConfig(-1.0, 0.0, 3, true);
  EXPECT_NE(message([&] { c.air(); }).find("freestream.Mach"), std::string::npos);
  c = fftest::plateConfig(2.0, 0.0, 3, true);
  c.freestream.p = c.freestream.T = 0;
  c.freestream.altitude = 30000;
  EXPECT_NE(message([&] { c.air(); }).find("freestream.altitude"), std::string::npos);
}
