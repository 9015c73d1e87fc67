// Classical RK4 for x'' = acc(tau, x, v), as the test FMUs mass and rigid_a integrate over a
// communication step (and the coupling tests replicate rigid_a's step with it): from t over h in
// n equal sub-steps, x and v updated in place.
#pragma once

namespace flexflight::fmu::test {

template <class Acc>
void rk4(double t, double h, int n, double& x, double& v, const Acc& acc) {
  const double dt = h / n;
  for (int i = 0; i < n; ++i) {
    const double s = t + i * dt;
    const double k1x = v, k1v = acc(s, x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = acc(s + 0.5 * dt, x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = acc(s + 0.5 * dt, x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = acc(s + dt, x + dt * k3x, v + dt * k3v);
    x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
}

}  // namespace flexflight::fmu::test
