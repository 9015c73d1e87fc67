// Moving grids (ALE): free-stream preservation under deformation, rotation and translation with
// variable-step BDF2 (discrete GCL), Galilean invariance of a translating body, a rigidly
// rotating grid about walls invariant under the rotation, bitwise restart on a moving mesh,
// step failures that keep the state; a changed flight condition (setFreeStream) as a fresh solver.
#include <gtest/gtest.h>

#include <cmath>

#include "conservation_checks.hpp"
#include "flexflight/aero/solver.hpp"
#include "flexflight/errors.hpp"
#include "wedge_case.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) {
  return std::string(AERO_MESH_DIR) + "/" + name;
}

Solver boxSolver(const FreeStream& inf, int order = 2) {
  SolverOptions opt;
  opt.order = order;
  Solver s(readGmsh(meshPath("box_fine.msh")), opt, inf);
  for (const char* b : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) s.setBoundary(b, BoundaryKind::FarField);
  return s;
}

// Smooth deformation of the unit box (zero on no face: the boundary moves too), rotated about an
// oblique axis through the box centre and translated, at time t.
std::vector<double> movedGrid(const std::vector<double>& x0, double t) {
  const RigidTransform T =
      RigidTransform::about({0.5, 0.5, 0.5}, {0.3, -0.5, 0.8}, 0.6 * t, {0.4 * t, -0.2 * t, 0.3 * t * t});
  std::vector<double> x(x0.size());
  for (std::size_t i = 0; i < x0.size() / 3; ++i) {
    const double a = x0[3 * i], b = x0[3 * i + 1], c = x0[3 * i + 2];
    const double w = 0.04 * std::sin(3 * t) * std::sin(M_PI * a + 0.3) * std::cos(M_PI * b) * std::sin(M_PI * c + 0.5);
    const Vec3 y = T.apply({a + w, b - 0.7 * w, c + 0.5 * w * (1 + a)});
    for (int k = 0; k < 3; ++k) x[3 * i + k] = y[k];
  }
  return x;
}

constexpr double kDt[] = {0.02, 0.02, 0.013, 0.031, 0.017, 0.02, 0.009, 0.025, 0.02, 0.015};
}  // namespace

TEST(AeroAle, FreeStreamPreservedUnderDeformationRotationTranslationVariableBdf2) {
  for (int order : {1, 2}) {
    const FreeStream inf = FreeStream::fromMach(0.8, 0.1, 0.05, 1e5, 288.15);
    Solver s = boxSolver(inf, order);
    const std::vector<double> x0 = s.geometry().x();
    s.startUnsteady();
    double t = 0, worst = 0, vol_change = 0;
    for (int n = 0; n < 20; ++n) {
      const double dt = kDt[n % 10];
      t += dt;
      s.setNextPositions(movedGrid(x0, t));
      for (int i = 0; i < s.geometry().nNodes(); ++i)
        vol_change = std::max(vol_change, std::fabs(s.geometry().volume()[i] / s.geometry().volumeN()[i] - 1));
      const auto r = s.step(dt, 3, 12);
      worst = std::max(worst, test::freeStreamDeviation(s));
      EXPECT_LT(r.residual0, 1e-9);
    }
    std::printf(
        "order %d: free-stream deviation after 20 variable BDF2 steps %.3e (dual volumes changed up to %.1f %%)\n",
        order, worst, 100 * vol_change);
    EXPECT_LT(worst, 1e-12);      // the bound
    EXPECT_LT(worst, 3e-14);      // what round-off gives (docs/theory.md)
    EXPECT_GT(vol_change, 1e-3);  // the grid really deforms
  }
}

TEST(AeroAle, FreeStreamPreservedUnderRigidTransformsOfTheReferenceGrid) {
  const FreeStream inf = FreeStream::fromMach(1.5, -0.2, 0.1, 1e5, 288.15);
  Solver s = boxSolver(inf);
  s.startUnsteady();
  double t = 0, worst = 0;
  for (int n = 0; n < 20; ++n) {
    const double dt = kDt[n % 10];
    t += dt;
    s.setNextRigidTransform(RigidTransform::about({0.5, 0.5, 0.5}, {1, 2, -1}, 2.0 * t, {3 * t, 0, -t}));
    s.step(dt, 3, 12);
    worst = std::max(worst, test::freeStreamDeviation(s));
  }
  std::printf("rigid transforms: free-stream deviation after 20 variable BDF2 steps %.3e\n", worst);
  EXPECT_LT(worst, 5e-14);
  // The rotated metrics are those recomputed at the rotated positions.
  SolverOptions opt;
  Solver ref(readGmsh(meshPath("box_fine.msh")), opt, inf);
  ref.setNodePositions(s.geometry().x());
  double dS = 0, Smax = 0, dV = 0;
  for (std::size_t k = 0; k < ref.dual().S.size(); ++k) {
    dS = std::max(dS, std::fabs(ref.dual().S[k] - s.dual().S[k]));
    Smax = std::max(Smax, std::fabs(ref.dual().S[k]));
  }
  for (int i = 0; i < ref.geometry().nNodes(); ++i)
    dV = std::max(dV, std::fabs(ref.dual().volume[i] / s.dual().volume[i] - 1));
  EXPECT_LT(dS, 1e-13 * Smax);
  EXPECT_LT(dV, 1e-12);
}

