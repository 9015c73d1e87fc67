// Solver set-up, spatial residual (gradients, limiter, edge fluxes, boundary fluxes).
#include "flexflight/aero/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace flexflight::aero {

BoundaryKind boundaryKindFromName(const std::string& n) {
  if (n == "farfield") return BoundaryKind::FarField;
  if (n == "wall" || n == "slip_wall") return BoundaryKind::SlipWall;
  if (n == "symmetry") return BoundaryKind::Symmetry;
  if (n == "supersonic_inflow") return BoundaryKind::SupersonicInflow;
  if (n == "supersonic_outflow") return BoundaryKind::SupersonicOutflow;
  throw std::invalid_argument("boundary kind '" + n +
                              "' is unknown; use farfield, wall, symmetry, supersonic_inflow or supersonic_outflow");
}

FreeStream FreeStream::fromMach(double Mach, double alpha, double beta, double p, double T,
                                double gamma, double R_gas) {
  FreeStream f;
  f.p = p;
  f.rho = p / (R_gas * T);
  const double V = Mach * std::sqrt(gamma * p / f.rho);
  f.V = {V * std::cos(alpha) * std::cos(beta), V * std::sin(beta), V * std::sin(alpha) * std::cos(beta)};
  return f;
}

Solver::Solver(Mesh mesh, const SolverOptions& opt, const FreeStream& inf)
    : mesh_(std::move(mesh)), opt_(opt), inf_(inf) {
  if (!(inf.rho > 0) || !(inf.p > 0))
    throw std::invalid_argument("free stream: density and pressure must be positive (rho=" +
                                std::to_string(inf.rho) + ", p=" + std::to_string(inf.p) + ")");
  if (opt.order != 1 && opt.order != 2)
    throw std::invalid_argument("solver order must be 1 or 2, not " + std::to_string(opt.order));
  if (opt.threads < 1) throw std::invalid_argument("threads must be >= 1");
  DualOptions dopt;
  dopt.edge_group_size = opt.edge_group_size;
  dopt.sweep = opt.sweep;
  dual_ = buildDualMesh(mesh_, dopt);
  fpar_.gamma = opt.gamma;
  fpar_.entropy_fix = opt.entropy_fix;
  fpar_.M_cutoff = opt.ausm_mach_cutoff;
  const double c_inf = std::sqrt(opt.gamma * inf.p / inf.rho);
  fpar_.M_inf = std::sqrt(inf.V[0] * inf.V[0] + inf.V[1] * inf.V[1] + inf.V[2] * inf.V[2]) / c_inf;
  W_inf_[0] = inf.rho;
  W_inf_[1] = inf.V[0];
  W_inf_[2] = inf.V[1];
  W_inf_[3] = inf.V[2];
  W_inf_[4] = inf.p;
  marker_kind_.assign(mesh_.marker_names.size(), BoundaryKind::FarField);
  marker_set_.assign(mesh_.marker_names.size(), 0);
  const std::size_t n = dual_.n_nodes;
  U_.assign(5 * n, 0.0);
  R_.assign(5 * n, 0.0);
  dU_.assign(5 * n, 0.0);
  W_.assign(5 * n, 0.0);
  grad_.assign(15 * n, 0.0);
  phi_.assign(5 * n, 1.0);
  Wmin_.assign(5 * n, 0.0);
  Wmax_.assign(5 * n, 0.0);
  lam_edge_.assign(dual_.n_edges, 0.0);
  lam_node_.assign(n, 0.0);
  updateGeometry();
  initializeFreeStream();
}

void Solver::setBoundary(const std::string& marker, BoundaryKind kind) {
  const int m = mesh_.marker(marker);
  marker_kind_[m] = kind;
  marker_set_[m] = 1;
}

void Solver::initializeFreeStream() {
  initialize([this](const Vec3&, double* W) {
    for (int k = 0; k < 5; ++k) W[k] = W_inf_[k];
  });
}

void Solver::initialize(const std::function<void(const Vec3& x, double* W)>& f) {
  const double g = opt_.gamma;
  for (int i = 0; i < dual_.n_nodes; ++i) {
    double W[5];
    f({dual_.xyz[3 * i], dual_.xyz[3 * i + 1], dual_.xyz[3 * i + 2]}, W);
    double* U = &U_[5 * i];
    U[0] = W[0];
    U[1] = W[0] * W[1];
    U[2] = W[0] * W[2];
    U[3] = W[0] * W[3];
    U[4] = W[4] / (g - 1) + 0.5 * W[0] * (W[1] * W[1] + W[2] * W[2] + W[3] * W[3]);
  }
}

