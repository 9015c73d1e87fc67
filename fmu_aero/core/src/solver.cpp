// Solver set-up and the spatial residual: primitives, reconstruction, edge terms, boundary
// conditions (the drivers are in time_integration.cpp, the linear solver in lusgs.cpp).
#include "flexflight/aero/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "flexflight/aero/jacobian.hpp"
#include "flexflight/errors.hpp"

namespace flexflight::aero {

FreeStream FreeStream::fromMach(double Mach, double alpha, double beta, double p, double T, double gamma,
                                double R_gas) {
  FreeStream f;
  f.p = p;
  f.rho = p / (R_gas * T);
  const double V = Mach * IdealGas{gamma}.soundSpeed(f.rho, p);
  f.V = {V * std::cos(alpha) * std::cos(beta), V * std::sin(beta), V * std::sin(alpha) * std::cos(beta)};
  return f;
}

const char* wallPressureName(WallPressure w) {
  return w == WallPressure::Nodal ? "nodal" : "reconstructed";
}

WallPressure wallPressureFromName(const std::string& name) {
  for (WallPressure w : {WallPressure::Nodal, WallPressure::Reconstructed})
    if (name == wallPressureName(w)) return w;
  throw ConfigurationError("wall pressure '" + name + "' is unknown; use nodal or reconstructed");
}

namespace {
void checkOptions(const SolverOptions& opt) {
  if (opt.order != 1 && opt.order != 2)
    throw ConfigurationError("solver order must be 1 or 2, not " + std::to_string(opt.order));
  if (opt.threads < 1) throw ConfigurationError("threads must be >= 1, not " + std::to_string(opt.threads));
  if (!(opt.gamma > 1)) throw ConfigurationError("gamma must be > 1, not " + std::to_string(opt.gamma));
  if (!(opt.cfl > 0) || !(opt.cfl_max > 0) || !(opt.cfl_inner > 0))
    throw ConfigurationError("cfl, cfl_max and cfl_inner must be positive");
  if (opt.linear_solver == LinearSolverKind::BlockImplicit) {
    if (!(opt.krylov_tolerance > 0 && opt.krylov_tolerance < 1))
      throw ConfigurationError("krylov_tolerance must be in (0, 1), not " + std::to_string(opt.krylov_tolerance));
    if (opt.krylov_max_iter < 1 || opt.krylov_restart < 1)
      throw ConfigurationError("krylov_max_iter and krylov_restart must be >= 1");
    if (!(opt.cfl_cut > 0 && opt.cfl_cut < 1))
      throw ConfigurationError("cfl_cut must be in (0, 1), not " + std::to_string(opt.cfl_cut));
    if (!(opt.cfl_min > 0) || !(opt.cfl_inner_max >= opt.cfl_inner))
      throw ConfigurationError("cfl_min must be positive and cfl_inner_max >= cfl_inner");
  }
}

DualOptions dualOptions(const SolverOptions& opt) {
  checkOptions(opt);
  DualOptions d;
  d.edge_group_size = opt.edge_group_size;
  d.sweep = opt.sweep;
  return d;
}
}  // namespace

Solver::Solver(Mesh mesh, const SolverOptions& opt, const FreeStream& inf)
    : geom_(std::move(mesh), dualOptions(opt)), opt_(opt) {
  gas_.gamma = opt.gamma;
  setFreeStream(inf);
  bc_.resize(geom_.mesh().marker_names.size());
  const int n = geom_.nNodes();
  part_ = Partition::serial(n);
  comm_ = std::make_shared<SerialCommunicator>();
  const std::size_t m = static_cast<std::size_t>(kNVar) * n;
  U_.assign(m, 0.0);
  R_.assign(m, 0.0);
  dU_.assign(m, 0.0);
  W_.assign(m, 0.0);
  lam_edge_.assign(geom_.dual().n_edges, 0.0);
  lam_node_.assign(n, 0.0);
  applyOptions();
  initializeFreeStream();
}

void Solver::setOptions(const SolverOptions& opt) {
  checkOptions(opt);
  if (opt.edge_group_size != opt_.edge_group_size || opt.sweep != opt_.sweep)
    throw ConfigurationError("edge_group_size and sweep order the mesh at construction; they cannot change");
  if (opt.gamma != opt_.gamma) throw ConfigurationError("gamma cannot change after construction");
  opt_ = opt;
  applyOptions();
  setFreeStream(inf_);  // AUSM+-up and the limiter read the free stream with the options
}

void Solver::applyOptions() {
  ReconstructionOptions ro;
  ro.order = opt_.order;
  ro.limiter = opt_.limiter;
  ro.venkat_K = opt_.venkat_K;
  ro.ref_length = opt_.ref_length;
  rec_.configure(ro, geom_.nNodes());
  edge_terms_.clear();
  edge_terms_.push_back(std::make_unique<ConvectiveTerm>(opt_.flux));
  if (opt_.linear_solver == LinearSolverKind::BlockImplicit) {
    KrylovOptions ko;
    ko.tolerance = opt_.krylov_tolerance;
    ko.max_iterations = opt_.krylov_max_iter;
    ko.restart = opt_.krylov_restart;
    linear_ = std::make_unique<BlockImplicit>(ko);
  } else {
    linear_ = std::make_unique<LuSgs>(opt_.omega, opt_.sweep_parallel, opt_.sweep_blocks);
  }
  fpar_.entropy_fix = opt_.entropy_fix;
  fpar_.M_cutoff = opt_.ausm_mach_cutoff;
}

void Solver::setFreeStream(const FreeStream& inf) {
  if (!(inf.rho > 0) || !(inf.p > 0))
    throw ConfigurationError("free stream: density and pressure must be positive (rho=" + std::to_string(inf.rho) +
                             ", p=" + std::to_string(inf.p) + ")");
  inf_ = inf;
  fpar_.gas = gas_;
  const double c_inf = gas_.soundSpeed(inf.rho, inf.p);
  fpar_.M_inf = std::sqrt(inf.V[0] * inf.V[0] + inf.V[1] * inf.V[1] + inf.V[2] * inf.V[2]) / c_inf;
  W_inf_[0] = inf.rho;
  W_inf_[1] = inf.V[0];
  W_inf_[2] = inf.V[1];
  W_inf_[3] = inf.V[2];
  W_inf_[4] = inf.p;
  const double ref[kNVar] = {inf.rho, c_inf, c_inf, c_inf, inf.p};
  for (int k = 0; k < kNVar; ++k) W_ref_[k] = ref[k];
}

ImplicitSystem Solver::implicitSystem(double cfl, double c_volume) const {
  ImplicitSystem sys{geom_.dual(), gas_, U_.data(), lam_edge_.data(), lam_node_.data(), cfl, c_volume, opt_.threads};
  sys.W = W_.data();
  sys.flux = &fpar_;
  sys.bc = bc_view_.data();
  sys.W_inf = W_inf_;
  sys.part = &part_;
  sys.comm = comm_.get();
  return sys;
}

void Solver::assembleJacobian(double c_volume, BlockMatrix& A) const {
  const DualMesh& d = geom_.dual();
  std::vector<double> W(U_.size());
  for (int i = 0; i < d.n_nodes; ++i) primitive(i, &W[kNVar * i]);
  const std::vector<double> lam_node(d.n_nodes, 0.0);  // no pseudo-time term on the diagonal
  ImplicitSystem sys = implicitSystem(1.0, c_volume);
  sys.W = W.data();
  sys.lam_node = lam_node.data();
  std::vector<int> pos_ij, pos_ji;
  edgeBlockPositions(d, A.pattern(), pos_ij, pos_ji);
  flexflight::aero::assembleJacobian(sys, pos_ij, pos_ji, A);
}

void Solver::setBoundary(const std::string& marker, BoundaryKind kind) {
  setBoundary(marker, makeBoundaryCondition(kind));
}

void Solver::setBoundary(const std::string& marker, std::unique_ptr<BoundaryCondition> bc) {
  if (!bc) throw ConfigurationError("setBoundary: no boundary condition given for marker '" + marker + "'");
  bc_[geom_.mesh().marker(marker)] = std::move(bc);
  bc_view_.resize(bc_.size());
  for (std::size_t m = 0; m < bc_.size(); ++m) bc_view_[m] = bc_[m].get();
  any_strong_ = false;
  for (const auto& b : bc_) any_strong_ = any_strong_ || (b && b->hasStrongRows());
}

void Solver::setPartition(Partition part, std::shared_ptr<const Communicator> comm) {
  const int n = geom_.nNodes();
  if (part.n_nodes != n || part.n_owned < 0 || part.n_owned > n ||
      (!part.local_to_global.empty() && static_cast<int>(part.local_to_global.size()) != n))
    throw ConfigurationError(
        "setPartition: " + std::to_string(part.n_owned) + " owned of " + std::to_string(part.n_nodes) + " nodes with " +
        std::to_string(part.local_to_global.size()) + " global numbers, for a solver of " + std::to_string(n) +
        " nodes (need n_nodes = " + std::to_string(n) + ", 0 <= n_owned <= n_nodes, one global number per node)");
  if (!comm) throw ConfigurationError("setPartition: no communicator given");
  part_ = std::move(part);
  comm_ = std::move(comm);
}

void Solver::initializeFreeStream() {
  initialize([this](const Vec3&, double* W) {
    for (int k = 0; k < kNVar; ++k) W[k] = W_inf_[k];
  });
}

void Solver::initialize(const std::function<void(const Vec3& x, double* W)>& f) {
  const std::vector<double>& x = geom_.x();
  for (int i = 0; i < geom_.nNodes(); ++i) {
    double W[kNVar];
    f({x[3 * i], x[3 * i + 1], x[3 * i + 2]}, W);
    gas_.conservative(W, &U_[kNVar * i]);
  }
}

void Solver::setState(const std::vector<double>& U) {
  if (U.size() != U_.size())
    throw ConfigurationError("setState: " + std::to_string(U.size()) + " values for " + std::to_string(geom_.nNodes()) +
                             " nodes (need " + std::to_string(kNVar) + " per node)");
  U_ = U;
}

void Solver::setNodePositions(const std::vector<double>& x) {
  if (x.size() != geom_.x().size())
    throw ConfigurationError("setNodePositions: " + std::to_string(x.size()) + " coordinates for " +
                             std::to_string(geom_.nNodes()) + " nodes (need 3 per node)");
  geom_.setPositions(x);
}

void Solver::setNextPositions(const std::vector<double>& x) {
  geom_.setNextPositions(x);
}

void Solver::setNextRigidTransform(const RigidTransform& T) {
  geom_.setNextRigidTransform(T);
}

void Solver::primitive(int i, double* W) const {
  gas_.primitive(&U_[kNVar * i], W);
}

double Solver::pressure(int i) const {
  return gas_.pressure(&U_[kNVar * i]);
}

std::string Solver::describeNode(int i) const {
  const std::vector<double>& x = geom_.x();
  return "node " + std::to_string(geom_.mesh().node_tag[i]) + " (gmsh tag) at (" + std::to_string(x[3 * i]) + ", " +
         std::to_string(x[3 * i + 1]) + ", " + std::to_string(x[3 * i + 2]) + ")";
}

void Solver::computePrimitives(const double* U) {
  const int n = geom_.nNodes();
#pragma omp parallel for schedule(static) num_threads(opt_.threads)
  for (int i = 0; i < n; ++i) gas_.primitive(U + kNVar * i, &W_[kNVar * i]);
}

void Solver::assembleEdges(double* R) {
  const DualMesh& d = geom_.dual();
  const int n = d.n_nodes;
  const EdgeContext ctx{d, W_.data(), rec_, fpar_};
  const int n_groups = static_cast<int>(d.group_ptr.size()) - 1;
  auto edgeTerms = [&](int e0, int e1, double* F, double* lam) {
    for (std::size_t t = 0; t < edge_terms_.size(); ++t) edge_terms_[t]->compute(ctx, e0, e1, F, lam, t > 0);
  };
  if (opt_.edge_loop == EdgeLoop::Gather) {
    if (flux_edge_.size() != kNVar * static_cast<std::size_t>(d.n_edges)) flux_edge_.assign(kNVar * d.n_edges, 0.0);
#pragma omp parallel num_threads(opt_.threads)
    {
      // Fluxes per edge (one edge group at a time), then each node gathers its edges in
      // adjacency order.
#pragma omp for schedule(static)
      for (int gr = 0; gr < n_groups; ++gr) {
        const int e0 = d.group_ptr[gr], e1 = d.group_ptr[gr + 1];
        edgeTerms(e0, e1, &flux_edge_[kNVar * e0], &lam_edge_[e0]);
      }
#pragma omp for schedule(static)
      for (int i = 0; i < n; ++i) {
        double r[kNVar] = {}, lam = 0;
        for (int a = d.adj_ptr[i]; a < d.adj_ptr[i + 1]; ++a) {
          const int e = d.adj_edge[a];
          const double* F = &flux_edge_[kNVar * e];
          const double sgn = d.edge_i[e] == i ? 1.0 : -1.0;
          for (int k = 0; k < kNVar; ++k) r[k] += sgn * F[k];
          lam += lam_edge_[e];
        }
        for (int k = 0; k < kNVar; ++k) R[kNVar * i + k] = r[k];
        lam_node_[i] = lam;
      }
    }
    return;
  }
  // Coloured edge groups: a node is written by one group per colour, in a fixed order.
#pragma omp parallel num_threads(opt_.threads)
  {
    std::vector<double> F(kNVar * static_cast<std::size_t>(std::max(1, opt_.edge_group_size)));
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < kNVar; ++k) R[kNVar * i + k] = 0;
      lam_node_[i] = 0;
    }
    for (int c = 0; c < d.nColours(); ++c) {
#pragma omp for schedule(static)
      for (int gr = d.colour_ptr[c]; gr < d.colour_ptr[c + 1]; ++gr) {
        const int e0 = d.group_ptr[gr], e1 = d.group_ptr[gr + 1];
        if (F.size() < kNVar * static_cast<std::size_t>(e1 - e0)) F.resize(kNVar * (e1 - e0));
        edgeTerms(e0, e1, F.data(), &lam_edge_[e0]);
        for (int e = e0; e < e1; ++e) {
          const int i = d.edge_i[e], j = d.edge_j[e];
          const double* f = &F[kNVar * (e - e0)];
          for (int k = 0; k < kNVar; ++k) {
            R[kNVar * i + k] += f[k];
            R[kNVar * j + k] -= f[k];
          }
          lam_node_[i] += lam_edge_[e];
          lam_node_[j] += lam_edge_[e];
        }
      }
    }
  }
}

