#pragma once
// Inviscid numerical fluxes through a (moving) face with area vector S and grid-velocity flux
// vg_n = v_g.S. States are primitive W = (rho, u, v, w, p); fluxes are per face (times area).
#include <algorithm>
#include <cmath>
#include <string>

#include "flexflight/aero/gas.hpp"

namespace flexflight::aero {

enum class FluxScheme { Roe, AusmPlusUp };
FluxScheme fluxSchemeFromName(const std::string& name);

struct FluxParams {
  IdealGas gas;
  double entropy_fix = 0.1;  ///< Harten's delta as a fraction of the Roe-averaged sound speed
  double M_inf = 0.5;        ///< reference Mach number of AUSM+-up's low-Mach scaling
  /// Cut-off of that reference Mach number: f_a -> 0 as M_inf -> 0 (flow at rest, wind-off
  /// start) divides the pressure-diffusion term by zero, so M_inf is bounded below by M_co.
  double M_cutoff = 0.1;
};

/// Physical flux F(W).S relative to the moving face (contravariant velocity V.S - vg_n).
inline void physicalFlux(const double* W, const double* S, double vg_n, const IdealGas& gas, double* F) {
  const double rho = W[0], u = W[1], v = W[2], w = W[3], p = W[4];
  const double Vn = u * S[0] + v * S[1] + w * S[2];
  const double theta = Vn - vg_n;
  const double rhoE = gas.totalEnergy(W);
  F[0] = rho * theta;
  F[1] = rho * u * theta + p * S[0];
  F[2] = rho * v * theta + p * S[1];
  F[3] = rho * w * theta + p * S[2];
  F[4] = rhoE * theta + p * Vn;
}

/// Jacobian dF/dU (kNVar x kNVar, row-major) of physicalFlux with respect to the conservative
/// state at W: the fixed-face Jacobian minus vg_n I (the grid-velocity, ALE, term).
inline void physicalFluxJacobian(const double* W, const double* S, double vg_n, const IdealGas& gas, double* J) {
  const double g1 = gas.gamma - 1;
  const double u = W[1], v = W[2], w = W[3];
  const double V[3] = {u, v, w};
  const double Vn = u * S[0] + v * S[1] + w * S[2];
  const double phi = 0.5 * g1 * (u * u + v * v + w * w);
  const double H = gas.totalEnthalpy(W);
  J[0] = -vg_n;
  for (int c = 0; c < 3; ++c) J[1 + c] = S[c];
  J[4] = 0;
  for (int r = 0; r < 3; ++r) {
    double* row = J + kNVar * (1 + r);
    row[0] = phi * S[r] - V[r] * Vn;
    for (int c = 0; c < 3; ++c) row[1 + c] = V[r] * S[c] - g1 * V[c] * S[r] + (r == c ? Vn - vg_n : 0.0);
    row[4] = g1 * S[r];
  }
  double* row = J + kNVar * 4;
  row[0] = (phi - H) * Vn;
  for (int c = 0; c < 3; ++c) row[1 + c] = H * S[c] - g1 * V[c] * Vn;
  row[4] = gas.gamma * Vn - vg_n;
}

/// Roe-averaged state of a face and its wave speeds (with Harten's entropy fix on the acoustic
/// waves); the flux and its frozen dissipation matrix are written with it.
struct RoeAverage {
  double A, nx, ny, nz;  // |S| and the unit normal
  double rho, u, v, w, H, q2, c2, c, Vn;
  double l1, l2, l5;  // |theta - c|, |theta|, |theta + c| (entropy-fixed)
  RoeAverage(const double* WL, const double* WR, const double* S, double vg_n, const FluxParams& par) {
    const IdealGas& gas = par.gas;
    A = std::sqrt(S[0] * S[0] + S[1] * S[1] + S[2] * S[2]);
    nx = S[0] / A, ny = S[1] / A, nz = S[2] / A;
    const double vgu = vg_n / A;
    const double rL = std::sqrt(WL[0]), rR = std::sqrt(WR[0]), wl = rL / (rL + rR), wr = 1 - wl;
    const double HL = gas.totalEnthalpy(WL), HR = gas.totalEnthalpy(WR);
    rho = rL * rR;
    u = wl * WL[1] + wr * WR[1], v = wl * WL[2] + wr * WR[2], w = wl * WL[3] + wr * WR[3];
    H = wl * HL + wr * HR;
    q2 = u * u + v * v + w * w;
    c2 = std::max(gas.soundSpeed2FromEnthalpy(H, q2), 1e-14 * H);
    c = std::sqrt(c2);
    Vn = u * nx + v * ny + w * nz;
    const double delta = par.entropy_fix * c;
    auto fix = [delta](double l) {
      l = std::fabs(l);
      return l < delta ? 0.5 * (l * l + delta * delta) / delta : l;
    };
    const double th = Vn - vgu;
    l1 = fix(th - c), l2 = std::fabs(th), l5 = fix(th + c);
  }
  /// Dissipation |A_n| dU per unit area from the jumps of the primitive variables.
  void dissipation(double dr, double du, double dv, double dw, double dp, double* D) const {
    const double dVn = du * nx + dv * ny + dw * nz;
    const double a1 = l1 * (dp - rho * c * dVn) / (2 * c2);
    const double a5 = l5 * (dp + rho * c * dVn) / (2 * c2);
    const double a2 = l2 * (dr - dp / c2);
    const double a3 = l2 * rho;
    D[0] = a1 + a2 + a5;
    D[1] = a1 * (u - c * nx) + a2 * u + a5 * (u + c * nx) + a3 * (du - dVn * nx);
    D[2] = a1 * (v - c * ny) + a2 * v + a5 * (v + c * ny) + a3 * (dv - dVn * ny);
    D[3] = a1 * (w - c * nz) + a2 * w + a5 * (w + c * nz) + a3 * (dw - dVn * nz);
    D[4] = a1 * (H - c * Vn) + a2 * 0.5 * q2 + a5 * (H + c * Vn) + a3 * (u * du + v * dv + w * dw - Vn * dVn);
  }
  /// The frozen dissipation matrix |A| (times the area, kNVar x kNVar row-major, on the
  /// conservative variables): the primitive jumps of a conservative one linearised at the
  /// Roe state, so that |A| dU is exactly what the flux subtracts (times 2).
  void dissipationMatrix(double gamma, double* M) const {
    for (int k = 0; k < kNVar; ++k) {
      double dU[kNVar] = {0, 0, 0, 0, 0};
      dU[k] = 1;
      const double du = (dU[1] - u * dU[0]) / rho, dv = (dU[2] - v * dU[0]) / rho, dw = (dU[3] - w * dU[0]) / rho;
      const double dp = (gamma - 1) * (0.5 * q2 * dU[0] - u * dU[1] - v * dU[2] - w * dU[3] + dU[4]);
      double D[kNVar];
      dissipation(dU[0], du, dv, dw, dp, D);
      for (int r = 0; r < kNVar; ++r) M[kNVar * r + k] = A * D[r];
    }
  }
};

/// Roe's approximate Riemann solver with Harten's entropy fix on the acoustic waves (the
/// linearly degenerate waves are left exact so that contacts at rest are preserved).
inline void roeFlux(const double* WL, const double* WR, const double* S, double vg_n, const FluxParams& par,
                    double* F) {
  double FL[kNVar], FR[kNVar];
  physicalFlux(WL, S, vg_n, par.gas, FL);
  physicalFlux(WR, S, vg_n, par.gas, FR);
  const RoeAverage r(WL, WR, S, vg_n, par);
  double D[kNVar];
  r.dissipation(WR[0] - WL[0], WR[1] - WL[1], WR[2] - WL[2], WR[3] - WL[3], WR[4] - WL[4], D);
  for (int k = 0; k < kNVar; ++k) F[k] = 0.5 * (FL[k] + FR[k]) - 0.5 * r.A * D[k];
}

/// First-order Jacobians of the Roe flux with |A| frozen: dF/dU_L = (A_L + |A|)/2,
/// dF/dU_R = (A_R - |A|)/2 (kNVar x kNVar row-major each), the grid-velocity term included.
inline void roeFluxJacobians(const double* WL, const double* WR, const double* S, double vg_n, const FluxParams& par,
                             double* JL, double* JR) {
  constexpr int nb = kNVar * kNVar;
  double M[nb];
  RoeAverage(WL, WR, S, vg_n, par).dissipationMatrix(par.gas.gamma, M);
  physicalFluxJacobian(WL, S, vg_n, par.gas, JL);
  physicalFluxJacobian(WR, S, vg_n, par.gas, JR);
  for (int k = 0; k < nb; ++k) {
    JL[k] = 0.5 * (JL[k] + M[k]);
    JR[k] = 0.5 * (JR[k] - M[k]);
  }
}

/// AUSM+-up (Liou 2006), all-speed form with the scaling f_a based on max(M_inf, M_cutoff).
inline void ausmPlusUpFlux(const double* WL, const double* WR, const double* S, double vg_n, const FluxParams& par,
                           double* F) {
  constexpr double Kp = 0.25, Ku = 0.75, sigma = 1.0, beta = 1.0 / 8.0;
  const double A = std::sqrt(S[0] * S[0] + S[1] * S[1] + S[2] * S[2]);
  const double nx = S[0] / A, ny = S[1] / A, nz = S[2] / A, vgu = vg_n / A;
  const double qL = WL[1] * nx + WL[2] * ny + WL[3] * nz - vgu;
  const double qR = WR[1] * nx + WR[2] * ny + WR[3] * nz - vgu;
  const double HL = par.gas.totalEnthalpy(WL), HR = par.gas.totalEnthalpy(WR);
  // Interface sound speed from the critical speeds (Liou 2006, Eq. 30).
  const double csL = par.gas.criticalSoundSpeed(HL), csR = par.gas.criticalSoundSpeed(HR);
  const double cL = csL * csL / std::max(csL, qL), cR = csR * csR / std::max(csR, -qR);
  const double a = std::min(cL, cR);
  const double ML = qL / a, MR = qR / a;
  const double Mbar2 = 0.5 * (qL * qL + qR * qR) / (a * a);
  const double M_ref = std::max(par.M_inf, par.M_cutoff);
  const double M02 = std::min(1.0, std::max(Mbar2, M_ref * M_ref));
  const double M0 = std::sqrt(M02);
  const double fa = M0 * (2 - M0);
  const double alpha = 3.0 / 16.0 * (-4 + 5 * fa * fa);
  auto M4p = [&](double M) {
    if (std::fabs(M) >= 1) return 0.5 * (M + std::fabs(M));
    const double p2 = 0.25 * (M + 1) * (M + 1), m2 = -0.25 * (M - 1) * (M - 1);
    return p2 * (1 - 16 * beta * m2);
  };
  auto M4m = [&](double M) {
    if (std::fabs(M) >= 1) return 0.5 * (M - std::fabs(M));
    const double p2 = 0.25 * (M + 1) * (M + 1), m2 = -0.25 * (M - 1) * (M - 1);
    return m2 * (1 + 16 * beta * p2);
  };
  auto P5p = [&](double M) {
    if (std::fabs(M) >= 1) return M > 0 ? 1.0 : 0.0;
    const double p2 = 0.25 * (M + 1) * (M + 1), m2 = -0.25 * (M - 1) * (M - 1);
    return p2 * ((2 - M) - 16 * alpha * M * m2);
  };
  auto P5m = [&](double M) {
    if (std::fabs(M) >= 1) return M < 0 ? 1.0 : 0.0;
    const double p2 = 0.25 * (M + 1) * (M + 1), m2 = -0.25 * (M - 1) * (M - 1);
    return m2 * ((-2 - M) + 16 * alpha * M * p2);
  };
  const double rho_half = 0.5 * (WL[0] + WR[0]);
  const double Mp = -Kp / fa * std::max(1 - sigma * Mbar2, 0.0) * (WR[4] - WL[4]) / (rho_half * a * a);
  const double m_half = M4p(ML) + M4m(MR) + Mp;
  const double pp = P5p(ML), pm = P5m(MR);
  const double pu = -Ku * pp * pm * (WL[0] + WR[0]) * fa * a * (qR - qL);
  const double p_half = pp * WL[4] + pm * WR[4] + pu;
  const double mdot = a * m_half * (m_half > 0 ? WL[0] : WR[0]);
  const double* Wu = m_half > 0 ? WL : WR;
  const double Hu = m_half > 0 ? HL : HR;
  F[0] = A * mdot;
  F[1] = A * (mdot * Wu[1] + p_half * nx);
  F[2] = A * (mdot * Wu[2] + p_half * ny);
  F[3] = A * (mdot * Wu[3] + p_half * nz);
  F[4] = A * (mdot * Hu + p_half * vgu);
}

inline void numericalFlux(FluxScheme s, const double* WL, const double* WR, const double* S, double vg_n,
                          const FluxParams& par, double* F) {
  if (s == FluxScheme::Roe)
    roeFlux(WL, WR, S, vg_n, par, F);
  else
    ausmPlusUpFlux(WL, WR, S, vg_n, par, F);
}

}  // namespace flexflight::aero
