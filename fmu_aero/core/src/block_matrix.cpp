#include "flexflight/aero/block_matrix.hpp"

#include <algorithm>
#include <cmath>

namespace flexflight::aero {

BlockPattern BlockPattern::fromGraph(int n, const std::vector<int>& adj_ptr, const std::vector<int>& adj_node) {
  BlockPattern p;
  p.n = n;
  p.row_ptr.assign(n + 1, 0);
  p.diag.assign(n, 0);
  p.col.reserve(adj_node.size() + n);
  for (int i = 0; i < n; ++i) {
    const std::size_t r0 = p.col.size();
    p.col.push_back(i);
    for (int a = adj_ptr[i]; a < adj_ptr[i + 1]; ++a) p.col.push_back(adj_node[a]);
    std::sort(p.col.begin() + r0, p.col.end());
    p.row_ptr[i + 1] = static_cast<int>(p.col.size());
    p.diag[i] = static_cast<int>(std::lower_bound(p.col.begin() + r0, p.col.end(), i) - p.col.begin());
  }
  return p;
}

int BlockPattern::find(int i, int j) const {
  const auto b = col.begin() + row_ptr[i], e = col.begin() + row_ptr[i + 1];
  const auto it = std::lower_bound(b, e, j);
  return it != e && *it == j ? static_cast<int>(it - col.begin()) : -1;
}

void BlockMatrix::multiply(const double* x, double* y, int threads) const {
  const BlockPattern& p = *p_;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int i = 0; i < p.n; ++i) {
    double s[kNVar] = {};
    for (int a = p.row_ptr[i]; a < p.row_ptr[i + 1]; ++a) blockMultiplyAdd(block(a), x + kNVar * p.col[a], s);
    for (int k = 0; k < kNVar; ++k) y[kNVar * i + k] = s[k];
  }
}

bool invertBlock(const double* A, double* Ainv) {
  double a[kNVar][2 * kNVar];
  for (int r = 0; r < kNVar; ++r)
    for (int c = 0; c < kNVar; ++c) {
      a[r][c] = A[kNVar * r + c];
      a[r][kNVar + c] = r == c ? 1.0 : 0.0;
    }
  for (int c = 0; c < kNVar; ++c) {
    int piv = c;
    for (int r = c + 1; r < kNVar; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[piv][c])) piv = r;
    if (!(std::fabs(a[piv][c]) > 0)) return false;
    if (piv != c)
      for (int k = 0; k < 2 * kNVar; ++k) std::swap(a[c][k], a[piv][k]);
    const double inv = 1.0 / a[c][c];
    for (int k = 0; k < 2 * kNVar; ++k) a[c][k] *= inv;
    for (int r = 0; r < kNVar; ++r) {
      if (r == c || a[r][c] == 0) continue;
      const double f = a[r][c];
      for (int k = 0; k < 2 * kNVar; ++k) a[r][k] -= f * a[c][k];
    }
  }
  for (int r = 0; r < kNVar; ++r)
    for (int c = 0; c < kNVar; ++c) Ainv[kNVar * r + c] = a[r][kNVar + c];
  return true;
}

}  // namespace flexflight::aero
