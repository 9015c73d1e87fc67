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

/// Roe's approximate Riemann solver with Harten's entropy fix on the acoustic waves (the
/// linearly degenerate waves are left exact so that contacts at rest are preserved).
inline void roeFlux(const double* WL, const double* WR, const double* S, double vg_n,
                    const FluxParams& par, double* F) {
  const IdealGas& gas = par.gas;
  const double A = std::sqrt(S[0] * S[0] + S[1] * S[1] + S[2] * S[2]);
  const double nx = S[0] / A, ny = S[1] / A, nz = S[2] / A, vgu = vg_n / A;
  double FL[kNVar], FR[kNVar];
  physicalFlux(WL, S, vg_n, gas, FL);
  physicalFlux(WR, S, vg_n, gas, FR);
  const double rL = std::sqrt(WL[0]), rR = std::sqrt(WR[0]), wl = rL / (rL + rR), wr = 1 - wl;
  const double HL = gas.totalEnthalpy(WL), HR = gas.totalEnthalpy(WR);
  const double rho = rL * rR;
  const double u = wl * WL[1] + wr * WR[1], v = wl * WL[2] + wr * WR[2], w = wl * WL[3] + wr * WR[3];
  const double H = wl * HL + wr * HR;
  const double q2 = u * u + v * v + w * w;
  const double c2 = std::max(gas.soundSpeed2FromEnthalpy(H, q2), 1e-14 * H);
  const double c = std::sqrt(c2);
  const double Vn = u * nx + v * ny + w * nz;
  const double dr = WR[0] - WL[0], dp = WR[4] - WL[4];
  const double du = WR[1] - WL[1], dv = WR[2] - WL[2], dw = WR[3] - WL[3];
  const double dVn = du * nx + dv * ny + dw * nz;
  const double delta = par.entropy_fix * c;
  auto fix = [delta](double l) {
    l = std::fabs(l);
    return l < delta ? 0.5 * (l * l + delta * delta) / delta : l;
  };
  const double th = Vn - vgu;
  const double l1 = fix(th - c), l2 = std::fabs(th), l5 = fix(th + c);
  const double a1 = l1 * (dp - rho * c * dVn) / (2 * c2);
  const double a5 = l5 * (dp + rho * c * dVn) / (2 * c2);
  const double a2 = l2 * (dr - dp / c2);
  const double a3 = l2 * rho;
  double D[kNVar];
  D[0] = a1 + a2 + a5;
  D[1] = a1 * (u - c * nx) + a2 * u + a5 * (u + c * nx) + a3 * (du - dVn * nx);
  D[2] = a1 * (v - c * ny) + a2 * v + a5 * (v + c * ny) + a3 * (dv - dVn * ny);
  D[3] = a1 * (w - c * nz) + a2 * w + a5 * (w + c * nz) + a3 * (dw - dVn * nz);
  D[4] = a1 * (H - c * Vn) + a2 * 0.5 * q2 + a5 * (H + c * Vn) + a3 * (u * du + v * dv + w * dw - Vn * dVn);
  for (int k = 0; k < kNVar; ++k) F[k] = 0.5 * (FL[k] + FR[k]) - 0.5 * A * D[k];
}

/// AUSM+-up (Liou 2006), all-speed form with the scaling f_a based on max(M_inf, M_cutoff).
inline void ausmPlusUpFlux(const double* WL, const double* WR, const double* S, double vg_n,
                           const FluxParams& par, double* F) {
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
