// Elastic rows of the rigid-flexible equations with the rigid motion given (the structure FMU):
//   M_e eta_ddot + (C_e + 2 G(w)) eta_dot + (K_e + G(w_dot) + N(w) + k_G(t)) eta
//       = Q + S1^T (g_b - V_dot - w~ V) - S2^T w_dot - c(w)
// with the geometric stiffness k_G(t) = sum_k c_k(t) k_G,k of the inertial load (when the modal
// model has it, docs/theory.md "Geometric stiffening")
// integrated over a step by classical RK4 (ARKODE ERKStep, fixed sub-steps) or CVODE BDF.
// Also the elastic inertial loads on the rigid body (the eta terms of the rigid rows).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>

#include "flexflight/structure/modal_integrals.hpp"

namespace flexflight::structure {

// Rigid-body motion and gravity in body axes: V_c, omega, their body-frame time derivatives, g_b.
struct RigidMotion {
  Eigen::Vector3d V = Eigen::Vector3d::Zero();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  Eigen::Vector3d V_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  bool operator==(const RigidMotion& o) const {
    return V == o.V && w == o.w && V_dot == o.V_dot && w_dot == o.w_dot && g == o.g;
  }
};

enum class ElasticIntegrator { RK4, BDF };

// Inputs at time tau within a step: the rigid motion and the generalized forces Q (size n).
using ElasticInputs = std::function<void(double tau, RigidMotion& motion, Eigen::VectorXd& Q)>;

struct ElasticLoads {
  Eigen::Vector3d F = Eigen::Vector3d::Zero();  // body axes, N
  Eigen::Vector3d M = Eigen::Vector3d::Zero();  // about O_b, body axes, N m
};

class ElasticDynamics {
 public:
  // substeps: RK4 steps per call of step(); rtol/atol for BDF.
  ElasticDynamics(const ModalIntegrals& integrals, ElasticIntegrator integrator, int substeps, double rtol = 1e-10,
                  double atol = 1e-14);
  ~ElasticDynamics();
  ElasticDynamics(const ElasticDynamics&) = delete;
  ElasticDynamics& operator=(const ElasticDynamics&) = delete;

  Eigen::VectorXd eta, eta_dot;

  // Advances eta, eta_dot from t to t + h. Throws std::runtime_error if the integrator fails.
  void step(double t, double h, const ElasticInputs& inputs);
  Eigen::VectorXd acceleration(const RigidMotion& m, const Eigen::VectorXd& Q) const;
  // Elastic inertial (and elastic gravity moment) loads for the flight FMU, with eta_ddot.
  ElasticLoads elasticLoads(const RigidMotion& m, const Eigen::VectorXd& eta_ddot) const;
  double strainEnergy() const { return 0.5 * eta.dot(I_.Ke.cwiseProduct(eta)); }
  double kineticEnergy() const { return 0.5 * eta_dot.dot(I_.Me.cwiseProduct(eta_dot)); }
  // The rigid-elastic cross terms of the kinetic energy (ModalIntegrals::couplingEnergy) and the
  // elastic part of the gravity potential, -g_b.(s(eta) - s0), at the rigid motion m.
  double couplingEnergy(const RigidMotion& m) const { return I_.couplingEnergy(m.V, m.w, eta, eta_dot); }
  double gravityEnergy(const RigidMotion& m) const { return -m.g.dot(I_.s(eta) - I_.s0); }
  const ModalIntegrals& integrals() const { return I_; }
  long rhsEvaluations() const { return nRhs_; }

  // Internal use by the SUNDIALS callbacks.
  void rhs(double t, const double* y, double* ydot);
  void jacobian(double t, double* J_colmajor);

 private:
  void updateCoefficients(const RigidMotion& m) const;
  const ModalIntegrals& I_;
  ElasticIntegrator integrator_;
  int substeps_;
  double rtol_, atol_;
  const ElasticInputs* inputs_ = nullptr;
  long nRhs_ = 0;
  // Coefficients for the current rigid motion, divided by M_e: eta_ddot = f0 + Q/M - A [eta; eta_dot].
  mutable RigidMotion cached_;
  mutable bool cacheValid_ = false;
  mutable Eigen::MatrixXd A_;
  mutable Eigen::VectorXd f0_;
  Eigen::VectorXd Q_, invMe_;
  struct Sundials;
  std::unique_ptr<Sundials> sun_;
};

}  // namespace flexflight::structure
