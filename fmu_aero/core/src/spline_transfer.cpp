// Thin-plate / radial spline transfer matrix H (dense), satellites for beams.
#include "flexflight/aero/spline_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "flexflight/errors.hpp"

namespace flexflight::aero {

namespace {
std::string pointText(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", p[0], p[1], p[2]);
  return buf;
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& a) {
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {a[0] / n, a[1] / n, a[2] / n};
}
}  // namespace

const char* splineKernelName(SplineKernel k) {
  switch (k) {
    case SplineKernel::Auto: return "auto";
    case SplineKernel::Volume: return "volume";
    case SplineKernel::Plate: return "plate";
  }
  return "?";
}

SplineKernel splineKernelFromName(const std::string& name) {
  for (SplineKernel k : {SplineKernel::Auto, SplineKernel::Volume, SplineKernel::Plate})
    if (name == splineKernelName(k)) return k;
  throw ConfigurationError("unknown spline kernel '" + name + "' (auto, volume, plate)");
}

SplineTransfer::SplineTransfer(const std::vector<Vec3>& structure, const std::vector<Vec3>& wall,
                               const SplineOptions& opt)
    : points_(structure), n_nodes_(static_cast<int>(structure.size())) {
  build(wall, opt);
}

SplineTransfer SplineTransfer::rigidLink(const std::vector<Vec3>& nodes, const std::vector<Vec3>& wall,
                                         const SplineOptions& opt) {
  const int n = static_cast<int>(nodes.size());
  if (n < 1) throw ConfigurationError("rigid-link transfer: needs at least 1 structural node");
  SplineTransfer T;
  T.beam_ = true;
  T.identity_ = true;
  T.kernel_ = SplineKernel::Volume;  // not used
  T.n_nodes_ = n;
  T.n_wall_ = static_cast<int>(wall.size());
  T.coverage_.bound = opt.max_distance;
  for (int k = 0; k < T.n_wall_; ++k) {
    int best = 0;
    double d2 = 1e300;
    for (int i = 0; i < n; ++i) {
      const double dx = wall[k][0] - nodes[i][0], dy = wall[k][1] - nodes[i][1], dz = wall[k][2] - nodes[i][2];
      const double d = dx * dx + dy * dy + dz * dz;
      if (d < d2) d2 = d, best = i;
    }
    T.points_.push_back(wall[k]);
    T.sat_node_.push_back(best);
    T.sat_offset_.push_back({wall[k][0] - nodes[best][0], wall[k][1] - nodes[best][1], wall[k][2] - nodes[best][2]});
    const double d = std::sqrt(d2);
    if (d > T.coverage_.max_distance) {
      T.coverage_.max_distance = d;
      T.coverage_.worst_point = k;
    }
    if (opt.max_distance > 0 && d > opt.max_distance) ++T.coverage_.uncovered_points;
  }
  if (T.coverage_.uncovered_points > 0 && !opt.allow_extrapolation) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  " is %.4g m from the nearest structural node (bound %.4g m); %d wall point(s) beyond",
                  T.coverage_.max_distance, T.coverage_.bound, T.coverage_.uncovered_points);
    throw ConfigurationError("rigid-link transfer: the structural nodes do not cover the wall: wall point " +
                             std::to_string(T.coverage_.worst_point) + " at " +
                             pointText(wall[T.coverage_.worst_point]) + buf);
  }
  return T;
}

SplineTransfer SplineTransfer::beam(const std::vector<Vec3>& nodes, double offset, const std::vector<Vec3>& wall,
                                    const SplineOptions& opt) {
  const int n = static_cast<int>(nodes.size());
  if (n < 2) throw ConfigurationError("beam spline: needs at least 2 beam nodes, got " + std::to_string(n));
  if (!(offset > 0))
    throw ConfigurationError("beam spline: satellite offset must be positive, got " + std::to_string(offset));
  SplineTransfer T;
  T.beam_ = true;
  T.n_nodes_ = n;
  for (int i = 0; i < n; ++i) {
    T.points_.push_back(nodes[i]);
    T.sat_node_.push_back(i);
    T.sat_offset_.push_back({0, 0, 0});
  }
  for (int i = 0; i < n; ++i) {
    // Local beam axis by central differences (one-sided at the ends).
    const Vec3& a = nodes[i > 0 ? i - 1 : i];
    const Vec3& b = nodes[i + 1 < n ? i + 1 : i];
    const Vec3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    if (d[0] == 0 && d[1] == 0 && d[2] == 0)
      throw ConfigurationError("beam spline: beam nodes " + std::to_string(i) + " and a neighbour coincide at " +
                               pointText(nodes[i]));
    const Vec3 t = unit(d);
    // First normal: the coordinate axis least aligned with t, made orthogonal.
    int least = 0;
    for (int c = 1; c < 3; ++c)
      if (std::abs(t[c]) < std::abs(t[least])) least = c;
    Vec3 e{0, 0, 0};
    e[least] = 1;
    const Vec3 e1 = unit(cross(cross(t, e), t));
    const Vec3 e2 = cross(t, e1);
    for (const Vec3& dir : {e1, e2})
      for (double s : {offset, -offset}) {
        const Vec3 r{s * dir[0], s * dir[1], s * dir[2]};
        T.points_.push_back({nodes[i][0] + r[0], nodes[i][1] + r[1], nodes[i][2] + r[2]});
        T.sat_node_.push_back(i);
        T.sat_offset_.push_back(r);
      }
  }
  T.build(wall, opt);
  return T;
}

