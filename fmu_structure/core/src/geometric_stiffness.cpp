#include "flexflight/structure/geometric_stiffness.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <stdexcept>
#include <string>

#include "flexflight/modal/load_cases.hpp"

namespace flexflight::structure {
namespace {
using Mat12 = Eigen::Matrix<double, 12, 12>;

Mat12 beamTransform(const FeModel& model, const Beam& b) {
  const Eigen::Matrix3d R = beamFrame(model.nodes[b.n1], model.nodes[b.n2], b.v_ref);
  Mat12 T = Mat12::Zero();
  for (int i = 0; i < 4; ++i) T.block<3, 3>(3 * i, 3 * i) = R;
  return T;
}

// Rows of the 12 element DOFs in the 6 N global vector.
int globalDof(const Beam& b, int i) {
  return (i < 6 ? 6 * b.n1 : 6 * b.n2) + i % 6;
}

// The rigid-body acceleration field of load case k at a node at x: translation and rotation.
void caseField(int k, const Eigen::Vector3d& x, Eigen::Vector3d& t, Eigen::Vector3d& r) {
  t.setZero();
  r.setZero();
  if (k < 3) {
    t(k) = 1.0;
  } else if (k < 6) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k - 3);
    t = -e.cross(x);
    r = -e;
  } else if (k < 9) {
    const int a = k - 6;
    t = x;
    t(a) = 0.0;
  } else {
    static const int pair[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    const int a = pair[k - 9][0], b = pair[k - 9][1];
    t(a) = -x(b);
    t(b) = -x(a);
  }
}
}  // namespace

Mat12 beamGeometricStiffness(const FeModel& model, const Beam& b, double P) {
  const Section& s = model.sections[b.section];
  const double L = (model.nodes[b.n2] - model.nodes[b.n1]).norm();
  Mat12 k = Mat12::Zero();
  auto bar = [&](int i, int j, double c) {
    k(i, i) += c;
    k(j, j) += c;
    k(i, j) -= c;
    k(j, i) -= c;
  };
  bar(0, 6, P / L);
  bar(3, 9, P * (s.Iy + s.Iz) / (s.A * L));
  Eigen::Matrix4d g;
  g << 36, 3 * L, -36, 3 * L,            //
      3 * L, 4 * L * L, -3 * L, -L * L,  //
      -36, -3 * L, 36, -3 * L,           //
      3 * L, -L * L, -3 * L, 4 * L * L;
  g *= P / (30.0 * L);
  const int xy[4] = {1, 5, 7, 11}, xz[4] = {2, 4, 8, 10};
  const Eigen::Vector4d flip(1, -1, 1, -1);  // theta_y = -dw/dx, as in beamMatrices
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      k(xy[i], xy[j]) += g(i, j);
      k(xz[i], xz[j]) += flip(i) * flip(j) * g(i, j);
    }
  const Mat12 T = beamTransform(model, b);
  return T.transpose() * k * T;
}

std::vector<double> beamAxialForces(const FeModel& model, const Eigen::VectorXd& u) {
  if (u.size() != model.nDofs())
    throw std::invalid_argument("beamAxialForces: " + std::to_string(u.size()) + " displacements for " +
                                std::to_string(model.nDofs()) + " DOFs");
  std::vector<double> P;
  P.reserve(model.beams.size());
  for (const Beam& b : model.beams) {
    const Eigen::Vector3d x1 = model.nodes[b.n1], x2 = model.nodes[b.n2];
    const double L = (x2 - x1).norm();
    const Eigen::Vector3d ex = (x2 - x1) / L;
    const double stretch = ex.dot(u.segment<3>(6 * b.n2) - u.segment<3>(6 * b.n1));
    P.push_back(model.materials[b.material].E * model.sections[b.section].A * stretch / L);
  }
  return P;
}

Eigen::MatrixXd modalGeometricStiffness(const FeModel& model, const std::vector<double>& P,
                                        const Eigen::MatrixXd& phi) {
  if (P.size() != model.beams.size() || phi.rows() != model.nDofs())
    throw std::invalid_argument("modalGeometricStiffness: sizes do not match the model");
  const int n = static_cast<int>(phi.cols());
  Eigen::MatrixXd kG = Eigen::MatrixXd::Zero(n, n);
  Eigen::Matrix<double, 12, Eigen::Dynamic> phi_e(12, n);
  for (std::size_t e = 0; e < model.beams.size(); ++e) {
    if (P[e] == 0.0) continue;
    const Beam& b = model.beams[e];
    for (int i = 0; i < 12; ++i) phi_e.row(i) = phi.row(globalDof(b, i));
    kG.noalias() += phi_e.transpose() * beamGeometricStiffness(model, b, P[e]) * phi_e;
  }
  return 0.5 * (kG + kG.transpose());  // symmetric to the last bit
}

