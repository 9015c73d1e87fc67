// Median-dual construction: edges, orderings, colouring (the metrics: dual_metrics.cpp).
#include "flexflight/aero/dual_mesh.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <unordered_map>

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

}  // namespace flexflight::aero
