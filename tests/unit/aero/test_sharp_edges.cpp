// Nodes split at sharp wall edges (sharp_edges.hpp) and the split dual (dual_mesh.hpp) on the
// 4 % diamond airfoil, in tetrahedra (diamond_slab_12k) and in one layer of prisms
// (diamond_prisms): which nodes are split and into how many copies, counted from the geometry;
// closed control surfaces, and volumes, dual faces and boundary shares that add up to the
// unsplit dual's; the discrete GCL of both moving passes; free-stream preservation on deforming
// and rigidly moving split grids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "conservation_checks.hpp"
#include "flexflight/aero/deformation.hpp"
#include "flexflight/aero/sharp_edges.hpp"
#include "flexflight/aero/solver.hpp"
#include "flexflight/aero/topology.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) {
  return std::string(AERO_MESH_DIR) + "/" + name;
}
constexpr double kDeg = M_PI / 180;
// Both meshes: slab or layer thickness w, the body's faces meet at 2 atan(0.04) = 4.58 deg at the
// ridges and at 175.4 deg at the leading and trailing edges.
constexpr const char* kMeshes[] = {"diamond_slab_12k.msh", "diamond_prisms.msh"};
constexpr double kWidth[] = {0.1, 0.05};

// The sharp line of the diamond (chord 1, thickness 0.04) a position lies on: 0 leading edge,
// 1 upper ridge, 2 lower ridge, 3 trailing edge, -1 none.
int sharpLine(const Vec3& x) {
  const double e = 1e-9;
  if (std::fabs(x[1]) < e && std::fabs(x[0]) < e) return 0;
  if (std::fabs(x[0] - 0.5) < e && std::fabs(x[1] - 0.02) < e) return 1;
  if (std::fabs(x[0] - 0.5) < e && std::fabs(x[1] + 0.02) < e) return 2;
  if (std::fabs(x[1]) < e && std::fabs(x[0] - 1) < e) return 3;
  return -1;
}

// Nodes on each sharp line, those on the symmetry planes (z = 0, w) among them apart.
struct SharpCount {
  int line[4] = {0, 0, 0, 0};
  int on_planes = 0;
  int all() const { return line[0] + line[1] + line[2] + line[3]; }
  int knife() const { return line[0] + line[3]; }
};
SharpCount countSharp(const Mesh& m, double w) {
  SharpCount c;
  for (const Vec3& x : m.x) {
    const int l = sharpLine(x);
    if (l < 0) continue;
    ++c.line[l];
    c.on_planes += std::fabs(x[2]) < 1e-9 || std::fabs(x[2] - w) < 1e-9;
  }
  return c;
}

std::vector<int> nodesOf(const std::vector<int>& ptr, const std::vector<int>& nodes, int k) {
  return std::vector<int>(nodes.begin() + ptr[k], nodes.begin() + ptr[k + 1]);
}
std::vector<int> parents(const Mesh& m, std::vector<int> v) {
  for (int& i : v) i = m.node_parent[i];
  return v;
}
FaceKey keyOf(const std::vector<int>& v) {
  return faceKey(v.data(), static_cast<int>(v.size()));
}

