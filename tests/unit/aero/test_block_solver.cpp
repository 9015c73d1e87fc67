// Pieces of the block-implicit solver on small problems: the flux and boundary Jacobians
// against differences, block ILU(0) (exact on a pattern without fill, level-scheduled = serial
// bit for bit), FGMRES against a dense solve, the assembled matrix against differences of the
// first-order residual.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "flexflight/aero/jacobian.hpp"
#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) {
  return std::string(AERO_MESH_DIR) + "/" + name;
}
const double kS[3] = {0.3, -0.2, 0.9};

// Central differences of f(U) (kNVar outputs) in the conservative variables at W.
template <class F>
void differenceJacobian(const double* W, const IdealGas& gas, F f, double* J) {
  double U[kNVar];
  gas.conservative(W, U);
  for (int k = 0; k < kNVar; ++k) {
    const double h = 1e-6 * (std::fabs(U[k]) + std::sqrt(U[0] * U[4]));
    double Up[kNVar], Um[kNVar], Wp[kNVar], Wm[kNVar], Fp[kNVar], Fm[kNVar];
    for (int q = 0; q < kNVar; ++q) Up[q] = Um[q] = U[q];
    Up[k] += h;
    Um[k] -= h;
    gas.primitive(Up, Wp);
    gas.primitive(Um, Wm);
    f(Wp, Fp);
    f(Wm, Fm);
    for (int r = 0; r < kNVar; ++r) J[kNVar * r + k] = (Fp[r] - Fm[r]) / (2 * h);
  }
}

double maxAbs(const double* a, int n) {
  double m = 0;
  for (int k = 0; k < n; ++k) m = std::max(m, std::fabs(a[k]));
  return m;
}

// Block tridiagonal-like test matrix on a chain, or on a mesh graph: random blocks, diagonally
// dominant.
BlockMatrix randomMatrix(const BlockPattern& p, unsigned seed) {
  BlockMatrix A(&p);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < p.n; ++i)
    for (int a = p.row_ptr[i]; a < p.row_ptr[i + 1]; ++a)
      for (int k = 0; k < kBlock; ++k)
        A.block(a)[k] =
            u(rng) + (a == p.diag[i] && k % (kNVar + 1) == 0 ? 4.0f * (p.row_ptr[i + 1] - p.row_ptr[i]) : 0.0f);
  return A;
}

Eigen::MatrixXd dense(const BlockMatrix& A) {
  const BlockPattern& p = A.pattern();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(kNVar * p.n, kNVar * p.n);
  for (int i = 0; i < p.n; ++i)
    for (int a = p.row_ptr[i]; a < p.row_ptr[i + 1]; ++a)
      for (int r = 0; r < kNVar; ++r)
        for (int c = 0; c < kNVar; ++c) M(kNVar * i + r, kNVar * p.col[a] + c) = A.block(a)[kNVar * r + c];
  return M;
}

BlockPattern chain(int n) {
  std::vector<int> ptr(n + 1, 0), adj;
  for (int i = 0; i < n; ++i) {
    if (i > 0) adj.push_back(i - 1);
    if (i + 1 < n) adj.push_back(i + 1);
    ptr[i + 1] = static_cast<int>(adj.size());
  }
  return BlockPattern::fromGraph(n, ptr, adj);
}
}  // namespace

TEST(AeroJacobian, PhysicalFluxJacobianEqualsDifferences) {
  const IdealGas gas{1.4};
  const double W[][5] = {{1.2, 100, -20, 5, 1e5}, {0.4, 600, 30, -50, 2e4}, {1.0, 0.5, 0.1, 0.0, 1.0 / 1.4}};
  for (const auto& w : W)
    for (double vg : {0.0, 0.37 * w[1]}) {
      double J[kBlock], D[kBlock];
      physicalFluxJacobian(w, kS, vg, gas, J);
      differenceJacobian(
          w, gas, [&](const double* Wp, double* F) { physicalFlux(Wp, kS, vg, gas, F); }, D);
      for (int k = 0; k < kBlock; ++k) EXPECT_NEAR(J[k], D[k], 1e-6 * maxAbs(D, kBlock)) << k << " vg " << vg;
    }
}

TEST(AeroJacobian, RoeJacobiansAreExactAtEqualStates) {
  // With equal states the jump is zero, so dF/dU_L = (A + |A|)/2 and dF/dU_R = (A - |A|)/2 are
  // exact: the frozen-|A| approximation only drops d|A|/dU times the jump.
  FluxParams par;
  const double W[][5] = {{1.2, 100, -20, 5, 1e5}, {0.4, 600, 30, -50, 2e4}, {1.0, 0.3, 0.1, 0.0, 1.0 / 1.4}};
  for (const auto& w : W)
    for (double vg : {0.0, 0.3 * w[1]}) {
      double JL[kBlock], JR[kBlock], DL[kBlock], DR[kBlock];
      roeFluxJacobians(w, w, kS, vg, par, JL, JR);
      differenceJacobian(
          w, par.gas, [&](const double* Wp, double* F) { roeFlux(Wp, w, kS, vg, par, F); }, DL);
      differenceJacobian(
          w, par.gas, [&](const double* Wp, double* F) { roeFlux(w, Wp, kS, vg, par, F); }, DR);
      const double s = maxAbs(DL, kBlock);
      for (int k = 0; k < kBlock; ++k) {
        EXPECT_NEAR(JL[k], DL[k], 2e-6 * s) << k << " vg " << vg;
        EXPECT_NEAR(JR[k], DR[k], 2e-6 * s) << k << " vg " << vg;
      }
    }
}

