// Dual time stepping: Sod shock tube against the exact Riemann solution (L1 convergence),
// second-order time accuracy of BDF2, thread-count independence.
#include <gtest/gtest.h>

#include <cmath>

#include "acoustic_pulse.hpp"
#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) {
  return std::string(AERO_MESH_DIR) + "/" + name;
}
constexpr double g = 1.4;

// Exact solution of the Riemann problem (Toro, ch. 4): density at x/t = xi.
struct Riemann {
  double rL, uL, pL, rR, uR, pR, p_star, u_star;
  Riemann(double rl, double ul, double pl, double rr, double ur, double pr)
      : rL(rl), uL(ul), pL(pl), rR(rr), uR(ur), pR(pr) {
    auto f = [](double p, double r, double pk, double& df) {
      const double c = std::sqrt(g * pk / r);
      if (p > pk) {
        const double A = 2 / ((g + 1) * r), B = (g - 1) / (g + 1) * pk, s = std::sqrt(A / (p + B));
        df = s * (1 - 0.5 * (p - pk) / (p + B));
        return (p - pk) * s;
      }
      const double e = (g - 1) / (2 * g);
      df = 1 / (r * c) * std::pow(p / pk, -(g + 1) / (2 * g));
      return 2 * c / (g - 1) * (std::pow(p / pk, e) - 1);
    };
    double p = 0.5 * (pL + pR);
    for (int k = 0; k < 100; ++k) {
      double dL, dR;
      const double F = f(p, rL, pL, dL) + f(p, rR, pR, dR) + uR - uL;
      p = std::max(1e-12, p - F / (dL + dR));
    }
    double d;
    p_star = p;
    u_star = 0.5 * (uL + uR) + 0.5 * (f(p, rR, pR, d) - f(p, rL, pL, d));
  }
  double density(double xi) const {
    const double cL = std::sqrt(g * pL / rL), cR = std::sqrt(g * pR / rR);
    if (xi < u_star) {
      if (p_star > pL) {
        const double S = uL - cL * std::sqrt((g + 1) / (2 * g) * p_star / pL + (g - 1) / (2 * g));
        return xi < S ? rL : rL * (p_star / pL + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * p_star / pL + 1);
      }
      const double r_star = rL * std::pow(p_star / pL, 1 / g);
      const double head = uL - cL, tail = u_star - cL * std::pow(p_star / pL, (g - 1) / (2 * g));
      if (xi < head) return rL;
      if (xi > tail) return r_star;
      return rL * std::pow(2 / (g + 1) + (g - 1) / ((g + 1) * cL) * (uL - xi), 2 / (g - 1));
    }
    if (p_star > pR) {
      const double S = uR + cR * std::sqrt((g + 1) / (2 * g) * p_star / pR + (g - 1) / (2 * g));
      return xi > S ? rR : rR * (p_star / pR + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * p_star / pR + 1);
    }
    const double r_star = rR * std::pow(p_star / pR, 1 / g);
    const double head = uR + cR, tail = u_star + cR * std::pow(p_star / pR, (g - 1) / (2 * g));
    if (xi > head) return rR;
    if (xi < tail) return r_star;
    return rR * std::pow(2 / (g + 1) - (g - 1) / ((g + 1) * cR) * (uR - xi), 2 / (g - 1));
  }
};

Solver tube(const std::string& mesh, int order, bool limiter, int threads = 1, FluxScheme flux = FluxScheme::Roe) {
  SolverOptions opt;
  opt.flux = flux;
  opt.order = order;
  opt.limiter = limiter;
  opt.threads = threads;
  opt.cfl_inner = 1e3;
  FreeStream inf;
  inf.rho = 1;
  inf.p = 1;
  Solver s(readGmsh(meshPath(mesh)), opt, inf);
  for (const char* b : {"left", "right", "sides"}) s.setBoundary(b, BoundaryKind::SlipWall);
  return s;
}

