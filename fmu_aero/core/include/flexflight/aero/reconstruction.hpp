#pragma once
// Reconstruction step of the second-order scheme: least-squares gradients of the primitive
// variables W, their neighbour bounds, Venkatakrishnan's limiter, and the MUSCL states at the
// edge midpoints. Node loops over the adjacency (each node owns its sums: no write conflicts).
#include <vector>

#include "flexflight/aero/dual_mesh.hpp"
#include "flexflight/aero/gas.hpp"

namespace flexflight::aero {

struct ReconstructionOptions {
  int order = 2;        ///< 1: piecewise constant; 2: MUSCL
  bool limiter = true;  ///< Venkatakrishnan (second order only)
  double venkat_K = 5.0;
  double ref_length = 1.0;  ///< length scale of the threshold eps^2 = (K h / L)^3 W_ref^2 [m]
};

class Reconstruction {
 public:
  void configure(const ReconstructionOptions& opt, int n_nodes);
  bool secondOrder() const { return opt_.order == 2; }
  bool limited() const { return opt_.order == 2 && opt_.limiter; }

  /// Gradients (3 per variable, kNVar variables per node) and neighbour bounds of W.
  void computeGradients(const DualMesh& d, const std::vector<double>& lsq_inv, const double* W, int threads);
  /// Limiter per node and variable; W_ref: reference magnitudes (rho, c, c, c, p) of the threshold.
  void computeLimiter(const DualMesh& d, const double* W, const double* W_ref, int threads);

  /// States left and right of the midpoint of edge (i, j); first order where the
  /// reconstructed density or pressure is not positive.
  void edgeStates(const DualMesh& d, const double* W, int i, int j, double* WL, double* WR) const {
    const double* Wi = W + kNVar * i;
    const double* Wj = W + kNVar * j;
    for (int k = 0; k < kNVar; ++k) {
      WL[k] = Wi[k];
      WR[k] = Wj[k];
    }
    if (!secondOrder()) return;
    const bool lim = limited();
    const double hx = 0.5 * (d.xyz[3 * j] - d.xyz[3 * i]), hy = 0.5 * (d.xyz[3 * j + 1] - d.xyz[3 * i + 1]),
                 hz = 0.5 * (d.xyz[3 * j + 2] - d.xyz[3 * i + 2]);
    double L[kNVar], R[kNVar];
    for (int k = 0; k < kNVar; ++k) {
      const double* gi = &grad_[3 * kNVar * i + 3 * k];
      const double* gj = &grad_[3 * kNVar * j + 3 * k];
      const double pi = lim ? phi_[kNVar * i + k] : 1.0, pj = lim ? phi_[kNVar * j + k] : 1.0;
      L[k] = Wi[k] + pi * (gi[0] * hx + gi[1] * hy + gi[2] * hz);
      R[k] = Wj[k] - pj * (gj[0] * hx + gj[1] * hy + gj[2] * hz);
    }
    if (L[0] > 0 && L[4] > 0 && R[0] > 0 && R[4] > 0)
      for (int k = 0; k < kNVar; ++k) {
        WL[k] = L[k];
        WR[k] = R[k];
      }
  }

  /// Node-blocked arrays, for the halo exchange points.
  double* gradientData() { return grad_.data(); }
  double* boundsData(bool upper) { return upper ? Wmax_.data() : Wmin_.data(); }
  double* limiterData() { return phi_.data(); }
  const std::vector<double>& gradients() const { return grad_; }
  const std::vector<double>& limiter() const { return phi_; }
  /// Smallest / largest W over each node and its neighbours (kNVar per node).
  const std::vector<double>& lowerBounds() const { return Wmin_; }
  const std::vector<double>& upperBounds() const { return Wmax_; }

 private:
  ReconstructionOptions opt_;
  std::vector<double> grad_, phi_, Wmin_, Wmax_;
};

}  // namespace flexflight::aero
