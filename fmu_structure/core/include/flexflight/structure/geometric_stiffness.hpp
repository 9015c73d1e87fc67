// Geometric (stress) stiffness of the beam model and its projection on the modes: the stiffening
// of K by the stresses that inertial and gravity loads set up (a rotating blade, a bar swinging
// through the vertical). For the modal dynamics (docs/theory.md, "Geometric stiffening"): the
// static stresses of the 12 unit inertial load cases of flexflight/modal/load_cases.hpp are found
// with the supports of the model (inertia relief on its rigid-body modes), and
// k_G,k = phi^T K_G(P_k) phi is stored in the modal model file.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "flexflight/structure/fe_model.hpp"
#include "flexflight/structure/modal_analysis.hpp"

namespace flexflight::structure {

// Consistent geometric stiffness of a beam under the axial force P (N, tension > 0), global
// axes, 12 x 12: P/L on the axial DOFs, P r_p^2/L on torsion (r_p^2 = (Iy + Iz)/A), and the
// Hermite-cubic P/(30 L) [36 3L -36 3L; ...] in both bending planes (also used for Timoshenko
// elements, which neglects the shear correction of the geometric term).
Eigen::Matrix<double, 12, 12> beamGeometricStiffness(const FeModel& model, const Beam& b, double P);

// Axial force of every beam (N, tension > 0) in the displacement field u (all 6 N DOFs),
// with the model's E A (stiffness_scale 1).
std::vector<double> beamAxialForces(const FeModel& model, const Eigen::VectorXd& u);

// phi^T K_G(P) phi for per-beam axial forces P; phi on all 6 N DOFs (ModalResult::phi).
Eigen::MatrixXd modalGeometricStiffness(const FeModel& model, const std::vector<double>& P, const Eigen::MatrixXd& phi);

// Static displacement (all DOFs) of the model with its supports under the load vector F (all
// DOFs). Loads on the rigid-body modes the supports leave free are removed first (inertia relief,
// M-orthogonal projection), and the displacement is M-orthogonal to those modes.
Eigen::VectorXd staticDisplacement(const FeModel& model, const ModalResult& modes, const Eigen::VectorXd& F);

// k_G of the 12 unit inertial load cases (flexflight::modal::kLoadCases order), n x n each,
// symmetric, about the model's origin in its axes.
std::vector<Eigen::MatrixXd> inertialGeometricStiffness(const FeModel& model, const ModalResult& modes);

}  // namespace flexflight::structure
