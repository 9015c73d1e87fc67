#include "flexflight/structure/modal_integrals.hpp"

#include <cmath>
#include <stdexcept>

namespace flexflight::structure {

ModalIntegrals::ModalIntegrals(const ModalModel& model, int n_modes, const Eigen::Vector3d& origin, double stiffness_scale)
    : n_(n_modes) {
  if (n_modes < 0 || n_modes > model.nModes())
    throw std::invalid_argument("n_modes = " + std::to_string(n_modes) + " but the modal model has " + std::to_string(model.nModes()) + " modes");
  if (!model.hasMasses())
    throw std::invalid_argument("the modal model has no node masses: the inertial coupling integrals need them");
  const int n = n_modes;
  S1 = Eigen::MatrixXd::Zero(3, n);
  S2 = Eigen::MatrixXd::Zero(3, n);
  for (auto& x : N) x = Eigen::MatrixXd::Zero(n, n);
  for (auto& x : P) x = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < model.nNodes(); ++i) {
    const double m = model.masses[i].m;
    const Eigen::Matrix3d& Ji = model.masses[i].J;
    const Eigen::Vector3d rho = model.nodes[i] - origin;
    const Eigen::MatrixXd Phi = model.phi.block(6 * i, 0, 3, n);
    const Eigen::MatrixXd Psi = model.phi.block(6 * i + 3, 0, 3, n);
    mass += m;
    s0 += m * rho;
    J0 += m * skew(rho).transpose() * skew(rho) + Ji;
    S1 += m * Phi;
    S2 += m * skew(rho) * Phi + Ji * Psi;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        N[3 * a + b] += m * Phi.row(a).transpose() * Phi.row(b);
        P[3 * a + b] += m * rho(b) * Phi.row(a).transpose();
      }
  }
  // H_k = sum_ab (e_k~)_ab N_ab: H_x = N_zy - N_yz, H_y = N_xz - N_zx, H_z = N_yx - N_xy.
  H[0] = N[7] - N[5];
  H[1] = N[2] - N[6];
  H[2] = N[3] - N[1];
  Nsym_[0] = N[1] + N[3];
  Nsym_[1] = N[2] + N[6];
  Nsym_[2] = N[5] + N[7];
  Me = model.generalized_mass.head(n);
  Ke = stiffness_scale * model.generalized_stiffness.head(n);
  setDamping(model.damping_ratio.head(n));
}

void ModalIntegrals::setDamping(const Eigen::VectorXd& zeta) {
  Ce = 2.0 * zeta.array() * (Ke.array() * Me.array()).sqrt();
}

Eigen::MatrixXd ModalIntegrals::X2(const Eigen::VectorXd& eta) const {
  Eigen::MatrixXd x(3, n_);
  for (int k = 0; k < 3; ++k) x.row(k) = (H[k] * eta).transpose();
  return x;
}

Eigen::Matrix3d ModalIntegrals::dJ(const Eigen::VectorXd& eta) const {
  Eigen::Matrix3d Pe, Ne;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      Pe(a, b) = P[3 * a + b].dot(eta);
      Ne(a, b) = eta.dot(N[3 * a + b] * eta);
    }
  return -(Pe + Pe.transpose()) + (2.0 * Pe.trace() + Ne.trace()) * Eigen::Matrix3d::Identity() - Ne;
}

Eigen::Matrix3d ModalIntegrals::dJdot(const Eigen::VectorXd& eta, const Eigen::VectorXd& eta_dot) const {
  Eigen::Matrix3d Pd, Nd;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      Pd(a, b) = P[3 * a + b].dot(eta_dot);
      Nd(a, b) = eta_dot.dot(N[3 * a + b] * eta) + eta.dot(N[3 * a + b] * eta_dot);
    }
  return -(Pd + Pd.transpose()) + (2.0 * Pd.trace() + Nd.trace()) * Eigen::Matrix3d::Identity() - Nd;
}

Eigen::MatrixXd ModalIntegrals::G(const Eigen::Vector3d& w) const { return w.x() * H[0] + w.y() * H[1] + w.z() * H[2]; }

Eigen::MatrixXd ModalIntegrals::Ncf(const Eigen::Vector3d& w) const {
  // w~ w~ = w w^T - |w|^2 I: sum_a (w_a^2 - |w|^2) N_aa + sum_{a<b} w_a w_b (N_ab + N_ba).
  const double w2 = w.squaredNorm();
  Eigen::MatrixXd r = (w.x() * w.x() - w2) * N[0];
  r.noalias() += (w.y() * w.y() - w2) * N[4];
  r.noalias() += (w.z() * w.z() - w2) * N[8];
  r.noalias() += (w.x() * w.y()) * Nsym_[0];
  r.noalias() += (w.x() * w.z()) * Nsym_[1];
  r.noalias() += (w.y() * w.z()) * Nsym_[2];
  return r;
}

Eigen::VectorXd ModalIntegrals::ccf(const Eigen::Vector3d& w) const {
  Eigen::VectorXd r = -w.squaredNorm() * (P[0] + P[4] + P[8]);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (w(a) * w(b) != 0.0) r += w(a) * w(b) * P[3 * a + b];
  return r;
}

}  // namespace flexflight::structure
