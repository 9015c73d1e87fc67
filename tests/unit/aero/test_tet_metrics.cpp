// The tetrahedron's closed-form median-dual metrics and swept volumes (tet_metrics.hpp) against
// the per-triangle kernel they replace on moving grids, and the discrete GCL of the moving pass
// on a mesh of all four cell kinds.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "conservation_checks.hpp"
#include "flexflight/aero/dual_mesh.hpp"
#include "flexflight/aero/tet_metrics.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) {
  return std::string(AERO_MESH_DIR) + "/" + name;
}

// The same quantities summed over the cell's twelve dual triangles (edge midpoint, cell
// centroid, face centroid), as the general pass of dual_mesh.cpp does.
TetDualMetrics byTriangles(const Vec3 x0[4], const Vec3 x1[4]) {
  const CellTopology& t = topology(CellType::Tet);
  TetDualMetrics m{};
  auto centroid = [](const Vec3* x, const int* idx, int n) {
    Vec3 c{0, 0, 0};
    for (int k = 0; k < n; ++k)
      for (int r = 0; r < 3; ++r) c[r] += x[idx[k]][r] / n;
    return c;
  };
  const int all[4] = {0, 1, 2, 3};
  const Vec3 ce0 = centroid(x0, all, 4), ce1 = centroid(x1, all, 4);
  for (int f = 0; f < 4; ++f) {
    const Vec3 cf0 = centroid(x0, t.face[f], 3), cf1 = centroid(x1, t.face[f], 3);
    for (int k = 0; k < 3; ++k) {
      const int p = t.face[f][k], q = t.face[f][(k + 1) % 3];
      const int e = t.face_edge[f][k];
      const double sign = t.face_edge_sign[f][k];  // the triangle's vector points p -> q
      Vec3 m0, m1;
      for (int r = 0; r < 3; ++r) {
        m0[r] = 0.5 * (x0[p][r] + x0[q][r]);
        m1[r] = 0.5 * (x1[p][r] + x1[q][r]);
      }
      const Vec3 s = triangleAreaVector(m1, ce1, cf1);
      for (int r = 0; r < 3; ++r) m.S[e][r] += sign * s[r];
      m.swept[e] += sign * sweptVolume(m0, ce0, cf0, m1, ce1, cf1, s);
    }
  }
  const Vec3 a{x1[1][0] - x1[0][0], x1[1][1] - x1[0][1], x1[1][2] - x1[0][2]};
  const Vec3 b{x1[2][0] - x1[0][0], x1[2][1] - x1[0][1], x1[2][2] - x1[0][2]};
  const Vec3 c{x1[3][0] - x1[0][0], x1[3][1] - x1[0][1], x1[3][2] - x1[0][2]};
  m.volume =
      (a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0])) /
      6;
  return m;
}
}  // namespace

TEST(AeroTetMetrics, ClosedFormEqualsTheDualTrianglesOnRandomDeformedTets) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto& edge = topology(CellType::Tet).edge;
  for (int e = 0; e < 6; ++e) {  // the kernel's constant edge table is the topology's
    EXPECT_EQ(kTetEdge[e][0], edge[e][0]);
    EXPECT_EQ(kTetEdge[e][1], edge[e][1]);
  }
  double dS = 0, dV = 0, dW = 0, w_max = 0;
  int n = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // A random positive tet at level 0, moved by a displacement up to 60 % of its size (the
    // largest cases invert it: the identities do not need a valid cell), both shifted.
    Vec3 x0[4], x1[4];
    const double shift = 2 * u(rng), amp = 0.6 * std::fabs(u(rng));
    for (int k = 0; k < 4; ++k)
      for (int r = 0; r < 3; ++r) x0[k][r] = (k == r + 1 ? 1.0 : 0.0) + 0.3 * u(rng);
    for (int k = 0; k < 4; ++k)
      for (int r = 0; r < 3; ++r) {
        x1[k][r] = x0[k][r] + amp * u(rng) + shift;
        x0[k][r] += shift;
      }
    const TetDualMetrics ref = byTriangles(x0, x1);
    const double V0 = byTriangles(x0, x0).volume;
    const double* p0[4] = {x0[0].data(), x0[1].data(), x0[2].data(), x0[3].data()};
    const double* p1[4] = {x1[0].data(), x1[1].data(), x1[2].data(), x1[3].data()};
    TetDualMetrics m;
    tetDualMetrics(p0, p1, m);
    double s_scale = 0, w_scale = 0;
    for (int e = 0; e < 6; ++e) {
      for (int r = 0; r < 3; ++r) s_scale = std::max(s_scale, std::fabs(ref.S[e][r]));
      w_scale = std::max(w_scale, std::fabs(ref.swept[e]));
    }
    for (int e = 0; e < 6; ++e) {
      for (int r = 0; r < 3; ++r) dS = std::max(dS, std::fabs(m.S[e][r] - ref.S[e][r]) / s_scale);
      dW = std::max(dW, std::fabs(m.swept[e] - ref.swept[e]) / V0);  // as the GCL sees it
    }
    dV = std::max(dV, std::fabs(m.volume - ref.volume) / V0);
    w_max = std::max(w_max, w_scale);
    // Without x0 the metrics alone, the same bits.
    TetDualMetrics only;
    tetDualMetrics(nullptr, p1, only);
    for (int e = 0; e < 6; ++e)
      for (int r = 0; r < 3; ++r) EXPECT_EQ(only.S[e][r], m.S[e][r]);
    ++n;
  }
  std::printf(
      "%d random tets: closed form against the dual triangles: S %.2e relative, swept %.2e of the cell volume, volume "
      "%.2e\n",
      n, dS, dW, dV);
  EXPECT_LT(dS, 2e-14);
  EXPECT_LT(dW, 1e-13);
  EXPECT_LT(dV, 1e-14);
  EXPECT_GT(w_max, 0.01);  // the cells really move
}

