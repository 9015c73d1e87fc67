// Discrete conservation: edge fluxes telescope, so only boundary fluxes change the totals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) { return std::string(AERO_MESH_DIR) + "/" + name; }

}  // namespace

TEST(AeroConservation, EdgeFluxesTelescopeToRoundOff) {
  // Closed duct (walls only), arbitrary state: the summed mass and energy residuals vanish
  // (no flux through walls), momentum sums to the wall pressure force.
  SolverOptions opt;
  FreeStream inf;
  Solver s(readGmsh(meshPath("bump_1.msh")), opt, inf);
  for (const char* b : {"inlet", "outlet", "wall", "symmetry"}) s.setBoundary(b, BoundaryKind::SlipWall);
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
  const Loads L = s.loads({"inlet", "outlet", "wall", "symmetry"}, {0, 0, 0}, 0.0);
  for (int k = 0; k < 3; ++k) {
    double mom = 0, scale = 0;
    for (int i = 0; i < s.dual().n_nodes; ++i) {
      mom += R[5 * i + 1 + k];
      scale += std::fabs(R[5 * i + 1 + k]);
    }
    EXPECT_NEAR(mom, L.force[k], 1e-13 * scale) << "momentum component " << k;
  }
}
