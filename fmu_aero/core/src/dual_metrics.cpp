// Median-dual metrics: dual faces, volumes, boundary shares, swept volumes and face moments,
// built by one traversal of the cells per call (fixed grids, moving grids, rigid steps).
#include <algorithm>
#include <array>
#include <numeric>

#include "flexflight/aero/dual_mesh.hpp"
#include "flexflight/aero/tet_metrics.hpp"
#include "flexflight/aero/topology.hpp"

namespace flexflight::aero {
namespace {

Vec3 at(const double* x, int i) {
  return {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
}
Vec3 at(const std::vector<double>& x, int i) {
  return at(x.data(), i);
}

// The corners of the dual triangles at L sets of node positions at once (L = 2: both ends of a
// time step for the swept volumes), so that every metric is built by one traversal.
template <int L>
using Points = std::array<Vec3, L>;

// Interior dual triangles (edge midpoint m, face centroid cf, cell centroid ce) of every cell
// face side: visit(e, sign, p, q, m, cf, ce), sign = +1 if the triangle's area vector
// triangleAreaVector(m, ce, cf) points along edge e's orientation. Cells as `cells` lists them
// (the mesh's order, or a CellTraversal's).
struct CellArrays {
  int n;
  const CellType* type;
  const int *ptr, *nodes, *edge_ptr, *edge;
};
CellArrays cellsOf(const Mesh& mesh, const DualMesh& d) {
  return {mesh.nCells(),          mesh.cell_type.data(),  mesh.cell_ptr.data(),
          mesh.cell_nodes.data(), d.cell_edge_ptr.data(), d.cell_edge.data()};
}
CellArrays cellsOf(const CellTraversal& t) {
  return {
      static_cast<int>(t.type.size()), t.type.data(), t.ptr.data(), t.nodes.data(), t.edge_ptr.data(), t.edge.data()};
}

template <int L, class Visit>
void cellDualTriangles(const CellArrays& cells, int c, const std::array<const double*, L>& x, Visit&& visit) {
  const CellTopology& t = topology(cells.type[c]);
  const int* cn = &cells.nodes[cells.ptr[c]];
  const int* ce_map = &cells.edge[cells.edge_ptr[c]];
  Points<L> ce{};
  for (int l = 0; l < L; ++l) {
    for (int k = 0; k < t.n_nodes; ++k)
      for (int a = 0; a < 3; ++a) ce[l][a] += x[l][3 * cn[k] + a];
    for (int a = 0; a < 3; ++a) ce[l][a] /= t.n_nodes;
  }
  for (int f = 0; f < t.n_faces; ++f) {
    const int fs = t.face_size[f];
    Points<L> cf{};
    for (int l = 0; l < L; ++l) {
      for (int k = 0; k < fs; ++k)
        for (int a = 0; a < 3; ++a) cf[l][a] += x[l][3 * cn[t.face[f][k]] + a];
      for (int a = 0; a < 3; ++a) cf[l][a] /= fs;
    }
    for (int k = 0; k < fs; ++k) {
      const int p = cn[t.face[f][k]], q = cn[t.face[f][(k + 1) % fs]];
      Points<L> m;
      for (int l = 0; l < L; ++l)
        for (int a = 0; a < 3; ++a) m[l][a] = 0.5 * (x[l][3 * p + a] + x[l][3 * q + a]);
      const int e = ce_map[t.face_edge[f][k]];
      visit(e, p < q ? 1.0 : -1.0, p, q, m, cf, ce);  // edge_i[e] < edge_j[e]
    }
  }
}

template <int L, class Visit>
void forEachDualTriangle(const CellArrays& cells, const std::array<const double*, L>& x, Visit&& visit) {
  for (int c = 0; c < cells.n; ++c) cellDualTriangles<L>(cells, c, x, visit);
}

// Boundary dual triangles: each face node's share is the quadrilateral (node, edge midpoints,
// face centroid), split into (x_p, m, cf) for entry kp and (m, x_q, cf) for entry kq of
// mesh.face_nodes: visit(kp, kq, xp, m, xq, cf).
template <int L, class Visit>
void faceBoundaryTriangles(const Mesh& mesh, int b, const std::array<const double*, L>& x, Visit&& visit) {
  const int k0 = mesh.face_ptr[b], fs = mesh.face_ptr[b + 1] - k0;
  Points<L> cf{};
  for (int l = 0; l < L; ++l) {
    for (int k = 0; k < fs; ++k)
      for (int a = 0; a < 3; ++a) cf[l][a] += x[l][3 * mesh.face_nodes[k0 + k] + a];
    for (int a = 0; a < 3; ++a) cf[l][a] /= fs;
  }
  for (int k = 0; k < fs; ++k) {
    const int kq = (k + 1) % fs;
    Points<L> xp, xq, m;
    for (int l = 0; l < L; ++l) {
      for (int a = 0; a < 3; ++a) {
        xp[l][a] = x[l][3 * mesh.face_nodes[k0 + k] + a];
        xq[l][a] = x[l][3 * mesh.face_nodes[k0 + kq] + a];
      }
      for (int a = 0; a < 3; ++a) m[l][a] = 0.5 * (xp[l][a] + xq[l][a]);
    }
    visit(k0 + k, k0 + kq, xp, m, xq, cf);
  }
}

// The corner share of split face f at its split node p (Mesh::split_node), the quadrilateral
// (x_p, midpoint to the next node, face centroid, midpoint to the previous node) as the two
// triangles (x_p, m_next, cf) and (m_prev, x_p, cf), oriented as the face (from p's control
// volume into its twin's): visit(a, b, c) per triangle.
template <int L, class Visit>
void splitFaceTriangles(const Mesh& mesh, int f, const std::array<const double*, L>& x, Visit&& visit) {
  const int k0 = mesh.split_ptr[f], fs = mesh.split_ptr[f + 1] - k0;
  const int* fn = &mesh.split_nodes[k0];
  const int k = static_cast<int>(std::find(fn, fn + fs, mesh.split_node[f]) - fn);
  const int p = fn[k], q = fn[(k + 1) % fs], r = fn[(k + fs - 1) % fs];
  Points<L> xp, mq, mr, cf{};
  for (int l = 0; l < L; ++l) {
    for (int v = 0; v < fs; ++v)
      for (int a = 0; a < 3; ++a) cf[l][a] += x[l][3 * fn[v] + a];
    for (int a = 0; a < 3; ++a) {
      cf[l][a] /= fs;
      xp[l][a] = x[l][3 * p + a];
      mq[l][a] = 0.5 * (x[l][3 * p + a] + x[l][3 * q + a]);
      mr[l][a] = 0.5 * (x[l][3 * r + a] + x[l][3 * p + a]);
    }
  }
  visit(xp, mq, cf);
  visit(mr, xp, cf);
}

template <int L, class Visit>
void forEachBoundaryTriangle(const Mesh& mesh, const std::array<const double*, L>& x, Visit&& visit) {
  for (int b = 0; b < mesh.nFaces(); ++b) faceBoundaryTriangles<L>(mesh, b, x, visit);
}

// Where one traversal of the cells writes: the metrics at the positions of the last
// level (null: not wanted) and the volumes swept from the first level to the last (null: not
// wanted, L = 1). One pass for both, so that a moving grid reads its cells once per step.
struct PassOutput {
  double* S = nullptr;
  double* volume = nullptr;
  double* face_node_S = nullptr;
  double* swept_edge = nullptr;
  double* swept_bvert = nullptr;
};

template <int L>
void dualPass(const Mesh& mesh, const DualMesh& d, const CellArrays& cells, const std::array<const double*, L>& x,
              const PassOutput& out) {
  constexpr int l1 = L - 1;  // the level the metrics belong to
  const bool metrics = out.S != nullptr;
  const bool swept = L == 2 && out.swept_edge != nullptr;
  auto triangle = [&](int e, double sign, int p, int q, const Points<L>& m, const Points<L>& cf, const Points<L>& ce) {
    const Vec3 s = triangleAreaVector(m[l1], ce[l1], cf[l1]);
    if (metrics) {
      for (int r = 0; r < 3; ++r) out.S[3 * e + r] += sign * s[r];
      // Dual volume by the divergence theorem about each node (flat triangles
      // through the node contribute nothing): V_p += (t - x_p).S/3.
      const Vec3 xp = at(x[l1], p), xq = at(x[l1], q);
      const Vec3 tc{(m[l1][0] + cf[l1][0] + ce[l1][0]) / 3, (m[l1][1] + cf[l1][1] + ce[l1][1]) / 3,
                    (m[l1][2] + cf[l1][2] + ce[l1][2]) / 3};
      out.volume[p] += ((tc[0] - xp[0]) * s[0] + (tc[1] - xp[1]) * s[1] + (tc[2] - xp[2]) * s[2]) / 3;
      out.volume[q] -= ((tc[0] - xq[0]) * s[0] + (tc[1] - xq[1]) * s[1] + (tc[2] - xq[2]) * s[2]) / 3;
    }
    if (swept) out.swept_edge[e] += sign * sweptVolume(m[0], ce[0], cf[0], m[l1], ce[l1], cf[l1], s);
  };
  if constexpr (L == 2) {
    // Moving grid: tetrahedra by their closed form (tet_metrics.hpp), the other shapes by their
    // dual triangles.
    TetDualMetrics tm{};
    for (int c = 0; c < cells.n; ++c) {
      if (cells.type[c] != CellType::Tet) {
        cellDualTriangles<L>(cells, c, x, triangle);
        continue;
      }
      const int* cn = &cells.nodes[cells.ptr[c]];
      const int* ce_map = &cells.edge[cells.edge_ptr[c]];
      const double* p0[4] = {&x[0][3 * cn[0]], &x[0][3 * cn[1]], &x[0][3 * cn[2]], &x[0][3 * cn[3]]};
      const double* p1[4] = {&x[1][3 * cn[0]], &x[1][3 * cn[1]], &x[1][3 * cn[2]], &x[1][3 * cn[3]]};
      tetDualMetrics(swept ? p0 : nullptr, p1, tm);
      for (int k = 0; k < 6; ++k) {
        const int e = ce_map[k];
        const double sign = cn[kTetEdge[k][0]] < cn[kTetEdge[k][1]] ? 1.0 : -1.0;  // edge_i[e] < edge_j[e]
        if (metrics)
          for (int r = 0; r < 3; ++r) out.S[3 * e + r] += sign * tm.S[k][r];
        if (swept) out.swept_edge[e] += sign * tm.swept[k];
      }
      if (metrics)
        for (int k = 0; k < 4; ++k) out.volume[cn[k]] += 0.25 * tm.volume;
    }
  } else {
    forEachDualTriangle<L>(cells, x, triangle);
  }
  // The dual faces between the copies of split nodes (flat through the node: no volume).
  for (int f = 0; f < mesh.nSplitFaces(); ++f) {
    const int e = d.split_edge[f];
    const double sign = mesh.split_node[f] < mesh.split_twin[f] ? 1.0 : -1.0;  // edge_i[e] < edge_j[e]
    splitFaceTriangles<L>(mesh, f, x, [&](const Points<L>& a, const Points<L>& b, const Points<L>& c) {
      const Vec3 s = triangleAreaVector(a[l1], b[l1], c[l1]);
      if (metrics)
        for (int r = 0; r < 3; ++r) out.S[3 * e + r] += sign * s[r];
      if (swept) out.swept_edge[e] += sign * sweptVolume(a[0], b[0], c[0], a[l1], b[l1], c[l1], s);
    });
  }
  auto share = [&](int kp, int kq, const Points<L>& xp, const Points<L>& m, const Points<L>& xq, const Points<L>& cf) {
    const Vec3 sp = triangleAreaVector(xp[l1], m[l1], cf[l1]);
    const Vec3 sq = triangleAreaVector(m[l1], xq[l1], cf[l1]);
    if (metrics)
      for (int r = 0; r < 3; ++r) {
        out.face_node_S[3 * kp + r] += sp[r];
        out.face_node_S[3 * kq + r] += sq[r];
      }
    if (swept) {
      out.swept_bvert[d.face_bv[kp]] += sweptVolume(xp[0], m[0], cf[0], xp[l1], m[l1], cf[l1], sp);
      out.swept_bvert[d.face_bv[kq]] += sweptVolume(m[0], xq[0], cf[0], m[l1], xq[l1], cf[l1], sq);
    }
  };
  if constexpr (L == 2) {
    // Moving grid: triangular faces by their closed form, quadrilaterals by their shares' triangles.
    TriangleShares ts{};
    for (int b = 0; b < mesh.nFaces(); ++b) {
      const int k0 = mesh.face_ptr[b];
      if (mesh.face_ptr[b + 1] - k0 != 3) {
        faceBoundaryTriangles<L>(mesh, b, x, share);
        continue;
      }
      const int* fn = &mesh.face_nodes[k0];
      const double* p0[3] = {&x[0][3 * fn[0]], &x[0][3 * fn[1]], &x[0][3 * fn[2]]};
      const double* p1[3] = {&x[1][3 * fn[0]], &x[1][3 * fn[1]], &x[1][3 * fn[2]]};
      triangleShares(swept ? p0 : nullptr, p1, ts);
      for (int k = 0; k < 3; ++k) {
        if (metrics)
          for (int r = 0; r < 3; ++r) out.face_node_S[3 * (k0 + k) + r] += ts.S[r];
        if (swept) out.swept_bvert[d.face_bv[k0 + k]] += ts.swept[k];
      }
    }
  } else {
    forEachBoundaryTriangle<L>(mesh, x, share);
  }
}

void checkVolumes(const Mesh& mesh, const std::vector<double>& x, const std::vector<double>& volume) {
  for (std::size_t i = 0; i < volume.size(); ++i)
    if (!(volume[i] > 0))
      throw MeshError(mesh.source + ": node " + std::to_string(mesh.node_tag[i]) + " at (" + std::to_string(x[3 * i]) +
                      ", " + std::to_string(x[3 * i + 1]) + ", " + std::to_string(x[3 * i + 2]) +
                      ") has non-positive dual volume " + std::to_string(volume[i]) + " (tangled cells)");
}

// Boundary-vertex area vectors: sums of their face-node shares.
void gatherBoundary(const DualMesh& d, const std::vector<double>& face_node_S, std::vector<double>& bv_S) {
  bv_S.assign(3 * static_cast<std::size_t>(d.n_bvert), 0.0);
  for (std::size_t k = 0; k < d.face_bv.size(); ++k)
    for (int r = 0; r < 3; ++r) bv_S[3 * d.face_bv[k] + r] += face_node_S[3 * k + r];
}

void checkSize(const std::vector<double>& x, int n, const char* what) {
  if (static_cast<int>(x.size()) != 3 * n)
    throw MeshError(std::string(what) + ": " + std::to_string(x.size()) + " coordinates for " + std::to_string(n) +
                    " nodes (need 3 per node)");
}

}  // namespace

void computeMetrics(const Mesh& mesh, const std::vector<double>& x, DualMesh& d) {
  checkSize(x, d.n_nodes, "computeMetrics");
  d.xyz = x;
  d.S.assign(3 * static_cast<std::size_t>(d.n_edges), 0.0);
  d.volume.assign(d.n_nodes, 0.0);
  d.face_node_S.assign(3 * mesh.face_nodes.size(), 0.0);
  PassOutput out;
  out.S = d.S.data();
  out.volume = d.volume.data();
  out.face_node_S = d.face_node_S.data();
  dualPass<1>(mesh, d, cellsOf(mesh, d), {x.data()}, out);
  checkVolumes(mesh, x, d.volume);
  gatherBoundary(d, d.face_node_S, d.bv_S);
}

CellTraversal localCellTraversal(const Mesh& mesh, const DualMesh& d) {
  const int nc = mesh.nCells();
  std::vector<int> first(nc), order(nc);
  for (int c = 0; c < nc; ++c)
    first[c] = *std::min_element(&mesh.cell_nodes[mesh.cell_ptr[c]], &mesh.cell_nodes[mesh.cell_ptr[c + 1]]);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return first[a] < first[b]; });
  CellTraversal t;
  t.type.reserve(nc);
  t.nodes.reserve(mesh.cell_nodes.size());
  t.edge.reserve(d.cell_edge.size());
  for (int c : order) {
    t.type.push_back(mesh.cell_type[c]);
    t.nodes.insert(t.nodes.end(), &mesh.cell_nodes[mesh.cell_ptr[c]], &mesh.cell_nodes[mesh.cell_ptr[c + 1]]);
    t.ptr.push_back(static_cast<int>(t.nodes.size()));
    t.edge.insert(t.edge.end(), &d.cell_edge[d.cell_edge_ptr[c]], &d.cell_edge[d.cell_edge_ptr[c + 1]]);
    t.edge_ptr.push_back(static_cast<int>(t.edge.size()));
  }
  return t;
}

