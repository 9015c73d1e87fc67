// Median-dual construction: edges, orderings, colouring and metrics.
#include "flexflight/aero/dual_mesh.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "flexflight/aero/tet_metrics.hpp"
#include "flexflight/aero/topology.hpp"

namespace flexflight::aero {
namespace {

// Sorted neighbour lists of every node, from the mesh's edge list and the edges between the
// copies of split nodes.
std::vector<std::vector<int>> nodeGraph(const Mesh& m) {
  std::vector<int> ei, ej;
  meshEdges(m, ei, ej);
  std::vector<std::vector<int>> g(m.nNodes());
  for (std::size_t e = 0; e < ei.size(); ++e) {  // (i, j) sorted: every list comes out sorted
    g[ei[e]].push_back(ej[e]);
    g[ej[e]].push_back(ei[e]);
  }
  if (m.nSplitFaces() > 0) {
    for (int f = 0; f < m.nSplitFaces(); ++f) {
      g[m.split_node[f]].push_back(m.split_twin[f]);
      g[m.split_twin[f]].push_back(m.split_node[f]);
    }
    for (auto& l : g) {
      std::sort(l.begin(), l.end());
      l.erase(std::unique(l.begin(), l.end()), l.end());
    }
  }
  return g;
}

// Reverse Cuthill-McKee order (order[k] = old node), component by component; front[v] is
// the BFS depth counted in the reversed direction (fronts ascend along the order).
std::vector<int> rcm(const std::vector<std::vector<int>>& g, std::vector<int>& front) {
  const int n = static_cast<int>(g.size());
  std::vector<int> order;
  order.reserve(n);
  std::vector<char> seen(n, 0);
  std::vector<int> depth(n, 0);
  auto bfs = [&](int start, std::vector<int>& out) {
    out.clear();
    std::vector<char> mark(n, 0);
    out.push_back(start);
    mark[start] = 1;
    depth[start] = 0;
    for (std::size_t h = 0; h < out.size(); ++h) {
      std::vector<int> nb;
      for (int j : g[out[h]])
        if (!mark[j] && !seen[j]) nb.push_back(j);
      std::sort(nb.begin(), nb.end(),
                [&](int a, int b) { return g[a].size() != g[b].size() ? g[a].size() < g[b].size() : a < b; });
      for (int j : nb) {
        mark[j] = 1;
        depth[j] = depth[out[h]] + 1;
        out.push_back(j);
      }
    }
  };
  std::vector<int> comp;
  int offset = 0;
  front.assign(n, 0);
  for (int s = 0; s < n; ++s) {
    if (seen[s]) continue;
    // Pseudo-peripheral start: the last node reached by a BFS from s.
    bfs(s, comp);
    const int start = comp.back();
    bfs(start, comp);
    const int dmax = depth[comp.back()];
    for (int v : comp) {
      seen[v] = 1;
      front[v] = offset + depth[v];
    }
    offset += dmax + 1;
    order.insert(order.end(), comp.begin(), comp.end());
  }
  std::reverse(order.begin(), order.end());
  for (int& f : front) f = offset - 1 - f;
  return order;
}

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

}  // namespace

DualMesh buildDualMesh(Mesh& mesh, const DualOptions& opt) {
  const int n = mesh.nNodes();
  DualMesh d;
  d.n_nodes = n;
  d.level_ptr.push_back(0);
  if (opt.renumber) {
    const auto g0 = nodeGraph(mesh);
    std::vector<int> front;
    const std::vector<int> order = rcm(g0, front);
    std::vector<int> rank(n);
    for (int k = 0; k < n; ++k) rank[order[k]] = k;
    // Sweep level of each node; nodes of one level are never neighbours.
    std::vector<long long> level(n, 0);
    if (opt.sweep == SweepOrdering::FrontColouring) {
      // Greedy colouring inside each RCM front: level = (front, colour).
      std::vector<int> colour(n, -1);
      for (int k = 0; k < n; ++k) {
        const int i = order[k];
        std::uint64_t used = 0;
        for (int j : g0[i])
          if (front[j] == front[i] && colour[j] >= 0 && colour[j] < 64) used |= 1ull << colour[j];
        colour[i] = used == ~0ull ? 64 : __builtin_ctzll(~used);
        if (colour[i] >= 64)  // pathological: fall back to one more level per extra colour
          for (int j : g0[i])
            if (front[j] == front[i]) colour[i] = std::max(colour[i], colour[j] + 1);
        level[i] = static_cast<long long>(front[i]) * 1024 + colour[i];
      }
    } else {
      // Longest chain of lower neighbours in RCM order (Sharov & Nakahashi's wavefronts).
      for (int k = 0; k < n; ++k) {
        const int i = order[k];
        long long l = 0;
        for (int j : g0[i])
          if (rank[j] < k) l = std::max(l, level[j] + 1);
        level[i] = l;
      }
    }
    std::vector<int> by_level(order);
    std::stable_sort(by_level.begin(), by_level.end(), [&](int a, int b) { return level[a] < level[b]; });
    std::vector<int> new_of_old(n);
    for (int k = 0; k < n; ++k) new_of_old[by_level[k]] = k;
    mesh.renumberNodes(new_of_old);
    for (int k = 1; k < n; ++k)
      if (level[by_level[k]] != level[by_level[k - 1]]) d.level_ptr.push_back(k);
  } else {
    for (int i = 1; i < n; ++i) d.level_ptr.push_back(i);  // sequential sweep
  }
  d.level_ptr.push_back(n);
  auto g = nodeGraph(mesh);

  // Edges sorted by (i, j), grouped, groups coloured greedily.
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < n; ++i)
    for (int j : g[i])
      if (j > i) edges.emplace_back(i, j);
  const int ne = static_cast<int>(edges.size());
  const int gs = std::max(1, opt.edge_group_size);
  const int n_groups = (ne + gs - 1) / gs;
  std::vector<int> group_colour(n_groups);
  int n_colours = 0;
  {
    int words = 2;
    for (;;) {
      std::vector<std::uint64_t> used(static_cast<std::size_t>(n) * words, 0);
      bool ok = true;
      n_colours = 0;
      for (int gi = 0; gi < n_groups && ok; ++gi) {
        std::vector<std::uint64_t> mask(words, 0);
        const int e0 = gi * gs, e1 = std::min(ne, e0 + gs);
        for (int e = e0; e < e1; ++e)
          for (int v : {edges[e].first, edges[e].second})
            for (int w = 0; w < words; ++w) mask[w] |= used[static_cast<std::size_t>(v) * words + w];
        int c = -1;
        for (int w = 0; w < words && c < 0; ++w)
          if (~mask[w]) c = 64 * w + __builtin_ctzll(~mask[w]);
        if (c < 0) {
          ok = false;
          break;
        }
        group_colour[gi] = c;
        n_colours = std::max(n_colours, c + 1);
        for (int e = e0; e < e1; ++e)
          for (int v : {edges[e].first, edges[e].second})
            used[static_cast<std::size_t>(v) * words + c / 64] |= 1ull << (c % 64);
      }
      if (ok) break;
      words *= 2;
    }
  }
  d.n_edges = ne;
  d.edge_i.reserve(ne);
  d.edge_j.reserve(ne);
  d.group_ptr.push_back(0);
  d.colour_ptr.push_back(0);
  for (int c = 0; c < n_colours; ++c) {
    for (int gi = 0; gi < n_groups; ++gi) {
      if (group_colour[gi] != c) continue;
      const int e0 = gi * gs, e1 = std::min(ne, e0 + gs);
      for (int e = e0; e < e1; ++e) {
        d.edge_i.push_back(edges[e].first);
        d.edge_j.push_back(edges[e].second);
      }
      d.group_ptr.push_back(static_cast<int>(d.edge_i.size()));
    }
    d.colour_ptr.push_back(static_cast<int>(d.group_ptr.size()) - 1);
  }

