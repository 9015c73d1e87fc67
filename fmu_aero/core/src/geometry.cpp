// Geometry: positions and volumes at three time levels, swept volumes and the GCL grid fluxes,
// least-squares matrices, rigid transforms of the reference grid, wall distance.
#include "flexflight/aero/geometry.hpp"

#include <cmath>

#include "flexflight/aero/deformation.hpp"
#include "flexflight/errors.hpp"

namespace flexflight::aero {

Vec3 RigidTransform::apply(const Vec3& x) const {
  return {R[0] * x[0] + R[1] * x[1] + R[2] * x[2] + t[0], R[3] * x[0] + R[4] * x[1] + R[5] * x[2] + t[1],
          R[6] * x[0] + R[7] * x[1] + R[8] * x[2] + t[2]};
}

RigidTransform RigidTransform::about(const Vec3& c, const Vec3& axis, double angle, const Vec3& shift) {
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double a = axis[0] / n, b = axis[1] / n, d = axis[2] / n;
  const double C = std::cos(angle), S = std::sin(angle), K = 1 - C;
  RigidTransform T;
  T.R = {C + a * a * K,     a * b * K - d * S, a * d * K + b * S,  // Rodrigues
         b * a * K + d * S, C + b * b * K,     b * d * K - a * S,  //
         d * a * K - b * S, d * b * K + a * S, C + d * d * K};
  // x' = R (x - c) + c + shift
  const Vec3 Rc = T.apply(c);
  for (int k = 0; k < 3; ++k) T.t[k] = c[k] - Rc[k] + shift[k];
  return T;
}

Geometry::Geometry(Mesh mesh, const DualOptions& opt) : mesh_(std::move(mesh)) {
  d_ = buildDualMesh(mesh_, opt);
  computeLeastSquares(d_.xyz, lsq_inv_);
  storeReference();
  resetLevels();
  swept_e_.assign(d_.n_edges, 0.0);
  swept_b_.assign(d_.n_bvert, 0.0);
  swept_e_prev_ = swept_e_;
  swept_b_prev_ = swept_b_;
}

void Geometry::storeReference() {
  x_ref_ = d_.xyz;
  S_ref_ = d_.S;
  bv_S_ref_ = d_.bv_S;
  face_S_ref_ = d_.face_node_S;
  vol_ref_ = d_.volume;
  lsq_ref_ = lsq_inv_;
  rigid_ = false;
  pose_ = {true, RigidTransform{}};
  face_moments_e_.clear();  // of the old reference; built again by the first rigid step
  face_moments_b_.clear();
}

void Geometry::computeLeastSquares(const std::vector<double>& x, std::vector<double>& M) const {
  // Least-squares matrices M = sum d d^T over the edges of each node, inverted in place.
  const int n = d_.n_nodes;
  M.assign(6 * static_cast<std::size_t>(n), 0.0);
  for (int e = 0; e < d_.n_edges; ++e) {
    const int i = d_.edge_i[e], j = d_.edge_j[e];
    const double* xi = &x[3 * i];
    const double* xj = &x[3 * j];
    const double d[3] = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
    const double m6[6] = {d[0] * d[0], d[0] * d[1], d[0] * d[2], d[1] * d[1], d[1] * d[2], d[2] * d[2]};
    for (int k = 0; k < 6; ++k) {
      M[6 * i + k] += m6[k];
      M[6 * j + k] += m6[k];
    }
  }
  for (int i = 0; i < n; ++i) {
    const double a = M[6 * i], b = M[6 * i + 1], c = M[6 * i + 2], d = M[6 * i + 3], e = M[6 * i + 4], f = M[6 * i + 5];
    const double A = d * f - e * e, B = c * e - b * f, C = b * e - c * d;
    const double det = a * A + b * B + c * C;
    const double scale = (a + d + f) * (a + d + f) * (a + d + f);
    if (!(std::fabs(det) > 1e-14 * scale))
      throw MeshError(mesh_.source + ": node " + std::to_string(mesh_.node_tag[i]) +
                      " has coplanar neighbours; the least-squares gradient is singular");
    double* r = &M[6 * i];
    r[0] = A / det;
    r[1] = B / det;
    r[2] = C / det;
    r[3] = (a * f - c * c) / det;
    r[4] = (b * c - a * e) / det;
    r[5] = (a * d - b * b) / det;
  }
}

void Geometry::setPositions(const std::vector<double>& x) {
  computeMetrics(mesh_, x, d_);
  computeLeastSquares(d_.xyz, lsq_inv_);
  storeReference();
  resetLevels();
  swept_e_.assign(d_.n_edges, 0.0);
  swept_b_.assign(d_.n_bvert, 0.0);
  swept_e_prev_ = swept_e_;
  swept_b_prev_ = swept_b_;
  d_.vg_n.assign(d_.n_edges, 0.0);
  d_.bv_vg_n.assign(d_.n_bvert, 0.0);
}

void Geometry::setNextPositions(const std::vector<double>& x) {
  if (x.size() != d_.xyz.size())
    throw ConfigurationError("setNextPositions: " + std::to_string(x.size()) + " coordinates for " +
                             std::to_string(d_.n_nodes) + " nodes (need 3 per node, solver numbering)");
  // Metrics, swept volumes and least-squares matrices into the spare arrays, swapped in once the
  // new grid is accepted (the live ones stay as they were if it is not; no allocation per step).
  if (cells_.type.empty()) cells_ = localCellTraversal(mesh_, d_);
  try {
    computeMovingMetrics(mesh_, d_, x_n_, x, cells_, next_);
    computeLeastSquares(x, lsq_next_);
  } catch (const MeshError& e) {
    throw StepFailure(std::string("grid motion refused: ") + e.what());
  }
  d_.xyz = x;
  d_.S.swap(next_.S);
  d_.volume.swap(next_.volume);
  d_.bv_S.swap(next_.bv_S);
  d_.face_node_S.swap(next_.face_node_S);
  swept_e_.swap(next_.swept_edge);
  swept_b_.swap(next_.swept_bvert);
  lsq_inv_.swap(lsq_next_);
  moving_ = true;
  rigid_ = false;
  pose_.known = false;
}

namespace {
void rotate(const std::array<double, 9>& R, const std::vector<double>& in, std::vector<double>& out) {
  out.resize(in.size());
  for (std::size_t k = 0; k < in.size(); k += 3) {
    const double a = in[k], b = in[k + 1], c = in[k + 2];
    out[k] = R[0] * a + R[1] * b + R[2] * c;
    out[k + 1] = R[3] * a + R[4] * b + R[5] * c;
    out[k + 2] = R[6] * a + R[7] * b + R[8] * c;
  }
}
}  // namespace

void Geometry::placeRigid(const RigidTransform& T) {
  const int n = d_.n_nodes;
  d_.xyz.resize(x_ref_.size());
  for (int i = 0; i < n; ++i) {
    const Vec3 y = T.apply({x_ref_[3 * i], x_ref_[3 * i + 1], x_ref_[3 * i + 2]});
    for (int k = 0; k < 3; ++k) d_.xyz[3 * i + k] = y[k];
  }
  rotate(T.R, S_ref_, d_.S);
  rotate(T.R, bv_S_ref_, d_.bv_S);
  rotate(T.R, face_S_ref_, d_.face_node_S);
  d_.volume = vol_ref_;
  // M^-1 -> R M^-1 R^T (symmetric, 6 per node).
  const auto& R = T.R;
  lsq_inv_.resize(lsq_ref_.size());
  for (int i = 0; i < n; ++i) {
    const double* m = &lsq_ref_[6 * i];
    const double A[9] = {m[0], m[1], m[2], m[1], m[3], m[4], m[2], m[4], m[5]};
    double RA[9], B[9];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) RA[3 * r + c] = R[3 * r] * A[c] + R[3 * r + 1] * A[3 + c] + R[3 * r + 2] * A[6 + c];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        B[3 * r + c] = RA[3 * r] * R[3 * c] + RA[3 * r + 1] * R[3 * c + 1] + RA[3 * r + 2] * R[3 * c + 2];
    double* o = &lsq_inv_[6 * i];
    o[0] = B[0];
    o[1] = B[1];
    o[2] = B[2];
    o[3] = B[4];
    o[4] = B[5];
    o[5] = B[8];
  }
  rigid_ = true;
  rigid_T_ = T;
  pose_ = {true, T};
}