// The split mesh against the mesh it was made from: copies where their parents are, cells and
// boundary faces the same but for the copies, every copy in a cell, and the cell faces that lost
// their partner (the cells on both sides list different copies) exactly the split faces.
void expectConsistentSplit(const Mesh& m0, const Mesh& m, const SharpEdgeSplit& split) {
  const int n0 = m0.nNodes();
  ASSERT_EQ(m.nNodes(), n0 + split.copies);
  ASSERT_EQ(static_cast<int>(m.node_parent.size()), m.nNodes());
  for (int i = 0; i < m.nNodes(); ++i) {
    const int p = m.node_parent[i];
    if (i < n0) {
      EXPECT_EQ(p, i);
      continue;
    }
    ASSERT_GE(p, 0);
    ASSERT_LT(p, n0);
    EXPECT_EQ(m.x[i], m0.x[p]);  // same position, bit for bit
    EXPECT_EQ(m.node_tag[i], m0.node_tag[p]);
  }
  ASSERT_EQ(m.nCells(), m0.nCells());
  ASSERT_EQ(m.nFaces(), m0.nFaces());
  std::vector<int> cells_at(m.nNodes(), 0);
  std::map<FaceKey, int> cell_faces;  // face (split numbering) -> how many cells have it
  for (int c = 0; c < m.nCells(); ++c) {
    const std::vector<int> cn = nodesOf(m.cell_ptr, m.cell_nodes, c);
    EXPECT_EQ(parents(m, cn), nodesOf(m0.cell_ptr, m0.cell_nodes, c)) << "cell " << c;
    for (int i : cn) ++cells_at[i];
    const CellTopology& t = topology(m.cell_type[c]);
    for (int f = 0; f < t.n_faces; ++f) {
      std::vector<int> fn;
      for (int v = 0; v < t.face_size[f]; ++v) fn.push_back(cn[t.face[f][v]]);
      ++cell_faces[keyOf(fn)];
    }
  }
  for (int i = 0; i < m.nNodes(); ++i)
    EXPECT_GT(cells_at[i], 0) << "node " << i << " (parent " << m.node_parent[i] << ")";
  std::set<FaceKey> boundary;
  for (int b = 0; b < m.nFaces(); ++b) {
    const std::vector<int> fn = nodesOf(m.face_ptr, m.face_nodes, b);
    EXPECT_EQ(parents(m, fn), nodesOf(m0.face_ptr, m0.face_nodes, b)) << "boundary face " << b;
    EXPECT_EQ(cell_faces[keyOf(fn)], 1) << "boundary face " << b << " is not the face of one cell";
    boundary.insert(keyOf(fn));
  }
  // Unpartnered interior cell faces, by their parents' key: two per geometric face cut apart.
  std::map<FaceKey, int> cut;
  for (const auto& [key, count] : cell_faces)
    if (count == 1 && !boundary.count(key)) {
      std::vector<int> fn;
      for (int v : key)
        if (v >= 0) fn.push_back(m.node_parent[v]);
      ++cut[keyOf(fn)];
    }
  std::set<FaceKey> listed;
  for (int f = 0; f < m.nSplitFaces(); ++f) {
    const std::vector<int> fn = nodesOf(m.split_ptr, m.split_nodes, f);
    const int p = m.split_node[f], q = m.split_twin[f];
    EXPECT_NE(p, q);
    EXPECT_EQ(m.node_parent[p], m.node_parent[q]) << "split face " << f;
    EXPECT_NE(std::find(fn.begin(), fn.end(), p), fn.end()) << "split face " << f;
    EXPECT_EQ(cell_faces[keyOf(fn)], 1) << "split face " << f << " is not a face of one cell";
    listed.insert(keyOf(parents(m, fn)));
  }
  EXPECT_EQ(static_cast<int>(cut.size()), static_cast<int>(listed.size()));
  for (const auto& [key, count] : cut) {
    EXPECT_EQ(count, 2);
    EXPECT_TRUE(listed.count(key));
  }
  EXPECT_EQ(split.faces, m.nSplitFaces());
}
}  // namespace

