// The Euler model and the aero FMU with the nodes at sharp wall edges split
// (numerics.sharp_edge_angle, splitSharpEdges): the copies move exactly with their parent under
// the modes and a control-surface rotation, the loads are the core's integral and the
// generalized forces keep their meaning (rigid modes give the force), the FMU state round trip
// is bitwise, bad values are errors naming the parameter, and the drag of the M 2 diamond slab
// comes closer to shock-expansion theory.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "aero/gas_dynamics.hpp"
#include "aero_fmu_test.hpp"
#include "flexflight/aero/aero_model.hpp"
#include "flexflight/aero/euler_model.hpp"
#include "flexflight/aero/solver.hpp"

namespace vr = flexflight::fmu::aero::vr;
namespace ae = flexflight::aero;

namespace {

using fftest::Fmu;
using fftest::kDeg;
using fftest::kFlapMesh;
using fftest::kRes;
using fftest::rigidModes;
constexpr double kSharp = 2 * kDeg;  // the 4 % diamond turns by 4.6 deg at its edges, the tip by 90

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::any_of(v.begin(), v.end(), [&](const std::string& x) { return x.find(s) != std::string::npos; });
}

// The packaged wing with its rear half as control surface 1 (hinged at the ridge x = 0.15),
// the first two modes of its beam model, sharp edges split.
ae::AeroConfig flapWing() {
  ae::AeroConfig cfg;
  cfg.model = "euler";
  cfg.wall.mesh_file = kFlapMesh;
  cfg.wall.markers = {"wall"};
  cfg.wall.modal_file = kRes + "/plate_wing.modal";
  cfg.wall.n_modes = 2;
  cfg.wall.axes = "-x +y -z";
  cfg.wall.c_ref = 0.3;
  cfg.wall.controls = {ae::ControlSpec{"flap", {0.15, 0, 0}, {0, 1, 0}}};
  cfg.farfield_markers = {"farfield"};
  cfg.symmetry_markers = {"symmetry"};
  cfg.freestream.alpha = 2 * kDeg;
  cfg.reference.c = 0.3;
  cfg.euler.steady_iterations = 40;
  cfg.euler.sharp_edge_angle = kSharp;
  return cfg;
}

ae::AeroInputs shape(double eta1, double eta2, double delta) {
  ae::AeroInputs in;
  in.eta = {eta1, eta2};
  in.eta_dot = {0, 0};
  in.delta = {delta};
  return in;
}

// Copies of split nodes (solver numbering): (copy, parent).
std::vector<std::pair<int, int>> copies(const ae::Mesh& m) {
  std::vector<std::pair<int, int>> c;
  for (int i = 0; i < static_cast<int>(m.node_parent.size()); ++i)
    if (m.node_parent[i] != i) c.push_back({i, m.node_parent[i]});
  return c;
}

}  // namespace

