// Load-time topology and geometry checks; boundary faces are re-oriented outward here.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "flexflight/aero/mesh.hpp"
#include "flexflight/aero/topology.hpp"

namespace flexflight::aero {
namespace {

Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

std::string tagList(const Mesh& m, const int* nodes, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? " " : "") + std::to_string(m.node_tag[nodes[i]]);
  return s;
}

}  // namespace

// Sub-tetrahedra (cell centroid, face centroid, face edge) volumes; returns the smallest.
double cellVolumes(const Mesh& m, const std::vector<Vec3>& x, int c, double& total) {
  const CellTopology& t = topology(m.cell_type[c]);
  const int* cn = &m.cell_nodes[m.cell_ptr[c]];
  Vec3 ce{0, 0, 0};
  for (int k = 0; k < t.n_nodes; ++k)
    for (int d = 0; d < 3; ++d) ce[d] += x[cn[k]][d] / t.n_nodes;
  total = 0;
  double smallest = 1e300;
  for (int f = 0; f < t.n_faces; ++f) {
    const int fs = t.face_size[f];
    Vec3 cf{0, 0, 0};
    for (int k = 0; k < fs; ++k)
      for (int d = 0; d < 3; ++d) cf[d] += x[cn[t.face[f][k]]][d] / fs;
    for (int k = 0; k < fs; ++k) {
      const Vec3& p = x[cn[t.face[f][k]]];
      const Vec3& q = x[cn[t.face[f][(k + 1) % fs]]];
      const double v = dot(cross(sub(p, cf), sub(q, cf)), sub(cf, ce)) / 6.0;
      total += v;
      smallest = std::min(smallest, v);
    }
  }
  return smallest;
}

double cellVolume(const Mesh& mesh, int c) {
  double v = 0;
  cellVolumes(mesh, mesh.x, c, v);
  return v;
}

int Mesh::marker(const std::string& name) const {
  for (std::size_t i = 0; i < marker_names.size(); ++i)
    if (marker_names[i] == name) return static_cast<int>(i);
  std::string known;
  for (const auto& n : marker_names) known += " '" + n + "'";
  throw MeshError(source + ": no boundary marker '" + name + "'; the mesh has:" + known);
}

void Mesh::renumberNodes(const std::vector<int>& new_of_old) {
  std::vector<Vec3> nx(x.size());
  std::vector<std::int64_t> nt(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    nx[new_of_old[i]] = x[i];
    nt[new_of_old[i]] = node_tag[i];
  }
  x = std::move(nx);
  node_tag = std::move(nt);
  for (int& v : cell_nodes) v = new_of_old[v];
  for (int& v : face_nodes) v = new_of_old[v];
  for (int& v : split_nodes) v = new_of_old[v];
  for (int& v : split_node) v = new_of_old[v];
  for (int& v : split_twin) v = new_of_old[v];
  if (!node_parent.empty()) {
    std::vector<int> np(node_parent.size());
    for (std::size_t i = 0; i < node_parent.size(); ++i) np[new_of_old[i]] = new_of_old[node_parent[i]];
    node_parent = std::move(np);
  }
}

