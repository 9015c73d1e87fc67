// Drag of the M 2 diamond wing benchmark's 2D section (bench/aero/diamond_slab.geo: the 4 %
// diamond airfoil through a slab with symmetry planes on both sides) against exact
// shock-expansion theory, independent of any CFD code. The drag error of this vertex-centred
// scheme is first order in the cell size at the sharp edges: the one node at the leading edge
// has a control volume straddling the attached shock, so the jump is smeared over about a cell
// downstream of the edge (docs/aero.md, "Drag at sharp edges"). Refining there alone removes most
// of it, which is what the second case checks; so does reconstructing the wall pressure to the
// dual-face shares (WallPressure::Reconstructed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "flexflight/aero/solver.hpp"
#include "gas_dynamics.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) {
  return std::string(AERO_MESH_DIR) + "/" + name;
}
constexpr double kSlabWidth = 0.1;  // diamond_slab.geo's default w [m]

struct DragErrors {
  double nodal, reconstructed;  // relative, with WallPressure::Nodal / Reconstructed
};

// Relative drag errors against shock-expansion theory on one slab mesh (the benchmark's flow:
// p = 1, rho = 1.4, |U| = 2, drag = Fx with p_ref = 1).
DragErrors slabDragErrors(const std::string& mesh) {
  FreeStream inf;
  inf.rho = 1.4;
  inf.V = {2.0, 0.0, 0.0};
  inf.p = 1.0;
  Solver s(readGmsh(meshPath(mesh)), SolverOptions{}, inf);
  s.setBoundary("inlet", BoundaryKind::SupersonicInflow);
  s.setBoundary("outlet", BoundaryKind::SupersonicOutflow);
  s.setBoundary("symmetry", BoundaryKind::Symmetry);
  s.setBoundary("farfield", BoundaryKind::FarField);
  s.setBoundary("body", BoundaryKind::SlipWall);
  s.initializeFreeStream();
  const auto r = s.solveSteady(1500, 7);
  EXPECT_TRUE(r.converged) << mesh;
  const double exact = test::diamondDragPerSpan(2.0, 0.04) * inf.p * kSlabWidth;
  const DragErrors e{s.loads({"body"}, {0, 0, 0}, inf.p, WallPressure::Nodal).force[0] / exact - 1,
                     s.loads({"body"}, {0, 0, 0}, inf.p, WallPressure::Reconstructed).force[0] / exact - 1};
  std::printf(
      "%s: %d nodes, %d iterations, shock-expansion theory %.6e, drag error %+.3f %% (nodal wall "
      "pressure), %+.3f %% (reconstructed)\n",
      mesh.c_str(), s.dual().n_nodes, r.iterations, exact, 100 * e.nodal, 100 * e.reconstructed);
  return e;
}
}  // namespace

TEST(AeroDiamondSlab, ShockExpansionTheory) {
  // The reference itself: against linear theory, Cd = 4 (t/c)^2 / sqrt(M^2 - 1), within its
  // O(t/c) error, and the value written in docs/aero.md (q = 2.8, half wing span 0.5).
  const double D = test::diamondDragPerSpan(2.0, 0.04);
  const double linear = 4 * 0.04 * 0.04 / std::sqrt(3.0) * 0.5 * 1.4 * 4;
  EXPECT_NEAR(D / linear, 1.00073, 1e-4);
  EXPECT_NEAR(0.5 * D, 5.17684e-3, 1e-8);
  // The half wing (span 0.5) loses 0.09 % of it to the tip in linear theory: 5.1720e-3.
  const double tip = test::diamondWingTipFactor(2.0, 0.5);
  EXPECT_NEAR(tip, 0.99907, 1e-4);
  EXPECT_NEAR(0.5 * D * tip, 5.1720e-3, 1e-6);
  EXPECT_NEAR(test::diamondWingTipFactor(2.0, 50.0), 1.0, 1e-4);  // a long wing: the 2D drag
}

TEST(AeroDiamondSlab, ReconstructedWallPressureIntegratesEveryShare) {
  // A uniform state has zero gradients: both integrations must give the same force, to
  // round-off, also with p_ref = 0 where every share carries load (a share left out or counted
  // twice shows).
  FreeStream inf;
  inf.rho = 1.4;
  inf.V = {2.0, 0.0, 0.0};
  inf.p = 1.0;
  Solver s(readGmsh(meshPath("diamond_slab.msh")), SolverOptions{}, inf);
  for (const char* m : {"inlet", "outlet", "symmetry", "farfield", "body"}) s.setBoundary(m, BoundaryKind::FarField);
  s.initializeFreeStream();
  s.residual();  // gradients of the current state
  for (const char* m : {"body", "symmetry", "inlet"}) {
    const Loads a = s.loads({m}, {0, 0, 0}, 0.0, WallPressure::Nodal);
    const Loads b = s.loads({m}, {0, 0, 0}, 0.0, WallPressure::Reconstructed);
    ASSERT_EQ(a.nodes, b.nodes) << m;
    ASSERT_GT(a.nodes.size(), 10u) << m;
    double scale = 0;
    for (const Vec3& f : a.node_force) scale = std::max(scale, std::fabs(f[0]) + std::fabs(f[1]) + std::fabs(f[2]));
    for (std::size_t k = 0; k < a.nodes.size(); ++k)
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(b.node_force[k][r], a.node_force[k][r], 1e-12 * scale) << m;
  }
}

TEST(AeroDiamondSlab, DragAgainstShockExpansionTheory) {
  // Same body and far sizes (hb 0.025, hf 0.1: the 50k wing's), 2,672 nodes uniform and 2,933
  // with cells of hb / 3 within hb / 3 of the edges. Nodal wall pressure: -1.39 % and -0.54 %;
  // reconstructed: -0.87 % and -0.18 % (docs/aero.md).
  const DragErrors uniform = slabDragErrors("diamond_slab.msh");
  const DragErrors edges = slabDragErrors("diamond_slab_edges.msh");
  EXPECT_LT(uniform.nodal, -0.007);  // the edge deficit: drag low, not high
  EXPECT_GT(uniform.nodal, -0.02);
  EXPECT_LT(std::fabs(edges.nodal), 0.008);
  EXPECT_GT(std::fabs(uniform.nodal), 2 * std::fabs(edges.nodal));  // the error sits at the edges
  EXPECT_LT(std::fabs(uniform.reconstructed), 0.75 * std::fabs(uniform.nodal));
  EXPECT_LT(std::fabs(edges.reconstructed), 0.003);
}
