// Conservation checks of the median dual shared by the metric and moving-grid tests: closed
// control surfaces, the discrete geometric conservation law of the swept volumes, and the
// deviation of a solver's state from the free stream.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "flexflight/aero/solver.hpp"

namespace flexflight::aero::test {

// Largest |sum of outward dual-face areas| of a node (edges and boundary vertices) relative to
// its total face area: zero to round-off for closed control surfaces.
inline double closureError(const DualMesh& d) {
  std::vector<double> sum(3 * d.n_nodes, 0.0), mag(d.n_nodes, 0.0);
  for (int e = 0; e < d.n_edges; ++e) {
    const double a =
        std::sqrt(d.S[3 * e] * d.S[3 * e] + d.S[3 * e + 1] * d.S[3 * e + 1] + d.S[3 * e + 2] * d.S[3 * e + 2]);
    for (int k = 0; k < 3; ++k) {
      sum[3 * d.edge_i[e] + k] += d.S[3 * e + k];
      sum[3 * d.edge_j[e] + k] -= d.S[3 * e + k];
    }
    mag[d.edge_i[e]] += a;
    mag[d.edge_j[e]] += a;
  }
  for (int b = 0; b < d.n_bvert; ++b)
    for (int k = 0; k < 3; ++k) sum[3 * d.bv_node[b] + k] += d.bv_S[3 * b + k];
  double worst = 0;
  for (int i = 0; i < d.n_nodes; ++i)
    worst = std::max(
        worst, std::sqrt(sum[3 * i] * sum[3 * i] + sum[3 * i + 1] * sum[3 * i + 1] + sum[3 * i + 2] * sum[3 * i + 2]) /
                   mag[i]);
  return worst;
}

// Largest |V1 - V0 - volume swept out of the dual cell| relative to V0 (the discrete GCL), the
// swept volumes per edge (oriented edge_i -> edge_j) and per boundary vertex (outward).
inline double gclError(const DualMesh& d, const std::vector<double>& V0, const std::vector<double>& V1,
                       const std::vector<double>& swept_edge, const std::vector<double>& swept_bvert) {
  std::vector<double> sum(d.n_nodes, 0.0);
  for (int e = 0; e < d.n_edges; ++e) {
    sum[d.edge_i[e]] += swept_edge[e];
    sum[d.edge_j[e]] -= swept_edge[e];
  }
  for (int b = 0; b < d.n_bvert; ++b) sum[d.bv_node[b]] += swept_bvert[b];
  double worst = 0;
  for (int i = 0; i < d.n_nodes; ++i) worst = std::max(worst, std::fabs(sum[i] - (V1[i] - V0[i])) / V0[i]);
  return worst;
}

// Largest deviation from the free stream, each conservative variable scaled by its free-stream
// magnitude (rho, rho c, rho c^2).
inline double freeStreamDeviation(const Solver& s) {
  const FreeStream& inf = s.freeStream();
  const double c = s.gas().soundSpeed(inf.rho, inf.p);
  double Winf[kNVar] = {inf.rho, inf.V[0], inf.V[1], inf.V[2], inf.p}, Uinf[kNVar];
  s.gas().conservative(Winf, Uinf);
  const double scale[kNVar] = {inf.rho, inf.rho * c, inf.rho * c, inf.rho * c, inf.rho * c * c};
  double worst = 0;
  for (std::size_t i = 0; i < s.state().size(); ++i)
    worst = std::max(worst, std::fabs(s.state()[i] - Uinf[i % kNVar]) / scale[i % kNVar]);
  return worst;
}

}  // namespace flexflight::aero::test
