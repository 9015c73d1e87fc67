// Explicit Runge-Kutta integration with SUNDIALS ARKODE ERKStep, for one communication step
// at a time. The ARKODE memory is created once for the chosen method (never re-initialised
// with a different table: ERKStepReInit followed by a table with more stages overflows the
// heap in 6.4.1) and reset to (t, y) at the start of every step, so that a step depends only on
// (t, y, h) and restoring a saved state reproduces the same result bit for bit.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace flexflight::flight {

enum class IntegratorKind : int {
  rk4 = 0,       // classical 4th-order Runge-Kutta, n_substeps fixed sub-steps per step
  adaptive = 1,  // ARKODE's default 4th-order adaptive ERK with rtol/atol
};

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::rk4;
  int n_substeps = 10;
  double rtol = 1e-8;
  double atol = 1e-10;
  long max_steps = 1000000;  // per communication step (adaptive)
};

class ErkIntegrator {
 public:
  // ydot = f(t, y); throws of f are turned into an integration failure.
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;
  // Called after every sub-step (rk4) or at the end of the step (adaptive) with the time
  // reached, to project y back onto its manifold (unit quaternion, algebraic constraints).
  using Projection = std::function<void(double t, double* y)>;

  ErkIntegrator(std::size_t n, Rhs rhs, const IntegratorSettings& settings);
  ~ErkIntegrator();
  ErkIntegrator(const ErkIntegrator&) = delete;
  ErkIntegrator& operator=(const ErkIntegrator&) = delete;

  // Advances y (size n) from t to t + h (h > 0). Throws std::runtime_error on failure.
  void advance(double t, double h, double* y, const Projection& project);

  long stepsTaken() const { return steps_; }  // sub-steps of the last advance()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long steps_ = 0;
};

}  // namespace flexflight::flight
