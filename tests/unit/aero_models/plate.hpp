// A flat plate in body axes for the aero model tests: chord 1 (x from 0 to 1), span 1 (y from 0
// to 1), z = 0, n x n quads on each side. The upper side (air at -z, body z down) and the lower
// side (air at +z) have their own nodes; faces are oriented outward of the fluid.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "flexflight/aero/mesh.hpp"
#include "flexflight/aero/piston.hpp"
#include "flexflight/modal/modal_model.hpp"

namespace fftest {

namespace ae = flexflight::aero;

inline ae::Mesh plateMesh(int n, bool upper = true, bool lower = true) {
  ae::Mesh m;
  m.source = "plate";
  m.marker_names = {"upper", "lower"};
  const auto node = [&](int side, int i, int j) { return side * (n + 1) * (n + 1) + i * (n + 1) + j; };
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) m.x.push_back({double(i) / n, double(j) / n, 0.0});
  for (int side = 0; side < 2; ++side) {
    if ((side == 0 && !upper) || (side == 1 && !lower)) continue;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        // Counter-clockwise in the x-y plane: normal +z, out of the upper air (at -z) into the
        // plate; the reverse order gives -z for the lower side.
        int q[4] = {node(side, i, j), node(side, i + 1, j), node(side, i + 1, j + 1), node(side, i, j + 1)};
        if (side == 1) std::swap(q[1], q[3]);
        for (int k : q) m.face_nodes.push_back(k);
        m.face_ptr.push_back(static_cast<int>(m.face_nodes.size()));
        m.face_marker.push_back(side);
      }
  }
  return m;
}

// Configuration of a piston model on the plate: freestream Mach M at p = 1e5 Pa, T = 300 K.
inline ae::AeroConfig plateConfig(double M, double alpha, int order, bool van_dyke) {
  ae::AeroConfig c;
  c.wall.markers = {"upper", "lower"};
  c.wall.axes = "+x +y +z";
  c.freestream.Mach = M;
  c.freestream.p = 1e5;
  c.freestream.T = 300;
  c.freestream.alpha = alpha;
  c.piston.order = order;
  c.piston.van_dyke = van_dyke;
  c.reference.S = 1.0;
  c.reference.c = 1.0;
  c.reference.b = 1.0;
  return c;
}

// A modal model file with rigid "modes" of the plate: translation z, translation x, rotation
// about the y axis through the origin (translations theta x r, rotations theta), on a 3 x 3 grid
// of structural nodes in the plate's plane.
inline std::string rigidModesFile(const std::string& name, const std::vector<Eigen::Vector3d>& nodes) {
  namespace st = flexflight::modal;
  st::ModalModel m;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    m.node_ids.push_back(static_cast<int>(k) + 1);
    m.nodes.push_back(nodes[k]);
  }
  const int N = static_cast<int>(m.nodes.size());
  m.has_rotations = true;
  m.phi = Eigen::MatrixXd::Zero(6 * N, 3);
  for (int s = 0; s < N; ++s) {
    m.phi(6 * s + 2, 0) = 1.0;
    m.phi(6 * s + 0, 1) = 1.0;
    const Eigen::Vector3d th(0, 1, 0);
    m.phi.block<3, 1>(6 * s, 2) = th.cross(m.nodes[s]);
    m.phi.block<3, 1>(6 * s + 3, 2) = th;
  }
  m.frequency_hz = Eigen::VectorXd::Constant(3, 1.0);
  m.generalized_mass = Eigen::VectorXd::Constant(3, 1.0);
  m.generalized_stiffness = Eigen::VectorXd::Constant(3, std::pow(2 * M_PI, 2));
  m.damping_ratio = Eigen::VectorXd::Zero(3);
  const std::string path = ::testing::TempDir() + "/ffa_" + name + ".modal";
  st::writeModalModel(m, path);
  return path;
}

inline std::string rigidModesFile(const std::string& name) {
  std::vector<Eigen::Vector3d> nodes;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) nodes.emplace_back(0.5 * i, 0.5 * j, 0.0);
  return rigidModesFile(name, nodes);
}

inline ae::AeroInputs rest(int n_modes = 0) {
  ae::AeroInputs in;
  in.eta.assign(n_modes, 0.0);
  in.eta_dot.assign(n_modes, 0.0);
  return in;
}

}  // namespace fftest
