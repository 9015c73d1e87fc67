#pragma once
// Restarted flexible GMRES (Saad 1993), right-preconditioned, on plain double vectors. Inner
// products are summed over a fixed number of chunks in a fixed order, so that the iterates do
// not depend on the thread count.
#include <cstddef>
#include <vector>

namespace flexflight::aero {

class LinearOperator {
 public:
  virtual ~LinearOperator() = default;
  /// y = Op x (x and y do not alias).
  virtual void apply(const double* x, double* y) const = 0;
};

struct KrylovOptions {
  double tolerance = 1e-2;  ///< relative: |b - A x| <= tolerance |b|
  int max_iterations = 40;  ///< matrix-vector products in all cycles
  int restart = 10;         ///< Krylov vectors per cycle
  int threads = 1;
};

struct KrylovResult {
  int iterations = 0;
  double residual_ratio = 1;  ///< |b - A x| / |b| (the Arnoldi estimate)
  bool converged = false;
};

class Fgmres {
 public:
  /// x (n values, overwritten; the iteration starts at zero) from A x = b with the
  /// preconditioner M applied on the right (M may change between iterations: flexible).
  KrylovResult solve(const LinearOperator& A, const LinearOperator& M, int n, const double* b, double* x,
                     const KrylovOptions& opt);
  /// Workspace held (2 restart + 2 vectors).
  std::size_t bytes() const { return (V_.capacity() + Z_.capacity() + r_.capacity()) * sizeof(double); }

 private:
  std::vector<double> V_, Z_, r_;
};

/// Inner product summed over fixed chunks (thread-count independent).
double dotProduct(int n, const double* a, const double* b, int threads);

}  // namespace flexflight::aero