TEST(AeroSharpEdges, SplitsTheLeadingAndTrailingEdgesAndTheRidges) {
  for (int k = 0; k < 2; ++k) {
    const Mesh m0 = readGmsh(meshPath(kMeshes[k]));
    const SharpCount n = countSharp(m0, kWidth[k]);
    for (int l = 0; l < 4; ++l) EXPECT_GE(n.line[l], 2) << kMeshes[k];
    // Above the ridges' 4.58 deg: all four lines; a knife edge (leading, trailing) gets a copy
    // per face and one behind it, a ridge one per face.
    Mesh m = m0;
    const SharpEdgeSplit s = splitSharpEdges(m, {"body"}, 2 * kDeg);
    std::printf("%s: %d nodes on the sharp lines (%d, %d, %d, %d); %d split, %d copies, %d split faces\n", kMeshes[k],
                n.all(), n.line[0], n.line[1], n.line[2], n.line[3], s.nodes, s.copies, s.faces);
    EXPECT_EQ(s.refused, 0) << s.why_refused;
    EXPECT_EQ(s.nodes, n.all()) << kMeshes[k];
    EXPECT_EQ(s.copies, 2 * n.knife() + n.line[1] + n.line[2]) << kMeshes[k];
    EXPECT_GE(s.faces, s.copies);  // every copy has a face to another
    expectConsistentSplit(m0, m, s);
    // Which nodes were split, and how many of each one's copies have wall faces.
    std::vector<int> n_copies(m0.nNodes(), 1), on_wall(m.nNodes(), 0);
    for (int i = m0.nNodes(); i < m.nNodes(); ++i) ++n_copies[m.node_parent[i]];
    const int body = m.marker("body");
    for (int b = 0; b < m.nFaces(); ++b)
      if (m.face_marker[b] == body)
        for (int j = m.face_ptr[b]; j < m.face_ptr[b + 1]; ++j) on_wall[m.face_nodes[j]] = 1;
    std::vector<int> walled(m0.nNodes(), 0);
    for (int i = 0; i < m.nNodes(); ++i) walled[m.node_parent[i]] += on_wall[i];
    for (int i = 0; i < m0.nNodes(); ++i) {
      const int l = sharpLine(m0.x[i]);
      const int expect = l < 0 ? 1 : (l == 0 || l == 3 ? 3 : 2);
      EXPECT_EQ(n_copies[i], expect) << kMeshes[k] << " node " << i << " line " << l;
      if (l >= 0) {
        EXPECT_EQ(walled[i], 2) << kMeshes[k] << " node " << i << " line " << l;  // the one behind: none
      }
    }
    // A smaller angle splits nothing more (the faces of one side are coplanar); above the ridges
    // only the knife edges; angle 0 nothing.
    for (double deg : {1.0, 0.01}) {
      Mesh m1 = m0;
      const SharpEdgeSplit s1 = splitSharpEdges(m1, {"body"}, deg * kDeg);
      EXPECT_EQ(s1.nodes, s.nodes) << deg;
      EXPECT_EQ(s1.copies, s.copies) << deg;
      EXPECT_EQ(s1.faces, s.faces) << deg;
    }
    Mesh m2 = m0;
    const SharpEdgeSplit s2 = splitSharpEdges(m2, {"body"}, 10 * kDeg);
    EXPECT_EQ(s2.refused, 0);
    EXPECT_EQ(s2.nodes, n.knife());
    EXPECT_EQ(s2.copies, 2 * n.knife());
    expectConsistentSplit(m0, m2, s2);
    Mesh m3 = m0;
    const SharpEdgeSplit s3 = splitSharpEdges(m3, {"body"}, 0.0);
    EXPECT_EQ(s3.nodes + s3.copies + s3.faces + s3.refused, 0);
    EXPECT_EQ(m3.nNodes(), m0.nNodes());
    EXPECT_TRUE(m3.node_parent.empty());
    EXPECT_EQ(m3.cell_nodes, m0.cell_nodes);
    EXPECT_EQ(m3.nSplitFaces(), 0);
    // Split twice, or by a marker the mesh does not have: a MeshError.
    EXPECT_THROW(splitSharpEdges(m, {"body"}, 2 * kDeg), MeshError);
    Mesh m4 = m0;
    EXPECT_THROW(splitSharpEdges(m4, {"wing"}, 2 * kDeg), MeshError);
    // With the symmetry planes as walls too, the sharp nodes on them have wall faces of two
    // markers: left whole, counted and named; the others split as before.
    Mesh m5 = m0;
    const SharpEdgeSplit s5 = splitSharpEdges(m5, {"body", "symmetry"}, 2 * kDeg);
    EXPECT_GE(s5.refused, n.on_planes);  // also the body's nodes on the planes (90 deg, two markers)
    EXPECT_NE(s5.why_refused.find("more than one marker"), std::string::npos) << s5.why_refused;
    EXPECT_EQ(s5.nodes, n.all() - n.on_planes);
  }
}

