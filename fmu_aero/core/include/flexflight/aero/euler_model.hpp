#pragma once
// The Euler CFD model behind the aero FMU: the finite-volume Solver on the mesh, its steady flow
// for the initial state (or a restart file), then one dual-time physical step per FMU step.
// Loads are the solver's nodal pressure forces on the wall, summarized by wallLoads() exactly as
// the piston model's. The grid does not move yet: inputs that would move or deform the wall
// after initialization are refused (ConfigurationError) until the core has moving grids.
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
  /// Solver options and free stream this configuration and these inputs give (what a direct
  /// run of the core uses to reproduce the model).
  SolverOptions solverOptions() const;
  FreeStream freeStream(const AeroInputs& in) const;
  /// Nodal pressure forces on the wall, body axes (the nodal force vector of wallLoads()).
  std::vector<Vec3> nodalForces() const;
  /// Writes the flow state to a restart file (read back through EulerOptions::restart_file).
  void writeRestart(const std::string& path) const;

 private:
  void prepare(const AeroInputs& in);  // solver + wall for these initial inputs, no solve
  void checkFixedWall(const AeroInputs& in) const;
  void writeOutput(const std::string& tag) const;
  AeroOutputs outputs() const;

  Mesh mesh_;                        // kept for prepare()
  std::vector<BoundaryKind> kinds_;  // per mesh marker
  std::vector<std::string> wall_markers_;
  std::unique_ptr<Solver> solver_;
  AeroInputs initial_;
  int last_inner_ = 0;
  double last_drop_ = 0;
  long steps_ = 0;
};

}  // namespace flexflight::aero
