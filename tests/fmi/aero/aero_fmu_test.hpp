// Helpers of the aero FMU tests: an instance through the FMI 2.0 C API (its outputs), rigid "modes" of the
// packaged wing.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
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
inline const std::string kFlapMesh = FLEXFLIGHT_AERO_FLAP_MESH;  // plate_wing.geo -setnumber flap 1
constexpr double kDeg = M_PI / 180;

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

/// The FMU state test of every model: `steps` steps driven by drive(f, s) (s = 0, 1, ...), the
/// state saved and serialized, `steps` more; restoring it in the same instance and deserializing
/// it into a fresh instance set up by `configure` must repeat those outputs bitwise. `after`
/// receives the outputs of the steps after the save.
inline void expectStateRoundTripIsBitwise(const std::function<void(Fmu&)>& configure,
                                          const std::function<void(Fmu&, int)>& drive, double h, int steps,
                                          const std::string& what, std::vector<std::vector<double>>* after = nullptr) {
  Fmu a;
  configure(a);
  for (int s = 0; s < steps; ++s) {
    drive(a, s);
    ASSERT_EQ(a.step(s * h, h), fmi2OK) << what << "\n" << a.log.all();
  }
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(a.c, &state), fmi2OK);
  const std::vector<char> bytes = flexflight::test::serializeState(a.c, state);
  ASSERT_FALSE(bytes.empty());
  auto run = [&](Fmu& f) {
    std::vector<std::vector<double>> out;
    for (int s = steps; s < 2 * steps; ++s) {
      drive(f, s);
      EXPECT_EQ(f.step(s * h, h), fmi2OK) << what << "\n" << f.log.all();
      out.push_back(f.outputs());
    }
    return out;
  };
  const auto first = run(a);
  ASSERT_EQ(fmi2SetFMUstate(a.c, state), fmi2OK);
  EXPECT_EQ(run(a), first) << what << ": restore in the same instance";
  Fmu b;
  configure(b);
  fmi2FMUstate sb = nullptr;
  ASSERT_EQ(fmi2DeSerializeFMUstate(b.c, bytes.data(), bytes.size(), &sb), fmi2OK);
  ASSERT_EQ(fmi2SetFMUstate(b.c, sb), fmi2OK) << b.log.all();
  EXPECT_EQ(run(b), first) << what << ": deserialized into another instance";
  fmi2FreeFMUstate(a.c, &state);
  fmi2FreeFMUstate(b.c, &sb);
  if (after) *after = first;
}

}  // namespace fftest
