// Matrix-free LU-SGS (Jameson-Yoon form with spectral-radius diagonal, Sharov-Nakahashi
// level ordering for parallel sweeps) and the steady / dual-time drivers.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flexflight/aero/solver.hpp"

namespace flexflight::aero {
namespace {

inline void fluxOfConservative(const double* U, const double* S, double vg, double g, double* F) {
  const double r = 1.0 / U[0];
  const double u = U[1] * r, v = U[2] * r, w = U[3] * r;
  const double p = (g - 1) * (U[4] - 0.5 * (U[1] * u + U[2] * v + U[3] * w));
  const double Vn = u * S[0] + v * S[1] + w * S[2];
  const double th = Vn - vg;
  F[0] = U[0] * th;
  F[1] = U[1] * th + p * S[0];
  F[2] = U[2] * th + p * S[1];
  F[3] = U[3] * th + p * S[2];
  F[4] = U[4] * th + p * Vn;
}

}  // namespace

void Solver::lusgs(double cfl, const double* R, double diag_extra) {
  const DualMesh& d = dual_;
  const int nl = d.nLevels();
  const double g = opt_.gamma;
  const double diag_lam = 1.0 / cfl + 0.5 * opt_.omega;
  double* dU = dU_.data();
  const double* U = U_.data();
  // Off-diagonal product 0.5 (dF_j . S_ij - lambda_ij dU_j) for the neighbours j of i on one side.
  // Neighbours outside [lo, hi) are skipped (lagged couplings of the block-parallel sweep).
  auto offDiagonal = [&](int i, bool lower, int lo, int hi, double* acc) {
    for (int k = 0; k < 5; ++k) acc[k] = 0;
    for (int a = d.adj_ptr[i]; a < d.adj_ptr[i + 1]; ++a) {
      const int j = d.adj_node[a];
      if ((j < i) != lower || j < lo || j >= hi) continue;
      const int e = d.adj_edge[a];
      const double sgn = d.edge_i[e] == i ? 1.0 : -1.0;
      const double S[3] = {sgn * d.S[3 * e], sgn * d.S[3 * e + 1], sgn * d.S[3 * e + 2]};
      const double vg = sgn * d.vg_n[e];
      const double* Uj = U + 5 * j;
      const double* dUj = dU + 5 * j;
      const double Up[5] = {Uj[0] + dUj[0], Uj[1] + dUj[1], Uj[2] + dUj[2], Uj[3] + dUj[3], Uj[4] + dUj[4]};
      double F1[5], F0[5];
      fluxOfConservative(Up, S, vg, g, F1);
      fluxOfConservative(Uj, S, vg, g, F0);
      const double lam = lam_edge_[e];
      for (int k = 0; k < 5; ++k) acc[k] += 0.5 * (F1[k] - F0[k] - lam * dUj[k]);
    }
  };
  const int n = d.n_nodes;
  if (opt_.sweep_parallel == SweepParallel::Blocks) {
    const int nb = std::max(1, std::min(opt_.sweep_blocks, n));
#pragma omp parallel for schedule(static) num_threads(opt_.threads)
    for (int b = 0; b < nb; ++b) {
      const int lo = static_cast<int>(static_cast<long long>(n) * b / nb);
      const int hi = static_cast<int>(static_cast<long long>(n) * (b + 1) / nb);
      double acc[5];
      for (int i = lo; i < hi; ++i) {
        offDiagonal(i, true, lo, hi, acc);
        const double D = diag_lam * lam_node_[i] + diag_extra * d.volume[i];
        for (int k = 0; k < 5; ++k) dU[5 * i + k] = (-R[5 * i + k] - acc[k]) / D;
      }
      for (int i = hi - 1; i >= lo; --i) {
        offDiagonal(i, false, lo, hi, acc);
        const double D = diag_lam * lam_node_[i] + diag_extra * d.volume[i];
        for (int k = 0; k < 5; ++k) dU[5 * i + k] -= acc[k] / D;
      }
    }
    return;
  }
#pragma omp parallel num_threads(opt_.threads)
  {
    for (int l = 0; l < nl; ++l) {
#pragma omp for schedule(static)
      for (int i = d.level_ptr[l]; i < d.level_ptr[l + 1]; ++i) {
        double acc[5];
        offDiagonal(i, true, 0, n, acc);
        const double D = diag_lam * lam_node_[i] + diag_extra * d.volume[i];
        for (int k = 0; k < 5; ++k) dU[5 * i + k] = (-R[5 * i + k] - acc[k]) / D;
      }
    }
    for (int l = nl - 1; l >= 0; --l) {
#pragma omp for schedule(static)
      for (int i = d.level_ptr[l]; i < d.level_ptr[l + 1]; ++i) {
        double acc[5];
        offDiagonal(i, false, 0, n, acc);
        const double D = diag_lam * lam_node_[i] + diag_extra * d.volume[i];
        for (int k = 0; k < 5; ++k) dU[5 * i + k] -= acc[k] / D;
      }
    }
  }
}

bool Solver::applyUpdate() {
  const int n = dual_.n_nodes;
  const double gm1 = opt_.gamma - 1;
  int bad = 0;
#pragma omp parallel for schedule(static) num_threads(opt_.threads) reduction(+ : bad)
  for (int i = 0; i < n; ++i) {
    double* U = &U_[5 * i];
    const double* d = &dU_[5 * i];
    const double r = U[0] + d[0];
    const double ru = U[1] + d[1], rv = U[2] + d[2], rw = U[3] + d[3], rE = U[4] + d[4];
    const double p = gm1 * (rE - 0.5 * (ru * ru + rv * rv + rw * rw) / r);
    if (!(r > 0) || !(p > 0)) ++bad;
  }
  if (bad) return false;
#pragma omp parallel for schedule(static) num_threads(opt_.threads)
  for (int i = 0; i < 5 * n; ++i) U_[i] += dU_[i];
  return true;
}

Solver::SteadyResult Solver::solveSteady(int max_iter, double orders,
                                         const std::function<void(const IterationRecord&)>& monitor) {
  SteadyResult out;
  double cfl = opt_.cfl, cap = opt_.cfl_max;
  for (int it = 0; it <= max_iter; ++it) {
    computeResidual(U_.data(), R_.data());
    out.norms = residualNorms(R_);
    const double res = out.norms.max;
    if (!std::isfinite(res))
      throw std::runtime_error("steady solve, iteration " + std::to_string(it) + ": " + nonFiniteResidual(R_) +
                               " (a non-physical state there means the CFL is too large: cfl=" + std::to_string(cfl) +
                               ")");
    if (it == 0) out.residual0 = res;
    out.residual = res;
    out.iterations = it;
    if (monitor) monitor({it, time_, res, cfl, out.norms.rms});
    if (res <= out.residual0 * std::pow(10.0, -orders) || res == 0) {
      out.converged = true;
      break;
    }
    if (it == max_iter) break;
    lusgs(cfl, R_.data(), 0.0);
    if (!applyUpdate()) {
      // Non-physical update: retry from the same state with a smaller CFL and lower ceiling.
      cap = std::max(0.5, 0.5 * cfl);
      cfl = std::max(0.5, 0.25 * cfl);
      continue;
    }
    cfl = std::min(cap, cfl * opt_.cfl_growth);
  }
  return out;
}

void Solver::startUnsteady(double t0) {
  time_ = t0;
  n_steps_ = 0;
  dt_prev_ = 0;
  U_n_ = U_;
  U_nm1_ = U_;
  vol_n_ = dual_.volume;
  vol_nm1_ = dual_.volume;
  Rt_.assign(U_.size(), 0.0);
}

Solver::StepResult Solver::step(double dt, int max_inner, double orders) {
  if (!(dt > 0)) throw std::invalid_argument("time step must be positive, got " + std::to_string(dt));
  if (U_n_.size() != U_.size()) startUnsteady(time_);
  // BDF coefficients: first step BDF1, then variable-step BDF2 with w = dt_n / dt_{n-1}.
  double c0 = 1, c1 = 1, c2 = 0;
  if (n_steps_ > 0) {
    const double w = dt / dt_prev_;
    c0 = (1 + 2 * w) / (1 + w);
    c1 = 1 + w;
    c2 = w * w / (1 + w);
  }
  const int n = dual_.n_nodes;
  const std::vector<double>& V1 = dual_.volume;
  StepResult out;
  double cfl = opt_.cfl_inner;
  for (int k = 0; k <= max_inner; ++k) {
    computeResidual(U_.data(), R_.data());
#pragma omp parallel for schedule(static) num_threads(opt_.threads)
    for (int i = 0; i < n; ++i)
      for (int q = 0; q < 5; ++q) {
        const int a = 5 * i + q;
        Rt_[a] = R_[a] + (c0 * V1[i] * U_[a] - c1 * vol_n_[i] * U_n_[a] + c2 * vol_nm1_[i] * U_nm1_[a]) / dt;
      }
    out.norms = residualNorms(Rt_);
    const double res = out.norms.max;
    if (!std::isfinite(res))
      throw std::runtime_error("unsteady step at t=" + std::to_string(time_) + ", inner iteration " +
                               std::to_string(k) + ": " + nonFiniteResidual(Rt_) +
                               " (a non-physical state there means dt or cfl_inner is too large)");
    if (k == 0) out.residual0 = res;
    out.residual = res;
    out.inner = k;
    if (res <= out.residual0 * std::pow(10.0, -orders) || res == 0 || k == max_inner) break;
    lusgs(cfl, Rt_.data(), c0 / dt);
    if (!applyUpdate()) cfl = std::max(0.5, 0.5 * cfl);
  }
  U_nm1_ = U_n_;
  U_n_ = U_;
  vol_nm1_ = vol_n_;
  vol_n_ = V1;
  time_ += dt;
  dt_prev_ = dt;
  ++n_steps_;
  return out;
}

}  // namespace flexflight::aero