// The free stream is at rest (M_inf = 0): the flow starts from rest.
double sodL1(int N, int order, FluxScheme flux = FluxScheme::Roe) {
  Solver s = tube("tube_" + std::to_string(N) + ".msh", order, true, 1, flux);
  s.initialize([](const Vec3& x, double* W) {
    const bool left = x[0] < 0.5;
    W[0] = left ? 1.0 : 0.125;
    W[1] = W[2] = W[3] = 0;
    W[4] = left ? 1.0 : 0.1;
  });
  const double t_end = 0.2;
  const int steps = static_cast<int>(std::ceil(t_end / (0.4 / N)));
  s.startUnsteady();
  for (int k = 0; k < steps; ++k) s.step(t_end / steps, 40, 3);
  const Riemann exact(1.0, 0, 1.0, 0.125, 0, 0.1);
  double err = 0, vol = 0;
  for (int i = 0; i < s.dual().n_nodes; ++i) {
    const double x = s.dual().xyz[3 * i];
    err += std::fabs(s.state()[5 * i] - exact.density((x - 0.5) / t_end)) * s.dual().volume[i];
    vol += s.dual().volume[i];
  }
  return err / vol;
}
}  // namespace

TEST(AeroSod, ExactRiemannSolverReference) {
  const Riemann r(1.0, 0, 1.0, 0.125, 0, 0.1);
  EXPECT_NEAR(r.p_star, 0.30313, 1e-5);  // Toro, Table 4.2, test 1
  EXPECT_NEAR(r.u_star, 0.92745, 1e-5);
}

TEST(AeroSod, DensityL1ErrorConvergesSecondOrderLimited) {
  const double e50 = sodL1(50, 2), e100 = sodL1(100, 2), e200 = sodL1(200, 2);
  const double r1 = std::log2(e50 / e100), r2 = std::log2(e100 / e200);
  std::printf("Sod, 2nd order: L1(rho) = %.4e %.4e %.4e, rates %.2f %.2f\n", e50, e100, e200, r1, r2);
  // Discontinuities bound the L1 rate below 1 (contact ~2/3 for first order, shock 1); limited
  // MUSCL achieves 0.92 and 0.91 here (first order: 0.63, the next test), errors within 2 %
  // of the values in docs/theory.md.
  EXPECT_NEAR(e50, 1.442e-2, 0.02 * 1.442e-2);
  EXPECT_NEAR(e100, 7.641e-3, 0.02 * 7.641e-3);
  EXPECT_NEAR(e200, 4.053e-3, 0.02 * 4.053e-3);
  EXPECT_GT(r1, 0.85);
  EXPECT_GT(r2, 0.85);
}

TEST(AeroSod, FirstOrderConvergesAndIsLessAccurate) {
  const double e50 = sodL1(50, 1), e100 = sodL1(100, 1);
  std::printf("Sod, 1st order: L1(rho) = %.4e %.4e, rate %.2f\n", e50, e100, std::log2(e50 / e100));
  EXPECT_NEAR(e50, 3.346e-2, 0.02 * 3.346e-2);
  EXPECT_NEAR(e100, 2.156e-2, 0.02 * 2.156e-2);
  EXPECT_NEAR(std::log2(e50 / e100), 0.63, 0.05);
  // The second-order scheme is 2.8 times more accurate at N = 100.
  EXPECT_GT(e100, 2.5 * sodL1(100, 2));
}

TEST(AeroSod, AusmPlusUpStartsFromRest) {
  // Both states at rest and a free stream at rest (M_inf = 0): AUSM+-up gave NaN at the first
  // residual before the cut-off reference Mach number; now it resolves the tube like Roe.
  const double e_ausm = sodL1(100, 2, FluxScheme::AusmPlusUp), e_roe = sodL1(100, 2);
  std::printf("Sod N=100, 2nd order: L1(rho) AUSM+-up %.4e, Roe %.4e\n", e_ausm, e_roe);
  EXPECT_NEAR(e_ausm, e_roe, 0.2 * e_roe);
}

TEST(AeroTimeAccuracy, Bdf2IsSecondOrderInThePhysicalStep) {
  flexflight::aero::test::expectBdf2SecondOrder(
      "LU-SGS", [] { return tube("tube_50.msh", 2, false); }, 200);
}

class AeroThreads : public ::testing::TestWithParam<std::pair<EdgeLoop, SweepParallel>> {};

