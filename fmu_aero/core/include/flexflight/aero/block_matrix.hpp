#pragma once
// Block-sparse matrix on the node graph of the dual mesh: compressed rows by node, one
// kNVar x kNVar block per (node, node) pair joined by an edge plus the diagonal, blocks stored
// in single precision (the matrix is a first-order approximation of dR/dU; float halves its
// memory, products accumulate in double).
#include <cstddef>
#include <vector>

#include "flexflight/aero/gas.hpp"

namespace flexflight::aero {

constexpr int kBlock = kNVar * kNVar;

/// Sparsity pattern: rows 0..n-1, columns sorted, the diagonal in every row.
struct BlockPattern {
  int n = 0;
  std::vector<int> row_ptr, col, diag;  ///< diag[i]: position of (i, i)
  /// From a neighbour graph (CSR, without the diagonal; each row any order, no duplicates).
  static BlockPattern fromGraph(int n, const std::vector<int>& adj_ptr, const std::vector<int>& adj_node);
  /// Position of block (i, j), or -1 if (i, j) is not in the pattern.
  int find(int i, int j) const;
  int nBlocks() const { return static_cast<int>(col.size()); }
};

class BlockMatrix {
 public:
  BlockMatrix() = default;
  explicit BlockMatrix(const BlockPattern* pattern)
      : p_(pattern), val_(static_cast<std::size_t>(kBlock) * pattern->nBlocks(), 0.0f) {}
  const BlockPattern& pattern() const { return *p_; }
  float* block(int pos) { return &val_[static_cast<std::size_t>(kBlock) * pos]; }
  const float* block(int pos) const { return &val_[static_cast<std::size_t>(kBlock) * pos]; }
  /// y = A x (kNVar values per row), rows in parallel (the sum of each row in a fixed order).
  void multiply(const double* x, double* y, int threads) const;
  std::size_t bytes() const { return val_.size() * sizeof(float); }
  std::vector<float>& values() { return val_; }
  const std::vector<float>& values() const { return val_; }

 private:
  const BlockPattern* p_ = nullptr;
  std::vector<float> val_;
};

/// y += B x for one block (row-major), x and y kNVar values.
inline void blockMultiplyAdd(const float* B, const double* x, double* y) {
  for (int r = 0; r < kNVar; ++r) {
    double s = 0;
    for (int c = 0; c < kNVar; ++c) s += static_cast<double>(B[kNVar * r + c]) * x[c];
    y[r] += s;
  }
}

/// Inverse of a dense kNVar x kNVar block (Gauss-Jordan, partial pivoting, in double); false if
/// it is singular.
bool invertBlock(const double* A, double* Ainv);

}  // namespace flexflight::aero
