// The aero FMU's Euler model on a deforming grid, through the FMI 2.0 C API: the coupling
// sequence (wall displacement Phi eta + control rotation, mesh deformation, rigid placement, ALE
// step, loads) against the core run directly, generalized forces of rigid translation modes, and
// a deflection that inverts cells (fmi2Discard naming the cell, state before the step kept).
// The Euler model itself (no FMI) started with a nonzero eta and delta: initial grid and steady
// loads against the core, and its state restored into models initialized for other inputs.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "aero_fmu_test.hpp"
#include "flexflight/aero/aero_model.hpp"
#include "flexflight/aero/control_surface.hpp"
#include "flexflight/aero/deformation.hpp"
#include "flexflight/aero/euler_model.hpp"
#include "flexflight/aero/solver.hpp"
#include "flexflight/aero/wall.hpp"

namespace vr = flexflight::fmu::aero::vr;
namespace ae = flexflight::aero;

namespace {

using fftest::Fmu;
using fftest::kDeg;
using fftest::kFlapMesh;
using fftest::kRes;
using fftest::rigidModes;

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

// The flap wing run with the core's pieces directly, the paper's coupling sequence written out:
// G = body axes at zero attitude, A = diag(-1, 1, -1), origin 0.
struct CoreFlapWing {
  ae::Air air = [] {
    ae::AeroConfig cfg;
    cfg.freestream.alpha = 2 * kDeg;
    return cfg.air();
  }();
  ae::Solver s{ae::readGmsh(kFlapMesh), options(), freeStream(air)};
  // Mode shapes at the wall nodes (body axes) by the wall's transfer (the default rigid_link);
  // the wall has no controls: the flap rotation is the core's own.
  ae::Wall wall{s.mesh(), wallSpec()};
  ae::MeshDeformation def{s.mesh(), {"wall", "flap"}, {"symmetry"}};
  ae::ControlSurface flap{s.mesh(), "flap", {0.15, 0, 0}, {0, 1, 0}};

  CoreFlapWing() {
    for (const char* m : {"wall", "flap"}) s.setBoundary(m, ae::BoundaryKind::SlipWall);
    s.setBoundary("farfield", ae::BoundaryKind::FarField);
    s.setBoundary("symmetry", ae::BoundaryKind::Symmetry);
  }
  static ae::SolverOptions options() {
    ae::SolverOptions opt;
    opt.ref_length = 0.3;
    return opt;
  }
  static ae::FreeStream freeStream(const ae::Air& air) {
    ae::FreeStream inf;
    inf.rho = air.rho;
    inf.p = air.p;
    inf.V = {-air.V * std::cos(2 * kDeg), 0.0, -air.V * std::sin(2 * kDeg)};
    return inf;
  }
  static ae::WallSpec wallSpec() {
    ae::WallSpec spec;
    spec.mesh_file = kFlapMesh;
    spec.markers = {"wall", "flap"};
    spec.modal_file = kRes + "/plate_wing.modal";
    spec.n_modes = 2;
    spec.axes = "-x +y -z";
    spec.c_ref = 0.3;
    return spec;
  }
  // Wall displacement (geometry frame, one per mesh node): Phi eta, then the flap rotation.
  std::vector<ae::Vec3> wallDisplacement(double eta1, double eta2, double delta) const {
    const Eigen::MatrixXd& phi = wall.modeShapes();
    std::vector<ae::Vec3> d(s.mesh().nNodes(), ae::Vec3{0, 0, 0});
    for (int i = 0; i < wall.nNodes(); ++i) {
      const Eigen::Vector3d db = phi.block<3, 1>(3 * i, 0) * eta1 + phi.block<3, 1>(3 * i, 1) * eta2;
      d[wall.meshNode(i)] = {-db(0), db(1), -db(2)};  // A^T = A
    }
    flap.addDisplacement(delta, d);
    return d;
  }
  std::vector<ae::Vec3> grid(double eta1, double eta2, double delta) const {
    return def.positions(wallDisplacement(eta1, eta2, delta));
  }
  // x_G = Ry(theta) A x_geo.
  static std::vector<double> place(const std::vector<ae::Vec3>& x, double th) {
    std::vector<double> xg;
    const double c = std::cos(th), sn = std::sin(th);
    for (const ae::Vec3& p : x) {
      const double b[3] = {-p[0], p[1], -p[2]};
      xg.insert(xg.end(), {c * b[0] + sn * b[2], b[1], -sn * b[0] + c * b[2]});
    }
    return xg;
  }
  // Loads in body axes from the nodal forces (G -> body: Ry(theta)^T), about O_b at the wall
  // positions x (geometry frame); Q_k = sum f . phi_k.
  struct BodyLoads {
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    double Q[2] = {0, 0};
  };
  BodyLoads loads(const std::vector<ae::Vec3>& x, double th) const {
    const ae::Loads L = s.loads({"wall", "flap"}, {0, 0, 0}, air.p);
    const double c = std::cos(th), sn = std::sin(th);
    const Eigen::MatrixXd& phi = wall.modeShapes();
    BodyLoads b;
    for (std::size_t k = 0; k < L.nodes.size(); ++k) {
      const ae::Vec3& g = L.node_force[k];
      const Eigen::Vector3d fb(c * g[0] - sn * g[2], g[1], sn * g[0] + c * g[2]);
      const ae::Vec3& xk = x[L.nodes[k]];
      const Eigen::Vector3d r(-xk[0], xk[1], -xk[2]);
      b.F += fb;
      b.M += r.cross(fb);
      const int i = wall.wallNode(L.nodes[k]);
      for (int m = 0; m < 2; ++m) b.Q[m] += fb.dot(phi.block<3, 1>(3 * i, m));
    }
    return b;
  }
};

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