void Solver::setNodePositions(const std::vector<double>& x) {
  computeMetrics(mesh_, x, dual_);
  updateGeometry();
}

void Solver::updateGeometry() {
  // Least-squares matrices M = sum d d^T over the edges of each node, stored inverted.
  const int n = dual_.n_nodes;
  std::vector<double> M(6 * static_cast<std::size_t>(n), 0.0);
  for (int e = 0; e < dual_.n_edges; ++e) {
    const int i = dual_.edge_i[e], j = dual_.edge_j[e];
    const double* xi = &dual_.xyz[3 * i];
    const double* xj = &dual_.xyz[3 * j];
    const double d[3] = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
    const double m6[6] = {d[0] * d[0], d[0] * d[1], d[0] * d[2], d[1] * d[1], d[1] * d[2], d[2] * d[2]};
    for (int k = 0; k < 6; ++k) {
      M[6 * i + k] += m6[k];
      M[6 * j + k] += m6[k];
    }
  }
  lsq_inv_.assign(6 * static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    const double a = M[6 * i], b = M[6 * i + 1], c = M[6 * i + 2], d = M[6 * i + 3], e = M[6 * i + 4],
                 f = M[6 * i + 5];
    const double A = d * f - e * e, B = c * e - b * f, C = b * e - c * d;
    const double det = a * A + b * B + c * C;
    const double scale = (a + d + f) * (a + d + f) * (a + d + f);
    if (!(std::fabs(det) > 1e-14 * scale))
      throw MeshError(mesh_.source + ": node " + std::to_string(mesh_.node_tag[i]) +
                      " has coplanar neighbours; the least-squares gradient is singular");
    double* r = &lsq_inv_[6 * i];
    r[0] = A / det;
    r[1] = B / det;
    r[2] = C / det;
    r[3] = (a * f - c * c) / det;
    r[4] = (b * c - a * e) / det;
    r[5] = (a * d - b * b) / det;
  }
}

void Solver::primitive(int i, double* W) const {
  const double* U = &U_[5 * i];
  W[0] = U[0];
  W[1] = U[1] / U[0];
  W[2] = U[2] / U[0];
  W[3] = U[3] / U[0];
  W[4] = (opt_.gamma - 1) * (U[4] - 0.5 * (U[1] * W[1] + U[2] * W[2] + U[3] * W[3]));
}

double Solver::pressure(int i) const {
  double W[5];
  primitive(i, W);
  return W[4];
}

void Solver::computePrimitives(const double* U) {
  const int n = dual_.n_nodes;
  const double gm1 = opt_.gamma - 1;
#pragma omp parallel for schedule(static) num_threads(opt_.threads)
  for (int i = 0; i < n; ++i) {
    const double* u = U + 5 * i;
    double* W = &W_[5 * i];
    const double r = 1.0 / u[0];
    W[0] = u[0];
    W[1] = u[1] * r;
    W[2] = u[2] * r;
    W[3] = u[3] * r;
    W[4] = gm1 * (u[4] - 0.5 * (u[1] * W[1] + u[2] * W[2] + u[3] * W[3]));
  }
}

