// Spring-analogy mesh deformation: assembly of the fixed stiffness, CHOLMOD factorisation,
// back-solves, and the paper's Jacobi iteration as the reference.
#include "flexflight/aero/deformation.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>
#include <utility>

#include "flexflight/aero/topology.hpp"
#include "flexflight/errors.hpp"

namespace flexflight::aero {

namespace {
constexpr std::uint8_t kFree = 0, kWall = 1, kFixed = 2;

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Node adjacency (CSR) of an edge list.
void adjacency(int n, const std::vector<int>& ei, const std::vector<int>& ej, std::vector<int>& ptr,
               std::vector<int>& adj) {
  ptr.assign(n + 1, 0);
  adj.resize(2 * ei.size());
  for (std::size_t e = 0; e < ei.size(); ++e) {
    ++ptr[ei[e] + 1];
    ++ptr[ej[e] + 1];
  }
  for (int i = 0; i < n; ++i) ptr[i + 1] += ptr[i];
  std::vector<int> fill(ptr.begin(), ptr.end() - 1);
  for (std::size_t e = 0; e < ei.size(); ++e) {
    adj[fill[ei[e]]++] = ej[e];
    adj[fill[ej[e]]++] = ei[e];
  }
}

std::string nodeWhere(const Mesh& m, int i) {
  return "node " + std::to_string(m.node_tag[i]) + " at (" + std::to_string(m.x[i][0]) + ", " +
         std::to_string(m.x[i][1]) + ", " + std::to_string(m.x[i][2]) + ")";
}

// Axis (0, 1, 2) to which every face of a marker is normal (the marker may be several
// parallel planes, e.g. both sides of a quasi-2D slab); throws if there is none.
int planeAxis(const Mesh& m, int marker) {
  double ext = 0;
  for (const Vec3& p : m.x)
    for (int a = 0; a < 3; ++a) ext = std::max(ext, std::abs(p[a]));
  bool ok[3] = {true, true, true};
  double worst[3] = {0, 0, 0};
  for (int f = 0; f < m.nFaces(); ++f) {
    if (m.face_marker[f] != marker) continue;
    for (int a = 0; a < 3; ++a) {
      double lo = 1e300, hi = -1e300;
      for (int k = m.face_ptr[f]; k < m.face_ptr[f + 1]; ++k) {
        lo = std::min(lo, m.x[m.face_nodes[k]][a]);
        hi = std::max(hi, m.x[m.face_nodes[k]][a]);
      }
      worst[a] = std::max(worst[a], hi - lo);
      if (hi - lo > 1e-10 * ext) ok[a] = false;
    }
  }
  for (int a = 0; a < 3; ++a)
    if (ok[a]) return a;
  throw ConfigurationError(
      m.source + ": sliding marker '" + m.marker_names[marker] +
      "' is not made of planes normal to x, y or z (largest face extent along x, y, z: " + std::to_string(worst[0]) +
      ", " + std::to_string(worst[1]) + ", " + std::to_string(worst[2]) + "); declare it fixed instead");
}
}  // namespace

const char* stiffeningName(Stiffening s) {
  switch (s) {
    case Stiffening::None: return "none";
    case Stiffening::InverseVolume: return "inverse_volume";
    case Stiffening::WallDistance: return "wall_distance";
  }
  return "?";
}

Stiffening stiffeningFromName(const std::string& name) {
  for (Stiffening s : {Stiffening::None, Stiffening::InverseVolume, Stiffening::WallDistance})
    if (name == stiffeningName(s)) return s;
  throw ConfigurationError("unknown mesh stiffening '" + name + "' (none, inverse_volume, wall_distance)");
}

std::vector<int> markerNodes(const Mesh& mesh, const std::vector<std::string>& markers) {
  std::vector<char> use(mesh.marker_names.size(), 0);
  for (const std::string& name : markers) use[mesh.marker(name)] = 1;
  std::vector<int> nodes;
  for (int f = 0; f < mesh.nFaces(); ++f)
    if (use[mesh.face_marker[f]])
      nodes.insert(nodes.end(), mesh.face_nodes.begin() + mesh.face_ptr[f],
                   mesh.face_nodes.begin() + mesh.face_ptr[f + 1]);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

std::vector<double> wallDistance(const Mesh& mesh, const std::vector<int>& wall, const std::vector<int>& ei,
                                 const std::vector<int>& ej) {
  const int n = mesh.nNodes();
  std::vector<int> ptr, adj;
  adjacency(n, ei, ej, ptr, adj);
  // Dijkstra-like sweep where each node carries its nearest wall node (seed) and its distance
  // is the Euclidean distance to that seed: a neighbour adopts the seed if it is nearer.
  std::vector<double> dist(n, 1e300);
  std::vector<int> seed(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (int w : wall) {
    dist[w] = 0;
    seed[w] = w;
    q.push({0.0, w});
  }
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (d > dist[i]) continue;
    for (int k = ptr[i]; k < ptr[i + 1]; ++k) {
      const int j = adj[k];
      const double dj = distance(mesh.x[j], mesh.x[seed[i]]);
      if (dj < dist[j]) {
        dist[j] = dj;
        seed[j] = seed[i];
        q.push({dj, j});
      }
    }
  }
  return dist;
}

// One factored system: the free nodes of the components that share them.
struct MeshDeformation::Factor {
  std::vector<int> comps;      ///< components solved with this factor
  std::vector<int> free_node;  ///< free index -> node
  std::vector<int> free_of;    ///< node -> free index or -1
  /// Couplings of free rows to Dirichlet nodes (row, node, k): rhs_row += k d_node.
  std::vector<int> b_row, b_node;
  std::vector<double> b_k;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
  long lnz = 0;
};

MeshDeformation::~MeshDeformation() = default;
MeshDeformation::MeshDeformation(MeshDeformation&&) noexcept = default;
MeshDeformation& MeshDeformation::operator=(MeshDeformation&&) noexcept = default;

MeshDeformation::MeshDeformation(const Mesh& mesh, const std::vector<std::string>& moving,
                                 const std::vector<std::string>& sliding, const DeformationOptions& opt)
    : mesh_(&mesh) {
  const int n = mesh.nNodes();
  // Marker roles (markers checked by name first, so that a typo is reported as such).
  std::vector<int> marker_role(mesh.marker_names.size(), -1);  // -1 fixed, 3 moving, 0..2 sliding axis
  for (const std::string& name : sliding) marker_role[mesh.marker(name)] = planeAxis(mesh, mesh.marker(name));
  for (const std::string& name : moving) marker_role[mesh.marker(name)] = 3;
  wall_nodes_ = markerNodes(mesh, moving);

  role_.assign(n, {kFree, kFree, kFree});
  const auto pass_of = [](int r) { return r == 3 ? 0 : r == -1 ? 1 : 2; };
  for (int pass = 0; pass < 3; ++pass)  // moving, then fixed, then sliding: the priority
    for (int f = 0; f < mesh.nFaces(); ++f) {
      const int r = marker_role[mesh.face_marker[f]];
      if (pass_of(r) != pass) continue;
      for (int k = mesh.face_ptr[f]; k < mesh.face_ptr[f + 1]; ++k) {
        auto& ro = role_[mesh.face_nodes[k]];
        for (int c = 0; c < 3; ++c) {
          if (ro[c] != kFree) continue;
          if (r == 3)
            ro[c] = kWall;
          else if (r == -1 || r == c)
            ro[c] = kFixed;
        }
      }
    }
  // The copies of a node split at a sharp edge (sharp_edges.hpp) move as one node: the one behind
  // a knife edge has no wall face, yet must go where its parent goes, or the split faces between
  // them no longer close their control volumes. The roles merge (moving over fixed over free), and
  // the springs are the unsplit mesh's, between the parents: one unknown per parent.
  parent_.resize(n);
  for (int i = 0; i < n; ++i) parent_[i] = mesh.node_parent.empty() ? i : mesh.node_parent[i];
  for (int pass = 0; pass < 2; ++pass)  // copies into parents, then parents back into copies
    for (int i = 0; i < n; ++i) {
      if (parent_[i] == i) continue;
      auto& from = pass == 0 ? role_[i] : role_[parent_[i]];
      auto& to = pass == 0 ? role_[parent_[i]] : role_[i];
      for (int c = 0; c < 3; ++c)
        if (pass == 1 || from[c] == kWall || (from[c] == kFixed && to[c] == kFree)) to[c] = from[c];
    }

  // Springs on the initial grid's edges: the mesh's one edge list (topology.hpp), as the dual
  // mesh's node graph; sorted by (i, j), which the edge look-up below relies on (the dual mesh's
  // own edge arrays are in colour-group order, and a MeshDeformation needs no DualMesh).
  meshEdges(mesh, ei_, ej_);
  if (!mesh.node_parent.empty()) {
    std::vector<std::pair<int, int>> pe(ei_.size());
    for (std::size_t e = 0; e < ei_.size(); ++e) pe[e] = std::minmax(parent_[ei_[e]], parent_[ej_[e]]);
    std::sort(pe.begin(), pe.end());
    pe.erase(std::unique(pe.begin(), pe.end()), pe.end());
    ei_.resize(pe.size());
    ej_.resize(pe.size());
    for (std::size_t e = 0; e < pe.size(); ++e) std::tie(ei_[e], ej_[e]) = pe[e];
  }
  const std::size_t ne = ei_.size();
  k_.resize(ne);
  std::vector<double> scale(ne, 1.0);
  if (opt.stiffening == Stiffening::InverseVolume) {
    std::vector<double> cell_v(mesh.nCells());
    double vmax = 0;
    for (int c = 0; c < mesh.nCells(); ++c) {
      cell_v[c] = cellVolume(mesh, c);
      vmax = std::max(vmax, cell_v[c]);
    }
    // Smallest volume of the cells at each edge.
    std::vector<double> vmin(ne, 1e300);
    for (int c = 0; c < mesh.nCells(); ++c) {
      const CellTopology& t = topology(mesh.cell_type[c]);
      const int* cn = &mesh.cell_nodes[mesh.cell_ptr[c]];
      for (int e = 0; e < t.n_edges; ++e) {
        const auto [a, b] = std::minmax(parent_[cn[t.edge[e][0]]], parent_[cn[t.edge[e][1]]]);
        // Edges of a node are contiguous in the sorted list: binary search within them.
        const auto lo = std::lower_bound(ei_.begin(), ei_.end(), a) - ei_.begin();
        const auto hi = std::upper_bound(ei_.begin(), ei_.end(), a) - ei_.begin();
        const auto pos = std::lower_bound(ej_.begin() + lo, ej_.begin() + hi, b) - ej_.begin();
        vmin[pos] = std::min(vmin[pos], cell_v[c]);
      }
    }
    for (std::size_t e = 0; e < ne; ++e) scale[e] = std::pow(vmax / vmin[e], opt.exponent);
  } else if (opt.stiffening == Stiffening::WallDistance && !wall_nodes_.empty()) {
    std::vector<int> wall = wall_nodes_;  // seeds on the parents' edge graph
    for (int& i : wall) i = parent_[i];
    std::vector<double> d = wallDistance(mesh, wall, ei_, ej_);
    for (int i = 0; i < n; ++i) d[i] = d[parent_[i]];  // copies: no edges of their own
    const double dmax = *std::max_element(d.begin(), d.end());
    for (std::size_t e = 0; e < ne; ++e) {
      const double dm = std::max(0.5 * (d[ei_[e]] + d[ej_[e]]), 1e-12 * dmax);
      scale[e] = std::pow(dmax / dm, opt.exponent);
    }
  }
  for (std::size_t e = 0; e < ne; ++e) k_[e] = scale[e] / distance(mesh.x[ei_[e]], mesh.x[ej_[e]]);

  // Components with the same free nodes share one factor (usually all three, or two and one
  // with a sliding plane).
  for (int c = 0; c < 3; ++c) {
    factor_of_[c] = -1;
    for (int c2 = 0; c2 < c; ++c2) {
      bool same = true;
      for (int i = 0; i < n && same; ++i) same = (role_[i][c] == kFree) == (role_[i][c2] == kFree);
      if (same) {
        factor_of_[c] = factor_of_[c2];
        factors_[factor_of_[c]]->comps.push_back(c);
        break;
      }
    }
    if (factor_of_[c] >= 0) continue;
    auto F = std::make_unique<Factor>();
    F->comps.push_back(c);
    F->free_of.assign(n, -1);
    for (int i = 0; i < n; ++i)
      if (role_[i][c] == kFree && parent_[i] == i) {
        F->free_of[i] = static_cast<int>(F->free_node.size());
        F->free_node.push_back(i);
      }
    const int nf = static_cast<int>(F->free_node.size());
    // Every free region must be held by some Dirichlet node (else K_ff is singular).
    {
      std::vector<int> ptr, adj;
      adjacency(n, ei_, ej_, ptr, adj);
      std::vector<char> held(n, 0);
      std::vector<int> stack;
      for (int i = 0; i < n; ++i)
        if (role_[i][c] != kFree) {
          held[i] = 1;
          stack.push_back(i);
        }
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        for (int k = ptr[i]; k < ptr[i + 1]; ++k)
          if (!held[adj[k]]) {
            held[adj[k]] = 1;
            stack.push_back(adj[k]);
          }
      }
      for (int i = 0; i < n; ++i)
        if (!held[i] && parent_[i] == i)
          throw ConfigurationError(mesh.source + ": mesh deformation: " + nodeWhere(mesh, i) +
                                   " lies in a region with no moving or fixed boundary node (component " +
                                   std::to_string(c) + "); declare one of its markers fixed");
    }
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(nf + 2 * ne);
    std::vector<double> diag(nf, 0.0);
    for (std::size_t e = 0; e < ne; ++e) {
      const int a = F->free_of[ei_[e]], b = F->free_of[ej_[e]];
      if (a >= 0) diag[a] += k_[e];
      if (b >= 0) diag[b] += k_[e];
      if (a >= 0 && b >= 0) {
        trip.emplace_back(std::max(a, b), std::min(a, b), -k_[e]);
      } else if (a >= 0) {
        F->b_row.push_back(a);
        F->b_node.push_back(ej_[e]);
        F->b_k.push_back(k_[e]);
      } else if (b >= 0) {
        F->b_row.push_back(b);
        F->b_node.push_back(ei_[e]);
        F->b_k.push_back(k_[e]);
      }
    }
    for (int a = 0; a < nf; ++a) trip.emplace_back(a, a, diag[a]);
    Eigen::SparseMatrix<double> K(nf, nf);
    K.setFromTriplets(trip.begin(), trip.end());
    if (nf > 0) {
      F->llt.compute(K);
      if (F->llt.info() != Eigen::Success)
        throw ConfigurationError(mesh.source + ": mesh deformation: CHOLMOD could not factor the spring stiffness (" +
                                 std::to_string(nf) + " free nodes)");
      F->lnz = static_cast<long>(F->llt.cholmod().lnz);
    }
    factor_of_[c] = static_cast<int>(factors_.size());
    factors_.push_back(std::move(F));
  }
}

long MeshDeformation::factorNonzeros() const {
  long s = 0;
  for (const auto& F : factors_) s += F->lnz;
  return s;
}

std::vector<Vec3> MeshDeformation::displacement(const std::vector<Vec3>& d_wall) const {
  const int n = mesh_->nNodes();
  if (static_cast<int>(d_wall.size()) != n)
    throw ConfigurationError("mesh deformation: wall displacement has " + std::to_string(d_wall.size()) +
                             " entries, the mesh " + std::to_string(n) + " nodes");
  std::vector<Vec3> d(n, Vec3{0, 0, 0});
  for (int i : wall_nodes_) d[parent_[i]] = d_wall[i];
  for (int i = 0; i < n; ++i) d[i] = d[parent_[i]];  // copies with their parent
  for (const auto& F : factors_) {
    const int nf = static_cast<int>(F->free_node.size());
    if (nf == 0) continue;
    const int nc = static_cast<int>(F->comps.size());
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nf, nc);
    for (std::size_t b = 0; b < F->b_row.size(); ++b)
      for (int q = 0; q < nc; ++q) rhs(F->b_row[b], q) += F->b_k[b] * d[F->b_node[b]][F->comps[q]];
    const Eigen::MatrixXd sol = F->llt.solve(rhs);
    for (int a = 0; a < nf; ++a)
      for (int q = 0; q < nc; ++q) d[F->free_node[a]][F->comps[q]] = sol(a, q);
  }
  for (int i = 0; i < n; ++i) d[i] = d[parent_[i]];
  return d;
}