TEST(AeroTetMetrics, TriangularFaceSharesEqualTheirTriangles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  double dS = 0, dW = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Vec3 x0[3], x1[3];
    const double shift = 2 * u(rng), amp = 0.6 * std::fabs(u(rng));
    for (int k = 0; k < 3; ++k)
      for (int r = 0; r < 3; ++r) {
        x0[k][r] = (k == r + 1 ? 1.0 : 0.0) + 0.3 * u(rng) + shift;
        x1[k][r] = x0[k][r] + amp * u(rng);
      }
    // Node k's share: (x_k, m_k,k+1, c) and (m_k-1,k, x_k, c), as the general pass splits it.
    Vec3 c0{0, 0, 0}, c1{0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int r = 0; r < 3; ++r) {
        c0[r] += x0[k][r] / 3;
        c1[r] += x1[k][r] / 3;
      }
    auto mid = [](const Vec3& a, const Vec3& b) {
      return Vec3{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
    };
    double ref_S[3][3] = {}, ref_W[3] = {}, scale = 0;
    for (int k = 0; k < 3; ++k) {
      const int q = (k + 1) % 3;
      const Vec3 m0 = mid(x0[k], x0[q]), m1 = mid(x1[k], x1[q]);
      const Vec3 sp = triangleAreaVector(x1[k], m1, c1), sq = triangleAreaVector(m1, x1[q], c1);
      for (int r = 0; r < 3; ++r) {
        ref_S[k][r] += sp[r];
        ref_S[q][r] += sq[r];
        scale = std::max(scale, std::fabs(sp[r]));
      }
      ref_W[k] += sweptVolume(x0[k], m0, c0, x1[k], m1, c1, sp);
      ref_W[q] += sweptVolume(m0, x0[q], c0, m1, x1[q], c1, sq);
    }
    const double* p0[3] = {x0[0].data(), x0[1].data(), x0[2].data()};
    const double* p1[3] = {x1[0].data(), x1[1].data(), x1[2].data()};
    TriangleShares t;
    triangleShares(p0, p1, t);
    for (int k = 0; k < 3; ++k) {
      for (int r = 0; r < 3; ++r) dS = std::max(dS, std::fabs(t.S[r] - ref_S[k][r]) / scale);
      dW = std::max(dW, std::fabs(t.swept[k] - ref_W[k]) / scale);  // per unit length of the face
    }
  }
  std::printf("2000 random triangles: shares against their triangles: S %.2e, swept %.2e (of |S| x 1)\n", dS, dW);
  EXPECT_LT(dS, 5e-14);
  EXPECT_LT(dW, 5e-14);
}

// The moving pass (computeMovingMetrics: closed forms for the tetrahedra and triangular boundary
// faces, dual triangles for the hexahedra, prisms, pyramids and quadrilateral faces) against the fixed-grid metrics at
// x1, and its swept volumes summed over each dual cell against the change of the cell's volume (the GCL).
TEST(AeroTetMetrics, MovingPassOnAllCellKindsKeepsTheGcl) {
  for (const char* name : {"mms_mixed_1.msh", "box.msh"}) {
    Mesh mesh = readGmsh(meshPath(name));
    DualMesh d = buildDualMesh(mesh);
    int n_tet = 0;
    for (CellType c : mesh.cell_type) n_tet += c == CellType::Tet;
    const std::vector<double> x0 = d.xyz;
    std::vector<double> x1(x0.size());
    for (std::size_t i = 0; i < x0.size(); i += 3) {
      const double a = x0[i], b = x0[i + 1], c = x0[i + 2];
      const double w = 0.05 * std::sin(M_PI * a + 0.3) * std::cos(2 * b) * std::sin(M_PI * c + 0.5);
      x1[i] = a + w + 0.1 * b;
      x1[i + 1] = b - 0.7 * w + 0.05;
      x1[i + 2] = c + 0.5 * w * (1 + a) - 0.1 * a;
    }
    MovingMetrics mm;
    computeMovingMetrics(mesh, d, x0, x1, localCellTraversal(mesh, d), mm);
    DualMesh fixed = d;
    computeMetrics(mesh, x1, fixed);
    double dS = 0, S_max = 0, dV = 0, change = 0;
    for (std::size_t k = 0; k < mm.S.size(); ++k) {
      dS = std::max(dS, std::fabs(mm.S[k] - fixed.S[k]));
      S_max = std::max(S_max, std::fabs(fixed.S[k]));
    }
    for (std::size_t k = 0; k < mm.bv_S.size(); ++k) dS = std::max(dS, std::fabs(mm.bv_S[k] - fixed.bv_S[k]));
    const double gcl = test::gclError(d, d.volume, mm.volume, mm.swept_edge, mm.swept_bvert);
    for (int i = 0; i < d.n_nodes; ++i) {
      dV = std::max(dV, std::fabs(mm.volume[i] / fixed.volume[i] - 1));
      change = std::max(change, std::fabs(mm.volume[i] / d.volume[i] - 1));
    }
    std::printf(
        "%s (%d of %d cells tets): moving pass vs fixed metrics S and boundary S %.2e, volumes %.2e; GCL %.2e of the "
        "dual "
        "volume (volumes change up to %.1f %%)\n",
        name, n_tet, mesh.nCells(), dS / S_max, dV, gcl, 100 * change);
    EXPECT_GT(n_tet, 0);
    EXPECT_LT(dS, 1e-14 * S_max);
    EXPECT_LT(dV, 1e-13);
    EXPECT_LT(gcl, 1e-14);
    EXPECT_GT(change, 0.01);
  }
}