void Solver::addBoundaryFluxes(double* R) {
  const DualMesh& d = geom_.dual();
  const int n_groups = static_cast<int>(d.bv_group_ptr.size()) - 1;
  // Reconstructed wall pressure: the pressure-only conditions (slip wall, symmetry) apply the
  // share pressures, the same force Solver::loads integrates. Work through a moving face: the
  // share-area mean of the correction times v_g.S (exact for a flat vertex).
  const bool reconstruct = opt_.wall_pressure == WallPressure::Reconstructed && rec_.secondOrder();
  if (reconstruct) {
    wall_use_.assign(bc_.size(), 0);
    for (std::size_t m = 0; m < bc_.size(); ++m)
      wall_use_[m] = bc_[m]->kind() == BoundaryKind::SlipWall || bc_[m]->kind() == BoundaryKind::Symmetry;
    wallPressureCorrection(wall_use_, wall_dp_);
  }
#pragma omp parallel for schedule(static) num_threads(opt_.threads)
  for (int gr = 0; gr < n_groups; ++gr)
    for (int b = d.bv_group_ptr[gr]; b < d.bv_group_ptr[gr + 1]; ++b) {
      const int i = d.bv_node[b];
      const BoundaryCondition& bc = *bc_[d.bv_marker[b]];
      const BoundaryContext ctx{gas_, W_inf_, &d.xyz[3 * i]};
      double F[kNVar], lam;
      bc.weakFlux(&W_[kNVar * i], &d.bv_S[3 * b], d.bv_vg_n[b], ctx, F, lam);
      if (reconstruct && wall_use_[d.bv_marker[b]]) {
        const double* c = &wall_dp_[4 * static_cast<std::size_t>(b)];
        for (int r = 0; r < 3; ++r) F[1 + r] += c[r];
        F[4] += c[3] * d.bv_vg_n[b];
      }
      for (int k = 0; k < kNVar; ++k) R[kNVar * i + k] += F[k];
      lam_node_[i] += bc.implicitDiagonal(lam);
    }
  if (any_strong_)
    for (int b = 0; b < d.n_bvert; ++b) {
      const BoundaryCondition& bc = *bc_[d.bv_marker[b]];
      if (bc.hasStrongRows()) bc.strongRows(&W_[kNVar * d.bv_node[b]], &R[kNVar * d.bv_node[b]]);
    }
}

