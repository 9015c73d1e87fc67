#pragma once
// The aero model behind the aero FMU: one small interface, two implementations (piston theory,
// Euler CFD) on the same wall surface (wall.hpp) with the same rigid motion, deformation,
// transfer and loads (wall_loads.hpp). No FMI types: the FMU glue (fmu_aero/fmu) fills an
// AeroConfig from its parameters, passes AeroInputs each step and publishes AeroOutputs.
// Errors: flexflight::ConfigurationError (bad file, marker, value) and flexflight::StepFailure
// (a step that could not be taken; the model keeps the state before it).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "flexflight/aero/wall.hpp"
#include "flexflight/aero/wall_loads.hpp"

namespace flexflight::aero {

/// Free-stream air: Mach + ISA altitude, or p and T (and V). See AeroConfig::air().
struct FreeStreamSpec {
  double Mach = 2.0;
  double altitude = 10000.0;   ///< [m], ISA 1976
  double p = 0, T = 0;         ///< [Pa], [K]; both > 0 replace the ISA values
  double V = 0;                ///< [m/s]; > 0 replaces Mach a
  double alpha = 0, beta = 0;  ///< [rad] direction of the stream (VelocitySource::FreeStream)
};

/// Thermodynamic state of the undisturbed air and the free-stream speed.
struct Air {
  double p = 0, T = 0, rho = 0, a = 0, V = 0;
  double gamma = 1.4, R_gas = 287.05287;
};

/// Where the velocity of the body relative to the air comes from.
enum class VelocitySource {
  FreeStream,  ///< the stream V (alpha, beta) fixed in G, plus the motion inputs
  Inputs,      ///< the body moves through still air with the inputs u v w p q r
};

struct PistonOptions {
  int order = 3;         ///< 1, 2 or 3 terms of the expansion in the normal-wash Mach number
  bool van_dyke = true;  ///< linear term times M / sqrt(M^2 - 1) (Ackeret's steady lift)
};

struct EulerOptions {
  std::string flux = "roe";
  int order = 2;
  double cfl = 5.0, cfl_inner = 100.0;
  int max_inner = 30;
  double residual_drop = 3.0;
  int steady_iterations = 2000;
  double steady_residual_drop = 6.0;
  std::string linear_solver = "lusgs";
  int threads = 1;
  std::string restart_file;  ///< flow state to start from instead of the steady solve
  /// [rad] wall nodes where the wall's faces turn by more than this are split, one control
  /// volume per side (splitSharpEdges, sharp_edges.hpp); 0: off. In [0, pi).
  double sharp_edge_angle = 0;
  std::string wall_pressure = "nodal";  ///< nodal | reconstructed (SolverOptions::wall_pressure)
};

/// Everything an aero model is built from (the FMU's parameters, files already resolved).
struct AeroConfig {
  std::string model = "piston";  ///< piston | euler
  WallSpec wall;                 ///< mesh, markers, modal file, transfer, geometry mapping
  std::vector<std::string> farfield_markers, symmetry_markers;
  VelocitySource velocity_source = VelocitySource::FreeStream;
  FreeStreamSpec freestream;
  Reference reference;
  PistonOptions piston;
  EulerOptions euler;
  std::string output_directory;  ///< "" none
  int output_interval = 0;       ///< every n steps; 0: only after initialization

  /// The free-stream air; throws ConfigurationError naming a non-physical value.
  Air air() const;
};

/// The inputs of one evaluation (body axes, SI; the flight and structure FMUs' outputs).
struct AeroInputs {
  Vec3 R{0, 0, 0};                   ///< O_b in G [m]
  Vec3 euler{0, 0, 0};               ///< phi, theta, psi [rad]
  Vec3 V_c{0, 0, 0};                 ///< velocity of O_b, body axes [m/s]
  Vec3 omega{0, 0, 0};               ///< angular velocity, body axes [rad/s]
  std::vector<double> eta, eta_dot;  ///< n_modes each
  std::vector<double> delta;         ///< one per control surface [rad]
};

struct AeroOutputs {
  WallLoads loads;  ///< F, M about O_b (body axes), coefficients, Q
  double Mach = 0, q_dyn = 0;
  int inner_iterations = 0;
  double residual_drop = 0;
  double min_cell_quality = 1.0;
};

class AeroModel {
 public:
  virtual ~AeroModel() = default;
  /// Prepares the model for the initial inputs at t0 (the CFD model converges the steady flow
  /// or reads its restart file) and returns the outputs at t0.
  virtual AeroOutputs initialize(double t0, const AeroInputs& in) = 0;
  /// Advances from t to t + dt; `in` are the inputs at t + dt (the wall's position and
  /// velocity there). Throws StepFailure leaving the state before the step.
  virtual AeroOutputs step(double t, double dt, const AeroInputs& in) = 0;
  /// Outputs for changed inputs without advancing (the piston model is algebraic in its
  /// inputs; the CFD model's loads depend on its flow state only).
  virtual AeroOutputs evaluate(const AeroInputs& in) const = 0;
  /// Everything that evolves, as bytes (FMU state, implicit-coupling rollback); restoring it
  /// reproduces later steps bitwise.
  virtual std::vector<std::uint8_t> saveState() const = 0;
  virtual void loadState(const std::vector<std::uint8_t>& bytes) = 0;
  /// Warnings the model wants logged (taken once; e.g. piston theory below Mach 1.3).
  std::vector<std::string> takeWarnings() { return std::move(warnings_); }
  /// Information the model wants logged (taken once; e.g. the nodes split at sharp edges).
  std::vector<std::string> takeNotes() { return std::move(notes_); }

  const Wall& wall() const { return *wall_; }
  const Air& air() const { return air_; }

 protected:
  AeroModel(const AeroConfig& cfg, std::shared_ptr<const Wall> wall);
  /// Body velocity through the air at O_b (body axes) for these inputs.
  Vec3 airVelocity(const AeroInputs& in) const;
  /// Velocity of the air in G (the stream of VelocitySource::FreeStream, 0 for Inputs).
  Eigen::Vector3d windVelocity() const;
  /// C_gb = Rz(psi) Ry(theta) Rx(phi) of the attitude inputs (v_G = C_gb v_b).
  static Eigen::Matrix3d attitude(const Vec3& euler);
  /// Wall positions and velocities through the air for these inputs.
  WallState wallState(const AeroInputs& in) const;
  /// F, M, coefficients and Q of nodal forces on the wall in this state.
  AeroOutputs summarize(const WallState& s, const std::vector<Vec3>& node_force, const AeroInputs& in) const;
  void warn(const std::string& w) { warnings_.push_back(w); }
  void note(const std::string& n) { notes_.push_back(n); }
  /// Writes the surface-pressure CSV of this state into the output directory (if any).
  void writeSurfaceCsv(const std::string& name, const WallState& s, const std::vector<double>& node_p) const;

  AeroConfig cfg_;
  std::shared_ptr<const Wall> wall_;
  Air air_;

 private:
  std::vector<std::string> warnings_, notes_;
};

/// Builds the model cfg.model names (ConfigurationError for an unknown name or bad input).
std::unique_ptr<AeroModel> makeAeroModel(const AeroConfig& cfg);

}  // namespace flexflight::aero