void Solver::computeGradients() {
  // Node loop over the adjacency: each node owns its sums (no write conflicts, no colours).
  const int n = dual_.n_nodes;
  const DualMesh& d = dual_;
#pragma omp parallel for schedule(static) num_threads(opt_.threads)
  for (int i = 0; i < n; ++i) {
    double r[15] = {};
    double* wmin = &Wmin_[5 * i];
    double* wmax = &Wmax_[5 * i];
    const double* Wi = &W_[5 * i];
    for (int k = 0; k < 5; ++k) wmin[k] = wmax[k] = Wi[k];
    const double xi = d.xyz[3 * i], yi = d.xyz[3 * i + 1], zi = d.xyz[3 * i + 2];
    for (int a = d.adj_ptr[i]; a < d.adj_ptr[i + 1]; ++a) {
      const int j = d.adj_node[a];
      const double dx = d.xyz[3 * j] - xi, dy = d.xyz[3 * j + 1] - yi, dz = d.xyz[3 * j + 2] - zi;
      const double* Wj = &W_[5 * j];
      for (int k = 0; k < 5; ++k) {
        const double dw = Wj[k] - Wi[k];
        r[3 * k] += dw * dx;
        r[3 * k + 1] += dw * dy;
        r[3 * k + 2] += dw * dz;
        wmin[k] = std::min(wmin[k], Wj[k]);
        wmax[k] = std::max(wmax[k], Wj[k]);
      }
    }
    const double* m = &lsq_inv_[6 * i];
    double* g = &grad_[15 * i];
    for (int k = 0; k < 5; ++k) {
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

void Solver::computeLimiter() {
  const int n = dual_.n_nodes;
  const DualMesh& d = dual_;
  const double c_inf = std::sqrt(opt_.gamma * inf_.p / inf_.rho);
  const double ref[5] = {inf_.rho, c_inf, c_inf, c_inf, inf_.p};
  const double K3 = opt_.venkat_K * opt_.venkat_K * opt_.venkat_K / std::pow(opt_.ref_length, 3);
#pragma omp parallel for schedule(static) num_threads(opt_.threads)
  for (int i = 0; i < n; ++i) {
    double phi[5] = {1, 1, 1, 1, 1};
    const double eps = K3 * d.volume[i];
    const double xi = d.xyz[3 * i], yi = d.xyz[3 * i + 1], zi = d.xyz[3 * i + 2];
    const double* g = &grad_[15 * i];
    for (int a = d.adj_ptr[i]; a < d.adj_ptr[i + 1]; ++a) {
      const int j = d.adj_node[a];
      const double hx = 0.5 * (d.xyz[3 * j] - xi), hy = 0.5 * (d.xyz[3 * j + 1] - yi),
                   hz = 0.5 * (d.xyz[3 * j + 2] - zi);
      for (int k = 0; k < 5; ++k) {
        const double di = g[3 * k] * hx + g[3 * k + 1] * hy + g[3 * k + 2] * hz;
        const double wi = W_[5 * i + k];
        phi[k] = std::min(phi[k], venkat(di, Wmax_[5 * i + k] - wi, Wmin_[5 * i + k] - wi, eps * ref[k] * ref[k]));
      }
    }
    for (int k = 0; k < 5; ++k) phi_[5 * i + k] = phi[k];
  }
}

void Solver::boundaryFlux(int b, const double* Wi, double* F, double& lambda) const {
  const DualMesh& d = dual_;
  const double* S = &d.bv_S[3 * b];
  const double vg = d.bv_vg_n[b];
  const double g = opt_.gamma;
  const double A = std::sqrt(S[0] * S[0] + S[1] * S[1] + S[2] * S[2]);
  const double ci = std::sqrt(g * Wi[4] / Wi[0]);
  const double Vni = Wi[1] * S[0] + Wi[2] * S[1] + Wi[3] * S[2];
  lambda = std::fabs(Vni - vg) + ci * A;
  switch (marker_kind_[d.bv_marker[b]]) {
    case BoundaryKind::SlipWall:
    case BoundaryKind::Symmetry:
      // No flow through the (moving) wall: only the pressure acts, and does work v_g.S p.
      F[0] = 0;
      F[1] = Wi[4] * S[0];
      F[2] = Wi[4] * S[1];
      F[3] = Wi[4] * S[2];
      F[4] = Wi[4] * vg;
      return;
    case BoundaryKind::SupersonicInflow:
      physicalFlux(W_inf_, S, vg, g, F);
      return;
    case BoundaryKind::SupersonicOutflow:
      physicalFlux(Wi, S, vg, g, F);
      return;
    case BoundaryKind::FarField: {
      // Riemann invariants normal to the boundary (relative to the grid).
      const double nx = S[0] / A, ny = S[1] / A, nz = S[2] / A, vgu = vg / A;
      const double qi = Vni / A - vgu;
      const double qo = W_inf_[1] * nx + W_inf_[2] * ny + W_inf_[3] * nz - vgu;
      const double co = std::sqrt(g * W_inf_[4] / W_inf_[0]);
      double Wb[5];
      if (qo <= -co) {  // supersonic inflow
        physicalFlux(W_inf_, S, vg, g, F);
        return;
      }
      if (qi >= ci) {  // supersonic outflow
        physicalFlux(Wi, S, vg, g, F);
        return;
      }
      const double Rp = qi + 2 * ci / (g - 1), Rm = qo - 2 * co / (g - 1);
      const double qb = 0.5 * (Rp + Rm), cb = 0.25 * (g - 1) * (Rp - Rm);
      const double* Wu = qb < 0 ? W_inf_ : Wi;  // entropy and tangential velocity upwind
      const double qu = qb < 0 ? qo : qi;
      const double s = Wu[4] / std::pow(Wu[0], g);
      Wb[0] = std::pow(cb * cb / (g * s), 1.0 / (g - 1));
      Wb[1] = Wu[1] + (qb - qu) * nx;
      Wb[2] = Wu[2] + (qb - qu) * ny;
      Wb[3] = Wu[3] + (qb - qu) * nz;
      Wb[4] = Wb[0] * cb * cb / g;
      physicalFlux(Wb, S, vg, g, F);
      return;
    }
  }
}

void Solver::edgeFlux(int e, bool second, bool limited, double* F) {
  const DualMesh& d = dual_;
  const int i = d.edge_i[e], j = d.edge_j[e];
  const double* S = &d.S[3 * e];
  const double* Wi = &W_[5 * i];
  const double* Wj = &W_[5 * j];
  double WL[5], WR[5];
  for (int k = 0; k < 5; ++k) {
    WL[k] = Wi[k];
    WR[k] = Wj[k];
  }
  if (second) {
    const double hx = 0.5 * (d.xyz[3 * j] - d.xyz[3 * i]), hy = 0.5 * (d.xyz[3 * j + 1] - d.xyz[3 * i + 1]),
                 hz = 0.5 * (d.xyz[3 * j + 2] - d.xyz[3 * i + 2]);
    double L[5], Rr[5];
    for (int k = 0; k < 5; ++k) {
      const double* gi = &grad_[15 * i + 3 * k];
      const double* gj = &grad_[15 * j + 3 * k];
      const double pi = limited ? phi_[5 * i + k] : 1.0, pj = limited ? phi_[5 * j + k] : 1.0;
      L[k] = Wi[k] + pi * (gi[0] * hx + gi[1] * hy + gi[2] * hz);
      Rr[k] = Wj[k] - pj * (gj[0] * hx + gj[1] * hy + gj[2] * hz);
    }
    if (L[0] > 0 && L[4] > 0 && Rr[0] > 0 && Rr[4] > 0)  // else first order on this edge
      for (int k = 0; k < 5; ++k) {
        WL[k] = L[k];
        WR[k] = Rr[k];
      }
  }
  numericalFlux(opt_.flux, WL, WR, S, d.vg_n[e], fpar_, F);
  // Spectral radius of the flux Jacobian at the edge-averaged state (LU-SGS, time step).
  const double A = std::sqrt(S[0] * S[0] + S[1] * S[1] + S[2] * S[2]);
  const double un = 0.5 * ((Wi[1] + Wj[1]) * S[0] + (Wi[2] + Wj[2]) * S[1] + (Wi[3] + Wj[3]) * S[2]);
  const double cm = std::sqrt(opt_.gamma * (Wi[4] + Wj[4]) / (Wi[0] + Wj[0]));
  lam_edge_[e] = std::fabs(un - d.vg_n[e]) + cm * A;
}

void Solver::computeResidual(const double* U, double* R) {
  for (std::size_t m = 0; m < marker_set_.size(); ++m)
    if (!marker_set_[m])
      throw std::logic_error("boundary marker '" + mesh_.marker_names[m] +
                             "' has no boundary condition; call setBoundary() for it");
  computePrimitives(U);
  const bool second = opt_.order == 2;
  if (second) {
    computeGradients();
    if (opt_.limiter) computeLimiter();
  }
  const bool limited = second && opt_.limiter;
  const int n = dual_.n_nodes;
  const DualMesh& d = dual_;
  const int nt = opt_.threads;
  const bool gather = opt_.edge_loop == EdgeLoop::Gather;
  if (gather && flux_edge_.size() != 5 * static_cast<std::size_t>(d.n_edges)) flux_edge_.assign(5 * d.n_edges, 0.0);
#pragma omp parallel num_threads(nt)
  {
    if (gather) {
      // Fluxes per edge, then each node gathers its edges in adjacency order.
#pragma omp for schedule(static)
      for (int e = 0; e < d.n_edges; ++e) edgeFlux(e, second, limited, &flux_edge_[5 * e]);
#pragma omp for schedule(static)
      for (int i = 0; i < n; ++i) {
        double r[5] = {0, 0, 0, 0, 0}, lam = 0;
        for (int a = d.adj_ptr[i]; a < d.adj_ptr[i + 1]; ++a) {
          const int e = d.adj_edge[a];
          const double* F = &flux_edge_[5 * e];
          const double sgn = d.edge_i[e] == i ? 1.0 : -1.0;
          for (int k = 0; k < 5; ++k) r[k] += sgn * F[k];
          lam += lam_edge_[e];
        }
        for (int k = 0; k < 5; ++k) R[5 * i + k] = r[k];
        lam_node_[i] = lam;
      }
    } else {
      // Coloured edge groups: a node is written by one group per colour, in a fixed order.
#pragma omp for schedule(static)
      for (int i = 0; i < n; ++i) {
        for (int k = 0; k < 5; ++k) R[5 * i + k] = 0;
        lam_node_[i] = 0;
      }
      for (int c = 0; c < d.nColours(); ++c) {
#pragma omp for schedule(static)
        for (int gr = d.colour_ptr[c]; gr < d.colour_ptr[c + 1]; ++gr)
          for (int e = d.group_ptr[gr]; e < d.group_ptr[gr + 1]; ++e) {
            double F[5];
            edgeFlux(e, second, limited, F);
            const int i = d.edge_i[e], j = d.edge_j[e];
            for (int k = 0; k < 5; ++k) {
              R[5 * i + k] += F[k];
              R[5 * j + k] -= F[k];
            }
            lam_node_[i] += lam_edge_[e];
            lam_node_[j] += lam_edge_[e];
          }
      }
    }
    const int n_groups = static_cast<int>(d.bv_group_ptr.size()) - 1;
#pragma omp for schedule(static)
    for (int gr = 0; gr < n_groups; ++gr)
      for (int b = d.bv_group_ptr[gr]; b < d.bv_group_ptr[gr + 1]; ++b) {
        const int i = d.bv_node[b];
        double F[5], lam;
        boundaryFlux(b, &W_[5 * i], F, lam);
        for (int k = 0; k < 5; ++k) R[5 * i + k] += F[k];
        lam_node_[i] += lam;
      }
  }
}

const std::vector<double>& Solver::residual() {
  computeResidual(U_.data(), R_.data());
  return R_;
}

ResidualNorms Solver::residualNorms(const std::vector<double>& R) const {
  double s[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < dual_.n_nodes; ++i) {
    const double v = 1.0 / dual_.volume[i];
    for (int k = 0; k < 5; ++k) {
      const double r = R[5 * i + k] * v;
      s[k] += r * r;
    }
  }
  const double c_inf = std::sqrt(opt_.gamma * inf_.p / inf_.rho);
  const double ref[5] = {inf_.rho, inf_.rho * c_inf, inf_.rho * c_inf, inf_.rho * c_inf, inf_.rho * c_inf * c_inf};
  ResidualNorms out;
  bool finite = true;
  for (int k = 0; k < 5; ++k) {
    out.rms[k] = std::sqrt(s[k] / dual_.n_nodes);
    finite = finite && std::isfinite(out.rms[k]);
    out.max = std::max(out.max, out.rms[k] / ref[k]);
  }
  // std::max drops a NaN; a non-finite residual must never look converged.
  if (!finite) out.max = std::numeric_limits<double>::quiet_NaN();
  return out;
}

std::string Solver::nonFiniteResidual(const std::vector<double>& R) const {
  for (int i = 0; i < dual_.n_nodes; ++i)
    for (int k = 0; k < 5; ++k)
      if (!std::isfinite(R[5 * i + k])) {
        double W[5];
        primitive(i, W);
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "residual of equation %d is not finite at node %ld (x = %g, %g, %g; rho = %g, "
                      "V = %g, %g, %g, p = %g)",
                      k, static_cast<long>(mesh_.node_tag[i]), dual_.xyz[3 * i], dual_.xyz[3 * i + 1],
                      dual_.xyz[3 * i + 2], W[0], W[1], W[2], W[3], W[4]);
        return buf;
      }
  return "residual is not finite";
}

}  // namespace flexflight::aero