  // Adjacency with edge indices.
  std::unordered_map<std::uint64_t, int> edge_of;
  edge_of.reserve(ne * 2);
  auto key = [](int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
  };
  for (int e = 0; e < ne; ++e) edge_of[key(d.edge_i[e], d.edge_j[e])] = e;
  d.adj_ptr.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) d.adj_ptr[i + 1] = d.adj_ptr[i] + static_cast<int>(g[i].size());
  d.adj_node.resize(d.adj_ptr[n]);
  d.adj_edge.resize(d.adj_ptr[n]);
  for (int i = 0; i < n; ++i)
    for (std::size_t k = 0; k < g[i].size(); ++k) {
      d.adj_node[d.adj_ptr[i] + k] = g[i][k];
      d.adj_edge[d.adj_ptr[i] + k] = edge_of[key(i, g[i][k])];
    }
  d.cell_edge_ptr.assign(mesh.nCells() + 1, 0);
  for (int c = 0; c < mesh.nCells(); ++c) {
    const CellTopology& t = topology(mesh.cell_type[c]);
    const int* cn = &mesh.cell_nodes[mesh.cell_ptr[c]];
    for (int e = 0; e < t.n_edges; ++e) d.cell_edge.push_back(edge_of[key(cn[t.edge[e][0]], cn[t.edge[e][1]])]);
    d.cell_edge_ptr[c + 1] = static_cast<int>(d.cell_edge.size());
  }
  d.split_edge.resize(mesh.nSplitFaces());
  for (int f = 0; f < mesh.nSplitFaces(); ++f) d.split_edge[f] = edge_of[key(mesh.split_node[f], mesh.split_twin[f])];

  // Boundary vertices, one per (node, marker), sorted by node.
  std::vector<std::pair<int, int>> bv;
  for (int b = 0; b < mesh.nFaces(); ++b)
    for (int k = mesh.face_ptr[b]; k < mesh.face_ptr[b + 1]; ++k)
      bv.emplace_back(mesh.face_nodes[k], mesh.face_marker[b]);
  std::sort(bv.begin(), bv.end());
  bv.erase(std::unique(bv.begin(), bv.end()), bv.end());
  d.n_bvert = static_cast<int>(bv.size());
  for (const auto& [node, marker] : bv) {
    d.bv_node.push_back(node);
    d.bv_marker.push_back(marker);
  }
  d.bv_group_ptr.push_back(0);
  for (int k = 1; k < d.n_bvert; ++k)
    if (d.bv_node[k] != d.bv_node[k - 1]) d.bv_group_ptr.push_back(k);
  d.bv_group_ptr.push_back(d.n_bvert);
  d.face_bv.resize(mesh.face_nodes.size());
  for (int b = 0; b < mesh.nFaces(); ++b)
    for (int k = mesh.face_ptr[b]; k < mesh.face_ptr[b + 1]; ++k)
      d.face_bv[k] = static_cast<int>(
          std::lower_bound(bv.begin(), bv.end(), std::make_pair(mesh.face_nodes[k], mesh.face_marker[b])) - bv.begin());

  d.vg_n.assign(ne, 0.0);
  d.bv_vg_n.assign(d.n_bvert, 0.0);
  std::vector<double> x(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) x[3 * i + k] = mesh.x[i][k];
  computeMetrics(mesh, x, d);
  return d;
}

namespace {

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