namespace flexflight::aero {

Solver::TimeState Solver::saveState() const {
  TimeState st;
  st.U = U_;
  st.U_n = U_n_;
  st.U_nm1 = U_nm1_;
  st.vol_n = vol_n_;
  st.vol_nm1 = vol_nm1_;
  st.xyz = dual_.xyz;
  st.vg_n = dual_.vg_n;
  st.bv_vg_n = dual_.bv_vg_n;
  st.time = time_;
  st.dt_prev = dt_prev_;
  st.n_steps = n_steps_;
  return st;
}

void Solver::loadState(const TimeState& st) {
  if (st.U.size() != U_.size() || st.xyz.size() != dual_.xyz.size())
    throw std::invalid_argument("loadState: state of a different mesh (" + std::to_string(st.U.size() / 5) +
                                " nodes, this solver has " + std::to_string(dual_.n_nodes) + ")");
  if (st.xyz != dual_.xyz) setNodePositions(st.xyz);
  U_ = st.U;
  U_n_ = st.U_n;
  U_nm1_ = st.U_nm1;
  vol_n_ = st.vol_n;
  vol_nm1_ = st.vol_nm1;
  dual_.vg_n = st.vg_n;
  dual_.bv_vg_n = st.bv_vg_n;
  time_ = st.time;
  dt_prev_ = st.dt_prev;
  n_steps_ = st.n_steps;
  if (Rt_.size() != U_.size()) Rt_.assign(U_.size(), 0.0);
}

}  // namespace flexflight::aero