// Bending (modes 1 and 2) and a flap deflection: every copy of a split node, also the one behind
// a knife edge (no wall face of its own), is at its parent's position to the bit, in the grid of
// the step and in the grid of the initial solve; the wall's mode shapes of a copy are its
// parent's. Nodes where the wing and the flap markers meet (the hinge line) are left whole and
// the first of them is named in a warning.
TEST(AeroEulerModel, SharpEdgeCopiesMoveExactlyWithTheirParent) {
  ae::EulerModel model(flapWing(), ae::readGmsh(kFlapMesh));
  const std::vector<std::string> notes = model.takeNotes(), warnings = model.takeWarnings();
  EXPECT_TRUE(contains(notes, "nodes split into")) << (notes.empty() ? "" : notes[0]);
  EXPECT_TRUE(contains(warnings, "more than one marker")) << (warnings.empty() ? "" : warnings[0]);
  const double h = 2e-4;
  model.initialize(0.0, shape(0.004, -0.002, 1 * kDeg));
  const ae::Mesh& m = model.solver().mesh();
  const std::vector<std::pair<int, int>> cp = copies(m);
  const ae::Wall& wall = model.wall();
  int knife = 0, on_wall = 0;
  for (const auto& [i, p] : cp) {
    const int wi = wall.wallNode(i), wp = wall.wallNode(p);
    ASSERT_GE(wp, 0) << "a parent is a wall node";
    if (wi < 0) {
      ++knife;
      continue;
    }
    ++on_wall;
    for (int k = 0; k < wall.nModes(); ++k)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(wall.modeShapes()(3 * wi + c, k), wall.modeShapes()(3 * wp + c, k));
  }
  std::printf("%d nodes of %d are copies: %d with wall faces, %d behind knife edges\n", static_cast<int>(cp.size()),
              m.nNodes(), on_wall, knife);
  EXPECT_GT(on_wall, 0);
  EXPECT_GT(knife, 0);
  const std::vector<double> x0 = model.solver().geometry().x();
  const auto gap = [&](const std::vector<double>& x) {
    double g = 0;
    for (const auto& [i, p] : cp)
      for (int c = 0; c < 3; ++c) g = std::max(g, std::abs(x[3 * i + c] - x[3 * p + c]));
    return g;
  };
  EXPECT_EQ(gap(x0), 0.0) << "initial grid (eta and delta nonzero)";
  const ae::AeroInputs in = shape(0.012, -0.006, 2 * kDeg);
  model.step(0.0, h, in);
  const std::vector<double>& x1 = model.solver().geometry().x();
  EXPECT_EQ(gap(x1), 0.0) << "deformed step";
  // The wall's own motion of a copy (its moment arm in the loads) is its parent's too.
  const std::vector<ae::Vec3> d = wall.displacement(in.eta, in.delta);
  for (const auto& [i, p] : cp) {
    if (wall.wallNode(i) >= 0) {
      EXPECT_EQ(d[wall.wallNode(i)], d[wall.wallNode(p)]);
    }
  }
  // The copies did move (the flap trailing edge and the bending tip), knife-edge ones too.
  double moved = 0, moved_knife = 0;
  for (const auto& [i, p] : cp)
    for (int c = 0; c < 3; ++c) {
      const double dx = std::abs(x1[3 * i + c] - x0[3 * i + c]);
      moved = std::max(moved, dx);
      if (wall.wallNode(i) < 0) moved_knife = std::max(moved_knife, dx);
    }
  std::printf("copies moved up to %.2e m (knife-edge copies %.2e m), off their parent by %.1e m\n", moved, moved_knife,
              gap(x1));
  EXPECT_GT(moved, 1e-3);
  EXPECT_GT(moved_knife, 1e-3);
}

// The loads with split nodes: F and M are the core's pressure integral over the wall markers
// (copies' forces included), and Q_k = sum f . phi_k over the wall nodes with the copies' mode
// shapes, their parent's: rigid translation modes give the force components to round-off.
TEST(AeroFmuEuler, SharpEdgesKeepTheLoadsAndGeneralizedForces) {
  Fmu f;
  ASSERT_EQ(f.enter(), fmi2OK);
  ASSERT_EQ(f.setString(vr::model, "euler"), fmi2OK);
  ASSERT_EQ(f.setString(vr::modal_file, rigidModes("sharp_rigid")), fmi2OK);
  ASSERT_EQ(f.setInt(vr::n_modes, 3), fmi2OK);
  ASSERT_EQ(f.setInt(vr::numerics_steady_iterations, 40), fmi2OK);
  ASSERT_EQ(f.setReal(vr::freestream_alpha, 3 * kDeg), fmi2OK);
  ASSERT_EQ(f.setReal(vr::numerics_sharp_edge_angle, kSharp), fmi2OK);
  ASSERT_EQ(f.setString(vr::numerics_wall_pressure, "reconstructed"), fmi2OK);
  ASSERT_EQ(f.exit(), fmi2OK) << f.log.all();
  EXPECT_TRUE(f.log.contains("nodes split into")) << f.log.all();
  const double e1 = 0.003, h = 2e-4;
  ASSERT_EQ(f.setReal(vr::eta_1, e1), fmi2OK);
  ASSERT_EQ(f.step(0.0, h), fmi2OK) << f.log.all();
  const double Fz = f.real(vr::F_aero_z), Fx = f.real(vr::F_aero_x), My = f.real(vr::M_aero_y);
  EXPECT_LT(Fz, -1e3);  // lift
  EXPECT_NEAR(f.real(vr::Q_1), -Fz, 1e-12 * std::abs(Fz));
  EXPECT_NEAR(f.real(vr::Q_2), -Fx, 1e-12 * std::abs(Fz));
  // d = (0, 0, -e1) in body axes: (d x F)_y = d_z F_x.
  EXPECT_NEAR(f.real(vr::Q_3), My + e1 * Fx, 1e-12 * std::abs(Fz));
}

