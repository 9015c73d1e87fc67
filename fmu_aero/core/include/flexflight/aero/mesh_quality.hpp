#pragma once
// Cell validity and quality at given node positions (a deformed grid), checked every step
// before the flow solver moves to them.
// - Validity: every sub-tetrahedron of a cell's face decomposition (cell centroid, face
//   centroid, face edge; cellVolumes in mesh.hpp, the same test as at load) has a positive
//   volume. A tetrahedron is valid iff its volume is positive; a hex, prism or pyramid also
//   needs its faces not folded over the centre.
// - Quality: the interior dihedral angle at every cell edge, between the two cell faces that
//   meet there (quad faces by their mean normal). A flattened cell has an angle near 180 deg,
//   a concave (folded) one above 180 deg; 90 deg is a box corner, 70.5 deg the regular tet.
#include <string>
#include <vector>

#include "flexflight/aero/mesh.hpp"

namespace flexflight::aero {

struct MeshQuality {
  double min_volume = 0;     ///< smallest cell volume [m^3]
  int min_volume_cell = -1;  ///< cell index (Mesh::cell_tag gives the Gmsh tag)
  double min_subvolume = 0;  ///< smallest sub-tetrahedron volume [m^3] (<= 0: invalid cell)
  int min_subvolume_cell = -1;
  double max_dihedral = 0;  ///< largest interior dihedral angle over all cells [rad]
  int max_dihedral_cell = -1;
  double min_dihedral = 0;  ///< smallest interior dihedral angle [rad]
  int min_dihedral_cell = -1;
  int invalid_cells = 0;  ///< cells with a non-positive sub-tetrahedron
};

/// Quality of every cell of `mesh` at node positions x (one per node, solver numbering).
MeshQuality meshQuality(const Mesh& mesh, const std::vector<Vec3>& x);

/// Limits of checkMeshQuality; angles in rad.
struct QualityBounds {
  double max_dihedral = 179.0 * 3.14159265358979323846 / 180.0;
  double min_dihedral = 0.0;
};

/// meshQuality(), then throws flexflight::StepFailure if a cell is invalid or past a bound;
/// the message names the cell (Gmsh element tag, type), its centroid at x and the value. The
/// caller has not moved the solver yet, so the state before the step is kept and the step
/// can be retried (smaller step, smaller deflection).
MeshQuality checkMeshQuality(const Mesh& mesh, const std::vector<Vec3>& x, const QualityBounds& bounds = {});

/// Interior dihedral angles of cell c at positions x: smallest and largest [rad].
void cellDihedralRange(const Mesh& mesh, const std::vector<Vec3>& x, int c, double& lo, double& hi);

/// One-line description of cell c at positions x: "<type> element <tag> at (x, y, z)".
std::string describeCell(const Mesh& mesh, const std::vector<Vec3>& x, int c);

}  // namespace flexflight::aero
