// The wall surface of the aero models: faces of the wall markers in body axes, mode shapes
// transferred from the modal model file, control surfaces.
#include "flexflight/aero/wall.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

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
  std::vector<std::vector<char>> in_control(spec.controls.size());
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
    Control c;
    c.hinge = frame_.point(ev(spec.controls[k].hinge));
    const Eigen::Vector3d axis = ev(spec.controls[k].axis);
    if (control_marker[k] >= 0 && !(axis.norm() > 0))
      throw ConfigurationError("parameter 'control[" + std::to_string(k + 1) +
                               "].axis' is zero: give the hinge direction");
    c.axis = axis.norm() > 0 ? Eigen::Vector3d(frame_.A * axis.normalized()) : Eigen::Vector3d::UnitY();
    if (control_marker[k] >= 0) {
      std::vector<char> seen(x0_.size(), 0);
      for (int f = 0; f < mesh.nFaces(); ++f) {
        if (mesh.face_marker[f] != control_marker[k]) continue;
        for (int j = mesh.face_ptr[f]; j < mesh.face_ptr[f + 1]; ++j) {
          const int w = wall_of_mesh_[mesh.face_nodes[j]];
          if (!seen[w]) c.nodes.push_back(w);
          seen[w] = 1;
        }
      }
    }
    controls_.push_back(std::move(c));
  }
  transferModes(spec);
}

// Rigid-link transfer: wall node i follows the nearest structural node s,
// u_i = u_s + theta_s x (x_i - x_s). Rigid motions of the structure are reproduced exactly, and
// the loads go back by the transpose (Q = Phi_wall^T f), so force and work are conserved.
void Wall::transferModes(const WallSpec& spec) {
  phi_.resize(3 * nNodes(), 0);
  if (spec.modal_file.empty() || spec.n_modes == 0) return;
  if (spec.transfer != "rigid_link")
    throw ConfigurationError("parameter 'transfer' = '" + spec.transfer + "' is unknown; use rigid_link");
  modal::ModalModel file;
  try {
    file = modal::readModalModel(spec.modal_file);
  } catch (const std::exception& e) {
    throw ConfigurationError(std::string("modal_file: ") + e.what());
  }
  if (spec.n_modes < 0 || spec.n_modes > file.nModes())
    throw ConfigurationError("parameter 'n_modes' = " + std::to_string(spec.n_modes) + " but '" + spec.modal_file + "' has " +
                             std::to_string(file.nModes()) + " modes");
  if (file.nNodes() == 0) throw ConfigurationError("modal_file '" + spec.modal_file + "' has no nodes");
  // Nodes and shapes in body axes, by the same mapping as the mesh (and as the structure FMU's).
  const modal::ModalModel mm = modal::toBodyFrame(file, frame_);
  const std::vector<Eigen::Vector3d>& xs = mm.nodes;
  phi_.setZero(3 * nNodes(), spec.n_modes);
  double worst = 0;
  int worst_node = -1;
  for (int i = 0; i < nNodes(); ++i) {
    const Eigen::Vector3d xi = ev(x0_[i]);
    int best = 0;
    double d2 = std::numeric_limits<double>::max();
    for (int s = 0; s < mm.nNodes(); ++s) {
      const double d = (xs[s] - xi).squaredNorm();
      if (d < d2) d2 = d, best = s;
    }
    if (d2 > worst) worst = d2, worst_node = i;
    const Eigen::Vector3d arm = xi - xs[best];
    for (int k = 0; k < spec.n_modes; ++k) {
      const Eigen::Vector3d u = mm.phi.block<3, 1>(6 * best, k);
      const Eigen::Vector3d th = mm.phi.block<3, 1>(6 * best + 3, k);
      phi_.block<3, 1>(3 * i, k) = u + th.cross(arm);
    }
  }
  // Structural nodes must reach every part of the wall (a beam model inside the wing does).
  const double bound = 0.25 * extent_;
  if (std::sqrt(worst) > bound)
    throw ConfigurationError("modal_file '" + spec.modal_file + "': its nodes do not cover the wall: wall node at " +
                             fmtPoint(frame_.A.transpose() * ev(x0_[worst_node]) + frame_.origin) +
                             " (geometry frame) is " + fmt(std::sqrt(worst)) +
                             " m from the nearest structural node, more than " + fmt(bound) +
                             " m (a quarter of the wall's size); check geometry.origin/axes and the units");
}

WallState Wall::state(const Vec3& V_air, const Vec3& omega, const std::vector<double>& eta,
                      const std::vector<double>& eta_dot, const std::vector<double>& delta) const {
  const int n = nNodes();
  const int m = nModes();
  WallState s;
  s.x = x0_;
  s.v.assign(n, V_air);
  for (std::size_t k = 0; k < controls_.size() && k < delta.size(); ++k) {
    const Control& c = controls_[k];
    if (c.nodes.empty() || delta[k] == 0.0) continue;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(delta[k], c.axis).toRotationMatrix();
    for (int i : c.nodes) s.x[i] = av(c.hinge + R * (ev(x0_[i]) - c.hinge));
  }
  const Eigen::Vector3d w = ev(omega);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();
    for (int k = 0; k < m; ++k) {
      d += phi_.block<3, 1>(3 * i, k) * eta[k];
      dv += phi_.block<3, 1>(3 * i, k) * eta_dot[k];
    }
    const Eigen::Vector3d x = ev(s.x[i]) + d;
    s.x[i] = av(x);
    s.v[i] = av(ev(V_air) + w.cross(x) + dv);
  }
  return s;
}

}  // namespace flexflight::aero
