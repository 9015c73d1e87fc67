#pragma once
// Edge terms of the residual, a list (convective now, viscous next): each term computes, for a
// range of edges, the flux through the dual face (oriented edge_i -> edge_j, kNVar values per
// edge) and the spectral radius of its Jacobian (time step, implicit diagonal). The first term
// of the list stores, the others add. One virtual call per range of edges keeps the inner loop
// the free-function flux kernels of flux.hpp.
#include <memory>
#include <vector>

#include "flexflight/aero/dual_mesh.hpp"
#include "flexflight/aero/flux.hpp"
#include "flexflight/aero/reconstruction.hpp"

namespace flexflight::aero {

/// What an edge term reads: metrics at level n+1, primitives, the reconstruction, the gas.
struct EdgeContext {
  const DualMesh& dual;
  const double* W;
  const Reconstruction& rec;
  const FluxParams& flux;
};

class EdgeTerm {
 public:
  virtual ~EdgeTerm() = default;
  /// Edges [e0, e1): F[kNVar * (e - e0) + k], lambda[e - e0]; `add`: accumulate instead of store.
  virtual void compute(const EdgeContext& c, int e0, int e1, double* F, double* lambda, bool add) const = 0;
};

/// Inviscid flux (Roe or AUSM+-up) of the MUSCL states, spectral radius |theta| + c |S| at the
/// edge-averaged state.
class ConvectiveTerm final : public EdgeTerm {
 public:
  explicit ConvectiveTerm(FluxScheme scheme) : scheme_(scheme) {}
  void compute(const EdgeContext& c, int e0, int e1, double* F, double* lambda, bool add) const override;

 private:
  FluxScheme scheme_;
};

}  // namespace flexflight::aero
