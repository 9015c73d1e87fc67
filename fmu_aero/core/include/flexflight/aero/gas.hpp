#pragma once
// The gas model in one place: calorically perfect ideal gas, p = (gamma - 1)(rho E - rho |V|^2 / 2).
// Every conversion between conservative U = (rho, rho u, rho v, rho w, rho E) and primitive
// W = (rho, u, v, w, p) and every derived quantity (sound speed, enthalpy, entropy) is here,
// written once; the flux kernels, boundary conditions and the solver call these.

#include <cmath>

namespace flexflight::aero {

/// Conservative variables per node of the flow equations (a turbulence model appends its own
/// after these). Every node-blocked array of the core is strided by it.
constexpr int kNVar = 5;

struct IdealGas {
  double gamma = 1.4;

  /// W from U (one reciprocal of the density, then products).
  void primitive(const double* U, double* W) const {
    const double r = 1.0 / U[0];
    W[0] = U[0];
    W[1] = U[1] * r;
    W[2] = U[2] * r;
    W[3] = U[3] * r;
    W[4] = (gamma - 1) * (U[4] - 0.5 * (U[1] * W[1] + U[2] * W[2] + U[3] * W[3]));
  }
  /// U from W.
  void conservative(const double* W, double* U) const {
    U[0] = W[0];
    U[1] = W[0] * W[1];
    U[2] = W[0] * W[2];
    U[3] = W[0] * W[3];
    U[4] = totalEnergy(W);
  }
  /// rho E from W.
  double totalEnergy(const double* W) const {
    return W[4] / (gamma - 1) + 0.5 * W[0] * (W[1] * W[1] + W[2] * W[2] + W[3] * W[3]);
  }
  /// Pressure from U.
  double pressure(const double* U) const {
    double W[kNVar];
    primitive(U, W);
    return W[4];
  }
  /// Total enthalpy H = gamma/(gamma-1) p/rho + |V|^2/2 from W.
  double totalEnthalpy(const double* W) const {
    return gamma / (gamma - 1) * W[4] / W[0] + 0.5 * (W[1] * W[1] + W[2] * W[2] + W[3] * W[3]);
  }
  /// Sound speed from density and pressure.
  double soundSpeed(double rho, double p) const { return std::sqrt(gamma * p / rho); }
  /// Square of the sound speed from total enthalpy and |V|^2.
  double soundSpeed2FromEnthalpy(double H, double q2) const { return (gamma - 1) * (H - 0.5 * q2); }
  /// Critical sound speed c* of the total enthalpy (AUSM+-up's interface speed).
  double criticalSoundSpeed(double H) const { return std::sqrt(2 * (gamma - 1) / (gamma + 1) * H); }
  /// Entropy function s = p / rho^gamma.
  double entropy(double rho, double p) const { return p / std::pow(rho, gamma); }
  /// Density of the state with sound speed c and entropy function s.
  double densityFromSoundSpeed(double c, double s) const { return std::pow(c * c / (gamma * s), 1.0 / (gamma - 1)); }
  /// Pressure of density rho at sound speed c.
  double pressureFromSoundSpeed(double rho, double c) const { return rho * c * c / gamma; }
  /// Sound-speed part 2 c/(gamma - 1) of the Riemann invariants R+- = q +- 2 c/(gamma - 1).
  double riemannTerm(double c) const { return 2 * c / (gamma - 1); }
  /// Sound speed from the two Riemann invariants.
  double soundSpeedFromInvariants(double Rp, double Rm) const { return 0.25 * (gamma - 1) * (Rp - Rm); }
};

}  // namespace flexflight::aero
