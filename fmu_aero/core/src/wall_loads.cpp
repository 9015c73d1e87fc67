// Force, moment, coefficients and generalized forces from one nodal force vector.
#include "flexflight/aero/wall_loads.hpp"

#include <cmath>

namespace flexflight::aero {

WallLoads wallLoads(const std::vector<Vec3>& x, const std::vector<Vec3>& f, const Eigen::MatrixXd& phi,
                    const Reference& ref, const Vec3& V_air, double q_dyn) {
  WallLoads L;
  const int n = static_cast<int>(x.size());
  const int m = static_cast<int>(phi.cols());
  L.Q.assign(m, 0.0);
  for (int i = 0; i < n; ++i) {
    const Vec3& r = x[i];
    const Vec3& fi = f[i];
    for (int a = 0; a < 3; ++a) L.F[a] += fi[a];
    L.M[0] += r[1] * fi[2] - r[2] * fi[1];
    L.M[1] += r[2] * fi[0] - r[0] * fi[2];
    L.M[2] += r[0] * fi[1] - r[1] * fi[0];
    for (int k = 0; k < m; ++k) L.Q[k] += fi[0] * phi(3 * i, k) + fi[1] * phi(3 * i + 1, k) + fi[2] * phi(3 * i + 2, k);
  }
  const double qS = q_dyn * ref.S;
  const double V = std::sqrt(V_air[0] * V_air[0] + V_air[1] * V_air[1] + V_air[2] * V_air[2]);
  if (!(qS > 0) || !(V > 0)) return L;
  // Stability axes: alpha = atan2(w, u); drag along -V, lift along -(-sin a, 0, cos a).
  const double alpha = std::atan2(V_air[2], V_air[0]);
  const double drag = -(L.F[0] * V_air[0] + L.F[1] * V_air[1] + L.F[2] * V_air[2]) / V;
  const double lift = L.F[0] * std::sin(alpha) - L.F[2] * std::cos(alpha);
  L.C_D = drag / qS;
  L.C_L = lift / qS;
  L.C_Y = L.F[1] / qS;
  // Moment about the reference point: M_ref = M_O - r_ref x F.
  const Vec3& p = ref.point;
  const double Mr[3] = {L.M[0] - (p[1] * L.F[2] - p[2] * L.F[1]), L.M[1] - (p[2] * L.F[0] - p[0] * L.F[2]),
                        L.M[2] - (p[0] * L.F[1] - p[1] * L.F[0])};
  L.C_l = Mr[0] / (qS * ref.b);
  L.C_m = Mr[1] / (qS * ref.c);
  L.C_n = Mr[2] / (qS * ref.b);
  return L;
}

}  // namespace flexflight::aero