namespace {
// The split dual against the unsplit one, both without renumbering (the copies are appended):
// closed control surfaces, and the copies' volumes, dual faces to every other node and boundary
// shares adding up to their parent's.
void expectConservedSplitDual(const char* name, double angle) {
  Mesh m0 = readGmsh(meshPath(name));
  Mesh m = m0;
  const SharpEdgeSplit split = splitSharpEdges(m, {"body"}, angle);
  ASSERT_GT(split.copies, 0);
  DualOptions same;
  same.renumber = false;
  const DualMesh d0 = buildDualMesh(m0, same);
  const DualMesh d = buildDualMesh(m, same);
  const double closure0 = test::closureError(d0), closure = test::closureError(d);
  EXPECT_LT(closure0, 1e-14) << name;
  EXPECT_LT(closure, 1e-14) << name;
  const int n0 = d0.n_nodes;
  std::vector<double> V(n0, 0.0);
  for (int i = 0; i < d.n_nodes; ++i) V[m.node_parent[i]] += d.volume[i];
  double dV = 0;
  for (int i = 0; i < n0; ++i) dV = std::max(dV, std::fabs(V[i] / d0.volume[i] - 1));
  EXPECT_LT(dV, 1e-14) << name;
  // Dual faces between parents (oriented from the lower parent), the edges between copies of one
  // node apart: those are exactly the split edges.
  std::map<std::pair<int, int>, Vec3> S;
  std::set<int> split_edges(d.split_edge.begin(), d.split_edge.end());
  double split_area = 0;
  for (int e = 0; e < d.n_edges; ++e) {
    const int p = m.node_parent[d.edge_i[e]], q = m.node_parent[d.edge_j[e]];
    EXPECT_EQ(p == q, split_edges.count(e) == 1) << name << " edge " << e;
    if (p == q) {
      split_area +=
          std::sqrt(d.S[3 * e] * d.S[3 * e] + d.S[3 * e + 1] * d.S[3 * e + 1] + d.S[3 * e + 2] * d.S[3 * e + 2]);
      continue;
    }
    Vec3& s = S[{std::min(p, q), std::max(p, q)}];
    for (int r = 0; r < 3; ++r) s[r] += (p < q ? 1 : -1) * d.S[3 * e + r];
  }
  EXPECT_EQ(static_cast<int>(S.size()), d0.n_edges) << name;
  double S_max = 0, dS = 0;
  for (int e = 0; e < d0.n_edges; ++e) {
    const auto it = S.find({d0.edge_i[e], d0.edge_j[e]});
    ASSERT_NE(it, S.end()) << name << " edge " << e;
    for (int r = 0; r < 3; ++r) {
      S_max = std::max(S_max, std::fabs(d0.S[3 * e + r]));
      dS = std::max(dS, std::fabs(it->second[r] - d0.S[3 * e + r]));
    }
  }
  EXPECT_LT(dS, 1e-14 * S_max) << name;
  std::map<std::pair<int, int>, Vec3> bv;
  for (int b = 0; b < d.n_bvert; ++b) {
    Vec3& s = bv[{m.node_parent[d.bv_node[b]], d.bv_marker[b]}];
    for (int r = 0; r < 3; ++r) s[r] += d.bv_S[3 * b + r];
  }
  EXPECT_EQ(static_cast<int>(bv.size()), d0.n_bvert);
  double dB = 0;
  for (int b = 0; b < d0.n_bvert; ++b)
    for (int r = 0; r < 3; ++r)
      dB = std::max(dB, std::fabs(bv[{d0.bv_node[b], d0.bv_marker[b]}][r] - d0.bv_S[3 * b + r]));
  EXPECT_LT(dB, 1e-14 * S_max) << name;
  std::printf(
      "%s: split dual closure %.2e (unsplit %.2e), volumes %.2e, dual faces %.2e, boundary %.2e; split "
      "faces' area %.3e\n",
      name, closure, closure0, dV, dS / S_max, dB / S_max, split_area);
  EXPECT_GT(split_area, 0);
}
}  // namespace

TEST(AeroSharpEdges, SplitDualIsClosedAndAddsUpToTheUnsplitOne) {
  for (const char* name : kMeshes) {
    expectConservedSplitDual(name, 2 * kDeg);
    expectConservedSplitDual(name, 10 * kDeg);
  }
}

