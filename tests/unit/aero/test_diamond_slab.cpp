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
#include <vector>

#include "flexflight/aero/sharp_edges.hpp"
#include "flexflight/aero/solver.hpp"
#include "gas_dynamics.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) {
  return std::string(AERO_MESH_DIR) + "/" + name;
}
constexpr double kSlabWidth = 0.1;  // diamond_slab.geo's default w [m]
constexpr double kTc = 0.04;        // thickness ratio

struct SlabRun {
  int nodes = 0;
  double drag_exact = 0;              // shock-expansion theory for the slab
  double nodal = 0;                   // relative drag errors with WallPressure::Nodal
  double reconstructed = 0;           // ... and with WallPressure::Reconstructed
  double p_le_min = 0, p_le_max = 0;  // nodal pressures of the leading-edge nodes (x = 0)
  double strip = 0;                   // (drag of the nodes at x < 0.02 - the same shares at p2) / the exact drag
};

// The benchmark's flow on one slab mesh (p = 1, rho = 1.4, |U| = 2, drag = Fx with p_ref = 1),
// converged 7 decades, with the relative drag errors against shock-expansion theory.
// sharp > 0: the mesh's sharp edges split first (splitSharpEdges at that angle [rad]).
SlabRun slabRun(const std::string& mesh, SolverOptions opt = {}, double sharp = 0) {
  FreeStream inf;
  inf.rho = 1.4;
  inf.V = {2.0, 0.0, 0.0};
  inf.p = 1.0;
  Mesh grid = readGmsh(meshPath(mesh));
  const SharpEdgeSplit split = splitSharpEdges(grid, {"body"}, sharp);
  EXPECT_EQ(split.refused, 0) << split.why_refused;
  Solver s(std::move(grid), opt, inf);
  s.setBoundary("inlet", BoundaryKind::SupersonicInflow);
  s.setBoundary("outlet", BoundaryKind::SupersonicOutflow);
  s.setBoundary("symmetry", BoundaryKind::Symmetry);
  s.setBoundary("farfield", BoundaryKind::FarField);
  s.setBoundary("body", BoundaryKind::SlipWall);
  s.initializeFreeStream();
  const auto r = s.solveSteady(1500, 7);
  EXPECT_TRUE(r.converged) << mesh;
  SlabRun out;
  out.nodes = s.dual().n_nodes;
  out.drag_exact = test::diamondDragPerSpan(2.0, kTc) * inf.p * kSlabWidth;
  out.nodal = s.loads({"body"}, {0, 0, 0}, inf.p, WallPressure::Nodal).force[0] / out.drag_exact - 1;
  out.reconstructed = s.loads({"body"}, {0, 0, 0}, inf.p, WallPressure::Reconstructed).force[0] / out.drag_exact - 1;
  // Where the drag is lost: the nodal pressures at the leading edge, and the drag of the wall
  // strip x < 0.02 measured from p2 (the exact pressure there), i.e. its share of the error.
  const double p2 = test::shockPressureRatio(2.0, test::shockAngle(2.0, std::atan(kTc)));
  const Loads L = s.loads({"body"}, {0, 0, 0}, p2 * inf.p, WallPressure::Nodal);
  out.p_le_min = 1e30;
  out.p_le_max = -1e30;
  for (std::size_t k = 0; k < L.nodes.size(); ++k) {
    const double x = s.dual().xyz[3 * L.nodes[k]];
    if (x < 0.02) out.strip += L.node_force[k][0] / out.drag_exact;
    if (std::fabs(x) < 1e-9) {
      out.p_le_min = std::min(out.p_le_min, s.pressure(L.nodes[k]));
      out.p_le_max = std::max(out.p_le_max, s.pressure(L.nodes[k]));
    }
  }
  std::printf(
      "%s: %d nodes, %d iterations, shock-expansion theory %.6e, drag error %+.3f %% (nodal wall "
      "pressure), %+.3f %% (reconstructed); leading-edge p %.4f-%.4f (p2 %.4f), strip x < 0.02 %+.3f %%\n",
      mesh.c_str(), out.nodes, r.iterations, out.drag_exact, 100 * out.nodal, 100 * out.reconstructed, out.p_le_min,
      out.p_le_max, p2, 100 * out.strip);
  return out;
}
}  // namespace

