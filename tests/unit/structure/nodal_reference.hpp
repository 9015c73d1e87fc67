// Test-side reference for the rigid-flexible equations, derived here from first principles on the
// nodes of a modal model and sharing none of the code's inertia integrals (no S1, S2, X2, J(eta),
// G, N, c, dJ/dt; only the node positions, lumped masses, mode shapes and K of the modal model).
//
// Node i is a point mass m_i at r_i = rho_i + Phi_i eta (body axes, from O_b) with the absolute
// acceleration in body components
//     a_i = V_dot + w_dot x r_i + Phi_i eta_ddot + w x V + w x (w x r_i) + 2 w x Phi_i eta_dot,
// and the partial velocities of node i with respect to (V, w, eta_dot) are P_i = [I, -r_i~, Phi_i].
// Kane's equations (d'Alembert's forces projected on the partial velocities; equal to Newton for
// the whole body, the moment of momentum about O_b with absolute accelerations, and the modal
// projection):
//     sum P_i^T m_i (a_i - g_b) + [rotary terms] + [0; 0; C eta_dot + K eta] = [F; M; Q].
// The nodal rotary inertias J_i enter as the kinetic energy 1/2 W_i^T J_i W_i, W_i = w + Psi_i
// eta_dot, of docs/theory.md has them (J_i constant in body axes), by Lagrange's equations: rows
// w get J_i (w_dot + Psi_i eta_ddot) + w x J_i W_i, rows eta get Psi_i^T J_i (w_dot + Psi_i eta_ddot).
// Internal elastic forces do not appear in the rigid rows (U = 1/2 eta^T K eta depends on eta only).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <functional>
#include <vector>

namespace flexflight::structure::test {

inline Eigen::Matrix3d cross(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

// The nodal data the reference uses, copied out of a modal model.
struct NodalBody {
  int n = 0;
  std::vector<Eigen::Vector3d> rho;  // from O_b
  std::vector<double> m;
  std::vector<Eigen::Matrix3d> J;
  std::vector<Eigen::MatrixXd> Phi, Psi;  // 3 x n
  Eigen::VectorXd K, C;                   // diagonal modal stiffness and damping

  template <class Model>
  NodalBody(const Model& model, int n_modes, const Eigen::Vector3d& origin) : n(n_modes) {
    for (int i = 0; i < model.nNodes(); ++i) {
      rho.push_back(model.nodes[i] - origin);
      m.push_back(model.masses[i].m);
      J.push_back(model.masses[i].J);
      Phi.push_back(model.phi.block(6 * i, 0, 3, n));
      Psi.push_back(model.phi.block(6 * i + 3, 0, 3, n));
    }
    K = model.generalized_stiffness.head(n);
    C = Eigen::VectorXd::Zero(n);
  }

  // Generalized mass matrix by node sums, sum (Phi^T m Phi + Psi^T J Psi).
  Eigen::MatrixXd modalMass() const {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t i = 0; i < m.size(); ++i)
      M += m[i] * Phi[i].transpose() * Phi[i] + Psi[i].transpose() * J[i] * Psi[i];
    return M;
  }

  // The rigid rows of the undeformed body, [m V_dot - s0 x w_dot + w x p; s0 x V_dot + J0 w_dot + V x p + w x h]
  // with p = m V - s0 x w, h = s0 x V + J0 w (m, s0, J0 by node sums): what the flight FMU integrates.
  Eigen::Matrix<double, 6, 1> rigidRows(const Eigen::Vector3d& V, const Eigen::Vector3d& w,
                                        const Eigen::Vector3d& V_dot, const Eigen::Vector3d& w_dot) const {
    double mass = 0;
    Eigen::Vector3d s0 = Eigen::Vector3d::Zero();
    Eigen::Matrix3d J0 = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < m.size(); ++i) {
      mass += m[i];
      s0 += m[i] * rho[i];
      J0 += m[i] * cross(rho[i]).transpose() * cross(rho[i]) + J[i];
    }
    const Eigen::Vector3d p = mass * V - s0.cross(w), h = s0.cross(V) + J0 * w;
    Eigen::Matrix<double, 6, 1> r;
    r << mass * V_dot - s0.cross(w_dot) + w.cross(p), s0.cross(V_dot) + J0 * w_dot + V.cross(p) + w.cross(h);
    return r;
  }