// Rigid steps take their swept volumes from the reference faces' first moments; they must be the
// volumes the general moving pass (closed forms on the tetrahedra) integrates for the same paths
// (free-stream preservation alone does not see a wrong split between the faces of a cell).
TEST(AeroAle, RigidStepSweptVolumesAreThoseOfTheGeneralPass) {
  Geometry rigid(readGmsh(meshPath("box_fine.msh")), DualOptions{});
  DualOptions same;
  same.renumber = false;  // the mesh as renumbered above: the same nodes and edges
  Geometry general(rigid.mesh(), same);
  double worst = 0;
  for (int n = 1; n <= 3; ++n) {
    const double t = 0.4 * n;
    rigid.setNextRigidTransform(RigidTransform::about({0.5, 0.5, 0.5}, {1, 2, -1}, t, {0.5 * t, 0, -t * t}));
    general.setNextPositions(rigid.x());
    double scale = 0, d = 0;
    for (std::size_t e = 0; e < rigid.sweptEdge().size(); ++e) {
      scale = std::max(scale, std::fabs(general.sweptEdge()[e]));
      d = std::max(d, std::fabs(rigid.sweptEdge()[e] - general.sweptEdge()[e]));
    }
    for (std::size_t b = 0; b < rigid.sweptBoundary().size(); ++b)
      d = std::max(d, std::fabs(rigid.sweptBoundary()[b] - general.sweptBoundary()[b]));
    worst = std::max(worst, d / scale);
    rigid.advance();
    general.advance();
  }
  std::printf("rigid steps (0.4 rad each): swept volumes against the general pass %.2e relative\n", worst);
  EXPECT_LT(worst, 2e-14);
}

TEST(AeroAle, WallDistanceOfTheGeometry) {
  SolverOptions opt;
  FreeStream inf;
  Solver s(readGmsh(meshPath("box_fine.msh")), opt, inf);
  const std::vector<double> d = s.geometry().wallDistance({"zmin"});
  const Mesh& m = s.mesh();
  double worst = 0;
  for (int i = 0; i < m.nNodes(); ++i) {
    EXPECT_GE(d[i], m.x[i][2] - 1e-12);  // never nearer than the plane
    worst = std::max(worst, d[i] - m.x[i][2]);
  }
  EXPECT_LT(worst, 0.125);  // the nearest wall node is within a cell size of the foot point
}

TEST(AeroAle, RigidRotationAboutInvariantWallsLeavesTheFlowAtRest) {
  // Air at rest, walls z = 0 (slip) and z = 1 (symmetry) turning in their planes, far field on
  // the sides: nothing may move.
  FreeStream inf;
  inf.rho = 1.2;
  inf.p = 1e5;
  SolverOptions opt;
  Solver s(readGmsh(meshPath("box_fine.msh")), opt, inf);
  for (const char* b : {"xmin", "xmax", "ymin", "ymax"}) s.setBoundary(b, BoundaryKind::FarField);
  s.setBoundary("zmin", BoundaryKind::SlipWall);
  s.setBoundary("zmax", BoundaryKind::Symmetry);
  s.startUnsteady();
  const double c = s.gas().soundSpeed(inf.rho, inf.p);
  double t = 0, vmax = 0, dp = 0;
  for (int n = 0; n < 20; ++n) {
    const double dt = 1e-3 * kDt[n % 10] / 0.02;
    t += dt;
    s.setNextRigidTransform(RigidTransform::about({0.5, 0.5, 0}, {0, 0, 1}, 300.0 * t));  // ~0.3 rad/step
    s.step(dt, 3, 12);
    for (int i = 0; i < s.geometry().nNodes(); ++i) {
      double W[kNVar];
      s.primitive(i, W);
      vmax = std::max(vmax, std::sqrt(W[1] * W[1] + W[2] * W[2] + W[3] * W[3]) / c);
      dp = std::max(dp, std::fabs(W[4] / inf.p - 1));
    }
  }
  std::printf("rotating grid, air at rest: max |V|/c %.3e, max |p/p_inf - 1| %.3e\n", vmax, dp);
  EXPECT_LT(vmax, 3e-14);
  EXPECT_LT(dp, 3e-14);
}

