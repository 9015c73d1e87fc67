// Monolithic rigid-flexible solver: the full equations (rigid and elastic rows together, the
// paper's Eq. (13) M_G(q) q_dot + ... = F_G with the time-varying mass matrix), classical RK4 on
// the whole state. The test oracle for the co-simulated structure + flight FMUs; it uses the same
// ModalIntegrals as the structure FMU.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>

#include "flexflight/structure/modal_integrals.hpp"

namespace flexflight::structure {

enum class RigidConstraint {
  Free,    // 6 rigid DOF
  Pinned,  // O_b fixed in space, 3 rotations free
  Hinge,   // O_b fixed, rotation about one body axis only (the pendulum)
};

struct RigidFlexibleState {
  double t = 0.0;
  Eigen::Vector3d R = Eigen::Vector3d::Zero();            // O_b in the inertial frame
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // body -> inertial
  Eigen::Vector3d V = Eigen::Vector3d::Zero();            // body axes
  Eigen::Vector3d w = Eigen::Vector3d::Zero();            // body axes
  Eigen::VectorXd eta, eta_dot;
};

struct RigidFlexibleEnergy {
  double T = 0.0;    // kinetic, 1/2 q^T M_G q
  double U = 0.0;    // strain, 1/2 eta^T K eta
  double U_g = 0.0;  // gravity, -int g.R dm
  double total() const { return T + U + U_g; }
};

class RigidFlexibleSolver {
 public:
  // g: gravity in the inertial frame (z down: (0, 0, 9.81)). hinge_axis: body axis for Hinge.
  RigidFlexibleSolver(const ModalIntegrals& integrals, RigidConstraint constraint,
                      const Eigen::Vector3d& g = Eigen::Vector3d(0, 0, 9.81),
                      const Eigen::Vector3d& hinge_axis = Eigen::Vector3d::UnitY());

  RigidFlexibleState state;
  // Optional external loads (body axes, about O_b) and generalized forces, added to gravity.
  std::function<void(const RigidFlexibleState&, Eigen::Vector3d& F, Eigen::Vector3d& M, Eigen::VectorXd& Q)> external;

  void step(double h);  // one classical RK4 step
  RigidFlexibleEnergy energy() const;
  // Mass matrix M_G(eta) on [V, w, eta_dot].
  Eigen::MatrixXd massMatrix(const Eigen::VectorXd& eta) const;
  // Time derivatives of V, w, eta_dot at a state (the accelerations the elastic rows see).
  void accelerations(const RigidFlexibleState& s, Eigen::Vector3d& V_dot, Eigen::Vector3d& w_dot,
                     Eigen::VectorXd& eta_ddot) const;

 private:
  using Vec = Eigen::VectorXd;
  Vec pack(const RigidFlexibleState& s) const;
  RigidFlexibleState unpack(const Vec& y, double t) const;
  Vec derivative(const RigidFlexibleState& s) const;
  const ModalIntegrals& I_;
  RigidConstraint constraint_;
  Eigen::Vector3d g_;
  Eigen::MatrixXd E_;  // admissible velocities: [V; w; eta_dot] = E q_red
};

}  // namespace flexflight::structure
