// The aero FMU's Euler model on a deforming grid, through the FMI 2.0 C API: the coupling
// sequence (wall displacement Phi eta + control rotation, mesh deformation, rigid placement, ALE
// step, loads) against the core run directly, generalized forces of rigid translation modes, and
// a deflection that inverts cells (fmi2Discard naming the cell, state before the step kept).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "aero_fmu_test.hpp"
#include "flexflight/aero/aero_model.hpp"
#include "flexflight/aero/control_surface.hpp"
#include "flexflight/aero/deformation.hpp"
#include "flexflight/aero/solver.hpp"
#include "flexflight/aero/wall.hpp"

namespace vr = flexflight::fmu::aero::vr;
namespace ae = flexflight::aero;

namespace {

using fftest::Fmu;
using fftest::kRes;
using fftest::rigidModes;
const std::string kFlapMesh = FLEXFLIGHT_AERO_FLAP_MESH;  // plate_wing.geo -setnumber flap 1
constexpr double kDeg = M_PI / 180;

// Euler on the flap wing: the rear half of the section is control surface 1, hinged at the
// ridge x = 0.15 along the span (geometry frame).
void flapWing(Fmu& f, int n_modes, int steady_iterations = 60) {
  ASSERT_EQ(f.enter(), fmi2OK);
  ASSERT_EQ(f.setString(vr::model, "euler"), fmi2OK);
  ASSERT_EQ(f.setString(vr::mesh_file, kFlapMesh), fmi2OK);
  ASSERT_EQ(f.setInt(vr::n_modes, n_modes), fmi2OK);
  ASSERT_EQ(f.setString(vr::control_1_marker, "flap"), fmi2OK);
  ASSERT_EQ(f.setReal(vr::control_1_hinge_x, 0.15), fmi2OK);
  ASSERT_EQ(f.setReal(vr::control_1_axis_y, 1.0), fmi2OK);
  ASSERT_EQ(f.setInt(vr::numerics_steady_iterations, steady_iterations), fmi2OK);
  ASSERT_EQ(f.setReal(vr::freestream_alpha, 2 * kDeg), fmi2OK);
}

}  // namespace

