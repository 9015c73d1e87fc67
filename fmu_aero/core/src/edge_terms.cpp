#include "flexflight/aero/edge_terms.hpp"

#include <cmath>

namespace flexflight::aero {

void ConvectiveTerm::compute(const EdgeContext& c, int e0, int e1, double* F, double* lambda, bool add) const {
  const DualMesh& d = c.dual;
  const IdealGas& gas = c.flux.gas;
  for (int e = e0; e < e1; ++e) {
    const int i = d.edge_i[e], j = d.edge_j[e];
    const double* S = &d.S[3 * e];
    double WL[kNVar], WR[kNVar], f[kNVar];
    c.rec.edgeStates(d, c.W, i, j, WL, WR);
    numericalFlux(scheme_, WL, WR, S, d.vg_n[e], c.flux, f);
    // Spectral radius of the flux Jacobian at the edge-averaged state (LU-SGS, time step).
    const double* Wi = c.W + kNVar * i;
    const double* Wj = c.W + kNVar * j;
    const double A = std::sqrt(S[0] * S[0] + S[1] * S[1] + S[2] * S[2]);
    const double un = 0.5 * ((Wi[1] + Wj[1]) * S[0] + (Wi[2] + Wj[2]) * S[1] + (Wi[3] + Wj[3]) * S[2]);
    const double cm = gas.soundSpeed(Wi[0] + Wj[0], Wi[4] + Wj[4]);
    const double lam = std::fabs(un - d.vg_n[e]) + cm * A;
    double* Fe = F + kNVar * (e - e0);
    if (add) {
      for (int k = 0; k < kNVar; ++k) Fe[k] += f[k];
      lambda[e - e0] += lam;
    } else {
      for (int k = 0; k < kNVar; ++k) Fe[k] = f[k];
      lambda[e - e0] = lam;
    }
  }
}

}  // namespace flexflight::aero