void Solver::computeResidual(const double* U, double* R) {
  for (std::size_t m = 0; m < bc_.size(); ++m)
    if (!bc_[m])
      throw ConfigurationError("boundary marker '" + geom_.mesh().marker_names[m] +
                               "' has no boundary condition; call setBoundary() for it");
  const DualMesh& d = geom_.dual();
  computePrimitives(U);
  comm_->exchangeHalo(part_, W_.data(), kNVar);
  if (rec_.secondOrder()) {
    rec_.computeGradients(d, geom_.lsqInverse(), W_.data(), opt_.threads);
    comm_->exchangeHalo(part_, rec_.gradientData(), 3 * kNVar);
    comm_->exchangeHalo(part_, rec_.boundsData(false), kNVar);
    comm_->exchangeHalo(part_, rec_.boundsData(true), kNVar);
    if (rec_.limited()) {
      rec_.computeLimiter(d, W_.data(), W_ref_, opt_.threads);
      comm_->exchangeHalo(part_, rec_.limiterData(), kNVar);
    }
  }
  assembleEdges(R);
  addBoundaryFluxes(R);
  if (!source_.empty()) {
    const int n = kNVar * part_.n_owned;
#pragma omp parallel for schedule(static) num_threads(opt_.threads)
    for (int a = 0; a < n; ++a) R[a] -= source_[a];
  }
  comm_->exchangeHalo(part_, R, kNVar);
}