  // A x = b for x = [V_dot; w_dot; eta_ddot] at a state; g_b gravity in body axes; F, M, Q external.
  void system(const Eigen::Vector3d& V, const Eigen::Vector3d& w, const Eigen::VectorXd& eta,
              const Eigen::VectorXd& eta_dot, const Eigen::Vector3d& g_b, Eigen::MatrixXd& A,
              Eigen::VectorXd& b) const {
    const int N = 6 + n;
    A = Eigen::MatrixXd::Zero(N, N);
    b = Eigen::VectorXd::Zero(N);
    Eigen::MatrixXd P(3, N), R = Eigen::MatrixXd::Zero(3, N);
    R.block<3, 3>(0, 3).setIdentity();
    for (std::size_t i = 0; i < m.size(); ++i) {
      const Eigen::Vector3d r = rho[i] + Phi[i] * eta, u_dot = Phi[i] * eta_dot;
      P << Eigen::Matrix3d::Identity(), -cross(r), Phi[i];
      R.rightCols(n) = Psi[i];
      // The velocity-dependent part of a_i.
      const Eigen::Vector3d a0 = w.cross(V) + w.cross(w.cross(r)) + 2.0 * w.cross(u_dot);
      A += m[i] * P.transpose() * P + R.transpose() * J[i] * R;
      b += m[i] * P.transpose() * (g_b - a0);
      const Eigen::Vector3d W = w + Psi[i] * eta_dot;  // node angular velocity
      b.segment<3>(3) -= w.cross(J[i] * W);
    }
    b.tail(n) -= C.cwiseProduct(eta_dot) + K.cwiseProduct(eta);
  }
};

// Kinetic, strain and gravity energy by node sums (gravity g in the inertial frame).
struct NodalEnergy {
  double T = 0, U = 0, U_g = 0;
  double total() const { return T + U + U_g; }
};

// Free or pinned (O_b fixed, ball joint) body integrated by classical RK4 on
// [R, quaternion, V, w, eta, eta_dot], the quaternion normalised after each step.
class NodalReference {
 public:
  enum class Joint { Free, Pinned };
  NodalReference(const NodalBody& body, Joint joint, const Eigen::Vector3d& g) : b_(body), joint_(joint), g_(g) {
    eta = Eigen::VectorXd::Zero(b_.n);
    eta_dot = Eigen::VectorXd::Zero(b_.n);
  }
  double t = 0;
  Eigen::Vector3d R = Eigen::Vector3d::Zero(), V = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::VectorXd eta, eta_dot;

  // Accelerations [V_dot; w_dot; eta_ddot] at a state.
  Eigen::VectorXd accelerations(const Eigen::Quaterniond& qq, const Eigen::Vector3d& VV, const Eigen::Vector3d& ww,
                                const Eigen::VectorXd& e, const Eigen::VectorXd& ed) const {
    Eigen::MatrixXd A;
    Eigen::VectorXd rhs;
    b_.system(VV, ww, e, ed, qq.conjugate() * g_, A, rhs);
    if (joint_ == Joint::Free) return A.ldlt().solve(rhs);
    const int k = 3 + b_.n;  // V = V_dot = 0: the rows of w and eta without the V columns
    Eigen::VectorXd x = Eigen::VectorXd::Zero(6 + b_.n);
    x.tail(k) = A.bottomRightCorner(k, k).ldlt().solve(rhs.tail(k));
    return x;
  }

  void step(double h) {
    const int n = b_.n, S = 13 + 2 * n;
    auto pack = [&]() {
      Eigen::VectorXd y(S);
      y << R, q.coeffs(), V, w, eta, eta_dot;
      return y;
    };
    auto f = [&](const Eigen::VectorXd& y) {
      Eigen::Quaterniond qq;
      qq.coeffs() = y.segment<4>(3);
      const Eigen::Vector3d VV = y.segment<3>(7), ww = y.segment<3>(10);
      const Eigen::VectorXd acc = accelerations(qq, VV, ww, y.segment(13, n), y.tail(n));
      Eigen::VectorXd d(S);
      d.head<3>() = qq * VV;
      d.segment<4>(3) = 0.5 * (qq * Eigen::Quaterniond(0, ww.x(), ww.y(), ww.z())).coeffs();
      d.segment(7, 6 + n) = acc;  // V_dot, w_dot, eta_ddot
      d.segment(13, n) = y.tail(n);
      d.tail(n) = acc.tail(n);
      return d;
    };
    const Eigen::VectorXd y = pack();
    const Eigen::VectorXd k1 = f(y), k2 = f(y + 0.5 * h * k1), k3 = f(y + 0.5 * h * k2), k4 = f(y + h * k3);
    const Eigen::VectorXd y1 = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    R = y1.head<3>();
    q.coeffs() = y1.segment<4>(3);
    q.normalize();
    V = y1.segment<3>(7);
    w = y1.segment<3>(10);
    eta = y1.segment(13, n);
    eta_dot = y1.tail(n);
    t += h;
  }