void SplineTransfer::build(const std::vector<Vec3>& wall, const SplineOptions& opt) {
  const int n = static_cast<int>(points_.size());
  const int nw = static_cast<int>(wall.size());
  n_wall_ = nw;
  if (n < 3) throw ConfigurationError("spline transfer: needs at least 3 structural points, got " + std::to_string(n));

  // Centred, scaled coordinates and their principal axes (conditioning; plane of Plate).
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Vec3& p : points_) c += Eigen::Vector3d(p[0], p[1], p[2]) / n;
  Eigen::MatrixXd X(n, 3);
  for (int i = 0; i < n; ++i) X.row(i) = Eigen::Vector3d(points_[i][0], points_[i][1], points_[i][2]) - c;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeThinV);
  const Eigen::Vector3d sv = svd.singularValues();
  const Eigen::Matrix3d V = svd.matrixV();  // columns: principal axes, largest spread first
  if (sv(1) <= opt.planar_tolerance * sv(0))
    throw ConfigurationError(
        "spline transfer: the structural points lie on a line (beam model); use SplineTransfer::beam with a "
        "satellite offset about the section size");
  kernel_ = opt.kernel;
  if (kernel_ == SplineKernel::Auto)
    kernel_ = sv(2) <= opt.planar_tolerance * sv(0) ? SplineKernel::Plate : SplineKernel::Volume;
  const bool plate = kernel_ == SplineKernel::Plate;
  if (!plate && sv(2) <= 1e-12 * sv(0))
    throw ConfigurationError(
        "spline transfer: the structural points are coplanar: the Volume kernel's linear "
        "polynomial is undetermined; use the Plate kernel");
  const double L = sv(0) / std::sqrt(static_cast<double>(n));  // RMS spread along the main axis
  const int dims = plate ? 2 : 3;
  // Kernel coordinates: principal-axis coordinates over L (Plate drops the normal one).
  auto coords = [&](const Vec3& p) {
    const Eigen::Vector3d q = V.transpose() * (Eigen::Vector3d(p[0], p[1], p[2]) - c) / L;
    return plate ? Eigen::Vector3d(q(0), q(1), 0.0) : q;
  };
  auto phi = [&](double r) { return plate ? (r > 0 ? r * r * std::log(r) : 0.0) : r; };
  std::vector<Eigen::Vector3d> s(n);
  for (int i = 0; i < n; ++i) s[i] = coords(points_[i]);

  // Spline system [Phi P; P^T 0] [coefficients; polynomial] = [u; 0].
  const int m = dims + 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + m, n + m);
  double min_gap = 1e300;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double r = (s[i] - s[j]).norm();
      A(i, j) = phi(r);
      if (j != i) min_gap = std::min(min_gap, r);
    }
    A(i, n) = A(n, i) = 1;
    for (int d = 0; d < dims; ++d) A(i, n + 1 + d) = A(n + 1 + d, i) = s[i](d);
  }
  if (min_gap <= 1e-12)
    throw ConfigurationError("spline transfer: two structural points coincide (in the spline's coordinates)");
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);

  // H = [Phi_ws P_w] A^-1 [I; 0]; A is symmetric, so its rows come from one solve with B^T.
  Eigen::MatrixXd Bt(n + m, nw);
  for (int k = 0; k < nw; ++k) {
    const Eigen::Vector3d w = coords(wall[k]);
    for (int j = 0; j < n; ++j) Bt(j, k) = phi((w - s[j]).norm());
    Bt(n, k) = 1;
    for (int d = 0; d < dims; ++d) Bt(n + 1 + d, k) = w(d);
  }
  H_ = lu.solve(Bt).topRows(n).transpose();

  // Coverage: distance of each wall point to the nearest interpolation point (in the plane
  // for Plate), against the bound. The default bound scales with the node spacing: twice the
  // largest distance of a point to its dims-th nearest neighbour (so that a layer of points
  // across a thin body, or satellites, do not shrink it).
  double spacing = 0;
  std::vector<double> dist(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) dist[j] = (s[i] - s[j]).norm();
    std::nth_element(dist.begin(), dist.begin() + dims, dist.end());  // dist[0] = 0 is the point itself
    spacing = std::max(spacing, dist[dims]);
  }
  coverage_ = SplineCoverage{};
  coverage_.bound = opt.max_distance > 0 ? opt.max_distance : 2 * spacing * L;
  for (int k = 0; k < nw; ++k) {
    const Eigen::Vector3d w = coords(wall[k]);
    double nearest = 1e300;
    for (int j = 0; j < n; ++j) nearest = std::min(nearest, (w - s[j]).norm());
    nearest *= L;
    if (nearest > coverage_.max_distance) {
      coverage_.max_distance = nearest;
      coverage_.worst_point = k;
    }
    if (nearest > coverage_.bound) ++coverage_.uncovered_points;
  }
  if (coverage_.uncovered_points > 0 && !opt.allow_extrapolation) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  " is %.4g m from the nearest structural point (bound %.4g m); %d wall point(s) beyond",
                  coverage_.max_distance, coverage_.bound, coverage_.uncovered_points);
    throw ConfigurationError("spline transfer: the structural nodes do not cover the wall: wall point " +
                             std::to_string(coverage_.worst_point) + " at " + pointText(wall[coverage_.worst_point]) +
                             buf + " (add structural nodes there, or raise SplineOptions::max_distance)");
  }
}

