// Helpers of the aero FMU tests: an instance through the FMI 2.0 C API (its outputs), rigid "modes" of the
// packaged wing.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "aero_variables.hpp"
#include "flexflight/modal/modal_model.hpp"
#include "fmi2/fmi2Functions.h"
#include "fmi_test_instance.hpp"

namespace fftest {

namespace vr = flexflight::fmu::aero::vr;
using flexflight::test::Log;
using flexflight::test::logger;
inline const std::string kRes = FLEXFLIGHT_AERO_RESOURCES;

class Fmu : public flexflight::test::Instance {
 public:
  Fmu() : Instance("aero", vr::kGuid, kRes) {}
  // Every Real output (F, M, coefficients, Q, Mach, q_dyn, residual_drop, min_cell_quality).
  std::vector<double> outputs() {
    std::vector<fmi2ValueReference> r;
    for (unsigned v = vr::F_aero_x; v <= vr::min_cell_quality; ++v)
      if (v != vr::inner_iterations) r.push_back(v);
    std::vector<double> x(r.size());
    EXPECT_EQ(fmi2GetReal(c, r.data(), r.size(), x.data()), fmi2OK);
    return x;
  }
};

// Rigid "modes" of the packaged wing on its beam line (geometry frame, x chordwise, z up):
// translation z, translation x, rotation about the y axis through the origin.
inline std::string rigidModes(const std::string& name, double shift_y = 0.0) {
  namespace st = flexflight::modal;
  st::ModalModel m;
  for (int j = 0; j <= 10; ++j) {
    m.node_ids.push_back(j + 1);
    m.nodes.emplace_back(0.15, 0.1 * j + shift_y, 0.0);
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

}  // namespace fftest
