#pragma once
// Mesh deformation by the spring analogy (paper Sec. 2.3; Batina 1990): every edge of the
// initial grid is a spring of stiffness k_ij = s_ij / |x_i - x_j|, the wall displacement is
// Dirichlet data and the interior displacement d is the equilibrium
//   sum_j k_ij (d_i - d_j) = 0  for every free node i,
// i.e. the fixed point of the paper's Jacobi iteration d_i = sum_j k_ij d_j / sum_j k_ij. The
// stiffness belongs to the initial grid, so the system is factored once (SuiteSparse CHOLMOD)
// and each step costs one back-solve for the three components.
//
// Use (mesh = the solver's renumbered mesh, Solver::mesh()):
//   MeshDeformation def(mesh, {"wing", "rudder"}, {"symmetry"});   // others fixed
//   std::vector<Vec3> d(mesh.nNodes(), Vec3{0, 0, 0});             // wall displacement by node
//   for (int k : def.wallNodes()) d[k] = ...;                      // elastic (SplineTransfer)
//   rudder.addDisplacement(delta, d);                              // + control surface
//   std::vector<Vec3> x = def.positions(d);                        // all nodes, x0 + d
//   checkMeshQuality(mesh, x, bounds);                             // throws StepFailure
//   solver.setNextPositions(flat x)                                // then step()
// Displacements are about the initial grid (Mesh::x); a rigid motion of the whole vehicle is
// applied on top by the caller (a rigid transform, no solve).
#include <memory>
#include <string>
#include <vector>

#include "flexflight/aero/mesh.hpp"

namespace flexflight::aero {

/// Scaling s_ij of the spring stiffness k_ij = s_ij / L_ij (fixed by the initial grid).
enum class Stiffening {
  None,           ///< s = 1: the paper's springs
  InverseVolume,  ///< s = (V_ref / V_ij)^p, V_ij the smallest cell volume at the edge
  WallDistance,   ///< s = (d_ref / d_ij)^p, d_ij the edge midpoint's distance to the moving wall
};

const char* stiffeningName(Stiffening s);
/// "none", "inverse_volume", "wall_distance"; throws ConfigurationError naming the choices.
Stiffening stiffeningFromName(const std::string& name);

struct DeformationOptions {
  Stiffening stiffening = Stiffening::WallDistance;
  double exponent = 2.0;  ///< p of the stiffening
};

/// Boundary handling of the deformation, per marker: nodes of `moving` markers take the given
/// wall displacement; nodes of `sliding` markers (made of planes normal to one coordinate axis:
/// symmetry planes, a wind-tunnel wall) keep their normal coordinate and move freely in the
/// plane; nodes of any other marker (far field, fixed walls) stay in place. A node on several
/// markers: moving wins over fixed wins over sliding (a wing root on the symmetry plane takes
/// the wing's displacement; a node where the symmetry plane meets the far field is fixed). The
/// copies of a node split at a sharp edge (Mesh::node_parent) move as one node, with the
/// strongest role of any of them.
class MeshDeformation {
 public:
  /// Builds and factors the stiffness. Throws ConfigurationError for an unknown marker, a
  /// sliding marker that is not a plane normal to x, y or z, or a free region touching no
  /// moving or fixed node (singular stiffness).
  MeshDeformation(const Mesh& mesh, const std::vector<std::string>& moving,
                  const std::vector<std::string>& sliding = {}, const DeformationOptions& opt = {});
  ~MeshDeformation();
  MeshDeformation(MeshDeformation&&) noexcept;
  MeshDeformation& operator=(MeshDeformation&&) noexcept;

  /// Nodes of the moving markers (sorted, solver numbering): where displacements are read.
  const std::vector<int>& wallNodes() const { return wall_nodes_; }

  /// Displacement of every node for the wall displacement d_wall (size nNodes(); only the
  /// entries of wallNodes() are read). One CHOLMOD back-solve per distinct Dirichlet set.
  std::vector<Vec3> displacement(const std::vector<Vec3>& d_wall) const;
  /// Node positions x0 + displacement(d_wall).
  std::vector<Vec3> positions(const std::vector<Vec3>& d_wall) const;
  /// The same positions, 3 per node (the layout of Solver::setNextPositions).
  void positions(const std::vector<Vec3>& d_wall, std::vector<double>& x) const;

  /// The paper's Jacobi iteration on the same springs and boundary data (reference for the
  /// factored solve; slow: iterations ~ (mesh size / edge length)^2). Stops when the largest
  /// update is below tol times the largest wall displacement, or after max_iter sweeps;
  /// `iterations` receives the count.
  std::vector<Vec3> jacobiDisplacement(const std::vector<Vec3>& d_wall, double tol, int max_iter,
                                       int* iterations = nullptr) const;

  /// Edge springs (i < j; between parents on a split mesh) and their stiffness k_ij, for
  /// inspection and tests.
  const std::vector<int>& edgeI() const { return ei_; }
  const std::vector<int>& edgeJ() const { return ej_; }
  const std::vector<double>& stiffness() const { return k_; }
  /// Fill-in of the factors (nonzeros of L, all components' factors together).
  long factorNonzeros() const;

 private:
  struct Factor;
  const Mesh* mesh_;
  std::vector<int> wall_nodes_;
  std::vector<int> parent_;  ///< Mesh::node_parent (identity if unsplit): copies move as one node
  std::vector<int> ei_, ej_;
  std::vector<double> k_;
  /// Per node and component: 0 free, 1 moving wall (given), 2 fixed (zero).
  std::vector<std::array<std::uint8_t, 3>> role_;
  std::vector<std::unique_ptr<Factor>> factors_;  ///< one per distinct set of free nodes
  std::array<int, 3> factor_of_{};                ///< factor used by component 0, 1, 2
};

/// Nodes of the given markers, sorted and unique (solver numbering); throws MeshError for an
/// unknown marker. Same set and order as Solver::loads(markers).nodes.
std::vector<int> markerNodes(const Mesh& mesh, const std::vector<std::string>& markers);

/// Distance of every node to the nearest node of `wall` (nearest-seed propagation along the
/// edges, exact for the seed it carries; 0 on the wall). Used by Stiffening::WallDistance.
std::vector<double> wallDistance(const Mesh& mesh, const std::vector<int>& wall, const std::vector<int>& ei,
                                 const std::vector<int>& ej);

}  // namespace flexflight::aero