void Solver::setSource(std::vector<double> q) {
  const std::size_t n = static_cast<std::size_t>(kNVar) * geom_.dual().n_nodes;
  if (!q.empty() && q.size() != n)
    throw ConfigurationError("setSource: " + std::to_string(q.size()) + " values for " +
                             std::to_string(geom_.dual().n_nodes) + " nodes (need " + std::to_string(kNVar) +
                             " per node, or none)");
  source_ = std::move(q);
}

const std::vector<double>& Solver::residual() {
  computeResidual(U_.data(), R_.data());
  return R_;
}

ResidualNorms Solver::residualNorms(const std::vector<double>& R) const {
  const std::vector<double>& V = geom_.volume();
  double s[kNVar] = {};
  for (int i = 0; i < part_.n_owned; ++i) {
    const double v = 1.0 / V[i];
    for (int k = 0; k < kNVar; ++k) {
      const double r = R[kNVar * i + k] * v;
      s[k] += r * r;
    }
  }
  comm_->sum(s, kNVar);
  const double n = comm_->sum(part_.n_owned);
  const double c_inf = gas_.soundSpeed(inf_.rho, inf_.p);
  const double ref[kNVar] = {inf_.rho, inf_.rho * c_inf, inf_.rho * c_inf, inf_.rho * c_inf, inf_.rho * c_inf * c_inf};
  ResidualNorms out;
  bool finite = true;
  for (int k = 0; k < kNVar; ++k) {
    out.rms[k] = std::sqrt(s[k] / n);
    finite = finite && std::isfinite(out.rms[k]);
    out.max = std::max(out.max, out.rms[k] / ref[k]);
  }
  // std::max drops a NaN; a non-finite residual must never look converged.
  if (!finite) out.max = std::numeric_limits<double>::quiet_NaN();
  return out;
}

std::string Solver::nonFiniteResidual(const std::vector<double>& R) const {
  const std::vector<double>& x = geom_.x();
  for (int i = 0; i < geom_.nNodes(); ++i)
    for (int k = 0; k < kNVar; ++k)
      if (!std::isfinite(R[kNVar * i + k])) {
        double W[kNVar];
        primitive(i, W);
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "residual of equation %d is not finite at node %ld (x = %g, %g, %g; rho = %g, "
                      "V = %g, %g, %g, p = %g)",
                      k, static_cast<long>(geom_.mesh().node_tag[i]), x[3 * i], x[3 * i + 1], x[3 * i + 2], W[0], W[1],
                      W[2], W[3], W[4]);
        return buf;
      }
  return "residual is not finite";
}

Partition Partition::serial(int n) {
  Partition p;
  p.n_owned = p.n_nodes = n;
  p.local_to_global.resize(n);
  for (int i = 0; i < n; ++i) p.local_to_global[i] = i;
  return p;
}

}  // namespace flexflight::aero