void computeMovingMetrics(const Mesh& mesh, const DualMesh& d, const std::vector<double>& x0,
                          const std::vector<double>& x1, const CellTraversal& cells, MovingMetrics& m) {
  if (static_cast<int>(cells.type.size()) != mesh.nCells())
    throw MeshError("computeMovingMetrics: a cell traversal of " + std::to_string(cells.type.size()) + " cells for " +
                    std::to_string(mesh.nCells()));
  checkSize(x0, d.n_nodes, "computeMovingMetrics");
  checkSize(x1, d.n_nodes, "computeMovingMetrics");
  m.S.assign(3 * static_cast<std::size_t>(d.n_edges), 0.0);
  m.volume.assign(d.n_nodes, 0.0);
  m.face_node_S.assign(3 * mesh.face_nodes.size(), 0.0);
  m.swept_edge.assign(d.n_edges, 0.0);
  m.swept_bvert.assign(d.n_bvert, 0.0);
  PassOutput out;
  out.S = m.S.data();
  out.volume = m.volume.data();
  out.face_node_S = m.face_node_S.data();
  out.swept_edge = m.swept_edge.data();
  out.swept_bvert = m.swept_bvert.data();
  dualPass<2>(mesh, d, cellsOf(cells), {x0.data(), x1.data()}, out);
  checkVolumes(mesh, x1, m.volume);
  gatherBoundary(d, m.face_node_S, m.bv_S);
}

