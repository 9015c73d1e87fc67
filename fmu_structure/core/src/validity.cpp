#include "flexflight/structure/validity.hpp"

#include <Eigen/Dense>

namespace flexflight::structure {

DeformationCheck checkDeformation(const ModalModel& m, const Eigen::VectorXd& eta) {
  DeformationCheck c;
  if (m.nNodes() == 0) return c;
  Eigen::Vector3d lo = m.nodes[0], hi = m.nodes[0];
  const int n = static_cast<int>(eta.size());
  for (int i = 0; i < m.nNodes(); ++i) {
    lo = lo.cwiseMin(m.nodes[i]);
    hi = hi.cwiseMax(m.nodes[i]);
    const double d = (m.phi.block(6 * i, 0, 3, n) * eta).norm();
    if (d > c.translation) {
      c.translation = d;
      c.node = i;
    }
  }
  c.size = (hi - lo).norm();
  return c;
}

StiffnessCheck checkEffectiveStiffness(const ModalIntegrals& I, const RigidMotion& m) {
  StiffnessCheck c;
  Eigen::MatrixXd K = I.Ncf(m.w) + I.kG(m.g - m.V_dot - m.w.cross(m.V), m.w_dot, m.w);
  K.diagonal() += I.Ke;
  if (Eigen::LLT<Eigen::MatrixXd>(K).info() == Eigen::Success) return c;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K);
  c.positive = false;
  c.min_eigenvalue = es.eigenvalues()(0);
  es.eigenvectors().col(0).cwiseAbs().maxCoeff(&c.mode);
  return c;
}

}  // namespace flexflight::structure