namespace {
Mesh splitMesh(const char* name, double angle = 2 * kDeg) {
  Mesh m = readGmsh(meshPath(name));
  splitSharpEdges(m, {"body"}, angle);
  return m;
}

// A smooth deformation of the diamond's meshes at time t (every node moves, the copies of a node
// with it): strains of up to 2 % (dual volumes change by about 1 %), so the thin cells at the edges stay valid.
std::vector<double> deformed(const std::vector<double>& x0, double t) {
  std::vector<double> x(x0.size());
  for (std::size_t i = 0; i < x0.size(); i += 3) {
    const double a = x0[i], b = x0[i + 1], c = x0[i + 2];
    const double w =
        0.002 * std::sin(3 * t + 0.2) * std::sin(2.1 * a + 0.3) * std::cos(2.7 * b) * std::sin(9 * c + 0.5);
    x[i] = a + w;
    x[i + 1] = b - 0.7 * w + 0.001 * t * a;
    x[i + 2] = c + 0.5 * w * (1 + a);
  }
  return x;
}
std::vector<double> transformed(const std::vector<double>& x0, const RigidTransform& T) {
  std::vector<double> x(x0.size());
  for (std::size_t i = 0; i < x0.size(); i += 3) {
    const Vec3 y = T.apply({x0[i], x0[i + 1], x0[i + 2]});
    for (int r = 0; r < 3; ++r) x[i + r] = y[r];
  }
  return x;
}
}  // namespace

TEST(AeroSharpEdges, MovingSplitGridKeepsTheGcl) {
  // Both moving passes (computeMovingMetrics: closed forms on tetrahedra; computeSweptVolumes:
  // dual triangles), the split faces' swept volumes included: V1 - V0 = the volume swept out of
  // each dual cell, and the moving pass's metrics those of computeMetrics at x1.
  for (const char* name : kMeshes) {
    Mesh m = splitMesh(name);
    const DualMesh d = buildDualMesh(m);
    const std::vector<double>& x0 = d.xyz;
    const RigidTransform T = RigidTransform::about({0.5, 0, 0.05}, {0.3, -0.5, 0.8}, 0.3, {0.2, -0.1, 0.05});
    for (const std::vector<double>& x1 : {deformed(x0, 0.5), transformed(x0, T), transformed(deformed(x0, 0.5), T)}) {
      MovingMetrics mm;
      computeMovingMetrics(m, d, x0, x1, localCellTraversal(m, d), mm);
      DualMesh fixed = d;
      computeMetrics(m, x1, fixed);
      double dS = 0, S_max = 0, dV = 0, change = 0, split_swept = 0;
      for (std::size_t k = 0; k < mm.S.size(); ++k) {
        dS = std::max(dS, std::fabs(mm.S[k] - fixed.S[k]));
        S_max = std::max(S_max, std::fabs(fixed.S[k]));
      }
      for (std::size_t k = 0; k < mm.bv_S.size(); ++k) dS = std::max(dS, std::fabs(mm.bv_S[k] - fixed.bv_S[k]));
      for (int i = 0; i < d.n_nodes; ++i) {
        dV = std::max(dV, std::fabs(mm.volume[i] / fixed.volume[i] - 1));
        change = std::max(change, std::fabs(fixed.volume[i] / d.volume[i] - 1));
      }
      for (int e : d.split_edge)
        split_swept = std::max(split_swept, std::fabs(mm.swept_edge[e]) / d.volume[d.edge_i[e]]);
      const double gcl_moving = test::gclError(d, d.volume, mm.volume, mm.swept_edge, mm.swept_bvert);
      std::vector<double> swept_edge, swept_bvert;
      computeSweptVolumes(m, d, x0, x1, swept_edge, swept_bvert);
      const double gcl_swept = test::gclError(d, d.volume, fixed.volume, swept_edge, swept_bvert);
      std::printf(
          "%s: moving pass vs fixed metrics %.2e (S), %.2e (volumes); GCL %.2e (moving pass), %.2e (swept "
          "volumes); volumes change up to %.2f %%, split faces sweep up to %.2e of their cell\n",
          name, dS / S_max, dV, gcl_moving, gcl_swept, 100 * change, split_swept);
      EXPECT_LT(dS, 1e-14 * S_max) << name;
      EXPECT_LT(dV, 1e-13) << name;
      EXPECT_LT(gcl_moving, 1e-13) << name;
      EXPECT_LT(gcl_swept, 1e-13) << name;
      EXPECT_GT(split_swept, 1e-4) << name;  // the split faces sweep: the GCL sees them
    }
  }
}