Eigen::VectorXd staticDisplacement(const FeModel& model, const ModalResult& modes, const Eigen::VectorXd& F) {
  const Assembly a = assemble(model, 1.0);
  const int nf = a.nFree();
  Eigen::VectorXd f(nf);
  Eigen::MatrixXd R(nf, modes.rigid_phi.cols());
  for (int i = 0; i < nf; ++i) {
    f(i) = F(a.global_index[i]);
    R.row(i) = modes.rigid_phi.row(a.global_index[i]);
  }
  const Eigen::MatrixXd MR = a.M * R;  // R^T M R = I
  f -= MR * (R.transpose() * f);
  // (K + alpha M) u_{j+1} = f + alpha M u_j with u_j kept M-orthogonal to R: converges by
  // alpha / (lambda_1 + alpha) per iteration on the elastic modes and needs no factor of the
  // singular K of a structure with mechanisms. alpha: 1e-3 of the lowest elastic eigenvalue.
  double lambda1 = 0.0;
  if (modes.phi.cols() > 0) {
    Eigen::VectorXd p1(nf);
    for (int i = 0; i < nf; ++i) p1(i) = modes.phi(a.global_index[i], 0);
    lambda1 = p1.dot(a.K * p1) / p1.dot(a.M * p1);
  }
  if (!(lambda1 > 0)) throw std::runtime_error("staticDisplacement: the model has no elastic mode");
  const double alpha = R.cols() > 0 ? 1e-3 * lambda1 : 0.0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Eigen::SparseMatrix<double>(a.K + alpha * a.M));
  if (ldlt.info() != Eigen::Success) throw std::runtime_error("staticDisplacement: K + alpha M is singular");
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nf);
  for (int it = 0; it < 50; ++it) {
    Eigen::VectorXd next = ldlt.solve(f + alpha * (a.M * u));
    next -= R * (MR.transpose() * next);
    const double change = (next - u).norm();
    u = next;
    if (alpha == 0.0 || change <= 1e-15 * u.norm()) break;
  }
  Eigen::VectorXd full = Eigen::VectorXd::Zero(model.nDofs());
  for (int i = 0; i < nf; ++i) full(a.global_index[i]) = u(i);
  return full;
}

std::vector<Eigen::MatrixXd> inertialGeometricStiffness(const FeModel& model, const ModalResult& modes) {
  std::vector<Eigen::MatrixXd> kG;
  Mat12 ke, me;
  for (int k = 0; k < modal::kLoadCases; ++k) {
    // Load = the mass matrix times the case's acceleration field (consistent or lumped, as the
    // model's M), element by element so that fixed DOFs contribute to their neighbours.
    Eigen::VectorXd F = Eigen::VectorXd::Zero(model.nDofs());
    Eigen::Matrix<double, 12, 1> a_e;
    Eigen::Vector3d t, r;
    for (const Beam& b : model.beams) {
      beamMatrices(model, b, ke, me);
      for (int end = 0; end < 2; ++end) {
        caseField(k, model.nodes[end ? b.n2 : b.n1], t, r);
        a_e.segment<3>(6 * end) = t;
        a_e.segment<3>(6 * end + 3) = r;
      }
      const Eigen::Matrix<double, 12, 1> f_e = me * a_e;
      for (int i = 0; i < 12; ++i) F(globalDof(b, i)) += f_e(i);
    }
    for (const PointMass& p : model.masses) {
      caseField(k, model.nodes[p.node], t, r);
      F.segment<3>(6 * p.node) += p.m * t;
      F.segment<3>(6 * p.node + 3) += p.J * r;
    }
    const Eigen::VectorXd u = staticDisplacement(model, modes, F);
    kG.push_back(modalGeometricStiffness(model, beamAxialForces(model, u), modes.phi));
  }
  return kG;
}

}  // namespace flexflight::structure