// The FMU against the paper's coupling sequence written out with the core's pieces: bending
// (modes 1 and 2 of the packaged beam model), a flap deflection and a pitch motion at once.
TEST(AeroFmuEuler, DeformingGridEqualsTheCoreRunDirectly) {
  const double h = 2e-4;
  const auto theta = [](int k) { return 0.01 * std::sin(0.5 * k); };
  const auto eta1 = [](int k) { return 0.004 * k; };
  const auto eta2 = [](int k) { return -0.002 * k; };
  const auto delta = [](int k) { return 0.5 * kDeg * k; };
  Fmu f;
  flapWing(f, 2);
  ASSERT_EQ(f.exit(), fmi2OK) << f.log.all();
  EXPECT_EQ(f.real(vr::min_cell_quality), 1.0);
  for (int s = 0; s < 3; ++s) {
    ASSERT_EQ(f.setReal(vr::theta, theta(s + 1)), fmi2OK);
    ASSERT_EQ(f.setReal(vr::eta_1, eta1(s + 1)), fmi2OK);
    ASSERT_EQ(f.setReal(vr::eta_2, eta2(s + 1)), fmi2OK);
    ASSERT_EQ(f.setReal(vr::delta_1, delta(s + 1)), fmi2OK);
    ASSERT_EQ(f.step(s * h, h), fmi2OK) << f.log.all();
  }
  const double quality = f.real(vr::min_cell_quality);
  EXPECT_LT(quality, 1.0);
  EXPECT_GT(quality, 0.0);

  // The core alone: G = body axes at zero attitude, A = diag(-1, 1, -1), origin 0.
  ae::AeroConfig cfg;
  cfg.freestream.alpha = 2 * kDeg;
  const ae::Air air = cfg.air();
  ae::SolverOptions opt;
  opt.ref_length = 0.3;
  ae::FreeStream inf;
  inf.rho = air.rho;
  inf.p = air.p;
  inf.V = {-air.V * std::cos(2 * kDeg), 0.0, -air.V * std::sin(2 * kDeg)};
  ae::Solver s(ae::readGmsh(kFlapMesh), opt, inf);
  s.setBoundary("wall", ae::BoundaryKind::SlipWall);
  s.setBoundary("flap", ae::BoundaryKind::SlipWall);
  s.setBoundary("farfield", ae::BoundaryKind::FarField);
  s.setBoundary("symmetry", ae::BoundaryKind::Symmetry);
  const ae::Mesh& mesh = s.mesh();
  // Mode shapes at the wall nodes (body axes) by the wall's transfer (the default rigid_link).
  ae::WallSpec spec;
  spec.mesh_file = kFlapMesh;
  spec.markers = {"wall", "flap"};
  spec.modal_file = kRes + "/plate_wing.modal";
  spec.n_modes = 2;
  spec.axes = "-x +y -z";
  spec.c_ref = 0.3;
  const ae::Wall wall(mesh, spec);  // no controls: the rotation below is the core's own
  const Eigen::MatrixXd& phi = wall.modeShapes();
  const ae::MeshDeformation def(mesh, {"wall", "flap"}, {"symmetry"});
  const ae::ControlSurface flap(mesh, "flap", {0.15, 0, 0}, {0, 1, 0});
  const auto grid = [&](int k) {
    std::vector<ae::Vec3> d(mesh.nNodes(), ae::Vec3{0, 0, 0});
    for (int i = 0; i < wall.nNodes(); ++i) {
      const Eigen::Vector3d db = phi.block<3, 1>(3 * i, 0) * eta1(k) + phi.block<3, 1>(3 * i, 1) * eta2(k);
      d[wall.meshNode(i)] = {-db(0), db(1), -db(2)};  // A^T = A
    }
    flap.addDisplacement(delta(k), d);
    return def.positions(d);
  };
  // x_G = Ry(theta) A x_geo.
  const auto place = [&](const std::vector<ae::Vec3>& x, double th) {
    std::vector<double> xg;
    const double c = std::cos(th), sn = std::sin(th);
    for (const ae::Vec3& p : x) {
      const double b[3] = {-p[0], p[1], -p[2]};
      xg.insert(xg.end(), {c * b[0] + sn * b[2], b[1], -sn * b[0] + c * b[2]});
    }
    return xg;
  };
  s.setNodePositions(place(mesh.x, 0.0));
  s.initializeFreeStream();
  s.solveSteady(60, 6);
  s.startUnsteady(0);
  std::vector<ae::Vec3> x;
  for (int k = 1; k <= 3; ++k) {
    x = grid(k);
    s.setNextPositions(place(x, theta(k)));
    s.step(h, 30, 3);
  }
  // Loads in body axes from the nodal forces (G -> body: Ry(theta)^T), about O_b at the deformed
  // wall positions; Q_k = sum f . phi_k.
  const ae::Loads L = s.loads({"wall", "flap"}, {0, 0, 0}, air.p);
  const double th = theta(3), c = std::cos(th), sn = std::sin(th);
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = F;
  double Q[2] = {0, 0};
  for (std::size_t k = 0; k < L.nodes.size(); ++k) {
    const ae::Vec3& g = L.node_force[k];
    const Eigen::Vector3d fb(c * g[0] - sn * g[2], g[1], sn * g[0] + c * g[2]);
    const ae::Vec3& xk = x[L.nodes[k]];
    const Eigen::Vector3d r(-xk[0], xk[1], -xk[2]);
    F += fb;
    M += r.cross(fb);
    const int i = wall.wallNode(L.nodes[k]);
    for (int m = 0; m < 2; ++m) Q[m] += fb.dot(phi.block<3, 1>(3 * i, m));
  }
  const double scale = std::abs(F(2)) + std::abs(F(0));
  EXPECT_GT(scale, 10.0);
  const unsigned fv[3] = {vr::F_aero_x, vr::F_aero_y, vr::F_aero_z}, mv[3] = {vr::M_aero_x, vr::M_aero_y, vr::M_aero_z};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(f.real(fv[k]), F(k), 1e-12 * scale) << k;
    EXPECT_NEAR(f.real(mv[k]), M(k), 1e-12 * scale) << k;
  }
  EXPECT_NEAR(f.real(vr::Q_1), Q[0], 1e-12 * scale);
  EXPECT_NEAR(f.real(vr::Q_2), Q[1], 1e-12 * scale);
  EXPECT_GT(std::abs(Q[0]), 1e-3 * scale);
}

// Rigid translation "modes" (z and x of the geometry frame: body -z and -x) deform the grid by a
// uniform wall translation; their generalized forces are the force components to round-off, and
// the rotation mode's the moment about the undisplaced O_b: Q_3 = M_y - (d x F)_y.
TEST(AeroFmuEuler, RigidTranslationModesGiveTheForce) {
  for (const char* transfer : {"tps", "rigid_link"}) {
    Fmu f;
    ASSERT_EQ(f.enter(), fmi2OK);
    ASSERT_EQ(f.setString(vr::model, "euler"), fmi2OK);
    ASSERT_EQ(f.setString(vr::transfer, transfer), fmi2OK);
    ASSERT_EQ(f.setString(vr::modal_file, rigidModes("euler_rigid")), fmi2OK);
    ASSERT_EQ(f.setInt(vr::n_modes, 3), fmi2OK);
    ASSERT_EQ(f.setInt(vr::numerics_steady_iterations, 40), fmi2OK);
    ASSERT_EQ(f.setReal(vr::freestream_alpha, 3 * kDeg), fmi2OK);
    ASSERT_EQ(f.exit(), fmi2OK) << f.log.all();
    const double e1 = 0.003, e2 = 0.002, h = 2e-4;
    ASSERT_EQ(f.setReal(vr::eta_1, e1), fmi2OK);
    ASSERT_EQ(f.setReal(vr::eta_2, e2), fmi2OK);
    ASSERT_EQ(f.step(0.0, h), fmi2OK) << f.log.all();
    const double Fz = f.real(vr::F_aero_z), Fx = f.real(vr::F_aero_x), My = f.real(vr::M_aero_y);
    EXPECT_LT(Fz, -1e3) << transfer;  // lift
    EXPECT_NEAR(f.real(vr::Q_1), -Fz, 1e-12 * std::abs(Fz)) << transfer;
    EXPECT_NEAR(f.real(vr::Q_2), -Fx, 1e-12 * std::abs(Fz)) << transfer;
    // d = (-e2, 0, -e1) in body axes: (d x F)_y = d_z F_x - d_x F_z.
    const double dxF = -e1 * Fx + e2 * Fz;
    EXPECT_NEAR(f.real(vr::Q_3), My - dxF, 1e-12 * std::abs(Fz)) << transfer;
    EXPECT_GT(std::abs(dxF), 1e-6 * std::abs(Fz));
    // A translating grid: the cells keep their shape up to the spring analogy's shear.
    EXPECT_GT(f.real(vr::min_cell_quality), 0.5);
  }
}

