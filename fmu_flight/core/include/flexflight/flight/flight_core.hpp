// Rigid-body flight mechanics in quasi-coordinates (body axes), the flight discipline of
// FlexFlight. No FMI types here: the FMU glue (fmu_flight/fmu) binds this to flight.xml.
// Equations, frames and modes: docs/theory.md "Flight mechanics", docs/conventions.md.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>

#include "flexflight/flight/atmosphere.hpp"
#include "flexflight/flight/integrator.hpp"
#include "flexflight/flight/rotation.hpp"

namespace flexflight::flight {

enum class DofMode : int {
  free = 0,          // 6-DOF
  longitudinal = 1,  // u, w, q only (x, z, pitch)
  pitch_only = 2,    // rotation about body y, centre of mass fixed (or in uniform translation)
  forced_pitch = 3,  // theta = alpha0 + alpha_m sin(omega_f t) imposed, uniform horizontal flight
  hinge = 4,         // revolute joint: rotation about hinge_axis through O_b, O_b fixed (or in uniform translation)
  clamped = 5,       // no rigid motion (uniform translation with the initial V_c)
  ball = 6,          // ball joint: three rotations about O_b, O_b fixed (or in uniform translation)
};
inline constexpr int kNumDofModes = 7;
const char* dofModeName(DofMode m);

struct FlightParameters {
  double mass = 1.0;                // kg
  Mat3 inertia = Mat3::Identity();  // kg m^2, tensor about O_b in body axes (inertiaTensor())
  Vec3 r_cg = Vec3::Zero();         // m, centre of mass relative to O_b, body axes
  DofMode dof_mode = DofMode::free;
  Vec3 hinge_axis = Vec3::UnitY();  // body axes, dof_mode hinge: the joint axis (normalised by the core)
  // Initial state (at t0). Position of O_b in G (z down), 3-2-1 Euler angles, body velocity of
  // O_b and body rates.
  Vec3 R0 = Vec3::Zero();
  double phi0 = 0.0, theta0 = 0.0, psi0 = 0.0;
  Vec3 V0 = Vec3::Zero();
  Vec3 omega0 = Vec3::Zero();
  // Forced pitch law (dof_mode forced_pitch), t is the absolute simulation time.
  double alpha0 = 0.0, alpha_m = 0.0, omega_f = 0.0;
  bool gravity = true;
  double g = 9.80665;  // m/s^2, along +z of G
  IntegratorSettings integrator;
};

// External loads in body axes, forces at / moments about O_b. F_el, M_el are the elastic
// inertial loads computed by the structure (the eta terms of the momentum equations, moved to
// the right-hand side with their sign); they add to the aerodynamic loads.
struct Loads {
  Vec3 F_aero = Vec3::Zero();
  Vec3 M_aero = Vec3::Zero();
  Vec3 F_el = Vec3::Zero();
  Vec3 M_el = Vec3::Zero();
};
// Loads at time tau within the current step (e.g. linearly extrapolated inputs).
using LoadsAt = std::function<Loads(double tau)>;

// Complete dynamic state: y = [R_c(3), q(4), V_c(3), omega(3)] at time t. Trivially copyable,
// so it can be saved as raw bytes.
struct FlightState {
  static constexpr int kSize = 13;
  double t = 0.0;
  std::array<double, kSize> y{};
};

struct FlightOutputs {
  Vec3 R_c;                 // m, O_b in G
  Vec3 euler;               // rad, (phi, theta, psi)
  Quat quat;                // body -> G
  Vec3 V_c, omega;          // body axes
  Vec3 V_c_dot, omega_dot;  // time derivatives of the body components
  double alpha = 0, beta = 0, airspeed = 0, mach = 0, q_dyn = 0, altitude = 0;
  Atmosphere atmosphere;
  Vec3 g_body;  // gravity in body axes (zero with gravity off)
  // Load the constraints of the dof mode apply (body axes, about O_b); zero in free mode.
  Vec3 F_constraint, M_constraint;
  double M_drive = 0;                               // M_constraint.y: the driving moment of forced pitch
  double kinetic_energy = 0, potential_energy = 0;  // J; potential of gravity, -m g z_cg
  Vec3 R_cg;                                        // m, centre of mass in G
};

class FlightCore {
 public:
  // Validates the parameters (std::invalid_argument naming the parameter as in flight.xml)
  // and sets the initial state at t0.
  FlightCore(const FlightParameters& params, double t0);
  ~FlightCore();
  FlightCore(const FlightCore&) = delete;
  FlightCore& operator=(const FlightCore&) = delete;

  // Advances from time() to time() + h with the loads at the intermediate times.
  void step(double h, const LoadsAt& loads);
  // Outputs at time() given the loads at that time.
  FlightOutputs outputs(const Loads& loads) const;

  double time() const { return state_.t; }
  const FlightState& state() const { return state_; }
  void setState(const FlightState& s) { state_ = s; }
  const FlightParameters& parameters() const { return p_; }

  // Body accelerations (V_c_dot, omega_dot) of the mode's equations at state y, time t.
  void accelerations(double t, const double* y, const Loads& loads, Vec3& V_dot, Vec3& omega_dot) const;

 private:
  void rhs(double t, const double* y, double* ydot) const;
  void project(double t, double* y) const;
  void kinematicState(double t, double* y) const;  // forced_pitch and clamped
  bool pivoted() const {
    return p_.dof_mode == DofMode::pitch_only || p_.dof_mode == DofMode::hinge || p_.dof_mode == DofMode::ball;
  }

  FlightParameters p_;
  double t0_ = 0.0;
  FlightState state_;
  // Constant mass data of the mode, computed once.
  Eigen::Matrix<double, 6, 6> M6_;  // [[m I, -s~], [s~, J]]
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> M6_llt_;
  Eigen::LLT<Eigen::Matrix3d> longitudinal_llt_;  // rows/cols (u, w, q) of M6
  Vec3 s_;                                        // first mass moment m r_cg
  Vec3 r_pivot_ = Vec3::Zero();                   // fixed point of pitch_only / hinge / ball, from O_b
  Vec3 axis_ = Vec3::UnitY();                     // unit hinge axis (body), pitch_only: y
  Mat3 J_pivot_ = Mat3::Identity();               // inertia about the pivot
  Eigen::LLT<Mat3> J_pivot_llt_;
  Vec3 R_pivot0_ = Vec3::Zero();  // pivot in G at t0
  Vec3 V_pivot_ = Vec3::Zero();   // constant inertial velocity of the pivot
  Quat quat0_;                    // initial attitude (clamped, forced_pitch)
  std::unique_ptr<ErkIntegrator> integrator_;
  const LoadsAt* loads_ = nullptr;  // valid during step()
};

}  // namespace flexflight::flight