TEST(AeroAle, TranslatingWedgeInStillAirHasTheForcesOfTheFixedWedgeInAStream) {
  // Frame A: fixed wedge, free stream M 2. Frame B: the same wedge flying at -V through air at
  // rest (grid translated rigidly). Impulsive start in both; the wall forces must agree at every
  // step to the inner-iteration tolerance.
  const double M = 2.0;
  auto make = [&](double u_inf) {
    SolverOptions opt;
    opt.cfl_inner = 50;
    FreeStream inf;
    inf.p = 1.0 / 1.4;
    inf.V = {u_inf, 0, 0};
    Solver s(readGmsh(meshPath("wedge_coarse.msh")), opt, inf);
    test::setWedgeBoundaries(s);
    return s;
  };
  Solver A = make(M), B = make(0.0);
  A.initialize([&](const Vec3&, double* W) {
    W[0] = 1;
    W[1] = M;
    W[2] = W[3] = 0;
    W[4] = 1 / 1.4;
  });
  A.startUnsteady();
  B.startUnsteady();
  const double dt = 0.02;
  double worst = 0, t = 0;
  for (int n = 0; n < 6; ++n) {
    t += dt;
    B.setNextRigidTransform(RigidTransform::about({0, 0, 0}, {0, 0, 1}, 0.0, {-M * t, 0, 0}));
    const auto ra = A.step(dt, 200, 10);
    const auto rb = B.step(dt, 200, 10);
    EXPECT_LT(ra.residual, 1e-9 * ra.residual0);
    EXPECT_LT(rb.residual, 1e-9 * rb.residual0);
    const Loads la = A.loads({"wall"}, {0, 0, 0}, 1 / 1.4);
    const Loads lb = B.loads({"wall"}, {-M * t, 0, 0}, 1 / 1.4);
    const double scale = std::hypot(la.force[0], la.force[1]);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::fabs(la.force[k] - lb.force[k]) / scale);
    worst = std::max(worst, std::fabs(la.moment[2] - lb.moment[2]) / scale);
  }
  std::printf("Galilean: fixed vs translating wedge, largest force/moment difference %.3e of |F|\n", worst);
  EXPECT_LT(worst, 2e-10);
}

namespace {
// Sod-like disturbance on the box under deformation + rotation + translation.
Solver movingCase(std::vector<double>& x0) {
  const FreeStream inf = FreeStream::fromMach(0.6, 0.1, 0.0, 1e5, 288.15);
  Solver s = boxSolver(inf);
  s.initialize([&](const Vec3& x, double* W) {
    const double b = std::exp(-20 * ((x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.4) * (x[1] - 0.4)));
    W[0] = inf.rho * (1 + 0.2 * b);
    W[1] = inf.V[0] * (1 - 0.5 * b);
    W[2] = inf.V[1];
    W[3] = inf.V[2] + 30 * b;
    W[4] = inf.p * (1 + 0.3 * b);
  });
  x0 = s.geometry().x();
  s.startUnsteady();
  return s;
}

void advance(Solver& s, const std::vector<double>& x0, int n0, int n1) {
  double t = s.time();
  for (int n = n0; n < n1; ++n) {
    const double dt = 1e-3 * kDt[n % 10];
    t += dt;
    if (n % 4 == 3)
      s.setNextRigidTransform(RigidTransform::about({0.5, 0.5, 0.5}, {0, 1, 1}, 50 * t, {10 * t, 0, 0}));
    else
      s.setNextPositions(movedGrid(x0, 100 * t));
    s.step(dt, 6, 3);
  }
}
}  // namespace