void Geometry::setNextRigidTransform(const RigidTransform& T) {
  placeRigid(T);
  if (pose_n_.known)
    rigidSweptVolumes(pose_n_.T, T);
  else  // level n was deformed: the general pass
    computeSweptVolumes(mesh_, d_, x_n_, d_.xyz, swept_e_, swept_b_);
  moving_ = true;
}

namespace {
// Cofactor matrix (row-major) of A: (A u) x (A v) = cof(A) (u x v); cof(R) = R for a rotation.
std::array<double, 9> cofactor(const double* A) {
  std::array<double, 9> C;
  for (int i = 0; i < 3; ++i) {
    const double* a = &A[3 * ((i + 1) % 3)];
    const double* b = &A[3 * ((i + 2) % 3)];
    C[3 * i] = a[1] * b[2] - a[2] * b[1];
    C[3 * i + 1] = a[2] * b[0] - a[0] * b[2];
    C[3 * i + 2] = a[0] * b[1] - a[1] * b[0];
  }
  return C;
}
}  // namespace

void Geometry::rigidSweptVolumes(const RigidTransform& T0, const RigidTransform& T1) {
  // Between two rigid placements every point of the reference moves as x(s) = A(s) y + b(s),
  // A(s) = (1 - s) R0 + s R1: a dual face of reference area vector S sweeps
  // dV = integral of d(y) . cof(A(s)) S over the face and s, d(y) = (R1 - R0) y + t1 - t0, i.e.
  // dV = d(o) . (M S) + sum_ij B_ij P_ij with M = integral cof(A) ds (quadratic in s: Simpson is
  // exact), B = (R1 - R0)^T M and P the face's first moment about o (computeFaceMoments): one
  // small product per face instead of a pass over the cells. Summed over a closed dual cell it
  // is V (det R1 - det R0): zero to round-off, the GCL.
  if (face_moments_e_.empty()) computeFaceMoments(mesh_, d_, x_ref_, face_moments_e_, face_moments_b_);
  double Am[9], D[9];
  for (int k = 0; k < 9; ++k) {
    Am[k] = 0.5 * (T0.R[k] + T1.R[k]);
    D[k] = T1.R[k] - T0.R[k];
  }
  const auto C0 = cofactor(T0.R.data()), Cm = cofactor(Am), C1 = cofactor(T1.R.data());
  double M[9], B[9];
  for (int k = 0; k < 9; ++k) M[k] = (C0[k] + 4 * Cm[k] + C1[k]) / 6;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) B[3 * i + j] = D[i] * M[j] + D[3 + i] * M[3 + j] + D[6 + i] * M[6 + j];
  const double dt[3] = {T1.t[0] - T0.t[0], T1.t[1] - T0.t[1], T1.t[2] - T0.t[2]};
  auto face = [&](const double* o, const double* S, const double* P) {
    double d[3], v = 0;
    for (int r = 0; r < 3; ++r) d[r] = D[3 * r] * o[0] + D[3 * r + 1] * o[1] + D[3 * r + 2] * o[2] + dt[r];
    for (int r = 0; r < 3; ++r) v += d[r] * (M[3 * r] * S[0] + M[3 * r + 1] * S[1] + M[3 * r + 2] * S[2]);
    for (int k = 0; k < 9; ++k) v += B[k] * P[k];
    return v;
  };
  swept_e_.resize(d_.n_edges);
  swept_b_.resize(d_.n_bvert);
  for (int e = 0; e < d_.n_edges; ++e) {
    const double* xi = &x_ref_[3 * static_cast<std::size_t>(d_.edge_i[e])];
    const double* xj = &x_ref_[3 * static_cast<std::size_t>(d_.edge_j[e])];
    const double o[3] = {0.5 * (xi[0] + xj[0]), 0.5 * (xi[1] + xj[1]), 0.5 * (xi[2] + xj[2])};
    swept_e_[e] = face(o, &S_ref_[3 * static_cast<std::size_t>(e)], &face_moments_e_[9 * static_cast<std::size_t>(e)]);
  }
  for (int b = 0; b < d_.n_bvert; ++b)
    swept_b_[b] = face(&x_ref_[3 * static_cast<std::size_t>(d_.bv_node[b])],
                       &bv_S_ref_[3 * static_cast<std::size_t>(b)], &face_moments_b_[9 * static_cast<std::size_t>(b)]);
}