void checkMesh(Mesh& m) {
  const std::string& src = m.source;
  const int n = m.nNodes();
  if (n == 0 || m.nCells() == 0) throw MeshError(src + ": mesh has no nodes or no cells");

  // Every node belongs to a cell (otherwise it has no control volume).
  std::vector<char> used(n, 0);
  for (int v : m.cell_nodes) used[v] = 1;
  for (int i = 0; i < n; ++i)
    if (!used[i])
      throw MeshError(src + ": node " + std::to_string(m.node_tag[i]) +
                      " belongs to no volume element (remove it or mesh its region)");

  // Duplicate nodes: coincident positions within 1e-10 of the bounding-box diagonal.
  Vec3 lo = m.x[0], hi = m.x[0];
  for (const Vec3& p : m.x)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  const Vec3 diag = sub(hi, lo);
  const double tol = 1e-10 * std::sqrt(dot(diag, diag));
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return m.x[a][0] < m.x[b][0]; });
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n && m.x[order[b]][0] - m.x[order[a]][0] <= tol; ++b) {
      const Vec3 d = sub(m.x[order[a]], m.x[order[b]]);
      if (std::sqrt(dot(d, d)) <= tol)
        throw MeshError(src + ": duplicate nodes " + std::to_string(m.node_tag[order[a]]) + " and " +
                        std::to_string(m.node_tag[order[b]]) + " at the same position (" +
                        std::to_string(m.x[order[a]][0]) + ", " + std::to_string(m.x[order[a]][1]) + ", " +
                        std::to_string(m.x[order[a]][2]) + "); merge them (Coherence; in the .geo file)");
    }

  // Cell volumes and twist.
  for (int c = 0; c < m.nCells(); ++c) {
    double vol = 0;
    const double smallest = cellVolumes(m, m.x, c, vol);
    const int* cn = &m.cell_nodes[m.cell_ptr[c]];
    const int nn = m.cell_ptr[c + 1] - m.cell_ptr[c];
    if (vol <= 0)
      throw MeshError(src + ": " + cellTypeName(m.cell_type[c]) + " element " + std::to_string(m.cell_tag[c]) +
                      " (nodes " + tagList(m, cn, nn) + ") has negative volume " + std::to_string(vol) +
                      ": inverted node ordering or tangled mesh");
    if (smallest <= 0)
      throw MeshError(src + ": " + cellTypeName(m.cell_type[c]) + " element " + std::to_string(m.cell_tag[c]) +
                      " (nodes " + tagList(m, cn, nn) +
                      ") is wrongly oriented or twisted: a face folds over the cell centre");
  }

  // Cell faces: interior faces appear twice, boundary faces once.
  struct Owner {
    int cell, face, count;
  };
  std::unordered_map<FaceKey, Owner, FaceKeyHash> faces;
  faces.reserve(static_cast<std::size_t>(m.nCells()) * 3);
  for (int c = 0; c < m.nCells(); ++c) {
    const CellTopology& t = topology(m.cell_type[c]);
    const int* cn = &m.cell_nodes[m.cell_ptr[c]];
    for (int f = 0; f < t.n_faces; ++f) {
      int fn[4];
      for (int k = 0; k < t.face_size[f]; ++k) fn[k] = cn[t.face[f][k]];
      auto [it, fresh] = faces.try_emplace(faceKey(fn, t.face_size[f]), Owner{c, f, 0});
      if (++it->second.count > 2)
        throw MeshError(src + ": face (nodes " + tagList(m, fn, t.face_size[f]) +
                        ") is shared by more than two cells, e.g. element " + std::to_string(m.cell_tag[c]) +
                        ": overlapping volumes");
    }
  }
  std::vector<char> covered_marker(m.marker_names.size(), 0);
  std::unordered_map<FaceKey, int, FaceKeyHash> marked;
  for (int b = 0; b < m.nFaces(); ++b) {
    int* fn = &m.face_nodes[m.face_ptr[b]];
    const int fs = m.face_ptr[b + 1] - m.face_ptr[b];
    const FaceKey key = faceKey(fn, fs);
    const std::string where = "surface element " + std::to_string(m.face_tag[b]) + " (marker '" +
                              m.marker_names[m.face_marker[b]] + "', nodes " + tagList(m, fn, fs) + ")";
    const auto it = faces.find(key);
    if (it == faces.end())
      throw MeshError(src + ": " + where + " is not a face of any volume element (non-conforming surface mesh)");
    if (it->second.count != 1)
      throw MeshError(src + ": " + where + " is an interior face; boundary markers must lie on the boundary");
    if (!marked.emplace(key, b).second)
      throw MeshError(src + ": " + where + " is marked twice (face in two physical surfaces)");
    // Orientation from the owning cell: outward of the fluid.
    const Owner& o = it->second;
    const CellTopology& t = topology(m.cell_type[o.cell]);
    const int* cn = &m.cell_nodes[m.cell_ptr[o.cell]];
    for (int k = 0; k < fs; ++k) fn[k] = cn[t.face[o.face][k]];
    covered_marker[m.face_marker[b]] = 1;
  }
  for (const auto& [key, o] : faces) {
    if (o.count != 1 || marked.count(key)) continue;
    const CellTopology& t = topology(m.cell_type[o.cell]);
    const int* cn = &m.cell_nodes[m.cell_ptr[o.cell]];
    int fn[4];
    for (int k = 0; k < t.face_size[o.face]; ++k) fn[k] = cn[t.face[o.face][k]];
    throw MeshError(src + ": boundary face " + std::to_string(o.face) + " of " + cellTypeName(m.cell_type[o.cell]) +
                    " element " + std::to_string(m.cell_tag[o.cell]) + " (nodes " +
                    tagList(m, fn, t.face_size[o.face]) +
                    ") has no boundary marker; add its surface to a Physical Surface");
  }
  for (std::size_t k = 0; k < m.marker_names.size(); ++k)
    if (!covered_marker[k])
      throw MeshError(src + ": boundary marker '" + m.marker_names[k] +
                      "' has no faces (unreferenced physical surface)");
}

}  // namespace flexflight::aero
