#pragma once
// Assembly of the block-implicit matrix of one pseudo-time iteration,
//   A = V/dtau + c_V V + dR1/dU,
// with R1 the first-order residual: Roe's flux with |A| frozen on each edge (node states, the
// grid-velocity term in the flux Jacobians), each boundary vertex's Jacobian block. The
// second-order residual keeps this matrix (defect correction, as SU2 and FUN3D do). Strong
// boundary rows (BoundaryCondition::hasStrongRows; no Euler condition has any) are not in it yet.
#include <vector>

#include "flexflight/aero/block_matrix.hpp"
#include "flexflight/aero/linear_solver.hpp"

namespace flexflight::aero {

/// Positions of the blocks (edge_i, edge_j) and (edge_j, edge_i) of every edge.
void edgeBlockPositions(const DualMesh& d, const BlockPattern& p, std::vector<int>& pos_ij, std::vector<int>& pos_ji);

/// A := the matrix above at the state of sys (sys.W, sys.flux, sys.bc and sys.W_inf set).
/// Edge blocks in parallel over edges (each block written by its edge only), the diagonal as
/// minus the column sum of the off-diagonal blocks (conservation) plus the time terms, then the
/// boundary blocks node by node: the result does not depend on the thread count.
void assembleJacobian(const ImplicitSystem& sys, const std::vector<int>& pos_ij, const std::vector<int>& pos_ji,
                      BlockMatrix& A);

}  // namespace flexflight::aero
