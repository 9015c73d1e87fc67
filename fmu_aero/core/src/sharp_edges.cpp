// Sharp-edge node splitting (see sharp_edges.hpp).
#include "flexflight/aero/sharp_edges.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <tuple>
#include <unordered_map>

#include "flexflight/aero/dual_mesh.hpp"
#include "flexflight/aero/topology.hpp"

namespace flexflight::aero {
namespace {

// Compressed lists of the cells (or faces) at each node.
struct NodeLists {
  std::vector<int> ptr, item;
  const int* begin(int i) const { return item.data() + ptr[i]; }
  const int* end(int i) const { return item.data() + ptr[i + 1]; }
};
NodeLists invert(int n_nodes, const std::vector<int>& ptr, const std::vector<int>& nodes) {
  NodeLists l;
  l.ptr.assign(n_nodes + 1, 0);
  const int n_items = static_cast<int>(ptr.size()) - 1;
  for (int c = 0; c < n_items; ++c)
    for (int k = ptr[c]; k < ptr[c + 1]; ++k) ++l.ptr[nodes[k] + 1];
  std::partial_sum(l.ptr.begin(), l.ptr.end(), l.ptr.begin());
  l.item.resize(l.ptr[n_nodes]);
  std::vector<int> fill(l.ptr.begin(), l.ptr.end() - 1);
  for (int c = 0; c < n_items; ++c)
    for (int k = ptr[c]; k < ptr[c + 1]; ++k) l.item[fill[nodes[k]]++] = c;
  return l;
}

// Area vector of a boundary face (fan of triangles from its first node).
Vec3 faceArea(const Mesh& m, int b) {
  const int k0 = m.face_ptr[b], fs = m.face_ptr[b + 1] - k0;
  Vec3 s{0, 0, 0};
  for (int k = 1; k + 1 < fs; ++k) {
    const Vec3 t = triangleAreaVector(m.x[m.face_nodes[k0]], m.x[m.face_nodes[k0 + k]], m.x[m.face_nodes[k0 + k + 1]]);
    for (int r = 0; r < 3; ++r) s[r] += t[r];
  }
  return s;
}

double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 unit(const Vec3& a) {
  const double l = std::sqrt(dot(a, a));
  return l > 0 ? Vec3{a[0] / l, a[1] / l, a[2] / l} : a;
}

// The neighbours of node i along face b's edges (the previous and the next node).
void faceNeighbours(const Mesh& m, int b, int i, int& prev, int& next) {
  const int k0 = m.face_ptr[b], fs = m.face_ptr[b + 1] - k0;
  for (int k = 0; k < fs; ++k)
    if (m.face_nodes[k0 + k] == i) {
      prev = m.face_nodes[k0 + (k + fs - 1) % fs];
      next = m.face_nodes[k0 + (k + 1) % fs];
      return;
    }
  prev = next = -1;
}

int findRoot(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

// One split node's decision: its cells' groups (by position in the node's cell list).
struct Decision {
  int node = 0, n_groups = 0;
  std::vector<int> cells, group;
};

}  // namespace

SharpEdgeSplit splitSharpEdges(Mesh& m, const std::vector<std::string>& wall_markers, double angle) {
  SharpEdgeSplit out;
  if (!(angle > 0)) return out;
  if (!m.node_parent.empty()) throw MeshError(m.source + ": splitSharpEdges: the mesh's sharp edges are split already");
  std::vector<char> is_wall(m.marker_names.size(), 0);
  for (const std::string& name : wall_markers) is_wall[m.marker(name)] = 1;
  const int n = m.nNodes();
  const NodeLists node_cells = invert(n, m.cell_ptr, m.cell_nodes);
  const NodeLists node_faces = invert(n, m.face_ptr, m.face_nodes);
  std::vector<Vec3> face_S(m.nFaces());
  for (int b = 0; b < m.nFaces(); ++b)
    if (is_wall[m.face_marker[b]]) face_S[b] = faceArea(m, b);
  const double cos_max = std::cos(angle);

  std::vector<Decision> decisions;
  auto refuse = [&](int i, const std::string& why) {
    if (out.refused++ == 0)
      out.why_refused = m.source + ": node " + std::to_string(m.node_tag[i]) + " at (" + std::to_string(m.x[i][0]) +
                        ", " + std::to_string(m.x[i][1]) + ", " + std::to_string(m.x[i][2]) + ") left whole: " + why;
  };
  for (int i = 0; i < n; ++i) {
    std::vector<int> wf;  // the wall faces at i
    for (const int* b = node_faces.begin(i); b != node_faces.end(i); ++b)
      if (is_wall[m.face_marker[*b]]) wf.push_back(*b);
    if (wf.size() < 2) continue;
    // Smooth groups: faces sharing an edge through i with normals within the angle.
    const int nw = static_cast<int>(wf.size());
    std::vector<int> root(nw);
    std::iota(root.begin(), root.end(), 0);
    for (int a = 0; a < nw; ++a) {
      int pa, na;
      faceNeighbours(m, wf[a], i, pa, na);
      for (int c = a + 1; c < nw; ++c) {
        int pc, nc;
        faceNeighbours(m, wf[c], i, pc, nc);
        const bool adjacent = pa == pc || pa == nc || na == pc || na == nc;
        if (adjacent && dot(unit(face_S[wf[a]]), unit(face_S[wf[c]])) >= cos_max)
          root[findRoot(root, a)] = findRoot(root, c);
      }
    }
    std::vector<int> group_of_face(nw, -1), group_root;
    for (int a = 0; a < nw; ++a) {
      const int r = findRoot(root, a);
      auto it = std::find(group_root.begin(), group_root.end(), r);
      group_of_face[a] = static_cast<int>(it - group_root.begin());
      if (it == group_root.end()) group_root.push_back(r);
    }
    const int ng = static_cast<int>(group_root.size());
    if (ng < 2) continue;
    bool one_marker = true;
    for (int a = 1; a < nw; ++a) one_marker = one_marker && m.face_marker[wf[a]] == m.face_marker[wf[0]];
    if (!one_marker) {
      refuse(i, "its sharp wall faces belong to more than one marker");
      continue;
    }
    // Mean normal of each group, pointing into the fluid.
    std::vector<Vec3> N(ng, Vec3{0, 0, 0});
    for (int a = 0; a < nw; ++a)
      for (int r = 0; r < 3; ++r) N[group_of_face[a]][r] -= face_S[wf[a]][r];
    for (Vec3& v : N) v = unit(v);
    std::unordered_map<FaceKey, int, FaceKeyHash> wall_group;
    for (int a = 0; a < nw; ++a) {
      const int b = wf[a];
      wall_group[faceKey(&m.face_nodes[m.face_ptr[b]], m.face_ptr[b + 1] - m.face_ptr[b])] = group_of_face[a];
    }
    // Tangent of each group pointing away from the node (mean face-centroid direction minus its normal part).
    std::vector<Vec3> T(ng, Vec3{0, 0, 0});
    for (int a = 0; a < nw; ++a) {
      const int b = wf[a], k0 = m.face_ptr[b], fs = m.face_ptr[b + 1] - k0;
      for (int v = 0; v < fs; ++v)
        for (int r = 0; r < 3; ++r) T[group_of_face[a]][r] += (m.x[m.face_nodes[k0 + v]][r] - m.x[i][r]) / fs;
    }
    for (int g = 0; g < ng; ++g) {
      const double dn = dot(T[g], N[g]);
      for (int r = 0; r < 3; ++r) T[g][r] -= dn * N[g][r];
      T[g] = unit(T[g]);
    }
    bool free_group = true;
    for (int g = 0; g < ng; ++g)
      for (int h = g + 1; h < ng; ++h) free_group = free_group && dot(T[g], T[h]) > -0.5;
    Decision dec;
    dec.node = i;
    dec.n_groups = ng + (free_group ? 1 : 0);
    dec.cells.assign(node_cells.begin(i), node_cells.end(i));
    dec.group.assign(dec.cells.size(), -1);
    std::vector<char> forced(dec.cells.size(), 0), behind(dec.cells.size(), free_group ? 1 : 0);
    std::vector<Vec3> dir(dec.cells.size());
    bool ok = true;
    // The cells' faces at i: the groups forced by wall faces, and the face graph around i.
    std::unordered_map<FaceKey, std::vector<int>, FaceKeyHash> at_i;  // face -> positions in dec.cells
    for (std::size_t k = 0; k < dec.cells.size() && ok; ++k) {
      const int c = dec.cells[k];
      const CellTopology& t = topology(m.cell_type[c]);
      const int* cn = &m.cell_nodes[m.cell_ptr[c]];
      Vec3 centroid{0, 0, 0};
      for (int v = 0; v < t.n_nodes; ++v)
        for (int r = 0; r < 3; ++r) centroid[r] += m.x[cn[v]][r] / t.n_nodes;
      for (int f = 0; f < t.n_faces && ok; ++f) {
        int fn[4];
        bool has_i = false;
        for (int v = 0; v < t.face_size[f]; ++v) {
          fn[v] = cn[t.face[f][v]];
          has_i = has_i || fn[v] == i;
        }
        if (!has_i) continue;
        const FaceKey key = faceKey(fn, t.face_size[f]);
        at_i[key].push_back(static_cast<int>(k));
        auto w = wall_group.find(key);
        if (w == wall_group.end()) continue;
        if (dec.group[k] >= 0 && dec.group[k] != w->second) {
          refuse(i, "cell " + std::to_string(m.cell_tag[c]) + " has wall faces on both sides of the edge");
          ok = false;
        }
        dec.group[k] = w->second;
        forced[k] = 1;
      }
      if (!ok) continue;
      dir[k] = unit(Vec3{centroid[0] - m.x[i][0], centroid[1] - m.x[i][1], centroid[2] - m.x[i][2]});
      for (int g = 0; g < ng; ++g) behind[k] = behind[k] && dot(dir[k], T[g]) < 0;
    }
    if (!ok) continue;
    // The other cells by a priority flood from the wall cells through the faces at i, each taking
    // the group that its centroid faces most (dot of its direction with the group's normal), so
    // that every group is connected and the groups meet near the bisector. Behind a knife edge
    // (the group tangents within 120 degrees: the fluid wraps more than 240 degrees round it) the
    // cells behind every face form a group of their own, without wall, grown from the one most
    // behind: the nodes of the leading and trailing edges then stand for their faces only.
    const int nc = static_cast<int>(dec.cells.size());
    std::vector<std::vector<int>> nbr(nc);
    for (const auto& [key, cells] : at_i)
      if (cells.size() == 2) {
        nbr[cells[0]].push_back(cells[1]);
        nbr[cells[1]].push_back(cells[0]);
      }
    // How far a cell lies behind every face: min_g -dir.T_g (positive only behind all).
    auto depth = [&](int k) {
      double v = 1;
      for (int g = 0; g < ng; ++g) v = std::min(v, -dot(dir[k], T[g]));
      return v;
    };
    auto score = [&](int k, int g) { return g < ng ? dot(dir[k], N[g]) : depth(k); };
    std::priority_queue<std::tuple<double, int, int>> queue;  // (score, cell, group)
    auto offer = [&](int k) {
      for (int j : nbr[k])
        if (dec.group[j] < 0 && (dec.group[k] < ng || behind[j]))
          queue.emplace(score(j, dec.group[k]), j, dec.group[k]);
    };
    if (free_group) {
      int seed = -1;
      for (int k = 0; k < nc; ++k)
        if (behind[k] && !forced[k] && (seed < 0 || depth(k) > depth(seed))) seed = k;
      if (seed >= 0)
        dec.group[seed] = ng;
      else
        dec.n_groups = ng;
    } else {
      dec.n_groups = ng;
    }
    for (int k = 0; k < nc; ++k)
      if (dec.group[k] >= 0) offer(k);
    while (!queue.empty()) {
      const auto [sc, k, g] = queue.top();
      queue.pop();
      if (dec.group[k] >= 0) continue;
      dec.group[k] = g;
      offer(k);
    }
    // Every cell reached, and each group connected (two wall parts of one group may be cut apart).
    std::vector<int> croot(nc), main(dec.n_groups, -1);
    std::iota(croot.begin(), croot.end(), 0);
    for (int k = 0; k < nc; ++k)
      for (int j : nbr[k])
        if (dec.group[k] == dec.group[j]) croot[findRoot(croot, k)] = findRoot(croot, j);
    for (int k = 0; k < nc && ok; ++k) {
      const int g = dec.group[k];
      if (g < 0) {
        refuse(i, "cell " + std::to_string(m.cell_tag[dec.cells[k]]) + " is not reached through the cells at the node");
        ok = false;
      } else if (main[g] < 0) {
        main[g] = findRoot(croot, k);
      } else if (main[g] != findRoot(croot, k)) {
        refuse(i, "the wall faces of one side are not connected through the cells at the node");
        ok = false;
      }
    }
    if (ok) decisions.push_back(std::move(dec));
  }

  // Copies: group 0 keeps the node, group g > 0 gets a new one. Cells, boundary faces and the
  // split faces are rewritten from the decisions made on the unsplit mesh.
  m.node_parent.resize(n);
  std::iota(m.node_parent.begin(), m.node_parent.end(), 0);
  struct Rewrite {
    int pos, node;
  };
  std::vector<Rewrite> cell_rw, face_rw;
  struct SplitFace {
    int cell, face, node, twin;  // the face of `cell` (cell-local index) between copies node and twin
  };
  std::vector<SplitFace> split;
  for (const Decision& dec : decisions) {
    const int i = dec.node;
    std::vector<int> copy(dec.n_groups, i);
    const Vec3 xi = m.x[i];
    const std::int64_t tag = m.node_tag[i];
    for (int g = 1; g < dec.n_groups; ++g) {
      copy[g] = m.nNodes();
      m.x.push_back(xi);
      m.node_tag.push_back(tag);
      m.node_parent.push_back(i);
    }
    ++out.nodes;
    out.copies += dec.n_groups - 1;
    std::unordered_map<FaceKey, std::pair<int, int>, FaceKeyHash> seen;  // face -> (cell position, local face)
    std::unordered_map<FaceKey, int, FaceKeyHash> owner;                 // face -> cell position
    for (std::size_t k = 0; k < dec.cells.size(); ++k) {
      const int c = dec.cells[k];
      const CellTopology& t = topology(m.cell_type[c]);
      const int p0 = m.cell_ptr[c];
      for (int v = 0; v < t.n_nodes; ++v)
        if (m.cell_nodes[p0 + v] == i && dec.group[k] > 0) cell_rw.push_back({p0 + v, copy[dec.group[k]]});
      for (int f = 0; f < t.n_faces; ++f) {
        int fn[4];
        bool has_i = false;
        for (int v = 0; v < t.face_size[f]; ++v) {
          fn[v] = m.cell_nodes[p0 + t.face[f][v]];
          has_i = has_i || fn[v] == i;
        }
        if (!has_i) continue;
        const FaceKey key = faceKey(fn, t.face_size[f]);
        owner[key] = static_cast<int>(k);
        auto [it, fresh] = seen.try_emplace(key, static_cast<int>(k), f);
        if (fresh) continue;
        const int k1 = it->second.first;
        if (dec.group[k1] != dec.group[k])
          split.push_back({dec.cells[k1], it->second.second, copy[dec.group[k1]], copy[dec.group[k]]});
      }
    }
    for (const int* b = node_faces.begin(i); b != node_faces.end(i); ++b) {
      const int k0 = m.face_ptr[*b], fs = m.face_ptr[*b + 1] - k0;
      auto o = owner.find(faceKey(&m.face_nodes[k0], fs));
      if (o == owner.end()) continue;  // checkMesh guarantees an owner; a hand-made mesh may lack one
      const int g = dec.group[o->second];
      for (int v = 0; v < fs; ++v)
        if (m.face_nodes[k0 + v] == i && g > 0) face_rw.push_back({k0 + v, copy[g]});
    }
  }
  for (const Rewrite& r : cell_rw) m.cell_nodes[r.pos] = r.node;
  for (const Rewrite& r : face_rw) m.face_nodes[r.pos] = r.node;
  for (const SplitFace& s : split) {
    const CellTopology& t = topology(m.cell_type[s.cell]);
    const int p0 = m.cell_ptr[s.cell];
    for (int v = 0; v < t.face_size[s.face]; ++v) m.split_nodes.push_back(m.cell_nodes[p0 + t.face[s.face][v]]);
    m.split_ptr.push_back(static_cast<int>(m.split_nodes.size()));
    m.split_node.push_back(s.node);
    m.split_twin.push_back(s.twin);
  }
  out.faces = m.nSplitFaces();
  if (out.nodes == 0) m.node_parent.clear();
  return out;
}

}  // namespace flexflight::aero