TEST(AeroJacobian, BoundaryJacobiansEqualDifferences) {
  const IdealGas gas{1.4};
  const double W_inf[5] = {1.0, 0.6, 0.05, 0.02, 1 / 1.4};
  const BoundaryContext ctx{gas, W_inf};
  const double Wi[5] = {0.95, 0.55, 0.1, -0.03, 0.68};
  for (BoundaryKind k : {BoundaryKind::SlipWall, BoundaryKind::FarField, BoundaryKind::SupersonicInflow,
                         BoundaryKind::SupersonicOutflow})
    for (double vg : {0.0, 0.2}) {
      const auto bc = makeBoundaryCondition(k);
      double J[kBlock], D[kBlock];
      bc->jacobian(Wi, kS, vg, ctx, J);
      differenceJacobian(
          Wi, gas,
          [&](const double* Wp, double* F) {
            double lam;
            bc->weakFlux(Wp, kS, vg, ctx, F, lam);
          },
          D);
      const double s = std::max(1e-300, maxAbs(D, kBlock));
      for (int q = 0; q < kBlock; ++q) EXPECT_NEAR(J[q], D[q], 1e-5 * s) << static_cast<int>(k) << " entry " << q;
    }
}

TEST(AeroBlockIlu, ExactOnAChainAndLevelsGiveTheSerialFactorsBitwise) {
  // A chain has no fill: ILU(0) is the exact block LU, so one application solves A x = b.
  const BlockPattern p = chain(30);
  const BlockMatrix A = randomMatrix(p, 1);
  BlockIlu0 ilu;
  ASSERT_EQ(ilu.factor(A, {}, 1), -1);
  std::vector<double> b(kNVar * p.n), x(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) b[k] = std::sin(0.3 * k);
  ilu.apply(b.data(), x.data(), 1);
  const Eigen::VectorXd xe = dense(A).partialPivLu().solve(Eigen::Map<Eigen::VectorXd>(b.data(), b.size()));
  for (std::size_t k = 0; k < b.size(); ++k) EXPECT_NEAR(x[k], xe[k], 1e-5 * (1 + std::fabs(xe[k])));
  // Level-scheduled factors and solves (the LU-SGS levels of a mesh graph) against serial ones.
  Mesh mesh = readGmsh(meshPath("box.msh"));
  DualMesh d = buildDualMesh(mesh);
  const BlockPattern q = BlockPattern::fromGraph(d.n_nodes, d.adj_ptr, d.adj_node);
  const BlockMatrix B = randomMatrix(q, 2);
  BlockIlu0 serial, levels1, levels2;
  ASSERT_EQ(serial.factor(B, {}, 1), -1);
  ASSERT_EQ(levels1.factor(B, d.level_ptr, 1), -1);
  ASSERT_EQ(levels2.factor(B, d.level_ptr, 2), -1);
  std::vector<double> r(kNVar * q.n), z0(r.size()), z1(r.size()), z2(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) r[k] = std::cos(0.1 * k);
  serial.apply(r.data(), z0.data(), 1);
  levels1.apply(r.data(), z1.data(), 1);
  levels2.apply(r.data(), z2.data(), 2);
  for (std::size_t k = 0; k < r.size(); ++k) {
    ASSERT_EQ(z0[k], z1[k]) << k;
    ASSERT_EQ(z0[k], z2[k]) << k;
  }
  // Not exact on a mesh graph (fill dropped) but a good approximate inverse: |r - B z| < |r|/10.
  std::vector<double> Bz(r.size());
  B.multiply(z0.data(), Bz.data(), 1);
  double e = 0, n = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    e += (r[k] - Bz[k]) * (r[k] - Bz[k]);
    n += r[k] * r[k];
  }
  EXPECT_LT(std::sqrt(e / n), 0.1);
  EXPECT_GT(std::sqrt(e / n), 0.0);
}

