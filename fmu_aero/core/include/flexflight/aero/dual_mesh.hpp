#pragma once
// Vertex-centred median-dual metrics (edge-based, SU2/FUN3D style) and the orderings used by
// the solver: reverse Cuthill-McKee + Sharov-Nakahashi level renumbering of the nodes, edges
// sorted and grouped for locality, groups coloured so that an OpenMP loop over the groups of
// one colour never writes a node twice (no atomics, thread-count-independent sums).
#include <vector>

#include "flexflight/aero/mesh.hpp"

namespace flexflight::aero {

struct DualMesh {
  int n_nodes = 0;
  int n_edges = 0;
  std::vector<int> edge_i, edge_j;   ///< edge e joins nodes edge_i[e] < edge_j[e]
  std::vector<double> S;             ///< dual-face area vector of edge e, oriented i->j [m^2], 3 per edge
  std::vector<double> vg_n;          ///< grid-velocity flux of the dual face, v_g.S [m^3/s] (0: fixed grid)
  std::vector<double> xyz;           ///< node positions, 3 per node
  std::vector<double> volume;        ///< dual (control) volume of each node [m^3]

  /// Boundary vertices: one per (node, marker) pair, sorted by node.
  int n_bvert = 0;
  std::vector<int> bv_node, bv_marker;
  std::vector<double> bv_S;          ///< outward area vector of the vertex's share of the marker, 3 per
  std::vector<double> bv_vg_n;       ///< grid-velocity flux through it [m^3/s]
  std::vector<int> bv_group_ptr;     ///< vertices of one node are [bv_group_ptr[g], bv_group_ptr[g+1])
  std::vector<int> face_bv;          ///< boundary vertex of each mesh.face_nodes entry
  std::vector<double> face_node_S;   ///< area vector of each face-node share, 3 per face_nodes entry

  /// Edge groups: consecutive edges [group_ptr[g], group_ptr[g+1]); colour c holds groups
  /// [colour_ptr[c], colour_ptr[c+1]); groups of one colour share no node.
  std::vector<int> group_ptr, colour_ptr;

  /// Node adjacency (CSR): neighbours adj_node[k] through edge adj_edge[k], k in [adj_ptr[i], adj_ptr[i+1]).
  std::vector<int> adj_ptr, adj_node, adj_edge;
  /// LU-SGS levels: nodes [level_ptr[l], level_ptr[l+1]) have no neighbour in the same level,
  /// and all lower-numbered neighbours in lower levels (Sharov & Nakahashi 1998).
  std::vector<int> level_ptr;

  std::vector<int> cell_edge;        ///< global edge of each local edge of each cell (cell-major)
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
/// (3 per node, solver numbering) without changing the topology: the moving-grid entry point.
void computeMetrics(const Mesh& mesh, const std::vector<double>& x, DualMesh& dual);

}  // namespace flexflight::aero
