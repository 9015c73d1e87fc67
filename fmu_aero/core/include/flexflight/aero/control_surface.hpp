#pragma once
// Control surfaces (rudder, canard, flap, all-moving fin): the nodes of a wall marker rotate
// rigidly about a hinge axis by the deflection delta; that rotation is their wall displacement
// for MeshDeformation, added to the elastic one (linear superposition about the initial grid:
// d = d_elastic + (R(delta) - I)(x0 - p), exact for a rigid vehicle and to first order in the
// elastic displacement otherwise).
// Sign: positive delta turns the surface right-handed about `axis`. With the conventions of
// docs/conventions.md (body x forward, y right, z down) an elevator hinged along +y, or a
// rudder hinged along +z, turns trailing edge down, respectively trailing edge left.
// Nodes shared with another marker (the rudder's edges on the fin, a fin root on the body)
// move with the control surface: the faces of the neighbouring marker at that edge absorb the
// shear. Meshes for large deflections need a gap there (or a sliding symmetry plane for an
// all-moving fin rotating about its normal); checkMeshQuality reports when the shear is too large.
#include <string>
#include <vector>

#include "flexflight/aero/mesh.hpp"

namespace flexflight::aero {

class ControlSurface {
 public:
  /// Nodes of `marker` (MeshError if unknown) rotating about the line through hinge_point
  /// along hinge_axis (any non-zero length; ConfigurationError if zero).
  ControlSurface(const Mesh& mesh, const std::string& marker, const Vec3& hinge_point, const Vec3& hinge_axis);

  const std::string& marker() const { return marker_; }
  const std::vector<int>& nodes() const { return nodes_; }

  /// Adds the hinge rotation by delta [rad] of every node of the marker to d (one per mesh
  /// node, the wall-displacement array of MeshDeformation).
  void addDisplacement(double delta, std::vector<Vec3>& d) const;
  /// Displacement (R(delta) - I)(x0 - p) of nodes()[k] (the aero models' Wall maps it to its
  /// wall nodes: one rotation for the piston and the Euler model).
  Vec3 displacement(double delta, std::size_t k) const;

 private:
  std::string marker_;
  std::vector<int> nodes_;
  std::vector<Vec3> x0_;  ///< initial positions of the nodes
  Vec3 p_, a_;
};

}  // namespace flexflight::aero