TEST(AeroFgmres, SolvesAMeshMatrixToItsToleranceAndIsThreadIndependent) {
  Mesh mesh = readGmsh(meshPath("box.msh"));
  DualMesh d = buildDualMesh(mesh);
  const BlockPattern p = BlockPattern::fromGraph(d.n_nodes, d.adj_ptr, d.adj_node);
  const BlockMatrix A = randomMatrix(p, 3);
  const int n = kNVar * p.n;
  std::vector<double> b(n);
  for (int k = 0; k < n; ++k) b[k] = std::sin(0.7 * k) + 0.2;
  struct Identity : LinearOperator {
    int n;
    explicit Identity(int m) : n(m) {}
    void apply(const double* x, double* y) const override { std::copy(x, x + n, y); }
  };
  BlockIlu0 ilu;
  ASSERT_EQ(ilu.factor(A, d.level_ptr, 1), -1);
  const Eigen::VectorXd xe = dense(A).partialPivLu().solve(Eigen::Map<Eigen::VectorXd>(b.data(), n));
  KrylovOptions ko;
  ko.tolerance = 1e-8;
  ko.max_iterations = 200;
  ko.restart = 10;  // several restarts
  std::vector<double> x1(n), x2(n), x3(n);
  Fgmres g;
  const KrylovResult r1 = g.solve(BlockOperator(A, 1), BlockOperator(ilu, 1), n, b.data(), x1.data(), ko);
  ko.threads = 2;
  const KrylovResult r2 = g.solve(BlockOperator(A, 2), BlockOperator(ilu, 2), n, b.data(), x2.data(), ko);
  const KrylovResult r3 = g.solve(BlockOperator(A, 2), Identity(n), n, b.data(), x3.data(), ko);
  std::printf("FGMRES: ILU(0) %d iterations, none %d iterations\n", r1.iterations, r3.iterations);
  EXPECT_TRUE(r1.converged);
  EXPECT_TRUE(r3.converged);
  EXPECT_LE(r1.residual_ratio, 1e-8);
  EXPECT_EQ(r1.iterations, r2.iterations);
  // The preconditioner pays: fewer than half the iterations of none.
  EXPECT_LT(2 * r1.iterations, r3.iterations);
  double e = 0;
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(x1[k], x2[k]) << k;
    e = std::max(e, std::fabs(x1[k] - xe[k]));
  }
  EXPECT_LT(e, 1e-7 * xe.cwiseAbs().maxCoeff());
  // Short of its iterations it says so.
  ko.max_iterations = 2;
  const KrylovResult r4 = g.solve(BlockOperator(A, 1), Identity(n), n, b.data(), x3.data(), ko);
  EXPECT_FALSE(r4.converged);
  EXPECT_EQ(r4.iterations, 2);
  EXPECT_GT(r4.residual_ratio, 1e-8);
}

TEST(AeroJacobian, AssembledMatrixEqualsDifferencesOfTheFirstOrderResidual) {
  // At a uniform state every jump vanishes, so the frozen-|A| matrix is the exact Jacobian of the
  // first-order residual, boundaries included (slip wall, symmetry and characteristic far field).
  SolverOptions opt;
  opt.order = 1;
  const FreeStream inf = FreeStream::fromMach(0.6, 0.1, 0.05, 1e5, 300);
  Solver s(readGmsh(meshPath("bump_1.msh")), opt, inf);
  for (const char* b : {"inlet", "outlet", "top"}) s.setBoundary(b, BoundaryKind::FarField);
  s.setBoundary("wall", BoundaryKind::SlipWall);
  s.setBoundary("symmetry", BoundaryKind::Symmetry);
  const DualMesh& d = s.dual();
  const int n = d.n_nodes;
  const BlockPattern p = BlockPattern::fromGraph(n, d.adj_ptr, d.adj_node);
  BlockMatrix A(&p);
  s.assembleJacobian(0.0, A);
  // Direction: a smooth perturbation of every variable.
  std::vector<double> dU(kNVar * n), AdU(kNVar * n);
  const double c = s.gas().soundSpeed(inf.rho, inf.p);
  const double scale[5] = {inf.rho, inf.rho * c, inf.rho * c, inf.rho * c, inf.p};
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < kNVar; ++k) dU[kNVar * i + k] = scale[k] * std::sin(1.3 * i + 0.7 * k);
  A.multiply(dU.data(), AdU.data(), 1);
  const std::vector<double> U0 = s.state();
  const std::vector<double> R0 = s.residual();
  const double h = 1e-6;
  auto shifted = [&](double t) {
    std::vector<double> U = U0;
    for (std::size_t k = 0; k < U.size(); ++k) U[k] += t * dU[k];
    s.setState(U);
    return s.residual();
  };
  const std::vector<double> Rp = shifted(h), Rm = shifted(-h);
  double err = 0, ref = 0;
  for (std::size_t k = 0; k < Rp.size(); ++k) {
    const double fd = (Rp[k] - Rm[k]) / (2 * h);
    err = std::max(err, std::fabs(fd - AdU[k]));
    ref = std::max(ref, std::fabs(fd));
  }
  std::printf("assembled matrix vs differences: max error %.3e of %.3e\n", err, ref);
  EXPECT_LT(err, 5e-7 * ref);  // float blocks: about 1e-7 relative (measured 8e-8)
}
