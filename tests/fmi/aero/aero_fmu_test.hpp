// Helpers of the aero FMU tests: an instance through the FMI 2.0 C API (its outputs), rigid "modes" of the
// packaged wing.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "aero_models/plate.hpp"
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
  std::vector<Eigen::Vector3d> nodes;
  for (int j = 0; j <= 10; ++j) nodes.emplace_back(0.15, 0.1 * j + shift_y, 0.0);
  return rigidModesFile(name, nodes);
}

}  // namespace fftest
