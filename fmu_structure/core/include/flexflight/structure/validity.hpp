// Where the modal model stops being valid (docs/structure.md, "Range of validity"): a linear
// modal basis, even with geometric stiffening, holds for small deformations only, and the
// effective modal stiffness must stay positive definite. The structure FMU warns once per check.
#pragma once

#include <Eigen/Core>

#include "flexflight/structure/elastic_dynamics.hpp"

namespace flexflight::structure {

// Largest nodal translation allowed, as a fraction of the structure's size (its nodes' bounding
// box diagonal).
constexpr double kSmallDeformationLimit = 0.1;

struct DeformationCheck {
  double translation = 0.0;  // largest |Phi_i eta| over the nodes, m
  int node = -1;             // its node index
  double size = 0.0;         // bounding-box diagonal of the nodes, m
  bool exceeded() const { return translation > kSmallDeformationLimit * size; }
};
// With the first eta.size() modes of m.
DeformationCheck checkDeformation(const ModalModel& m, const Eigen::VectorXd& eta);

struct StiffnessCheck {
  bool positive = true;         // K_e + N(w) + k_G positive definite
  double min_eigenvalue = 0.0;  // if not: its smallest eigenvalue
  int mode = -1;                // and the mode (0-based) that dominates that eigenvector
};
// The symmetric effective stiffness K_e + N(w) + k_G(t) of the elastic rows at the rigid motion m
// (G(w_dot) is skew: it does no work and drops out of the quadratic form).
StiffnessCheck checkEffectiveStiffness(const ModalIntegrals& I, const RigidMotion& m);

}  // namespace flexflight::structure
