#pragma once
// The wall surface both aero models act on: the faces of the wall markers of the mesh, their
// nodes in body axes (geometry frame -> body frame as docs/conventions.md prescribes), the mode
// shapes transferred from the structural nodes of the modal model file to the wall nodes, and
// the control surfaces (wall nodes that rotate about a hinge line by delta). One object, built
// once, shared by the piston and the Euler model, so both see the same motion and deformation.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flexflight/aero/control_surface.hpp"
#include "flexflight/aero/mesh.hpp"
#include "flexflight/aero/spline_transfer.hpp"
#include "flexflight/modal/geometry_frame.hpp"
#include "flexflight/modal/modal_model.hpp"

namespace flexflight::aero {

struct ControlSpec {
  std::string marker;   ///< wall marker that rotates
  Vec3 hinge{0, 0, 0};  ///< a point of the hinge line, geometry frame [m]
  Vec3 axis{0, 1, 0};   ///< hinge direction, geometry frame (normalised on use)
};

struct WallSpec {
  std::string mesh_file;  ///< resolved path
  std::vector<std::string> markers{"wall"};
  std::string modal_file;  ///< resolved path; "" rigid wall (no modes)
  int n_modes = 0;
  std::string transfer = "rigid_link";  ///< tps | rigid_link
  Vec3 origin{0, 0, 0};
  std::string axes = "+x +y +z";
  std::vector<ControlSpec> controls;  ///< one per delta input (unused ones: empty marker)
  double c_ref = 1.0;                 ///< the mesh size is checked against it (units)
};

/// Positions and velocities through the air of the wall nodes (body axes).
struct WallState {
  std::vector<Vec3> x;  ///< position relative to O_b [m]
  std::vector<Vec3> v;  ///< velocity of the surface point relative to the air [m/s]
};

class Wall {
 public:
  /// Collects the wall faces of `mesh` (the mesh the model will use, in its node numbering),
  /// maps them to body axes, reads the modal model file and transfers its mode shapes to the
  /// wall nodes. Throws ConfigurationError naming the marker, file or value at fault: unknown
  /// markers, a mesh whose size does not fit c_ref (millimetres?), structural nodes that do not
  /// cover the wall, n_modes beyond the file's.
  Wall(const Mesh& mesh, const WallSpec& spec);

  int nNodes() const { return static_cast<int>(x0_.size()); }
  int nFaces() const { return static_cast<int>(face_ptr_.size()) - 1; }
  int nModes() const { return static_cast<int>(phi_.cols()); }
  /// Mesh node of wall node i (the mesh given to the constructor). The copies of a node split at
  /// a sharp edge (splitSharpEdges) that have wall faces are wall nodes of their own, with their
  /// parent's mode shapes and displacement, so that the loads on them add up as on one node.
  int meshNode(int i) const { return mesh_node_[i]; }
  /// Wall node of a mesh node, -1 if it is not on the wall.
  int wallNode(int mesh_node) const {
    return mesh_node < static_cast<int>(wall_of_mesh_.size()) ? wall_of_mesh_[mesh_node] : -1;
  }
  /// Faces (3 or 4 wall nodes, outward of the fluid, i.e. into the body).
  int faceBegin(int f) const { return face_ptr_[f]; }
  int faceEnd(int f) const { return face_ptr_[f + 1]; }
  int faceNode(int k) const { return face_nodes_[k]; }
  const std::vector<Vec3>& referencePositions() const { return x0_; }
  /// Mode shapes at the wall nodes, body axes: rows 3 i .. 3 i + 2 of node i.
  const Eigen::MatrixXd& modeShapes() const { return phi_; }
  /// Geometry -> body mapping (r_b = A (r_geo - origin)) of the mesh and the modal model file.
  const modal::GeometryFrame& frame() const { return frame_; }
  int nControls() const { return static_cast<int>(controls_.size()); }
  double extent() const { return extent_; }

  /// Displacement of the wall nodes (body axes) for modal coordinates and control deflections:
  /// Phi eta + the hinge rotations of the core's ControlSurface (linear superposition about
  /// the reference wall). The one wall motion of both models: the piston model evaluates on it,
  /// the Euler model hands it (mapped to the geometry frame) to MeshDeformation.
  std::vector<Vec3> displacement(const std::vector<double>& eta, const std::vector<double>& delta) const;

  /// Wall positions and velocities through the air for a rigid motion (velocity of O_b
  /// through the air V_air and angular velocity omega, body axes), modal coordinates and
  /// control deflections. Positions: reference + displacement(eta, delta); velocities
  /// V_air + omega x r + Phi eta_dot (quasi-static controls: no delta_dot term).
  WallState state(const Vec3& V_air, const Vec3& omega, const std::vector<double>& eta,
                  const std::vector<double>& eta_dot, const std::vector<double>& delta) const;

 private:
  void transferModes(const WallSpec& spec);
  SplineTransfer splineTransfer(const WallSpec& spec, const modal::ModalModel& body_model,
                                const std::vector<Vec3>& nodes) const;

  modal::GeometryFrame frame_;
  std::vector<int> mesh_node_, wall_of_mesh_;
  std::vector<Vec3> x0_;
  std::vector<int> face_ptr_{0}, face_nodes_;
  Eigen::MatrixXd phi_;
  std::vector<std::optional<ControlSurface>> controls_;  ///< geometry frame; empty: unused slot
  std::vector<std::pair<int, int>> copies_;              ///< (copy, parent) wall nodes of split sharp-edge nodes
  double extent_ = 0;
};

/// Splits "a, b,c" into names (empty entries dropped).
std::vector<std::string> splitList(const std::string& s);

/// The geometry frame of origin and geometry.axes; ConfigurationError naming the parameter.
modal::GeometryFrame geometryFrame(const Vec3& origin, const std::string& axes);

}  // namespace flexflight::aero
