// Least-squares gradients, bounds and Venkatakrishnan's limiter.
#include "flexflight/aero/reconstruction.hpp"

#include <algorithm>
#include <cmath>

namespace flexflight::aero {

void Reconstruction::configure(const ReconstructionOptions& opt, int n) {
  opt_ = opt;
  const std::size_t m = static_cast<std::size_t>(n);
  grad_.assign(3 * kNVar * m, 0.0);
  phi_.assign(kNVar * m, 1.0);
  Wmin_.assign(kNVar * m, 0.0);
  Wmax_.assign(kNVar * m, 0.0);
}

void Reconstruction::computeGradients(const DualMesh& d, const std::vector<double>& lsq_inv, const double* W,
                                      int threads) {
  const int n = d.n_nodes;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int i = 0; i < n; ++i) {
    double r[3 * kNVar] = {};
    double* wmin = &Wmin_[kNVar * i];
    double* wmax = &Wmax_[kNVar * i];
    const double* Wi = W + kNVar * i;
    for (int k = 0; k < kNVar; ++k) wmin[k] = wmax[k] = Wi[k];
    const double xi = d.xyz[3 * i], yi = d.xyz[3 * i + 1], zi = d.xyz[3 * i + 2];
    for (int a = d.adj_ptr[i]; a < d.adj_ptr[i + 1]; ++a) {
      const int j = d.adj_node[a];
      const double dx = d.xyz[3 * j] - xi, dy = d.xyz[3 * j + 1] - yi, dz = d.xyz[3 * j + 2] - zi;
      const double* Wj = W + kNVar * j;
      for (int k = 0; k < kNVar; ++k) {
        const double dw = Wj[k] - Wi[k];
        r[3 * k] += dw * dx;
        r[3 * k + 1] += dw * dy;
        r[3 * k + 2] += dw * dz;
        wmin[k] = std::min(wmin[k], Wj[k]);
        wmax[k] = std::max(wmax[k], Wj[k]);
      }
    }
    const double* m = &lsq_inv[6 * i];
    double* g = &grad_[3 * kNVar * i];
    for (int k = 0; k < kNVar; ++k) {
      const double bx = r[3 * k], by = r[3 * k + 1], bz = r[3 * k + 2];
      g[3 * k] = m[0] * bx + m[1] * by + m[2] * bz;
      g[3 * k + 1] = m[1] * bx + m[3] * by + m[4] * bz;
      g[3 * k + 2] = m[2] * bx + m[4] * by + m[5] * bz;
    }
  }
}

namespace {
// Venkatakrishnan's smooth limiter for the increment d2 towards a face, given the local
// bounds dmax >= 0 >= dmin and threshold eps2.
inline double venkat(double d2, double dmax, double dmin, double eps2) {
  if (d2 == 0) return 1.0;
  const double d1 = d2 > 0 ? dmax : dmin;
  const double num = (d1 * d1 + eps2) * d2 + 2 * d2 * d2 * d1;
  const double den = d2 * (d1 * d1 + 2 * d2 * d2 + d1 * d2 + eps2);
  return std::min(1.0, num / den);
}
}  // namespace

void Reconstruction::computeLimiter(const DualMesh& d, const double* W, const double* ref, int threads) {
  const int n = d.n_nodes;
  const double K3 = opt_.venkat_K * opt_.venkat_K * opt_.venkat_K / std::pow(opt_.ref_length, 3);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int i = 0; i < n; ++i) {
    double phi[kNVar];
    for (int k = 0; k < kNVar; ++k) phi[k] = 1;
    const double eps = K3 * d.volume[i];
    const double xi = d.xyz[3 * i], yi = d.xyz[3 * i + 1], zi = d.xyz[3 * i + 2];
    const double* g = &grad_[3 * kNVar * i];
    for (int a = d.adj_ptr[i]; a < d.adj_ptr[i + 1]; ++a) {
      const int j = d.adj_node[a];
      const double hx = 0.5 * (d.xyz[3 * j] - xi), hy = 0.5 * (d.xyz[3 * j + 1] - yi),
                   hz = 0.5 * (d.xyz[3 * j + 2] - zi);
      for (int k = 0; k < kNVar; ++k) {
        const double di = g[3 * k] * hx + g[3 * k + 1] * hy + g[3 * k + 2] * hz;
        const double wi = W[kNVar * i + k];
        phi[k] =
            std::min(phi[k], venkat(di, Wmax_[kNVar * i + k] - wi, Wmin_[kNVar * i + k] - wi, eps * ref[k] * ref[k]));
      }
    }
    for (int k = 0; k < kNVar; ++k) phi_[kNVar * i + k] = phi[k];
  }
}

}  // namespace flexflight::aero
