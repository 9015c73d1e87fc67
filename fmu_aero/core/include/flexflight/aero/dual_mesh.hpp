#pragma once
// Vertex-centred median-dual metrics (edge-based, SU2/FUN3D style) and the orderings used by
// the solver: reverse Cuthill-McKee + Sharov-Nakahashi level renumbering of the nodes, edges
// sorted and grouped for locality, groups coloured so that an OpenMP loop over the groups of
// one colour never writes a node twice (no atomics, thread-count-independent sums).
#include <functional>
#include <vector>

#include "flexflight/aero/mesh.hpp"

namespace flexflight::aero {

/// Area vector of the flat triangle (o, a, b), 0.5 (a - o) x (b - o): the one per-triangle
/// metric kernel (dual faces, boundary shares, volumes and swept volumes are sums of it).
inline Vec3 triangleAreaVector(const Vec3& o, const Vec3& a, const Vec3& b) {
  const Vec3 u{a[0] - o[0], a[1] - o[1], a[2] - o[2]}, v{b[0] - o[0], b[1] - o[1], b[2] - o[2]};
  return Vec3{0.5 * (u[1] * v[2] - u[2] * v[1]), 0.5 * (u[2] * v[0] - u[0] * v[2]), 0.5 * (u[0] * v[1] - u[1] * v[0])};
}

/// Volume swept by the triangle (o, a, b) whose corners move on straight lines from level 0 to
/// level 1, positive along its area vector, given its area vector s1 at level 1: mean corner
/// displacement times the time-averaged area vector. With u = a - o, v = b - o the area vector
/// is quadratic in time and its mean is (S0 + S1)/2 - du x dv / 12 (exact). Summed over the
/// closed surface of a dual cell it equals the change of the cell's volume exactly (the
/// discrete GCL).
inline double sweptVolume(const Vec3& o0, const Vec3& a0, const Vec3& b0, const Vec3& o1, const Vec3& a1,
                          const Vec3& b1, const Vec3& s1) {
  const Vec3 s0 = triangleAreaVector(o0, a0, b0);
  Vec3 du, dv, d;
  for (int k = 0; k < 3; ++k) {
    du[k] = (a1[k] - o1[k]) - (a0[k] - o0[k]);
    dv[k] = (b1[k] - o1[k]) - (b0[k] - o0[k]);
    d[k] = (o1[k] - o0[k] + a1[k] - a0[k] + b1[k] - b0[k]) / 3;
  }
  const Vec3 w{du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
  double v = 0;
  for (int k = 0; k < 3; ++k) v += d[k] * (0.5 * (s0[k] + s1[k]) - w[k] / 12);
  return v;
}

struct DualMesh {
  int n_nodes = 0;
  int n_edges = 0;
  std::vector<int> edge_i, edge_j;  ///< edge e joins nodes edge_i[e] < edge_j[e]
  std::vector<double> S;            ///< dual-face area vector of edge e, oriented i->j [m^2], 3 per edge
  std::vector<double> vg_n;         ///< grid-velocity flux of the dual face, v_g.S [m^3/s] (0: fixed grid)
  std::vector<double> xyz;          ///< node positions the metrics belong to (time level n+1), 3 per node
  std::vector<double> volume;       ///< dual (control) volume of each node [m^3]

  /// Boundary vertices: one per (node, marker) pair, sorted by node.
  int n_bvert = 0;
  std::vector<int> bv_node, bv_marker;
  std::vector<double> bv_S;         ///< outward area vector of the vertex's share of the marker, 3 per
  std::vector<double> bv_vg_n;      ///< grid-velocity flux through it [m^3/s]
  std::vector<int> bv_group_ptr;    ///< vertices of one node are [bv_group_ptr[g], bv_group_ptr[g+1])
  std::vector<int> face_bv;         ///< boundary vertex of each mesh.face_nodes entry
  std::vector<double> face_node_S;  ///< area vector of each face-node share, 3 per face_nodes entry

  /// Edge groups: consecutive edges [group_ptr[g], group_ptr[g+1]); colour c holds groups
  /// [colour_ptr[c], colour_ptr[c+1]); groups of one colour share no node.
  std::vector<int> group_ptr, colour_ptr;

  /// Node adjacency (CSR): neighbours adj_node[k] through edge adj_edge[k], k in [adj_ptr[i], adj_ptr[i+1]).
  std::vector<int> adj_ptr, adj_node, adj_edge;
  /// LU-SGS levels: nodes [level_ptr[l], level_ptr[l+1]) have no neighbour in the same level,
  /// and all lower-numbered neighbours in lower levels (Sharov & Nakahashi 1998).
  std::vector<int> level_ptr;

  /// Edge between the two copies of a split node, for each split face (Mesh::split_node): its
  /// dual face is the sum of the faces' corner shares (sharp_edges.hpp); it has no length.
  std::vector<int> split_edge;

  std::vector<int> cell_edge;  ///< global edge of each local edge of each cell (cell-major)
  std::vector<int> cell_edge_ptr;
  int nColours() const { return static_cast<int>(colour_ptr.size()) - 1; }
  int nLevels() const { return static_cast<int>(level_ptr.size()) - 1; }
};

/// How the LU-SGS sweep levels are formed (both are thread-count independent).
enum class SweepOrdering {
  FrontColouring,  ///< RCM fronts, greedily coloured inside each front: few, large levels
  Wavefront,       ///< longest chain of lower neighbours in RCM order: RCM sweep order exactly
};

struct DualOptions {
  int edge_group_size = 64;  ///< edges per coloured group (locality vs number of colours)
  bool renumber = true;      ///< RCM + level renumbering of the mesh nodes
  SweepOrdering sweep = SweepOrdering::FrontColouring;
};

/// Build the edge structure of the mesh (renumbering mesh nodes in place when asked) and
/// compute the metrics at the mesh's node positions.
DualMesh buildDualMesh(Mesh& mesh, const DualOptions& opt = {});

/// Recompute dual-face normals, dual volumes and boundary normals from node positions x
/// (3 per node, solver numbering) without changing the topology.
void computeMetrics(const Mesh& mesh, const std::vector<double>& x, DualMesh& dual);

/// Integral of a field f over every dual (control) volume, n_comp values per node: f(x, out)
/// writes n_comp values at x. Each dual cell is the union of the tetrahedra (x_p, edge midpoint,
/// face centroid, cell centroid) whose volumes make dual.volume, each integrated by the 4-point
/// degree-2 rule: exact for quadratic f, so a volume source (e.g. of a manufactured solution)
/// adds no error of its own to a second-order scheme. Positions from dual.xyz.
std::vector<double> integrateOverDualCells(const Mesh& mesh, const DualMesh& dual, int n_comp,
                                           const std::function<void(const Vec3& x, double* f)>& f);

/// The metrics of DualMesh that move with the grid (at x1) and the volumes swept by the dual
/// faces when the nodes move on straight lines from x0 to x1: per edge (oriented edge_i ->
/// edge_j, as S) and per boundary vertex (outward).
struct MovingMetrics {
  std::vector<double> S, volume, bv_S, face_node_S, swept_edge, swept_bvert;
};

/// The cells' nodes and edges (as Mesh::cell_nodes and DualMesh::cell_edge) copied in the order
/// of their lowest node: with the nodes in RCM order, a traversal of this copy reads node- and
/// edge-indexed arrays nearly in sequence (the moving grid's pass, every step).
struct CellTraversal {
  std::vector<CellType> type;
  std::vector<int> ptr{0}, nodes, edge_ptr{0}, edge;
};
CellTraversal localCellTraversal(const Mesh& mesh, const DualMesh& dual);

/// Metrics at x1 and swept volumes from x0 in one traversal of the cells as `cells` lists them:
/// tetrahedra by their closed form (tet_metrics.hpp), the other shapes by their dual triangles
/// (the metrics are computeMetrics' to round-off, summed in another order).
/// Throws MeshError naming the node of a non-positive dual volume. Reuses the capacity of `out`
/// (no allocation once sized).
void computeMovingMetrics(const Mesh& mesh, const DualMesh& dual, const std::vector<double>& x0,
                          const std::vector<double>& x1, const CellTraversal& cells, MovingMetrics& out);

/// Volumes swept by the dual faces when the nodes move on straight lines from x0 to x1: per edge
/// (oriented edge_i -> edge_j, as S) and per boundary vertex (outward).
void computeSweptVolumes(const Mesh& mesh, const DualMesh& dual, const std::vector<double>& x0,
                         const std::vector<double>& x1, std::vector<double>& swept_edge,
                         std::vector<double>& swept_bvert);

/// First moments of the dual faces at positions x: per edge the sum over its dual triangles of
/// (c - o) s^T (centroid c, signed area vector s as S, o the edge midpoint), per boundary vertex
/// the same over its boundary shares with o its node; 9 per edge / vertex, row-major. Under a
/// motion x = A(t) x + b(t) the volume a face sweeps is linear in them (Geometry's rigid steps).
void computeFaceMoments(const Mesh& mesh, const DualMesh& dual, const std::vector<double>& x,
                        std::vector<double>& P_edge, std::vector<double>& P_bvert);

}  // namespace flexflight::aero