void Geometry::computeGridFluxes(double c0, double c2, double dt) {
  if (!moving_) return;  // fixed grid: v_g.S stays zero
  const double r = 1.0 / dt;
  for (int e = 0; e < d_.n_edges; ++e) d_.vg_n[e] = (c0 * swept_e_[e] - c2 * swept_e_prev_[e]) * r;
  for (int b = 0; b < d_.n_bvert; ++b) d_.bv_vg_n[b] = (c0 * swept_b_[b] - c2 * swept_b_prev_[b]) * r;
}

void Geometry::advance() {
  x_nm1_.swap(x_n_);
  x_n_ = d_.xyz;
  vol_nm1_.swap(vol_n_);
  vol_n_ = d_.volume;
  swept_e_prev_.swap(swept_e_);
  swept_b_prev_.swap(swept_b_);
  pose_n_ = pose_;
  // Until the next motion, level n+1 stays where n is: nothing is swept.
  swept_e_.assign(d_.n_edges, 0.0);
  swept_b_.assign(d_.n_bvert, 0.0);
}

void Geometry::resetLevels() {
  x_n_ = d_.xyz;
  x_nm1_ = d_.xyz;
  vol_n_ = d_.volume;
  vol_nm1_ = d_.volume;
  pose_n_ = pose_;
  swept_e_prev_.assign(d_.n_edges, 0.0);
  swept_b_prev_.assign(d_.n_bvert, 0.0);
  swept_e_.assign(d_.n_edges, 0.0);
  swept_b_.assign(d_.n_bvert, 0.0);
}

