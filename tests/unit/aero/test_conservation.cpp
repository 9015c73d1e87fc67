// Discrete conservation: edge fluxes telescope, so only boundary fluxes change the totals;
// steady subsonic flow over a smooth bump: the entropy error vanishes with refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) { return std::string(AERO_MESH_DIR) + "/" + name; }


Solver bump(const std::string& mesh, double M = 0.5, FluxScheme flux = FluxScheme::Roe) {
  SolverOptions opt;
  opt.flux = flux;
  opt.limiter = false;  // smooth flow
  opt.cfl = 10;
  opt.cfl_max = 1e3;
  opt.cfl_growth = 1.2;
  FreeStream inf;
  inf.rho = 1;
  inf.p = 1 / 1.4;
  inf.V = {M, 0, 0};
  Solver s(readGmsh(meshPath(mesh)), opt, inf);
  for (const char* b : {"inlet", "outlet", "top"}) s.setBoundary(b, BoundaryKind::FarField);
  s.setBoundary("wall", BoundaryKind::SlipWall);
  s.setBoundary("symmetry", BoundaryKind::Symmetry);
  return s;
}

// Volume-weighted RMS of the entropy deviation s/s_inf - 1 (s = p / rho^gamma).
double entropyError(const Solver& s) {
  const double s_inf = s.freeStream().p / std::pow(s.freeStream().rho, 1.4);
  double e = 0, v = 0;
  for (int i = 0; i < s.dual().n_nodes; ++i) {
    double W[5];
    s.primitive(i, W);
    const double d = W[4] / std::pow(W[0], 1.4) / s_inf - 1;
    e += d * d * s.dual().volume[i];
    v += s.dual().volume[i];
  }
  return std::sqrt(e / v);
}
}  // namespace

TEST(AeroBump, EntropyErrorVanishesWithRefinement) {
  const char* meshes[] = {"bump_1.msh", "bump_2.msh", "bump_3.msh"};
  const double h[] = {0.1, 0.0707, 0.05};
  double e[3];
  for (int k = 0; k < 3; ++k) {
    Solver s = bump(meshes[k]);
    const auto r = s.solveSteady(2000, 5);
    EXPECT_TRUE(r.converged) << meshes[k] << " residual ratio " << r.residual / r.residual0;
    e[k] = entropyError(s);
    std::printf("bump h=%.4f: %d nodes, %d iterations, entropy error %.3e\n", h[k], s.dual().n_nodes,
                r.iterations, e[k]);
  }
  const double r1 = std::log(e[0] / e[1]) / std::log(h[0] / h[1]), r2 = std::log(e[1] / e[2]) / std::log(h[1] / h[2]);
  std::printf("entropy error orders %.2f %.2f\n", r1, r2);
  EXPECT_LT(e[1], e[0]);
  EXPECT_LT(e[2], e[1]);
  // Second order, pre-asymptotic on the coarsest mesh.
  EXPECT_GT(r1, 1.2);
  EXPECT_GT(r2, 1.5);
  EXPECT_GT(std::log(e[0] / e[2]) / std::log(h[0] / h[2]), 1.5);
}

TEST(AeroConservation, EdgeFluxesTelescopeToRoundOff) {
  // Closed duct (walls only), arbitrary state: the summed mass and energy residuals vanish
  // (no flux through walls), momentum sums to the wall pressure force.
  SolverOptions opt;
  FreeStream inf;
  Solver s(readGmsh(meshPath("bump_1.msh")), opt, inf);
  for (const char* b : {"inlet", "outlet", "wall", "top", "symmetry"}) s.setBoundary(b, BoundaryKind::SlipWall);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  s.initialize([&](const Vec3&, double* W) {
    W[0] = u(rng);
    W[1] = u(rng) - 1;
    W[2] = u(rng) - 1;
    W[3] = u(rng) - 1;
    W[4] = u(rng);
  });
  const auto& R = s.residual();
  double mass = 0, energy = 0, scale_m = 0, scale_e = 0;
  for (int i = 0; i < s.dual().n_nodes; ++i) {
    mass += R[5 * i];
    energy += R[5 * i + 4];
    scale_m += std::fabs(R[5 * i]);
    scale_e += std::fabs(R[5 * i + 4]);
  }
  std::printf("sum of mass residuals %.3e of %.3e, energy %.3e of %.3e\n", mass, scale_m, energy, scale_e);
  EXPECT_LT(std::fabs(mass), 1e-14 * scale_m);
  EXPECT_LT(std::fabs(energy), 1e-14 * scale_e);
  const Loads L = s.loads({"inlet", "outlet", "wall", "top", "symmetry"}, {0, 0, 0}, 0.0);
  for (int k = 0; k < 3; ++k) {
    double mom = 0, scale = 0;
    for (int i = 0; i < s.dual().n_nodes; ++i) {
      mom += R[5 * i + 1 + k];
      scale += std::fabs(R[5 * i + 1 + k]);
    }
    EXPECT_NEAR(mom, L.force[k], 1e-13 * scale) << "momentum component " << k;
  }
}

TEST(AeroBump, LowerEndOfTheMachRangeConverges) {
  // M 0.3 (the lower end required; no low-Mach preconditioning: M <= 0.2 stalls).
  for (FluxScheme f : {FluxScheme::Roe, FluxScheme::AusmPlusUp}) {
    Solver s = bump("bump_1.msh", 0.3, f);
    const auto r = s.solveSteady(1000, 4);
    std::printf("bump M 0.3 %s: %d iterations to 4 decades\n", f == FluxScheme::Roe ? "Roe" : "AUSM+-up",
                r.iterations);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(entropyError(s), 2e-3);
  }
}