std::vector<Vec3> MeshDeformation::positions(const std::vector<Vec3>& d_wall) const {
  std::vector<Vec3> x = displacement(d_wall);
  for (int i = 0; i < mesh_->nNodes(); ++i)
    for (int c = 0; c < 3; ++c) x[i][c] += mesh_->x[i][c];
  return x;
}

void MeshDeformation::positions(const std::vector<Vec3>& d_wall, std::vector<double>& x) const {
  const std::vector<Vec3> d = displacement(d_wall);
  x.resize(3 * d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    for (int c = 0; c < 3; ++c) x[3 * i + c] = mesh_->x[i][c] + d[i][c];
}

std::vector<Vec3> MeshDeformation::jacobiDisplacement(const std::vector<Vec3>& d_wall, double tol, int max_iter,
                                                      int* iterations) const {
  const int n = mesh_->nNodes();
  std::vector<Vec3> d(n, Vec3{0, 0, 0}), next;
  double scale = 0;
  for (int i : wall_nodes_) {
    d[parent_[i]] = d_wall[i];
    for (int c = 0; c < 3; ++c) scale = std::max(scale, std::abs(d_wall[i][c]));
  }
  for (int i = 0; i < n; ++i) d[i] = d[parent_[i]];
  std::vector<double> ksum(n, 0.0);
  for (std::size_t e = 0; e < ei_.size(); ++e) {
    ksum[ei_[e]] += k_[e];
    ksum[ej_[e]] += k_[e];
  }
  int it = 0;
  for (; it < max_iter; ++it) {
    // d_i <- sum_j k_ij d_j / sum_j k_ij on free node components (all from the old iterate).
    next.assign(n, Vec3{0, 0, 0});
    for (std::size_t e = 0; e < ei_.size(); ++e)
      for (int c = 0; c < 3; ++c) {
        next[ei_[e]][c] += k_[e] * d[ej_[e]][c];
        next[ej_[e]][c] += k_[e] * d[ei_[e]][c];
      }
    double change = 0;
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) {
        if (role_[i][c] != kFree || parent_[i] != i) continue;
        const double v = next[i][c] / ksum[i];
        change = std::max(change, std::abs(v - d[i][c]));
        d[i][c] = v;
      }
    for (int i = 0; i < n; ++i) d[i] = d[parent_[i]];
    if (change <= tol * scale) {
      ++it;
      break;
    }
  }
  if (iterations) *iterations = it;
  return d;
}

}  // namespace flexflight::aero
