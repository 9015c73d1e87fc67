#pragma once
// Unstructured volume mesh as read from Gmsh: mixed cells (tet, pyramid, prism, hex) and
// marked boundary faces (tri, quad). Node ordering of cells follows Gmsh; boundary faces are
// stored oriented outward of the fluid domain (fixed by the load-time checks).
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "flexflight/errors.hpp"

namespace flexflight::aero {

using Vec3 = std::array<double, 3>;

/// Cell shapes; the value is the number of nodes.
enum class CellType : std::uint8_t { Tet = 4, Pyramid = 5, Prism = 6, Hex = 8 };

const char* cellTypeName(CellType t);

/// Error in a mesh file or mesh topology; the message names the file, element or face.
struct MeshError : ConfigurationError {
  using ConfigurationError::ConfigurationError;
};

struct Mesh {
  std::string source;                  ///< file name, for error messages
  std::vector<Vec3> x;                 ///< node positions [m]
  std::vector<std::int64_t> node_tag;  ///< Gmsh node tag of each node

  std::vector<CellType> cell_type;
  std::vector<int> cell_ptr{0};  ///< nodes of cell c: cell_nodes[cell_ptr[c] .. cell_ptr[c+1])
  std::vector<int> cell_nodes;
  std::vector<std::int64_t> cell_tag;  ///< Gmsh element tag

  std::vector<int> face_ptr{0};  ///< boundary faces (3 or 4 nodes), outward of the fluid
  std::vector<int> face_nodes;
  std::vector<int> face_marker;        ///< index into marker_names
  std::vector<std::int64_t> face_tag;  ///< Gmsh element tag of the surface element
  std::vector<std::string> marker_names;

  /// Nodes split at sharp wall edges (splitSharpEdges, sharp_edges.hpp); all empty otherwise.
  /// node_parent[i]: the node a copy was made from (i for the others). A split face is a cell
  /// face between the cells of two copies of one node: its nodes as the cell on split_node's side
  /// lists them (outward of that cell), split_node[f] the copy on that side (one of the face's
  /// nodes) and split_twin[f] the copy on the other side. Its share of split_node's corner is the
  /// dual face between the two copies' control volumes.
  std::vector<int> node_parent;
  std::vector<int> split_ptr{0}, split_nodes, split_node, split_twin;

  int nNodes() const { return static_cast<int>(x.size()); }
  int nCells() const { return static_cast<int>(cell_type.size()); }
  int nFaces() const { return static_cast<int>(face_marker.size()); }
  int nSplitFaces() const { return static_cast<int>(split_node.size()); }
  /// Index of a marker by its physical-group name; throws MeshError listing the known names.
  int marker(const std::string& name) const;
  /// Renumber nodes: new index of old node i is new_of_old[i].
  void renumberNodes(const std::vector<int>& new_of_old);
};

/// Read a Gmsh MSH 4.1 file (ASCII or binary). Volume elements must belong to a physical
/// volume, boundary triangles/quads to named physical surfaces (the boundary markers).
/// Runs checkMesh() before returning.
Mesh readGmsh(const std::string& path);

/// Load-time checks, throwing MeshError naming the element/face: duplicate or unreferenced
/// nodes, negative or twisted cells, boundary faces that are not cell faces, cell faces on
/// the boundary without a marker, markers without faces. Orients boundary faces outward.
void checkMesh(Mesh& mesh);

/// Signed volume of a cell by its face decomposition (positive for Gmsh ordering).
double cellVolume(const Mesh& mesh, int c);
/// Volume of cell c at node positions x (any positions of the mesh's nodes) by the same face
/// decomposition into sub-tetrahedra (cell centroid, face centroid, face edge); returns the
/// smallest sub-tetrahedron volume and sets `total`. A cell is valid if the smallest is positive.
double cellVolumes(const Mesh& mesh, const std::vector<Vec3>& x, int c, double& total);

}  // namespace flexflight::aero