// A flap deflection that folds cells at the hinge: fmi2Discard naming the cell, the outputs and
// the state of before the step kept (restoring the state saved before and stepping with a
// smaller deflection gives bitwise what an instance that never failed gives).
TEST(AeroFmuEuler, InvertedCellIsADiscardNamingTheCell) {
  const double h = 2e-4;
  auto first = [&](Fmu& f) {
    flapWing(f, 0, 20);
    ASSERT_EQ(f.exit(), fmi2OK) << f.log.all();
    ASSERT_EQ(f.setReal(vr::delta_1, 1 * kDeg), fmi2OK);
    ASSERT_EQ(f.step(0.0, h), fmi2OK) << f.log.all();
  };
  Fmu ref;
  first(ref);
  ASSERT_EQ(ref.setReal(vr::delta_1, 2 * kDeg), fmi2OK);
  ASSERT_EQ(ref.step(h, h), fmi2OK) << ref.log.all();
  const std::vector<double> expected = ref.outputs();

  Fmu f;
  first(f);
  const std::vector<double> before = f.outputs();
  fmi2FMUstate saved = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(f.c, &saved), fmi2OK);
  ASSERT_EQ(f.setReal(vr::delta_1, 80 * kDeg), fmi2OK);
  EXPECT_EQ(f.step(h, h), fmi2Discard);
  EXPECT_TRUE(f.log.contains("element")) << f.log.all();
  EXPECT_TRUE(f.log.contains("delta[1] = 1.396")) << f.log.all();
  EXPECT_TRUE(f.log.contains("step from t =")) << f.log.all();
  EXPECT_EQ(f.outputs(), before);  // the CFD loads are those of the flow state
  ASSERT_EQ(fmi2SetFMUstate(f.c, saved), fmi2OK) << f.log.all();
  ASSERT_EQ(f.setReal(vr::delta_1, 2 * kDeg), fmi2OK);
  ASSERT_EQ(f.step(h, h), fmi2OK) << f.log.all();
  EXPECT_EQ(f.outputs(), expected);
  fmi2FreeFMUstate(f.c, &saved);
}

// numerics.linear_solver = implicit: the block-implicit inner solver through the FMU reaches
// the asked 3 decades in fewer inner iterations than LU-SGS, and both give the same loads to
// the inner-iteration tolerance.
TEST(AeroFmuEuler, ImplicitInnerSolverConvergesInFewerIterations) {
  const double h = 2e-4;
  struct Run {
    std::vector<double> C_L;
    int inner = 0;
    double worst_drop = 1e9;
  };
  auto run = [&](const char* solver) {
    Run r;
    Fmu f;
    flapWing(f, 0, 200);
    EXPECT_EQ(f.setString(vr::numerics_linear_solver, solver), fmi2OK);
    EXPECT_EQ(f.setInt(vr::numerics_max_inner_iterations, 100), fmi2OK);
    EXPECT_EQ(f.exit(), fmi2OK) << f.log.all();
    for (int s = 0; s < 3; ++s) {
      EXPECT_EQ(f.setReal(vr::theta, 0.2 * kDeg * (s + 1)), fmi2OK);
      EXPECT_EQ(f.step(s * h, h), fmi2OK) << f.log.all();
      r.C_L.push_back(f.real(vr::C_L));
      r.inner += f.integer(vr::inner_iterations);
      r.worst_drop = std::min(r.worst_drop, f.real(vr::residual_drop));
    }
    return r;
  };
  const Run lusgs = run("lusgs"), implicit = run("implicit");
  std::printf("inner iterations of 3 steps: lusgs %d (worst drop %.2f), implicit %d (worst drop %.2f)\n", lusgs.inner,
              lusgs.worst_drop, implicit.inner, implicit.worst_drop);
  EXPECT_GE(implicit.worst_drop, 3.0);
  EXPECT_LT(3 * implicit.inner, lusgs.inner);  // 19 vs 92 when written
  for (int s = 0; s < 3; ++s) EXPECT_NEAR(implicit.C_L[s] / lusgs.C_L[s], 1.0, 1e-3) << "step " << s;
}