// A deforming, pitching step with split nodes and numerics.wall_pressure = reconstructed: the
// model's force is the core's integral over the wall markers with the solver's own wall
// pressure (the option reaches the scheme and the loads), rotated to body axes.
TEST(AeroEulerModel, SharpEdgeLoadsAreTheCoresIntegral) {
  ae::AeroConfig cfg = flapWing();
  cfg.euler.wall_pressure = "reconstructed";
  ae::EulerModel model(cfg, ae::readGmsh(kFlapMesh));
  model.initialize(0.0, shape(0, 0, 0));
  ae::AeroInputs in = shape(0.004, 0, 1 * kDeg);
  in.euler[1] = 0.01;  // pitch
  const ae::AeroOutputs o = model.step(0.0, 2e-4, in);
  // The core's integral (the solver's own wall pressure option: reconstructed), G -> body.
  const ae::Solver& s = model.solver();
  const ae::Loads L = s.loads({"wall", "flap"}, {0, 0, 0}, model.air().p);
  const ae::Loads N = s.loads({"wall", "flap"}, {0, 0, 0}, model.air().p, ae::WallPressure::Nodal);
  const double c = std::cos(0.01), sn = std::sin(0.01);
  const Eigen::Vector3d F(c * L.force[0] - sn * L.force[2], L.force[1], sn * L.force[0] + c * L.force[2]);
  const double scale = std::abs(F(0)) + std::abs(F(2));
  EXPECT_GT(scale, 10.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(o.loads.F[k], F(k), 1e-12 * scale) << k;
  // The option reaches the loads: the nodal integral of the same flow differs.
  EXPECT_GT(std::abs(N.force[0] - L.force[0]), 1e-6 * scale);
}

// The FMU with both parameters set: the state saved after a deforming step continues bitwise,
// restored in the same instance and deserialized into another one.
TEST(AeroFmuEuler, SharpEdgeStateRoundTripIsBitwise) {
  auto configure = [](Fmu& f) {
    ASSERT_EQ(f.enter(), fmi2OK);
    ASSERT_EQ(f.setString(vr::model, "euler"), fmi2OK);
    ASSERT_EQ(f.setString(vr::mesh_file, kFlapMesh), fmi2OK);
    ASSERT_EQ(f.setInt(vr::n_modes, 2), fmi2OK);
    ASSERT_EQ(f.setString(vr::control_1_marker, "flap"), fmi2OK);
    ASSERT_EQ(f.setReal(vr::control_1_hinge_x, 0.15), fmi2OK);
    ASSERT_EQ(f.setInt(vr::numerics_steady_iterations, 30), fmi2OK);
    ASSERT_EQ(f.setReal(vr::numerics_sharp_edge_angle, kSharp), fmi2OK);
    ASSERT_EQ(f.setString(vr::numerics_wall_pressure, "reconstructed"), fmi2OK);
    ASSERT_EQ(f.exit(), fmi2OK) << f.log.all();
  };
  auto drive = [](Fmu& f, int s) {
    ASSERT_EQ(f.setReal(vr::theta, 0.001 * s), fmi2OK);
    ASSERT_EQ(f.setReal(vr::eta_1, 0.004 * std::sin(0.3 * s)), fmi2OK);
    ASSERT_EQ(f.setReal(vr::delta_1, 0.5 * kDeg * s), fmi2OK);
  };
  std::vector<std::vector<double>> after;
  fftest::expectStateRoundTripIsBitwise(
      configure, [&](Fmu& f, int s) { drive(f, s + 1); }, 2e-4, 2, "sharp edges split", &after);
  ASSERT_FALSE(after.empty());
  EXPECT_LT(after.back().back(), 1.0) << "min_cell_quality: the grid deforms";
}

// Out-of-range angles and unknown wall-pressure names: fmi2Error naming parameter and value (a
// NaN is refused by fmi2SetReal already).
TEST(AeroFmuEuler, BadSharpEdgeParametersAreErrorsNamingThem) {
  struct Case {
    double angle;
    const char* wall_pressure;
    const char* expect;
  };
  for (const Case& c : {Case{-0.1, "nodal", "'numerics.sharp_edge_angle' = -0.1"},
                        Case{M_PI, "nodal", "'numerics.sharp_edge_angle' = 3.14159"},
                        Case{0.1, "linear", "'numerics.wall_pressure': wall pressure 'linear' is unknown"}}) {
    Fmu f;
    ASSERT_EQ(f.enter(), fmi2OK);
    ASSERT_EQ(f.setString(vr::model, "euler"), fmi2OK);
    ASSERT_EQ(f.setReal(vr::numerics_sharp_edge_angle, c.angle), fmi2OK);
    ASSERT_EQ(f.setString(vr::numerics_wall_pressure, c.wall_pressure), fmi2OK);
    EXPECT_EQ(f.exit(), fmi2Error) << c.expect;
    EXPECT_TRUE(f.log.contains(c.expect)) << "expected '" << c.expect << "' in\n" << f.log.all();
  }
}

// The drag of the M 2 diamond slab (4 % diamond through a slab with symmetry planes: 2D, exact
// shock-expansion theory; tests/unit/aero/test_diamond_slab.cpp's 998-node mesh) through the
// Euler model, the inlet and outlet as characteristic far field: splitting the sharp edges
// removes most of the first-order drag error of the edges.
namespace {
struct SlabDrag {
  double error = 0;        // relative drag error, the loads of the model (its wall_pressure)
  double error_other = 0;  // the same flow's drag integrated with the other WallPressure
  double drop = 0;         // decades of the steady solve
};
SlabDrag slabDrag(double angle, const char* wall_pressure) {
  ae::AeroConfig cfg;
  cfg.model = "euler";
  cfg.wall.mesh_file = FLEXFLIGHT_AERO_SLAB_MESH;
  cfg.wall.markers = {"body"};
  cfg.wall.axes = "-x -y +z";  // the stream along +x of the mesh, body x forward
  cfg.wall.c_ref = 1.0;
  cfg.farfield_markers = {"inlet", "outlet", "farfield"};
  cfg.symmetry_markers = {"symmetry"};
  cfg.freestream.Mach = 2;
  cfg.freestream.p = 1e5;
  cfg.freestream.T = 288;
  cfg.reference = {0.1, 1.0, 0.1, {0, 0, 0}};
  cfg.euler.steady_iterations = 1500;
  cfg.euler.steady_residual_drop = 7;
  cfg.euler.sharp_edge_angle = angle;
  cfg.euler.wall_pressure = wall_pressure;
  ae::EulerModel model(cfg, ae::readGmsh(FLEXFLIGHT_AERO_SLAB_MESH));
  const ae::AeroOutputs o = model.initialize(0.0, ae::AeroInputs{});
  EXPECT_TRUE(model.takeWarnings().empty());  // converged, no sharp node left whole
  SlabDrag r;
  r.drop = o.residual_drop;
  const double exact = ae::test::diamondDragPerSpan(2.0, 0.04) * 1e5 * 0.1;
  r.error = -o.loads.F[0] / exact - 1;  // drag: -x in body axes
  // G = body axes at zero attitude.
  const ae::WallPressure other = ae::wallPressureFromName(wall_pressure) == ae::WallPressure::Nodal
                                     ? ae::WallPressure::Reconstructed
                                     : ae::WallPressure::Nodal;
  r.error_other = -model.solver().loads({"body"}, {0, 0, 0}, 1e5, other).force[0] / exact - 1;
  std::printf(
      "diamond slab, sharp edges %.1f deg, wall pressure %s: %d nodes, drag error %+.3f %% (%.2f decades); "
      "the same flow's loads integrated %s: %+.3f %%\n",
      angle / kDeg, wall_pressure, model.solver().mesh().nNodes(), 100 * r.error, r.drop, ae::wallPressureName(other),
      100 * r.error_other);
  return r;
}
}  // namespace

TEST(AeroEulerModel, SharpEdgesBringTheDiamondDragToShockExpansionTheory) {
  const SlabDrag off = slabDrag(0, "nodal"), on = slabDrag(kSharp, "nodal"), rec = slabDrag(kSharp, "reconstructed");
  for (const SlabDrag* r : {&off, &on, &rec}) EXPECT_GE(r->drop, 7.0);
  // Unsplit: test_diamond_slab.cpp's figures of this mesh (-1.972 % nodal, -0.997 % reconstructed).
  EXPECT_NEAR(100 * off.error, -1.972, 0.02);
  EXPECT_NEAR(100 * off.error_other, -0.997, 0.02);
  // Split (24 more control volumes): -0.547 %, +0.093 % with the loads reconstructed, and with
  // the reconstruction in the scheme's wall flux too -0.278 %.
  EXPECT_NEAR(100 * on.error, -0.547, 0.02);
  EXPECT_NEAR(100 * on.error_other, 0.093, 0.02);
  EXPECT_NEAR(100 * rec.error, -0.278, 0.02);
  EXPECT_LT(std::abs(on.error), 0.3 * std::abs(off.error));
}
