#pragma once
// Split nodes at sharp wall edges: one control volume per side of the edge.
//
// A vertex-centred scheme has one state at a node of a sharp edge (the leading and trailing
// edges, the ridge of a diamond airfoil, a wing tip). Its control volume straddles the attached
// shock or the expansion and its wall area vectors on both faces nearly cancel, so it does not
// turn the flow: the compression starts a node downstream, a drag error of first order in h
// (docs/aero.md, "Drag at sharp edges"). Splitting the node gives each side its own state, wall
// normal and neighbours, as the cells on that side of a cell-centred scheme have.
#include <string>
#include <vector>

#include "flexflight/aero/mesh.hpp"

namespace flexflight::aero {

struct SharpEdgeSplit {
  int nodes = 0;            ///< nodes split
  int copies = 0;           ///< nodes added (one per side beyond the first)
  int faces = 0;            ///< split faces (Mesh::split_node), the dual faces between copies
  int refused = 0;          ///< sharp nodes left whole (see splitSharpEdges)
  std::string why_refused;  ///< the first refusal, naming the node
};

/// Splits every node of the wall markers at which the faces of those markers around it fall into
/// two or more smooth groups: adjacent faces (sharing an edge through the node) whose normals
/// differ by more than `angle` [rad] belong to different groups. Each group keeps a copy of the
/// node (same position and tag), and at a knife edge (the groups' tangents, pointing away from
/// the node, within 120 degrees of each other: the fluid wraps more than 240 degrees round it,
/// as at a leading or trailing edge or a wing tip) the cells behind every face get a copy of
/// their own, without wall. Every cell around the node goes to one copy: a cell with a face of a
/// group to that group; the others by a priority flood through the faces at the node, each to
/// the group its centroid faces most (so the groups are connected and meet near the bisector).
/// Cells and boundary faces are renumbered to their copy, and the faces between the cells of
/// two copies are listed in Mesh::split_*, from which buildDualMesh makes the edge between the
/// copies (no length: first order across it). A node is left whole, counted in `refused` and
/// named in `why_refused`, when its wall faces belong to more than one marker (their prescribed
/// motions could differ), when one cell has faces in two groups, or when one group's cells are
/// not connected through faces at the node. angle <= 0 splits nothing. Throws MeshError for an
/// unknown marker or a mesh that was split already.
SharpEdgeSplit splitSharpEdges(Mesh& mesh, const std::vector<std::string>& wall_markers, double angle);

}  // namespace flexflight::aero
