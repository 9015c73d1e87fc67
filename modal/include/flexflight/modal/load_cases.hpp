// The unit inertial load cases of the geometric stiffening (docs/theory.md, "Geometric
// stiffening"). In axes rotating with the body, a material point at rho (from O_b) carries per
// unit mass the apparent load
//   b(rho) = (g_b - V_dot - w x V) - w_dot x rho - w x (w x rho),
// which is linear in 12 coefficients c_k: the three components of a = g_b - V_dot - w x V, the
// three of w_dot and the six products w_x^2, w_y^2, w_z^2, w_x w_y, w_x w_z, w_y w_z. Load case k
// is the field multiplying c_k (a_x: e_x; w_dot_x: -e_x x rho; w_xx: rho - e_x rho_x;
// w_xy: -(e_x rho_y + e_y rho_x)), and the modal geometric stiffness is k_G = sum_k c_k k_G,k.
#pragma once

#include <Eigen/Core>
#include <array>

namespace flexflight::modal {

constexpr int kLoadCases = 12;
// Names in the modal model file, in order.
constexpr const char* kLoadCaseNames[kLoadCases] = {"a.x",  "a.y",  "a.z",  "w_dot.x", "w_dot.y", "w_dot.z",
                                                    "w.xx", "w.yy", "w.zz", "w.xy",    "w.xz",    "w.yz"};

// c_k of the load b(rho) above: a = g_b - V_dot - w x V (uniform part), w_dot, w.
inline std::array<double, kLoadCases> loadCoefficients(const Eigen::Vector3d& a, const Eigen::Vector3d& w_dot,
                                                       const Eigen::Vector3d& w) {
  return {a.x(),         a.y(),         a.z(),         w_dot.x(),     w_dot.y(),     w_dot.z(),
          w.x() * w.x(), w.y() * w.y(), w.z() * w.z(), w.x() * w.y(), w.x() * w.z(), w.y() * w.z()};
}

}  // namespace flexflight::modal