TEST(AeroAle, RestartOnAMovingDeformingGridIsBitwise) {
  std::vector<double> x0;
  Solver s = movingCase(x0);
  advance(s, x0, 0, 4);  // the last of these is a rigid transform
  const Solver::TimeState saved = s.saveState();
  flexflight::ByteWriter w;
  saved.write(w);
  advance(s, x0, 4, 10);
  const std::vector<double> U1 = s.state(), x1 = s.geometry().x();
  const Loads L1 = s.loads({"zmin"}, {0, 0, 0}, 0);

  // Same solver, state restored.
  s.loadState(saved);
  advance(s, x0, 4, 10);
  ASSERT_EQ(s.state(), U1);
  ASSERT_EQ(s.geometry().x(), x1);

  // A fresh solver, state from bytes.
  std::vector<double> x0b;
  Solver r = movingCase(x0b);
  flexflight::ByteReader<flexflight::ConfigurationError> rd(w.bytes().data(), w.bytes().size(), "aero state");
  r.loadState(Solver::TimeState::read(rd));
  advance(r, x0, 4, 10);
  ASSERT_EQ(r.state(), U1);
  ASSERT_EQ(r.geometry().x(), x1);
  const Loads L2 = r.loads({"zmin"}, {0, 0, 0}, 0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(L1.force[k], L2.force[k]);
}

TEST(AeroAle, StepFailuresKeepTheStateBeforeTheStep) {
  std::vector<double> x0;
  Solver s = movingCase(x0);
  advance(s, x0, 0, 2);
  const std::vector<double> U0 = s.state(), xg = s.geometry().x();
  const double t0 = s.time();

  // A grid with a node thrown out of the box is refused, naming it; the geometry is unchanged.
  std::vector<double> bad = xg;
  int i = 0;
  while (s.mesh().x[i][0] < 0.3 || s.mesh().x[i][0] > 0.7 || s.mesh().x[i][1] < 0.3 || s.mesh().x[i][1] > 0.7 ||
         s.mesh().x[i][2] < 0.3 || s.mesh().x[i][2] > 0.7)
    ++i;
  bad[3 * i] += 3.0;
  try {
    s.setNextPositions(bad);
    ADD_FAILURE() << "a tangled grid was accepted";
  } catch (const flexflight::StepFailure& e) {
    EXPECT_NE(std::string(e.what()).find("node"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.geometry().x(), xg);

  // Unconverged inner iterations when asked to fail: StepFailure, state and time unchanged.
  SolverOptions o = s.options();
  o.fail_unconverged = true;
  s.setOptions(o);
  EXPECT_THROW(s.step(1e-3, 1, 12), flexflight::StepFailure);
  EXPECT_EQ(s.state(), U0);
  EXPECT_EQ(s.time(), t0);
  // ... and the same step succeeds when retried as the caller chooses.
  o.fail_unconverged = false;
  s.setOptions(o);
  EXPECT_NO_THROW(s.step(1e-3, 1, 12));

  // Configuration errors.
  EXPECT_THROW(s.step(-1, 1, 1), flexflight::ConfigurationError);
  EXPECT_THROW(s.setNextPositions(std::vector<double>(7, 0.0)), flexflight::ConfigurationError);
  FreeStream badInf;
  badInf.p = -1;
  EXPECT_THROW(s.setFreeStream(badInf), flexflight::ConfigurationError);
}

TEST(AeroFreeStream, NewFlightConditionConvergesToTheFreshSolversSolution) {
  // The M 2 compression corner converged, then the flight condition changed to M 2.5 with other
  // density and pressure (another sound speed, so the limiter's reference values change too) and
  // converged again: the same state as a solver built at M 2.5, and the inflow holds the new state.
  // (AUSM+-up's reference Mach number only matters below M 1: min(1, max(Mbar, M_inf))).
  auto wedge = [](const FreeStream& inf) {
    SolverOptions opt;
    opt.flux = FluxScheme::AusmPlusUp;
    opt.cfl = 5;
    opt.cfl_max = 1e3;
    opt.cfl_growth = 1.2;
    Solver s(readGmsh(meshPath("wedge_coarse.msh")), opt, inf);
    test::setWedgeBoundaries(s);
    return s;
  };
  FreeStream m2;
  m2.rho = 1.0;
  m2.p = 1.0 / 1.4;
  m2.V = {2.0, 0, 0};  // c = 1
  FreeStream m25;
  m25.rho = 1.3;
  m25.p = 1.6 / 1.4;
  m25.V = {2.5 * std::sqrt(1.6 / 1.3), 0, 0};
  Solver changed = wedge(m2);
  const auto r1 = changed.solveSteady(1500, 6);  // the start of the second solve need not be exact
  changed.setFreeStream(m25);
  const auto r2 = changed.solveSteady(3000, 10);
  Solver fresh = wedge(m25);
  const auto r3 = fresh.solveSteady(3000, 10);
  std::printf("setFreeStream: %d + %d iterations (fresh %d), residual %.2e / %.2e\n", r1.iterations, r2.iterations,
              r3.iterations, r2.residual, r3.residual);
  EXPECT_TRUE(r1.converged && r2.converged && r3.converged);
  const Loads a = changed.loads({"wall"}, {0.5, 0, 0}, m25.p), b = fresh.loads({"wall"}, {0.5, 0, 0}, m25.p);
  const double F = std::hypot(b.force[0], b.force[1]);
  std::printf("setFreeStream: wall force (%.9e, %.9e), differs from the fresh solver's by %.2e relative\n", a.force[0],
              a.force[1], std::hypot(a.force[0] - b.force[0], a.force[1] - b.force[1]) / F);
  EXPECT_NEAR(a.force[0], b.force[0], 1e-8 * F);
  EXPECT_NEAR(a.force[1], b.force[1], 1e-8 * F);
  double dU = 0, U_max = 0;
  for (std::size_t i = 0; i < fresh.state().size(); ++i) {
    dU = std::max(dU, std::fabs(changed.state()[i] - fresh.state()[i]));
    U_max = std::max(U_max, std::fabs(fresh.state()[i]));
  }
  std::printf("setFreeStream: state differs by %.2e of its largest entry\n", dU / U_max);
  EXPECT_LT(dU, 1e-8 * U_max);
  // The inflow nodes carry the new free stream.
  const DualMesh& d = changed.dual();
  int n_in = 0;
  double dp = 0;
  for (int b = 0; b < d.n_bvert; ++b) {
    if (d.bv_marker[b] != changed.mesh().marker("inflow")) continue;
    dp = std::max(dp, std::fabs(changed.pressure(d.bv_node[b]) - m25.p));
    ++n_in;
  }
  std::printf("setFreeStream: inflow pressure within %.2e of the new p_inf (%d nodes)\n", dp / m25.p, n_in);
  EXPECT_GT(n_in, 10);
  EXPECT_LT(dp, 1e-6 * m25.p);  // the old one is 60 % off
}

TEST(AeroFreeStream, NewSubsonicConditionStepsAsAFreshSolver) {
  // Below M 1 AUSM+-up's scaling reads M_inf (which the wedge cannot see), and AUSM+-up does not
  // converge the subsonic bump far (AeroImplicit.AusmPlusUpBumpStalls...): instead both solvers
  // take the same iterations from the same state, M 0.3 changed to M 0.5 (other rho, p) against
  // a solver built at M 0.5. Far field, AUSM+-up scaling and limiter references all enter.
  auto bump = [](const FreeStream& inf) {
    SolverOptions opt;
    opt.flux = FluxScheme::AusmPlusUp;
    opt.cfl = 5;
    Solver s(readGmsh(meshPath("bump_1.msh")), opt, inf);
    for (const char* b : {"inlet", "outlet", "top"}) s.setBoundary(b, BoundaryKind::FarField);
    s.setBoundary("wall", BoundaryKind::SlipWall);
    s.setBoundary("symmetry", BoundaryKind::Symmetry);
    return s;
  };
  FreeStream m03;
  m03.rho = 1.0;
  m03.p = 1.0 / 1.4;
  m03.V = {0.3, 0, 0};
  FreeStream m05;
  m05.rho = 1.2;
  m05.p = 1.5 / 1.4;
  m05.V = {0.5 * std::sqrt(1.5 / 1.2), 0, 0};
  Solver fresh = bump(m05);
  fresh.solveSteady(20, 8);
  const std::vector<double> U = fresh.state();  // a developing flow, not yet steady
  Solver changed = bump(m03);
  changed.solveSteady(20, 8);
  changed.setFreeStream(m05);
  changed.setState(U);
  fresh.setState(U);
  changed.solveSteady(10, 8);
  fresh.solveSteady(10, 8);
  double dU = 0, U_max = 0, change = 0;
  for (std::size_t i = 0; i < U.size(); ++i) {
    dU = std::max(dU, std::fabs(changed.state()[i] - fresh.state()[i]));
    U_max = std::max(U_max, std::fabs(U[i]));
    change = std::max(change, std::fabs(fresh.state()[i] - U[i]));
  }
  std::printf("setFreeStream subsonic: 10 iterations change the state by %.2e, the two solvers differ by %.2e\n",
              change / U_max, dU / U_max);
  EXPECT_GT(change, 1e-4 * U_max);  // the iterations did something
  EXPECT_LE(dU, 1e-14 * U_max);
}