TEST_P(AeroThreads, OneAndTwoThreadsGiveIdenticalResults) {
  auto run = [](int threads) {
    SolverOptions opt;
    opt.threads = threads;
    opt.edge_loop = GetParam().first;
    opt.sweep_parallel = GetParam().second;
    const FreeStream inf = FreeStream::fromMach(0.7, 0.05, 0.02, 1e5, 300);
    Solver s(readGmsh(meshPath("box_fine.msh")), opt, inf);
    for (const char* b : {"xmin", "xmax", "ymin", "ymax"}) s.setBoundary(b, BoundaryKind::FarField);
    s.setBoundary("zmin", BoundaryKind::SlipWall);
    s.setBoundary("zmax", BoundaryKind::Symmetry);
    s.initialize([&](const Vec3& x, double* W) {
      const double b = std::exp(-20 * ((x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.4) * (x[1] - 0.4)));
      W[0] = inf.rho * (1 + 0.2 * b);
      W[1] = inf.V[0] * (1 - 0.5 * b);
      W[2] = inf.V[1];
      W[3] = inf.V[2] + 30 * b;
      W[4] = inf.p * (1 + 0.3 * b);
    });
    s.solveSteady(10, 12);
    s.startUnsteady();
    s.step(1e-4, 5, 12);
    s.step(1e-4, 5, 12);
    return s.loads({"zmin"}, {0.5, 0.5, 0}, inf.p);
  };
  const Loads a = run(1), b = run(2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.force[k], b.force[k], 1e-12 * std::fabs(a.force[k])) << k;
    EXPECT_NEAR(a.moment[k], b.moment[k], 1e-12 * std::fabs(a.moment[k]) + 1e-300) << k;
  }
  EXPECT_GT(std::fabs(a.force[2]), 0.0);
  ASSERT_EQ(a.node_force.size(), b.node_force.size());
  for (std::size_t k = 0; k < a.node_force.size(); ++k)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(a.node_force[k][d], b.node_force[k][d]);
}

INSTANTIATE_TEST_SUITE_P(Variants, AeroThreads,
                         ::testing::Values(std::make_pair(EdgeLoop::Gather, SweepParallel::Levels),
                                           std::make_pair(EdgeLoop::Coloured, SweepParallel::Levels),
                                           std::make_pair(EdgeLoop::Gather, SweepParallel::Blocks)));

TEST(AeroLoads, UniformPressureOnAFlatFace) {
  FreeStream inf;
  inf.rho = 1.2;
  inf.p = 2.5e4;
  Solver s(readGmsh(meshPath("box.msh")), SolverOptions{}, inf);
  const Loads L = s.loads({"xmin"}, {0, 0, 0}, 0.0);
  EXPECT_NEAR(L.force[0], -2.5e4, 1e-9);
  EXPECT_NEAR(L.force[1], 0, 1e-9);
  EXPECT_NEAR(L.moment[1], -0.5 * 2.5e4, 1e-9);  // centre of pressure (0, 0.5, 0.5)
  EXPECT_NEAR(L.moment[2], 0.5 * 2.5e4, 1e-9);
  const Loads all = s.loads({"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}, {0.3, 0.2, 0.1}, 0.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(all.force[k], 0, 1e-9);  // closed surface
    EXPECT_NEAR(all.moment[k], 0, 1e-9);
  }
}

TEST(AeroState, SaveAndRestoreIsBitwise) {
  Solver s = tube("tube_50.msh", 2, true);
  s.initialize([](const Vec3& x, double* W) {
    W[0] = x[0] < 0.5 ? 1.0 : 0.125;
    W[1] = W[2] = W[3] = 0;
    W[4] = x[0] < 0.5 ? 1.0 : 0.1;
  });
  s.startUnsteady();
  for (int k = 0; k < 3; ++k) s.step(0.004, 10, 3);
  const Solver::TimeState saved = s.saveState();
  s.step(0.004, 10, 3);
  s.step(0.002, 10, 3);  // variable step: BDF2 coefficients depend on dt_prev
  const std::vector<double> U1 = s.state();
  const double t1 = s.time();
  s.loadState(saved);
  EXPECT_EQ(s.time(), saved.time);
  s.step(0.004, 10, 3);
  s.step(0.002, 10, 3);
  EXPECT_EQ(s.time(), t1);
  ASSERT_EQ(s.state().size(), U1.size());
  for (std::size_t k = 0; k < U1.size(); ++k) ASSERT_EQ(s.state()[k], U1[k]) << k;
}
