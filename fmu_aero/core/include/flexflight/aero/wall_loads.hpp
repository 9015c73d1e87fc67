#pragma once
// Loads of the aero models from ONE nodal force vector on the wall: force, moment about O_b
// (body axes), coefficients and generalized forces Q_k = sum_i f_i . phi_k(x_i). Both the piston
// and the Euler model call wallLoads(), so their F, M, C and Q can never disagree.
#include <Eigen/Core>
#include <vector>

#include "flexflight/aero/mesh.hpp"

namespace flexflight::aero {

/// Reference values of the coefficients.
struct Reference {
  double S = 1.0;       ///< area [m^2]
  double c = 1.0;       ///< length of C_m [m]
  double b = 1.0;       ///< span of C_l, C_n [m]
  Vec3 point{0, 0, 0};  ///< moment reference point, body axes relative to O_b [m]
};

struct WallLoads {
  Vec3 F{0, 0, 0};  ///< force on the vehicle, body axes [N]
  Vec3 M{0, 0, 0};  ///< moment about O_b, body axes [N m]
  double C_L = 0, C_D = 0, C_Y = 0, C_l = 0, C_m = 0, C_n = 0;
  std::vector<double> Q;  ///< generalized forces, one per mode
};

/// x: node positions relative to O_b, f: nodal forces (both body axes, one per wall node);
/// phi: mode shapes at the nodes (3 rows per node, body axes); V_air: velocity of O_b through
/// the air (body axes), which defines drag (along -V_air), lift (normal to it in the body x-z
/// plane, positive towards -z) and side force (body y); q_dyn the dynamic pressure (coefficients
/// are 0 when q_dyn S is 0).
WallLoads wallLoads(const std::vector<Vec3>& x, const std::vector<Vec3>& f, const Eigen::MatrixXd& phi,
                    const Reference& ref, const Vec3& V_air, double q_dyn);

}  // namespace flexflight::aero