void computeSweptVolumes(const Mesh& mesh, const DualMesh& d, const std::vector<double>& x0,
                         const std::vector<double>& x1, std::vector<double>& swept_edge,
                         std::vector<double>& swept_bvert) {
  swept_edge.assign(d.n_edges, 0.0);
  swept_bvert.assign(d.n_bvert, 0.0);
  PassOutput out;
  out.swept_edge = swept_edge.data();
  out.swept_bvert = swept_bvert.data();
  dualPass<2>(mesh, d, cellsOf(mesh, d), {x0.data(), x1.data()}, out);
}

void computeFaceMoments(const Mesh& mesh, const DualMesh& d, const std::vector<double>& x, std::vector<double>& P_edge,
                        std::vector<double>& P_bvert) {
  checkSize(x, d.n_nodes, "computeFaceMoments");
  P_edge.assign(9 * static_cast<std::size_t>(d.n_edges), 0.0);
  P_bvert.assign(9 * static_cast<std::size_t>(d.n_bvert), 0.0);
  // (c - o) s^T of a triangle of area vector s and centroid c, added to P (row-major).
  auto add = [](double* P, const Vec3& o, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& s, double sign) {
    for (int i = 0; i < 3; ++i) {
      const double r = sign * ((a[i] + b[i] + c[i]) / 3 - o[i]);
      for (int j = 0; j < 3; ++j) P[3 * i + j] += r * s[j];
    }
  };
  forEachDualTriangle<1>(
      cellsOf(mesh, d), {x.data()},
      [&](int e, double sign, int p, int q, const Points<1>& m, const Points<1>& cf, const Points<1>& ce) {
        const Vec3 o{0.5 * (x[3 * p] + x[3 * q]), 0.5 * (x[3 * p + 1] + x[3 * q + 1]),
                     0.5 * (x[3 * p + 2] + x[3 * q + 2])};
        add(&P_edge[9 * static_cast<std::size_t>(e)], o, m[0], ce[0], cf[0], triangleAreaVector(m[0], ce[0], cf[0]),
            sign);
      });
  for (int f = 0; f < mesh.nSplitFaces(); ++f) {
    const double sign = mesh.split_node[f] < mesh.split_twin[f] ? 1.0 : -1.0;
    const Vec3 o = at(x, mesh.split_node[f]);  // the midpoint of an edge of no length
    splitFaceTriangles<1>(mesh, f, {x.data()}, [&](const Points<1>& a, const Points<1>& b, const Points<1>& c) {
      add(&P_edge[9 * static_cast<std::size_t>(d.split_edge[f])], o, a[0], b[0], c[0],
          triangleAreaVector(a[0], b[0], c[0]), sign);
    });
  }
  forEachBoundaryTriangle<1>(
      mesh, {x.data()},
      [&](int kp, int kq, const Points<1>& xp, const Points<1>& m, const Points<1>& xq, const Points<1>& cf) {
        add(&P_bvert[9 * static_cast<std::size_t>(d.face_bv[kp])], xp[0], xp[0], m[0], cf[0],
            triangleAreaVector(xp[0], m[0], cf[0]), 1.0);
        add(&P_bvert[9 * static_cast<std::size_t>(d.face_bv[kq])], xq[0], m[0], xq[0], cf[0],
            triangleAreaVector(m[0], xq[0], cf[0]), 1.0);
      });
}