std::vector<double> Geometry::wallDistance(const std::vector<std::string>& markers) const {
  // The deformation's distance (one implementation), over the dual mesh's edges.
  return aero::wallDistance(mesh_, markerNodes(mesh_, markers), d_.edge_i, d_.edge_j);
}

Geometry::Levels Geometry::levels() const {
  Levels L;
  L.x_np1 = d_.xyz;
  L.x_n = x_n_;
  L.x_nm1 = x_nm1_;
  L.vol_n = vol_n_;
  L.vol_nm1 = vol_nm1_;
  L.swept_e = swept_e_;
  L.swept_b = swept_b_;
  L.swept_e_prev = swept_e_prev_;
  L.swept_b_prev = swept_b_prev_;
  L.vg_n = d_.vg_n;
  L.bv_vg_n = d_.bv_vg_n;
  L.moving = moving_;
  L.rigid = rigid_;
  L.rigid_T = rigid_T_;
  L.pose = pose_;
  L.pose_n = pose_n_;
  return L;
}

void Geometry::setLevels(const Levels& L) {
  if (L.x_np1.size() != d_.xyz.size() || L.vg_n.size() != d_.vg_n.size())
    throw ConfigurationError("state of a different mesh (" + std::to_string(L.x_np1.size() / 3) +
                             " nodes, this solver has " + std::to_string(d_.n_nodes) + ")");
  // Metrics rebuilt by the path that made them, so that they are the same bits: rotated, the
  // reference grid's (computeMetrics), or a deformed level's (the moving pass over cells_).
  if (L.rigid)
    placeRigid(L.rigid_T);
  else if (rigid_ || L.pose.known != pose_.known || L.x_np1 != d_.xyz) {
    if (L.pose.known) {
      computeMetrics(mesh_, L.x_np1, d_);
    } else {
      if (cells_.type.empty()) cells_ = localCellTraversal(mesh_, d_);
      computeMovingMetrics(mesh_, d_, L.x_np1, L.x_np1, cells_, next_);
      d_.xyz = L.x_np1;
      d_.S.swap(next_.S);
      d_.volume.swap(next_.volume);
      d_.bv_S.swap(next_.bv_S);
      d_.face_node_S.swap(next_.face_node_S);
    }
    computeLeastSquares(d_.xyz, lsq_inv_);
    rigid_ = false;
  }
  pose_ = L.pose;
  pose_n_ = L.pose_n;
  x_n_ = L.x_n;
  x_nm1_ = L.x_nm1;
  vol_n_ = L.vol_n;
  vol_nm1_ = L.vol_nm1;
  swept_e_ = L.swept_e;
  swept_b_ = L.swept_b;
  swept_e_prev_ = L.swept_e_prev;
  swept_b_prev_ = L.swept_b_prev;
  d_.vg_n = L.vg_n;
  d_.bv_vg_n = L.bv_vg_n;
  moving_ = L.moving;
}

}  // namespace flexflight::aero