  NodalEnergy energy() const {
    NodalEnergy e;
    const Eigen::Vector3d g_b = q.conjugate() * g_;
    for (std::size_t i = 0; i < b_.m.size(); ++i) {
      const Eigen::Vector3d r = b_.rho[i] + b_.Phi[i] * eta;
      const Eigen::Vector3d v = V + w.cross(r) + b_.Phi[i] * eta_dot, W = w + b_.Psi[i] * eta_dot;
      e.T += 0.5 * b_.m[i] * v.squaredNorm() + 0.5 * W.dot(b_.J[i] * W);
      e.U_g -= b_.m[i] * (g_.dot(R) + g_b.dot(r));
    }
    e.U = 0.5 * eta.dot(b_.K.cwiseProduct(eta));
    return e;
  }

 private:
  const NodalBody& b_;
  Joint joint_;
  Eigen::Vector3d g_;
};

// Rigid motion given as functions of time (body components, their body-frame derivatives).
struct PrescribedMotion {
  std::function<void(double t, Eigen::Vector3d& V, Eigen::Vector3d& w, Eigen::Vector3d& V_dot, Eigen::Vector3d& w_dot)>
      at;
};

// Elastic rows only, with the rigid motion prescribed (a hub driven through a given spin-up):
// A_ee eta_ddot = b_e - A_er [V_dot; w_dot]; and the load [F; M] the drive must apply,
// A_rr x_r + A_re eta_ddot - b_r. RK4 on [eta, eta_dot], no gravity.
class NodalPrescribed {
 public:
  NodalPrescribed(const NodalBody& body, PrescribedMotion motion) : b_(body), motion_(std::move(motion)) {
    eta = Eigen::VectorXd::Zero(b_.n);
    eta_dot = Eigen::VectorXd::Zero(b_.n);
  }
  double t = 0;
  Eigen::VectorXd eta, eta_dot;

  Eigen::VectorXd etaDdot(double tau, const Eigen::VectorXd& e, const Eigen::VectorXd& ed,
                          Eigen::Matrix<double, 6, 1>* drive = nullptr) const {
    Eigen::Vector3d V, w, Vd, wd;
    motion_.at(tau, V, w, Vd, wd);
    Eigen::MatrixXd A;
    Eigen::VectorXd rhs;
    b_.system(V, w, e, ed, Eigen::Vector3d::Zero(), A, rhs);
    Eigen::Matrix<double, 6, 1> xr;
    xr << Vd, wd;
    const int n = b_.n;
    const Eigen::VectorXd edd = A.bottomRightCorner(n, n).ldlt().solve(rhs.tail(n) - A.bottomLeftCorner(n, 6) * xr);
    if (drive) *drive = A.topLeftCorner<6, 6>() * xr + A.topRightCorner(6, n) * edd - rhs.head<6>();
    return edd;
  }

  void step(double h) {
    const int n = b_.n;
    auto f = [&](double tau, const Eigen::VectorXd& y) {
      Eigen::VectorXd d(2 * n);
      d.head(n) = y.tail(n);
      d.tail(n) = etaDdot(tau, y.head(n), y.tail(n));
      return d;
    };
    Eigen::VectorXd y(2 * n);
    y << eta, eta_dot;
    const Eigen::VectorXd k1 = f(t, y), k2 = f(t + 0.5 * h, y + 0.5 * h * k1), k3 = f(t + 0.5 * h, y + 0.5 * h * k2),
                          k4 = f(t + h, y + h * k3);
    y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    eta = y.head(n);
    eta_dot = y.tail(n);
    t += h;
  }

 private:
  const NodalBody& b_;
  PrescribedMotion motion_;
};

}  // namespace flexflight::structure::test
