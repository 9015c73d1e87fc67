#pragma once
// Reference topology of the cell shapes in Gmsh node ordering: faces listed with outward
// orientation (counter-clockwise seen from outside), edges derived from the faces.
#include <array>
#include <cstddef>
#include <vector>

#include "flexflight/aero/mesh.hpp"

namespace flexflight::aero {

struct CellTopology {
  int n_nodes = 0;
  int n_faces = 0;
  int face_size[6] = {};
  int face[6][4] = {};
  int n_edges = 0;
  int edge[12][2] = {};
  /// Local edge index and direction (+1 if face traverses edge[e][0]->edge[e][1]) for each
  /// consecutive node pair (face[f][k], face[f][k+1]).
  int face_edge[6][4] = {};
  int face_edge_sign[6][4] = {};
};

const CellTopology& topology(CellType t);

/// A face by its sorted nodes (-1 padded): equal for the two cells that share the face.
using FaceKey = std::array<int, 4>;
inline FaceKey faceKey(const int* nodes, int n) {
  FaceKey k{-1, -1, -1, -1};
  for (int i = 0; i < n; ++i) {
    // Insertion sort of at most four node indices.
    int j = i;
    for (; j > 0 && k[j - 1] > nodes[i]; --j) k[j] = k[j - 1];
    k[j] = nodes[i];
  }
  return k;
}
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::size_t h = 1469598103934665603ull;
    for (int v : k) h = (h ^ static_cast<std::size_t>(v + 1)) * 1099511628211ull;
    return h;
  }
};

/// Edges of the mesh cells (i < j, sorted by (i, j), unique): the one edge list of the mesh
/// (the dual mesh's edges and node graph, the spring network of the mesh deformation).
void meshEdges(const Mesh& mesh, std::vector<int>& ei, std::vector<int>& ej);

}  // namespace flexflight::aero
