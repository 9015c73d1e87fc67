// Exact relations of inviscid supersonic flow for the shock checks (test_wedge.cpp,
// test_diamond_slab.cpp): independent of the solver, closed forms and bisection only.
#pragma once

#include <cmath>

namespace flexflight::aero::test {

// Root of f on [lo, hi] (f changes sign there) by bisection.
template <class F>
double bisect(F f, double lo, double hi) {
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// Weak oblique-shock angle for Mach M and deflection theta (theta-beta-M relation).
inline double shockAngle(double M, double theta, double gamma = 1.4) {
  auto f = [&](double b) {
    return 2 / std::tan(b) * (M * M * std::sin(b) * std::sin(b) - 1) / (M * M * (gamma + std::cos(2 * b)) + 2) -
           std::tan(theta);
  };
  const double lo = std::asin(1 / M) + 1e-9;  // weak branch below the maximum deflection
  return bisect(f, lo, lo + 0.5);
}

inline double shockPressureRatio(double M, double beta, double gamma = 1.4) {
  return 1 + 2 * gamma / (gamma + 1) * (M * M * std::sin(beta) * std::sin(beta) - 1);
}

inline double machBehindShock(double M, double beta, double theta, double gamma = 1.4) {
  const double Mn = M * std::sin(beta);
  const double Mn2 = std::sqrt((1 + 0.5 * (gamma - 1) * Mn * Mn) / (gamma * Mn * Mn - 0.5 * (gamma - 1)));
  return Mn2 / std::sin(beta - theta);
}

inline double prandtlMeyer(double M, double gamma = 1.4) {
  const double a = std::sqrt((gamma + 1) / (gamma - 1)), m = std::sqrt(M * M - 1);
  return a * std::atan(m / a) - std::atan(m);
}

// p / p0 of isentropic flow at Mach M.
inline double isentropicPressure(double M, double gamma = 1.4) {
  return std::pow(1 + 0.5 * (gamma - 1) * M * M, -gamma / (gamma - 1));
}

// Drag per unit span over p_inf of a symmetric diamond airfoil (chord 1, thickness ratio tc)
// at Mach M, zero incidence, by shock-expansion theory: oblique shock at the leading edge,
// Prandtl-Meyer expansion through twice the half angle at the ridge. Exact for the inviscid
// surface pressure (the waves reflected where the fan meets the shock leave the airfoil).
inline double diamondDragPerSpan(double M, double tc, double gamma = 1.4) {
  const double theta = std::atan(tc);
  const double beta = shockAngle(M, theta, gamma);
  const double p2 = shockPressureRatio(M, beta, gamma);
  const double M2 = machBehindShock(M, beta, theta, gamma);
  const double nu3 = prandtlMeyer(M2, gamma) + 2 * theta;
  const double M3 = bisect([&](double m) { return prandtlMeyer(m, gamma) - nu3; }, 1.0001, 20.0);
  const double p3 = p2 * isentropicPressure(M3, gamma) / isentropicPressure(M2, gamma);
  return 2 * (p2 - p3) * 0.5 * tc;  // two sides; each face rises tc / 2
}

// 3D / 2D thickness drag of a rectangular half wing (chord 1, span b, root on a symmetry plane)
// with the diamond section, linear supersonic theory: the section is three wedges (+t/c at
// x = 0, -2 t/c at 0.5, +t/c at 1); in the Mach cone from the tip of each wedge's start the 2D
// perturbation is reduced to 1/2 + asin(beta y' / xi) / pi (y' inboard of the tip, xi behind
// the start). Midpoint rule on an n x n grid.
inline double diamondWingTipFactor(double M, double span, int n = 400) {
  const double beta = std::sqrt(M * M - 1);
  auto F = [](double s) { return s >= 1 ? 1.0 : 0.5 + std::asin(s) / M_PI; };
  double sum = 0;
  for (int a = 0; a < n; ++a)
    for (int c = 0; c < n; ++c) {
      const double x = (a + 0.5) / n, y = span * (c + 0.5) / n;
      double u = F(beta * y / x);
      if (x > 0.5) u -= 2 * F(beta * y / (x - 0.5));
      sum += x < 0.5 ? u : -u;
    }
  return sum / (double(n) * n);
}

}  // namespace flexflight::aero::test