std::vector<Vec3> SplineTransfer::toWall(const std::vector<double>& field) const {
  const int dof = dofsPerNode();
  if (static_cast<int>(field.size()) != dof * n_nodes_)
    throw ConfigurationError("spline transfer: structural field has " + std::to_string(field.size()) +
                             " values, expected " + std::to_string(dof) + " per node for " + std::to_string(n_nodes_) +
                             " nodes");
  const int n = static_cast<int>(points_.size());
  Eigen::MatrixXd u(n, 3);
  for (int p = 0; p < n; ++p) {
    const int i = beam_ ? sat_node_[p] : p;
    const double* f = &field[dof * i];
    Vec3 v{f[0], f[1], f[2]};
    if (beam_) {
      const Vec3 txr = cross(Vec3{f[3], f[4], f[5]}, sat_offset_[p]);
      for (int q = 0; q < 3; ++q) v[q] += txr[q];
    }
    u.row(p) = Eigen::RowVector3d(v[0], v[1], v[2]);
  }
  const Eigen::MatrixXd w = identity_ ? u : Eigen::MatrixXd(H_ * u);
  std::vector<Vec3> out(w.rows());
  for (Eigen::Index k = 0; k < w.rows(); ++k) out[k] = {w(k, 0), w(k, 1), w(k, 2)};
  return out;
}

std::vector<double> SplineTransfer::toStructure(const std::vector<Vec3>& wall_force) const {
  if (static_cast<int>(wall_force.size()) != n_wall_)
    throw ConfigurationError("spline transfer: " + std::to_string(wall_force.size()) + " wall forces for " +
                             std::to_string(n_wall_) + " wall points");
  Eigen::MatrixXd f(n_wall_, 3);
  for (int k = 0; k < n_wall_; ++k) f.row(k) = Eigen::RowVector3d(wall_force[k][0], wall_force[k][1], wall_force[k][2]);
  // Force at each interpolation point.
  const Eigen::MatrixXd fp = identity_ ? f : Eigen::MatrixXd(H_.transpose() * f);
  const int dof = dofsPerNode();
  std::vector<double> out(dof * n_nodes_, 0.0);
  for (Eigen::Index p = 0; p < fp.rows(); ++p) {
    const int i = beam_ ? sat_node_[p] : static_cast<int>(p);
    const Vec3 fv{fp(p, 0), fp(p, 1), fp(p, 2)};
    for (int q = 0; q < 3; ++q) out[dof * i + q] += fv[q];
    if (beam_) {
      // Transpose of theta x r: the moment r x f about the node.
      const Vec3 m = cross(sat_offset_[p], fv);
      for (int q = 0; q < 3; ++q) out[dof * i + 3 + q] += m[q];
    }
  }
  return out;
}

double generalizedForce(const std::vector<Vec3>& f, const std::vector<Vec3>& w) {
  if (f.size() != w.size())
    throw ConfigurationError("generalized force: " + std::to_string(f.size()) + " wall forces for a wall shape of " +
                             std::to_string(w.size()) + " points");
  double q = 0;
  for (std::size_t k = 0; k < f.size(); ++k) q += f[k][0] * w[k][0] + f[k][1] * w[k][1] + f[k][2] * w[k][2];
  return q;
}

}  // namespace flexflight::aero