namespace {
Solver freeStreamSolver(const char* name) {
  const FreeStream inf = FreeStream::fromMach(2.0, 0.1, 0.05, 1e5, 288.15);
  Solver s(splitMesh(name), SolverOptions{}, inf);
  // Far field all round (the body too): a uniform stream is then an exact solution.
  for (const std::string& b : s.mesh().marker_names) s.setBoundary(b, BoundaryKind::FarField);
  s.initializeFreeStream();
  s.startUnsteady();
  return s;
}
constexpr double kDt[] = {2e-4, 2e-4, 1.3e-4, 3.1e-4, 1.7e-4, 2e-4};
}  // namespace

TEST(AeroSharpEdges, FreeStreamPreservedOnMovingSplitGrids) {
  for (const char* name : kMeshes) {
    Solver s = freeStreamSolver(name);
    const std::vector<double> x0 = s.geometry().x();
    double t = 0, worst = 0, change = 0;
    for (double dt : kDt) {
      t += dt;
      s.setNextPositions(deformed(x0, 2000 * t));
      for (int i = 0; i < s.geometry().nNodes(); ++i)
        change = std::max(change, std::fabs(s.geometry().volume()[i] / s.geometry().volumeN()[i] - 1));
      s.step(dt, 3, 12);
      worst = std::max(worst, test::freeStreamDeviation(s));
    }
    // Rigid steps (the swept volumes from the reference faces' first moments).
    Solver r = freeStreamSolver(name);
    double worst_rigid = 0;
    t = 0;
    for (double dt : kDt) {
      t += dt;
      r.setNextRigidTransform(RigidTransform::about({0.5, 0, 0.05}, {1, 2, -1}, 1000 * t, {300 * t, 0, -100 * t}));
      r.step(dt, 3, 12);
      worst_rigid = std::max(worst_rigid, test::freeStreamDeviation(r));
    }
    std::printf(
        "%s (split): free-stream deviation after %d BDF2 steps %.2e deforming (volumes change up to %.2f %% "
        "a step), %.2e rigid\n",
        name, static_cast<int>(std::size(kDt)), worst, 100 * change, worst_rigid);
    EXPECT_LT(worst, 1e-13) << name;
    EXPECT_LT(worst_rigid, 1e-13) << name;
    EXPECT_GT(change, 1e-4) << name;
  }
}

TEST(AeroSharpEdges, RigidStepSweptVolumesOfSplitFacesAreThoseOfTheGeneralPass) {
  // The face moments of the split faces (computeFaceMoments) give the volumes the general pass
  // integrates for the same rigid paths, face by face (the free stream alone sees only sums).
  for (const char* name : kMeshes) {
    Geometry rigid(splitMesh(name), DualOptions{});
    DualOptions same;
    same.renumber = false;  // the mesh as renumbered above: the same nodes and edges
    Geometry general(rigid.mesh(), same);
    double worst = 0;
    for (int n = 1; n <= 2; ++n) {
      const double t = 0.4 * n;
      rigid.setNextRigidTransform(RigidTransform::about({0.5, 0, 0.05}, {1, 2, -1}, t, {0.5 * t, 0, -t * t}));
      general.setNextPositions(rigid.x());
      double scale = 0, dv = 0;
      for (std::size_t e = 0; e < rigid.sweptEdge().size(); ++e) {
        scale = std::max(scale, std::fabs(general.sweptEdge()[e]));
        dv = std::max(dv, std::fabs(rigid.sweptEdge()[e] - general.sweptEdge()[e]));
      }
      for (std::size_t b = 0; b < rigid.sweptBoundary().size(); ++b)
        dv = std::max(dv, std::fabs(rigid.sweptBoundary()[b] - general.sweptBoundary()[b]));
      worst = std::max(worst, dv / scale);
      rigid.advance();
      general.advance();
    }
    std::printf("%s (split): rigid-step swept volumes against the general pass %.2e relative\n", name, worst);
    EXPECT_LT(worst, 2e-14) << name;
  }
}