TEST(AeroDiamondSlab, ShockExpansionTheory) {
  // The reference itself: against linear theory, Cd = 4 (t/c)^2 / sqrt(M^2 - 1), within its
  // O(t/c) error, and the value written in docs/aero.md (q = 2.8, half wing span 0.5).
  const double D = test::diamondDragPerSpan(2.0, 0.04);
  const double linear = 4 * 0.04 * 0.04 / std::sqrt(3.0) * 0.5 * 1.4 * 4;
  EXPECT_NEAR(D / linear, 1.00073, 1e-4);
  EXPECT_NEAR(0.5 * D, 5.17684e-3, 1e-8);
  // The pressure behind the leading-edge shock (docs/aero.md: p2 = 1.136).
  EXPECT_NEAR(test::shockPressureRatio(2.0, test::shockAngle(2.0, std::atan(kTc))), 1.136, 5e-4);
  // The half wing (span 0.5) loses 0.09 % of it to the tip in linear theory: 5.1720e-3; the
  // strip within 0.05 of the tip carries 0.65 of the 2D sectional drag.
  EXPECT_NEAR(test::diamondWingTipFactor(2.0, 0.05, 800), 0.654, 0.002);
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

TEST(AeroDiamondSlab, DragConvergesAtFirstOrderFromTheSharpEdges) {
  // The drag study's uniform sequence (bench/aero/run_drag_study.sh, FAMILY=slab, 12k to 200k;
  // 998 to 8,285 nodes): the figures of docs/aero.md, "Drag at sharp edges".
  const char* meshes[] = {"diamond_slab_12k.msh", "diamond_slab_25k.msh", "diamond_slab.msh", "diamond_slab_100k.msh",
                          "diamond_slab_200k.msh"};
  const double nodal[] = {-1.972, -1.560, -1.390, -1.138, -0.916};          // % (docs/aero.md)
  const double reconstructed[] = {-0.997, -0.948, -0.871, -0.764, -0.658};  // %
  std::vector<double> h, F, lh, le;
  double exact = 0;
  for (int m = 0; m < 5; ++m) {
    const SlabRun r = slabRun(meshes[m]);
    EXPECT_NEAR(100 * r.nodal, nodal[m], 0.02) << meshes[m];
    EXPECT_NEAR(100 * r.reconstructed, reconstructed[m], 0.02) << meshes[m];
    exact = r.drag_exact;
    h.push_back(std::pow(r.nodes, -1.0 / 3));
    F.push_back((1 + r.nodal) * exact);
    lh.push_back(std::log(h.back()));
    le.push_back(std::log(-r.nodal));
    if (m == 2) {
      // 2,672 nodes: the leading-edge nodes carry about a third of the shock's jump (p2 = 1.136),
      // and the strip x < 0.02 accounts for most of the drag error (-1.39 %).
      EXPECT_NEAR(r.p_le_min, 1.02, 0.005);
      EXPECT_NEAR(r.p_le_max, 1.06, 0.005);
      EXPECT_NEAR(100 * r.strip, -1.13, 0.03);
    }
  }
  // Least squares over the five meshes: the order of |error| in h = N^(-1/3), and the
  // extrapolation F = F_inf + C h (first order).
  auto slope = [](const std::vector<double>& x, const std::vector<double>& y, double& icpt) {
    const double n = static_cast<double>(x.size());
    double mx = 0, my = 0;
    for (std::size_t k = 0; k < x.size(); ++k) mx += x[k] / n, my += y[k] / n;
    double sxy = 0, sxx = 0;
    for (std::size_t k = 0; k < x.size(); ++k) sxy += (x[k] - mx) * (y[k] - my), sxx += (x[k] - mx) * (x[k] - mx);
    icpt = my - sxy / sxx * mx;
    return sxy / sxx;
  };
  double icpt = 0;
  const double order = slope(lh, le, icpt);
  slope(h, F, icpt);
  std::printf("least-squares order %.3f, first-order extrapolation %.6e (%+.3f %% from theory)\n", order, icpt,
              100 * (icpt / exact - 1));
  EXPECT_NEAR(order, 1.05, 0.05);
  EXPECT_NEAR(icpt, 1.0362e-3, 0.0001e-3);
}

TEST(AeroDiamondSlab, RefinedEdgesAndReconstructedWallPressure) {
  // 2,672 nodes uniform and 2,933 (10 % more) with cells of hb / 3 within hb / 3 of the edges.
  // Nodal wall pressure: -1.39 % and -0.54 %; reconstructed: -0.87 % and -0.18 % (docs/aero.md).
  const SlabRun uniform = slabRun("diamond_slab.msh");
  const SlabRun edges = slabRun("diamond_slab_edges.msh");
  EXPECT_NEAR(static_cast<double>(edges.nodes) / uniform.nodes, 1.10, 0.01);
  EXPECT_NEAR(100 * uniform.nodal, -1.39, 0.02);
  EXPECT_NEAR(100 * edges.nodal, -0.54, 0.02);
  EXPECT_NEAR(100 * uniform.reconstructed, -0.87, 0.02);
  EXPECT_NEAR(100 * edges.reconstructed, -0.18, 0.02);
  // The reconstructed pressure in the scheme's own wall flux too (SolverOptions::wall_pressure,
  // consistent loads): the flow answers, and the drag is lower again, -1.03 % and -0.43 %.
  SolverOptions opt;
  opt.wall_pressure = WallPressure::Reconstructed;
  const SlabRun uniform_flux = slabRun("diamond_slab.msh", opt);
  const SlabRun edges_flux = slabRun("diamond_slab_edges.msh", opt);
  EXPECT_NEAR(100 * uniform_flux.reconstructed, -1.03, 0.02);
  EXPECT_NEAR(100 * edges_flux.reconstructed, -0.43, 0.02);
}

TEST(AeroDiamondSlab, NeitherTheLimiterNorTheFarFieldIsTheCause) {
  // 2,672-node slab, one change each (nodal wall pressure, -1.39 % as given): the limiter off
  // -1.13 %; the far field twice as far (ybox 1, 3,160 nodes) -1.28 %, within the mesh-to-mesh
  // scatter of the sequence above.
  SolverOptions opt;
  opt.limiter = false;
  const SlabRun no_limiter = slabRun("diamond_slab.msh", opt);
  EXPECT_NEAR(100 * no_limiter.nodal, -1.13, 0.02);
  const SlabRun far = slabRun("diamond_slab_ybox1.msh");
  EXPECT_EQ(far.nodes, 3160);
  EXPECT_NEAR(100 * far.nodal, -1.28, 0.02);
}

TEST(AeroDiamondSlab, SplitSharpEdgesRemoveMostOfTheEdgeError) {
  // The uniform sequence of DragConvergesAtFirstOrderFromTheSharpEdges with the leading edge,
  // ridge and trailing edge split (splitSharpEdges at 2 degrees; the faces meet at 4.58): one
  // state per face and one in front of / behind the knife edges (docs/aero.md, "Drag at sharp
  // edges"). Nodal and reconstructed wall pressure, % from shock-expansion theory.
  // The 6k mesh (619 control volumes) is the drag study's cheapest within 0.5 % (docs/benchmarks.md).
  const char* meshes[] = {"diamond_slab_6k.msh", "diamond_slab_12k.msh",  "diamond_slab_25k.msh",
                          "diamond_slab.msh",    "diamond_slab_100k.msh", "diamond_slab_200k.msh"};
  const double nodal[] = {-1.220, -0.547, -0.336, -0.289, -0.247, -0.226};      // % (docs/aero.md)
  const double reconstructed[] = {-0.104, 0.093, 0.093, 0.068, 0.034, -0.043};  // %
  const double strip[] = {0, -1.028, -1.018, -1.017, -0.809, -0.589};           // % (6k: not asserted)
  for (int m = 0; m < 6; ++m) {
    const SlabRun r = slabRun(meshes[m], {}, 2 * M_PI / 180);
    EXPECT_NEAR(100 * r.nodal, nodal[m], 0.02) << meshes[m];
    EXPECT_NEAR(100 * r.reconstructed, reconstructed[m], 0.02) << meshes[m];
    // The leading edge's wall copies still stand for a control volume reaching up to the face's
    // normal, across the shock (p 1.02-1.08 against p2 1.136): the strip x < 0.02 keeps most of
    // its error, and the split gains at the ridge and the trailing edge.
    if (m == 0) continue;
    EXPECT_NEAR(100 * r.strip, strip[m], 0.03) << meshes[m];
    EXPECT_GT(r.p_le_min, 1.015) << meshes[m];
    EXPECT_LT(r.p_le_max, 1.09) << meshes[m];
  }
}
