// The wall surface of the aero models: faces of the wall markers in body axes, mode shapes
// transferred from the modal model file, control surfaces.
#include "flexflight/aero/wall.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "flexflight/aero/spline_transfer.hpp"
#include "flexflight/errors.hpp"
#include "flexflight/modal/modal_model.hpp"

namespace flexflight::aero {

namespace {
std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
std::string fmtPoint(const Eigen::Vector3d& x) {
  return "(" + fmt(x(0)) + ", " + fmt(x(1)) + ", " + fmt(x(2)) + ")";
}
Eigen::Vector3d ev(const Vec3& v) {
  return {v[0], v[1], v[2]};
}
Vec3 av(const Eigen::Vector3d& v) {
  return {v(0), v(1), v(2)};
}
}  // namespace

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, ',')) {
    const auto b = cur.find_first_not_of(" \t");
    const auto e = cur.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(cur.substr(b, e - b + 1));
  }
  return out;
}

modal::GeometryFrame geometryFrame(const Vec3& origin, const std::string& axes) {
  try {
    return modal::makeGeometryFrame(ev(origin), axes);
  } catch (const std::invalid_argument& e) {
    throw ConfigurationError(std::string("parameter 'geometry.axes': ") + e.what());
  }
}

Wall::Wall(const Mesh& mesh, const WallSpec& spec) : frame_(geometryFrame(spec.origin, spec.axes)) {
  if (spec.markers.empty())
    throw ConfigurationError("parameter 'markers.wall' is empty: name the wall markers of '" + mesh.source + "'");
  std::vector<char> is_wall(mesh.marker_names.size(), 0);
  const auto markerIndex = [&](const std::string& name, const std::string& param) {
    try {
      return mesh.marker(name);
    } catch (const MeshError& e) {
      throw ConfigurationError("parameter '" + param + "': " + e.what());
    }
  };
  for (const std::string& m : spec.markers) is_wall[markerIndex(m, "markers.wall")] = 1;
  std::vector<int> control_marker(spec.controls.size(), -1);
  for (std::size_t k = 0; k < spec.controls.size(); ++k) {
    if (spec.controls[k].marker.empty()) continue;
    control_marker[k] = markerIndex(spec.controls[k].marker, "control[" + std::to_string(k + 1) + "].marker");
    is_wall[control_marker[k]] = 1;  // a control surface carries loads: it is wall
  }
  wall_of_mesh_.assign(mesh.nNodes(), -1);
  for (int f = 0; f < mesh.nFaces(); ++f) {
    if (!is_wall[mesh.face_marker[f]]) continue;
    for (int k = mesh.face_ptr[f]; k < mesh.face_ptr[f + 1]; ++k) {
      const int node = mesh.face_nodes[k];
      if (wall_of_mesh_[node] < 0) {
        wall_of_mesh_[node] = static_cast<int>(mesh_node_.size());
        mesh_node_.push_back(node);
      }
      face_nodes_.push_back(wall_of_mesh_[node]);
    }
    face_ptr_.push_back(static_cast<int>(face_nodes_.size()));
  }
  // Copies of a node split at a sharp edge (Mesh::node_parent) are one point of the surface:
  // they take their parent's mode shapes and displacement, never a motion of their own.
  if (!mesh.node_parent.empty())
    for (int i = 0; i < static_cast<int>(mesh_node_.size()); ++i) {
      const int p = wall_of_mesh_[mesh.node_parent[mesh_node_[i]]];
      if (p >= 0 && p != i) copies_.push_back({i, p});
    }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (int node : mesh_node_) {
    const Eigen::Vector3d x = frame_.point(ev(mesh.x[node]));
    x0_.push_back(av(x));
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  extent_ = (hi - lo).norm();
  // A mesh in millimetres (or any unit slip) is a factor 1000 off the reference length.
  if (!(spec.c_ref > 0)) throw ConfigurationError("parameter 'c_ref' = " + fmt(spec.c_ref) + " must be > 0");
  const double ratio = extent_ / spec.c_ref;
  if (ratio > 300 || ratio < 1.0 / 300)
    throw ConfigurationError("mesh '" + mesh.source + "': the wall is " + fmt(extent_) +
                             " m across (bounding-box diagonal) but c_ref = " + fmt(spec.c_ref) + " m (ratio " +
                             fmt(ratio) + "): is the mesh in millimetres? Meshes are in metres (docs/conventions.md)");
  for (std::size_t k = 0; k < spec.controls.size(); ++k) {
    const ControlSpec& c = spec.controls[k];
    if (control_marker[k] < 0) {
      controls_.emplace_back();
      continue;
    }
    if (!(ev(c.axis).norm() > 0))
      throw ConfigurationError("parameter 'control[" + std::to_string(k + 1) +
                               "].axis' is zero: give the hinge direction");
    controls_.emplace_back(ControlSurface(mesh, c.marker, c.hinge, c.axis));
  }
  transferModes(spec);
}

// Mode shapes at the wall nodes, Phi_wall = H Phi_s, by the core's SplineTransfer (one path for
// both models; loads go back by the transpose, Q = Phi_wall^T f, so force and virtual work are
// conserved). Two ways to build H:
// - tps: thin-plate/radial spline (kernel chosen by the structural points: the planar
//   Harder-Desmarais kernel for a plate model, the 3D one otherwise; rigid motions exact); a beam
//   model (structural nodes on a line, with rotations) gets satellite points at +-c_ref/2 normal
//   to it, moving rigidly with their node, so that torsion and bending reach the whole wing.
// - rigid_link: each wall node is a satellite of the nearest structural node,
//   u_i = u_s + theta_s x (x_i - x_s), H = I: the beam model's own kinematics (sections rigid).
void Wall::transferModes(const WallSpec& spec) {
  phi_.resize(3 * nNodes(), 0);
  if (spec.modal_file.empty() || spec.n_modes == 0) return;
  if (spec.transfer != "rigid_link" && spec.transfer != "tps")
    throw ConfigurationError("parameter 'transfer' = '" + spec.transfer + "' is unknown; use tps or rigid_link");
  modal::ModalModel file;
  try {
    file = modal::readModalModel(spec.modal_file);
  } catch (const ConfigurationError& e) {  // a FileError; out of memory stays fatal
    throw ConfigurationError(std::string("modal_file: ") + e.what());
  }
  if (spec.n_modes < 0 || spec.n_modes > file.nModes())
    throw ConfigurationError("parameter 'n_modes' = " + std::to_string(spec.n_modes) + " but '" + spec.modal_file +
                             "' has " + std::to_string(file.nModes()) + " modes");
  if (file.nNodes() == 0) throw ConfigurationError("modal_file '" + spec.modal_file + "' has no nodes");
  // Nodes and shapes in body axes, by the same mapping as the mesh (and as the structure FMU's).
  const modal::ModalModel mm = modal::toBodyFrame(file, frame_);
  std::vector<Vec3> sn;
  for (const Eigen::Vector3d& x : mm.nodes) sn.push_back(av(x));
  SplineTransfer T = spec.transfer == "tps" ? splineTransfer(spec, mm, sn) : [&] {
    // Structural nodes must reach every part of the wall (a beam model inside the wing does).
    SplineOptions opt;
    opt.allow_extrapolation = true;
    SplineTransfer R = SplineTransfer::rigidLink(sn, x0_, opt);
    const double bound = 0.25 * extent_;
    const SplineCoverage& c = R.coverage();
    if (c.max_distance > bound)
      throw ConfigurationError("modal_file '" + spec.modal_file + "': its nodes do not cover the wall: wall node at " +
                               fmtPoint(frame_.A.transpose() * ev(x0_[c.worst_point]) + frame_.origin) +
                               " (geometry frame) is " + fmt(c.max_distance) +
                               " m from the nearest structural node, more than " + fmt(bound) +
                               " m (a quarter of the wall's size); check geometry.origin/axes and the units");
    return R;
  }();
  phi_.setZero(3 * nNodes(), spec.n_modes);
  const int dofs = T.dofsPerNode();
  for (int k = 0; k < spec.n_modes; ++k) {
    std::vector<double> field(dofs * mm.nNodes());
    for (int s = 0; s < mm.nNodes(); ++s)
      for (int c = 0; c < dofs; ++c) field[dofs * s + c] = mm.phi(6 * s + c, k);
    const std::vector<Vec3> W = T.toWall(field);
    for (int i = 0; i < nNodes(); ++i)
      for (int c = 0; c < 3; ++c) phi_(3 * i + c, k) = W[i][c];
  }
  for (const auto& [i, p] : copies_) phi_.middleRows<3>(3 * i) = phi_.middleRows<3>(3 * p);
}

SplineTransfer Wall::splineTransfer(const WallSpec& spec, const modal::ModalModel& mm,
                                    const std::vector<Vec3>& sn) const {
  // A line of nodes (a beam model) makes the spline degenerate: use the beam form.
  Eigen::MatrixXd X(mm.nNodes(), 3);
  for (int s = 0; s < mm.nNodes(); ++s) X.row(s) = mm.nodes[s].transpose();
  X.rowwise() -= X.colwise().mean();
  const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::MatrixXd>(X).singularValues();
  const bool line = mm.nNodes() < 3 || sv(1) < 1e-6 * sv(0);
  if (line && !mm.has_rotations)
    throw ConfigurationError("modal_file '" + spec.modal_file +
                             "': the structural nodes lie on a line (a beam model) but the file has no "
                             "rotations, which the spline transfer of a beam needs; write the modes with rotations or "
                             "use transfer = rigid_link");
  try {
    return line ? SplineTransfer::beam(sn, 0.5 * spec.c_ref, x0_) : SplineTransfer(sn, x0_);
  } catch (const ConfigurationError& e) {
    throw ConfigurationError("modal_file '" + spec.modal_file + "' (transfer tps): " + e.what());
  }
}

std::vector<Vec3> Wall::displacement(const std::vector<double>& eta, const std::vector<double>& delta) const {
  const int n = nNodes();
  const int m = nModes();
  std::vector<Vec3> d(n, Vec3{0, 0, 0});
  for (std::size_t k = 0; k < controls_.size() && k < delta.size(); ++k) {
    if (!controls_[k] || delta[k] == 0.0) continue;
    const ControlSurface& c = *controls_[k];
    // The rotation is in the geometry frame of the mesh; body axes by A (a rotation, det +1).
    for (std::size_t j = 0; j < c.nodes().size(); ++j) {
      const Eigen::Vector3d dj = frame_.A * ev(c.displacement(delta[k], j));
      Vec3& di = d[wall_of_mesh_[c.nodes()[j]]];
      for (int q = 0; q < 3; ++q) di[q] += dj(q);
    }
  }
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < m; ++k)
      for (int q = 0; q < 3; ++q) d[i][q] += phi_(3 * i + q, k) * eta[k];
  for (const auto& [i, p] : copies_) d[i] = d[p];
  return d;
}

WallState Wall::state(const Vec3& V_air, const Vec3& omega, const std::vector<double>& eta,
                      const std::vector<double>& eta_dot, const std::vector<double>& delta) const {
  const int n = nNodes();
  const int m = nModes();
  const std::vector<Vec3> d = displacement(eta, delta);
  WallState s;
  s.x.resize(n);
  s.v.resize(n);
  const Eigen::Vector3d w = ev(omega);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d dv = Eigen::Vector3d::Zero();
    for (int k = 0; k < m; ++k) dv += phi_.block<3, 1>(3 * i, k) * eta_dot[k];
    const Eigen::Vector3d x = ev(x0_[i]) + ev(d[i]);
    s.x[i] = av(x);
    s.v[i] = av(ev(V_air) + w.cross(x) + dv);
  }
  return s;
}

}  // namespace flexflight::aero