TEST(AeroSharpEdges, DeformedSplitGridKeepsTheCopiesTogether) {
  // The spring deformation (deformation.hpp) of a split grid, the body bending and twisting: the
  // copies of a node (the one behind a knife edge has no wall face, so no Dirichlet data of its
  // own) must go where their parent goes, else the split faces no longer close the cells; and
  // the grid must deform as the unsplit one (the same springs, between the parents).
  for (const char* name : kMeshes) {
    const Mesh m0 = readGmsh(meshPath(name));
    Mesh m = m0;
    splitSharpEdges(m, {"body"}, 2 * kDeg);
    auto bend = [](const Mesh& mesh, const MeshDeformation& def) {
      std::vector<Vec3> d_wall(mesh.nNodes(), Vec3{0, 0, 0});
      for (int k : def.wallNodes()) {
        const Vec3& x = mesh.x[k];
        d_wall[k] = {-0.05 * x[1] * x[0], 0.02 * x[0] * x[0] + 0.05 * (x[0] - 0.25), 0};
      }
      std::vector<double> x;
      def.positions(d_wall, x);
      return x;
    };
    for (Stiffening stiffening : {Stiffening::WallDistance, Stiffening::InverseVolume}) {
      DeformationOptions opt;
      opt.stiffening = stiffening;
      const std::vector<double> x0 = bend(m0, MeshDeformation(m0, {"body"}, {"symmetry"}, opt));
      const std::vector<double> x = bend(m, MeshDeformation(m, {"body"}, {"symmetry"}, opt));
      double apart = 0, moved = 0, unsplit = 0;
      for (int i = 0; i < m.nNodes(); ++i) {
        const int p = m.node_parent[i];
        for (int r = 0; r < 3; ++r) {
          apart = std::max(apart, std::fabs(x[3 * i + r] - x[3 * p + r]));
          unsplit = std::max(unsplit, std::fabs(x[3 * i + r] - x0[3 * p + r]));
          moved = std::max(moved, std::fabs(x[3 * i + r] - m.x[i][r]));
        }
      }
      DualOptions same;
      same.renumber = false;
      DualMesh d = buildDualMesh(m, same);
      computeMetrics(m, x, d);
      const double closure = test::closureError(d);
      std::printf(
          "%s (split, %s, deformed up to %.3f): copies apart by %.2e, from the unsplit grid's %.2e, closure "
          "%.2e\n",
          name, stiffeningName(stiffening), moved, apart, unsplit, closure);
      EXPECT_GT(moved, 0.01) << name;
      EXPECT_EQ(apart, 0.0) << name;
      EXPECT_LT(unsplit, 1e-14 * moved) << name;
      EXPECT_LT(closure, 1e-14) << name;
    }
  }
  // The paper's Jacobi iteration on the same springs ties the copies too (the prisms: small).
  Mesh m = readGmsh(meshPath("diamond_prisms.msh"));
  splitSharpEdges(m, {"body"}, 2 * kDeg);
  const MeshDeformation def(m, {"body"}, {"symmetry"});
  std::vector<Vec3> d_wall(m.nNodes(), Vec3{0, 0, 0});
  for (int k : def.wallNodes()) d_wall[k] = {0, 0.05 * m.x[k][0], 0};
  int iterations = 0;
  const std::vector<Vec3> dj = def.jacobiDisplacement(d_wall, 1e-13, 100000, &iterations);
  const std::vector<Vec3> df = def.displacement(d_wall);
  double apart = 0, diff = 0;
  for (int i = 0; i < m.nNodes(); ++i)
    for (int r = 0; r < 3; ++r) {
      apart = std::max(apart, std::fabs(dj[i][r] - dj[m.node_parent[i]][r]));
      diff = std::max(diff, std::fabs(dj[i][r] - df[i][r]));
    }
  std::printf("diamond_prisms.msh (split): Jacobi (%d sweeps) copies apart by %.2e, from the factored solve %.2e\n",
              iterations, apart, diff);
  EXPECT_EQ(apart, 0.0);
  EXPECT_LT(diff, 1e-9);
}
