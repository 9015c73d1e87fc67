#pragma once
// The Euler CFD model behind the aero FMU: the finite-volume Solver on the mesh in the inertial
// frame G (docs/aero.md, "The CFD grid"). Each step, the paper's coupling sequence: the wall
// displacement of the inputs at t + dt (Wall::displacement: Phi eta, transferred once, plus the
// control-surface rotations by delta), the spring-analogy MeshDeformation of the grid, the
// quality check of the deformed grid (an inverted or flattened cell is a StepFailure naming it,
// before the solver is touched), the rigid placement at the position and attitude inputs
// (x_G = R + C_gb A (x_geo - origin)), Solver::setNextPositions (or setNextRigidTransform when
// the wall is at its initial shape), one dual-time physical step; the grid velocity of the ALE
// step, at the wall too, comes from the swept volumes of that motion (GCL exact), so that the
// wall velocity the flow sees is the one of the positions: V_c, omega and eta_dot enter through
// the position, attitude and eta they integrate to. The steady flow for the initial state (or a
// restart file) at initialization. Loads are the solver's nodal pressure forces on the wall, in
// body axes, summarized by wallLoads() exactly as the piston model's. With
// EulerOptions::sharp_edge_angle the mesh's sharp wall edges are split once, before anything maps
// wall nodes (splitSharpEdges); the copies move with their node (Wall, MeshDeformation).
#include <memory>

#include "flexflight/aero/aero_model.hpp"
#include "flexflight/aero/deformation.hpp"
#include "flexflight/aero/mesh_quality.hpp"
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
  /// Node positions (geometry frame, solver numbering) of the deformed, not yet placed grid for
  /// the eta and delta of `in`; the quality of the initial grid's cells is checked (StepFailure
  /// naming the cell) and `quality` receives min_cell_quality (see AeroOutputs).
  std::vector<Vec3> deformedGrid(const AeroInputs& in, double& quality) const;

 private:
  void prepare(const AeroInputs& in);             // solver + wall for these initial inputs, no solve
  bool initialShape(const AeroInputs& in) const;  // eta and delta as at initialization
  std::vector<double> placed(const std::vector<Vec3>& x, const AeroInputs& in) const;
  void writeOutput(const std::string& tag) const;
  AeroOutputs outputs() const;

  Mesh mesh_;                        // kept for prepare()
  std::vector<BoundaryKind> kinds_;  // per mesh marker
  std::vector<std::string> wall_markers_;
  std::unique_ptr<Solver> solver_;
  AeroInputs initial_, current_;             // inputs at initialization and at the current time
  RigidTransform T0_;                        // placement of the reference grid (initial inputs)
  std::unique_ptr<MeshDeformation> deform_;  // none for a wall without modes and controls
  double flat0_ = 0;                         // pi - largest dihedral angle of the undeformed mesh
  double quality_ = 1.0;                     // min_cell_quality of the current grid
  double quality0_ = 1.0;                    // ... of the initial grid
  int last_inner_ = 0;
  double last_drop_ = 0;
  long steps_ = 0;
};

}  // namespace flexflight::aero
