#pragma once
// The linear solver of a pseudo-time iteration, apart from the drivers that call it:
// approximately solve (V/dtau + c_V V + dR/dU) dU = -R. LU-SGS today; a block-implicit solver
// plugs in behind the same interface.
#include <vector>

#include "flexflight/aero/dual_mesh.hpp"
#include "flexflight/aero/gas.hpp"

namespace flexflight::aero {

/// How the LU-SGS sweeps are parallelised.
enum class SweepParallel {
  Levels,  ///< level-scheduled exact Gauss-Seidel sweep (Sharov-Nakahashi ordering)
  Blocks,  ///< fixed node blocks swept independently, couplings between blocks lagged
};

/// The implicit system of one pseudo-time iteration as the linear solver sees it.
struct ImplicitSystem {
  const DualMesh& dual;  ///< metrics and grid fluxes at level n+1
  const IdealGas& gas;
  const double* U;         ///< conservative state, kNVar per node
  const double* lam_edge;  ///< spectral radius per edge
  const double* lam_node;  ///< sum of spectral radii per node (edges + boundary diagonal)
  double cfl;              ///< pseudo-time step dtau_i = cfl V_i / lam_node_i
  double c_volume;         ///< extra diagonal per unit volume (BDF weight c0/dt in dual time)
  int threads;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// dU (kNVar per node) from the right-hand side -R.
  virtual void solve(const ImplicitSystem& sys, const double* R, double* dU) = 0;
};

/// Matrix-free LU-SGS, Jameson-Yoon form with the spectral-radius diagonal
/// D = (1/cfl + omega/2) lam_node + c_V V, exact flux differences off the diagonal.
class LuSgs final : public LinearSolver {
 public:
  LuSgs(double omega, SweepParallel parallel, int blocks) : omega_(omega), parallel_(parallel), blocks_(blocks) {}
  void solve(const ImplicitSystem& sys, const double* R, double* dU) override;

 private:
  double omega_;
  SweepParallel parallel_;
  int blocks_;
};

}  // namespace flexflight::aero