  // The core alone.
  CoreFlapWing core;
  ae::Solver& s = core.s;
  s.setNodePositions(core.place(s.mesh().x, 0.0));
  s.initializeFreeStream();
  s.solveSteady(60, 6);
  s.startUnsteady(0);
  std::vector<ae::Vec3> x;
  for (int k = 1; k <= 3; ++k) {
    x = core.grid(eta1(k), eta2(k), delta(k));
    s.setNextPositions(core.place(x, theta(k)));
    s.step(h, 30, 3);
  }
  const CoreFlapWing::BodyLoads b = core.loads(x, theta(3));
  const Eigen::Vector3d &F = b.F, &M = b.M;
  const double* Q = b.Q;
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

// The Euler model (the core behind the FMU) started with a nonzero modal amplitude eta and flap
// deflection delta: the steady initialization on the deformed grid, and its state restored into
// models initialized for other inputs.
namespace {

// The configuration flapWing() gives the FMU, with two modes.
ae::AeroConfig flapWingConfig() {
  ae::AeroConfig cfg;
  cfg.model = "euler";
  cfg.wall = CoreFlapWing::wallSpec();
  cfg.wall.markers = {"wall"};
  cfg.wall.controls = {ae::ControlSpec{"flap", {0.15, 0, 0}, {0, 1, 0}}};
  cfg.farfield_markers = {"farfield"};
  cfg.symmetry_markers = {"symmetry"};
  cfg.freestream.alpha = 2 * kDeg;
  cfg.reference.c = 0.3;
  cfg.euler.steady_iterations = 60;
  return cfg;
}

ae::AeroInputs shape(double eta1, double eta2, double delta) {
  ae::AeroInputs in;
  in.eta = {eta1, eta2};
  in.eta_dot = {0, 0};
  in.delta = {delta};
  return in;
}

constexpr double kEta1 = 0.012, kEta2 = -0.006, kDelta = 1.5 * kDeg;

}  // namespace

// The initial grid is the reference grid with its wall moved by Phi eta and the flap rotation
// (then placed), and the initial loads are those of the core's steady solve on that grid.
TEST(AeroEulerModel, InitialEtaAndDeltaDeformTheGridOfTheSteadySolve) {
  ae::EulerModel model(flapWingConfig(), ae::readGmsh(kFlapMesh));
  const ae::AeroOutputs o = model.initialize(0.0, shape(kEta1, kEta2, kDelta));
  CoreFlapWing core;
  const std::vector<ae::Vec3>& x0 = core.s.mesh().x;
  const std::vector<ae::Vec3> d = core.wallDisplacement(kEta1, kEta2, kDelta);
  const std::vector<double>& xm = model.solver().geometry().x();
  ASSERT_EQ(xm.size(), 3 * x0.size());
  // Wall nodes: x_G = A (x0 + d), A = diag(-1, 1, -1).
  double d_max = 0, wall_err = 0;
  for (int i = 0; i < core.wall.nNodes(); ++i) {
    const int n = core.wall.meshNode(i);
    const double sign[3] = {-1, 1, -1};
    for (int c = 0; c < 3; ++c) {
      d_max = std::max(d_max, std::abs(d[n][c]));
      wall_err = std::max(wall_err, std::abs(xm[3 * n + c] - sign[c] * (x0[n][c] + d[n][c])));
    }
  }
  EXPECT_GT(d_max, 5e-3);  // flap trailing edge and bending tip, wing chord 0.3
  EXPECT_LT(wall_err, 1e-14);
  // The whole grid: the spring-analogy deformation of that wall displacement.
  const std::vector<ae::Vec3> x = core.grid(kEta1, kEta2, kDelta);
  const std::vector<double> xg = CoreFlapWing::place(x, 0.0);
  double grid_err = 0;
  for (std::size_t k = 0; k < xg.size(); ++k) grid_err = std::max(grid_err, std::abs(xm[k] - xg[k]));
  EXPECT_LT(grid_err, 1e-14);
  std::printf("initial wall displacement up to %.2e m; wall nodes off by %.1e m, grid nodes by %.1e m\n", d_max,
              wall_err, grid_err);
  // The steady loads on it.
  core.s.setNodePositions(xg);
  core.s.initializeFreeStream();
  core.s.solveSteady(60, 6);
  const CoreFlapWing::BodyLoads b = core.loads(x, 0.0);
  const double scale = std::abs(b.F(2)) + std::abs(b.F(0));
  EXPECT_GT(scale, 10.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(o.loads.F[k], b.F(k), 1e-12 * scale) << k;
    EXPECT_NEAR(o.loads.M[k], b.M(k), 1e-12 * scale) << k;
  }
  ASSERT_EQ(o.loads.Q.size(), 2u);
  for (int m = 0; m < 2; ++m) EXPECT_NEAR(o.loads.Q[m], b.Q[m], 1e-12 * scale) << m;
  EXPECT_LT(o.min_cell_quality, 1.0);
}

// A state saved after starting with eta and delta continues bitwise in a model initialized
// without the eta, and in one initialized without the delta: loadState rebuilds the reference
// grid of the saved initial inputs (the rigid steps place it).
TEST(AeroEulerModel, StateWithInitialEtaAndDeltaRestoresIntoAnotherModel) {
  const ae::AeroConfig cfg = flapWingConfig();
  const ae::AeroInputs in0 = shape(kEta1, kEta2, kDelta);
  // Pitch at the initial shape (a rigid step), then the wing bends further (a deforming step).
  const auto at = [&](int k) {
    ae::AeroInputs in = in0;
    in.euler[1] = 0.2 * kDeg * k;
    if (k == 3) in.eta[0] += 0.002;
    return in;
  };
  const double h = 2e-4;
  ae::EulerModel a(cfg, ae::readGmsh(kFlapMesh));
  a.initialize(0.0, in0);
  a.step(0.0, h, at(1));
  const std::vector<std::uint8_t> bytes = a.saveState();
  const ae::AeroOutputs a2 = a.step(h, h, at(2)), a3 = a.step(2 * h, h, at(3));
  for (const ae::AeroInputs& other : {shape(0, 0, kDelta), shape(kEta1, kEta2, 0)}) {
    ae::EulerModel b(cfg, ae::readGmsh(kFlapMesh));
    b.initialize(0.0, other);
    b.loadState(bytes);
    const ae::AeroOutputs b2 = b.step(h, h, at(2)), b3 = b.step(2 * h, h, at(3));
    EXPECT_EQ(b2.loads.F, a2.loads.F) << "eta " << other.eta[0] << ", delta " << other.delta[0];
    EXPECT_EQ(b2.loads.M, a2.loads.M);
    EXPECT_EQ(b2.loads.Q, a2.loads.Q);
    EXPECT_EQ(b3.loads.F, a3.loads.F);
    EXPECT_EQ(b3.loads.Q, a3.loads.Q);
    EXPECT_EQ(b3.min_cell_quality, a3.min_cell_quality);
  }
}