std::vector<double> integrateOverDualCells(const Mesh& mesh, const DualMesh& d, int n_comp,
                                           const std::function<void(const Vec3& x, double* f)>& f) {
  const std::vector<double>& x = d.xyz;
  std::vector<double> out(static_cast<std::size_t>(n_comp) * d.n_nodes, 0.0), val(n_comp);
  // 4-point rule on a tetrahedron (degree 2): barycentric (a, b, b, b) and permutations.
  constexpr double qa = 0.5854101966249685, qb = 0.1381966011250105;
  // Tetrahedron (apex, m, c_face, c_cell) of signed volume sign (t - apex).s / 3, as the dual
  // volumes of computeMetrics, added to node i.
  auto add = [&](int i, const Vec3& apex, const Vec3& m, const Vec3& cf, const Vec3& ce, const Vec3& s, double sign) {
    const Vec3 tc{(m[0] + cf[0] + ce[0]) / 3, (m[1] + cf[1] + ce[1]) / 3, (m[2] + cf[2] + ce[2]) / 3};
    const double vol = sign * ((tc[0] - apex[0]) * s[0] + (tc[1] - apex[1]) * s[1] + (tc[2] - apex[2]) * s[2]) / 3;
    const Vec3* v[4] = {&apex, &m, &cf, &ce};
    for (int g = 0; g < 4; ++g) {
      Vec3 xg{0, 0, 0};
      for (int k = 0; k < 4; ++k)
        for (int r = 0; r < 3; ++r) xg[r] += (k == g ? qa : qb) * (*v[k])[r];
      f(xg, val.data());
      for (int c = 0; c < n_comp; ++c) out[static_cast<std::size_t>(n_comp) * i + c] += 0.25 * vol * val[c];
    }
  };
  forEachDualTriangle<1>(cellsOf(mesh, d), {x.data()},
                         [&](int, double, int p, int q, const Points<1>& m, const Points<1>& cf, const Points<1>& ce) {
                           const Vec3 s = triangleAreaVector(m[0], ce[0], cf[0]);
                           add(p, at(x, p), m[0], cf[0], ce[0], s, 1.0);
                           add(q, at(x, q), m[0], cf[0], ce[0], s, -1.0);
                         });
  return out;
}

}  // namespace flexflight::aero
