#pragma once
// The Euler CFD model behind the aero FMU: the finite-volume Solver on the mesh in the inertial
// frame G, the grid placed rigidly at the vehicle's position and attitude (inputs x y z phi theta
// psi; the core's ALE step takes the grid velocity from the positions, GCL exact), the air at
// rest or streaming (VelocitySource). The steady flow for the initial state (or a restart file)
// at initialization, then one dual-time physical step per FMU step. Loads are the solver's
// nodal pressure forces on the wall, in body axes, summarized by wallLoads() exactly as the
// piston model's. The wall does not deform yet: eta, eta_dot or delta other than their initial
// values are refused (ConfigurationError) until the mesh deformation is in the core.
#include <memory>

#include "flexflight/aero/aero_model.hpp"
#include "flexflight/aero/solver.hpp"

namespace flexflight::aero {

class EulerModel final : public AeroModel {
 public:
  EulerModel(const AeroConfig& cfg, Mesh mesh);
  AeroOutputs initialize(double t0, const AeroInputs& in) override;
  AeroOutputs step(double t, double dt, const AeroInputs& in) override;
  AeroOutputs evaluate(const AeroInputs& in) const override;
  std::vector<std::uint8_t> saveState() const override;
  void loadState(const std::vector<std::uint8_t>& bytes) override;

  const Solver& solver() const { return *solver_; }
  /// Solver options of this configuration (what a direct run of the core uses).
  SolverOptions solverOptions() const;
  /// Geometry frame -> G placement of the grid for the position and attitude of `in`.
  RigidTransform placement(const AeroInputs& in) const;
  /// Nodal pressure forces on the wall, body axes (the nodal force vector of wallLoads()).
  std::vector<Vec3> nodalForces() const;
  /// Writes the flow state to a restart file (read back through EulerOptions::restart_file).
  void writeRestart(const std::string& path) const;

 private:
  void prepare(const AeroInputs& in);  // solver + wall for these initial inputs, no solve
  void checkRigidWall(const AeroInputs& in) const;
  void writeOutput(const std::string& tag) const;
  AeroOutputs outputs() const;

  Mesh mesh_;                          // kept for prepare()
  std::vector<BoundaryKind> kinds_;    // per mesh marker
  std::vector<std::string> wall_markers_;
  std::unique_ptr<Solver> solver_;
  AeroInputs initial_, current_;       // inputs at initialization and at the current time
  RigidTransform T0_;                  // placement of the reference grid (initial inputs)
  int last_inner_ = 0;
  double last_drop_ = 0;
  long steps_ = 0;
};

}  // namespace flexflight::aero
