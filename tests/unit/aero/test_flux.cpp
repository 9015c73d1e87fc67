// Numerical fluxes: consistency, conservation, upwinding.
#include <gtest/gtest.h>

#include <cmath>

#include "flexflight/aero/flux.hpp"

using namespace flexflight::aero;

namespace {
const double kS[3] = {0.3, -0.2, 0.9};

void expectNear(const double* a, const double* b, double tol) {
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(a[k], b[k], tol * (1 + std::fabs(b[k]))) << "component " << k;
}
}  // namespace

TEST(AeroFlux, ConsistentWithPhysicalFlux) {
  const double W[][5] = {{1.2, 100, -20, 5, 1e5}, {0.4, 600, 30, -50, 2e4}, {1.0, 0.5, 0.1, 0.0, 1.0 / 1.4}};
  FluxParams par;
  for (FluxScheme s : {FluxScheme::Roe, FluxScheme::AusmPlusUp})
    for (const auto& w : W)
      for (double vg : {0.0, 0.37}) {
        par.M_inf = 0.5;
        double F[5], Fe[5];
        numericalFlux(s, w, w, kS, vg, par, F);
        physicalFlux(w, kS, vg, par.gas, Fe);
        expectNear(F, Fe, 1e-13);
      }
}

TEST(AeroFlux, ConservativeUnderReversal) {
  const double WL[5] = {1.0, 50, 10, -5, 9e4}, WR[5] = {0.8, 20, -10, 3, 7e4};
  const double Sm[3] = {-kS[0], -kS[1], -kS[2]};
  FluxParams par;
  for (FluxScheme s : {FluxScheme::Roe, FluxScheme::AusmPlusUp}) {
    double F[5], G[5];
    numericalFlux(s, WL, WR, kS, 0.1, par, F);
    numericalFlux(s, WR, WL, Sm, -0.1, par, G);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(F[k], -G[k], 1e-10 * (1 + std::fabs(F[k])));
  }
}

TEST(AeroFlux, SupersonicFlowIsFullyUpwind) {
  // Normal Mach 2 from left to right: both schemes return the left physical flux.
  const double n = std::sqrt(kS[0] * kS[0] + kS[1] * kS[1] + kS[2] * kS[2]);
  const double c = std::sqrt(1.4 * 1e5 / 1.2), V = 2.0 * c;
  const double WL[5] = {1.2, V * kS[0] / n, V * kS[1] / n, V * kS[2] / n, 1e5};
  const double WR[5] = {1.1, 1.05 * WL[1], 1.05 * WL[2], 1.05 * WL[3], 1.1e5};
  FluxParams par;
  par.M_inf = 2.0;
  double Fe[5];
  physicalFlux(WL, kS, 0.0, IdealGas{1.4}, Fe);
  for (FluxScheme s : {FluxScheme::Roe, FluxScheme::AusmPlusUp}) {
    double F[5];
    numericalFlux(s, WL, WR, kS, 0.0, par, F);
    expectNear(F, Fe, 1e-12);
  }
}

TEST(AeroFlux, StationaryContactIsExact) {
  // Density jump at rest with equal pressure: no mass flux, pressure flux only.
  const double WL[5] = {1.0, 0, 0, 0, 1.0}, WR[5] = {0.125, 0, 0, 0, 1.0};
  FluxParams par;
  for (FluxScheme s : {FluxScheme::Roe, FluxScheme::AusmPlusUp}) {
    double F[5];
    numericalFlux(s, WL, WR, kS, 0.0, par, F);
    EXPECT_NEAR(F[0], 0.0, 1e-14);
    EXPECT_NEAR(F[1], kS[0], 1e-14);
    EXPECT_NEAR(F[4], 0.0, 1e-14);
  }
}

TEST(AeroFlux, AusmPlusUpAtRestWithZeroReferenceMach) {
  // Wind-off start: M_inf = 0 made f_a = 0 and the pressure-diffusion term 0/0 = NaN; the
  // cut-off M_co bounds the reference Mach number. A uniform state at rest passes p S only; a
  // pressure jump at rest drives mass from high to low pressure and stays finite.
  FluxParams par;
  par.M_inf = 0.0;
  const double W[5] = {1.2, 0, 0, 0, 1e5};
  double F[5];
  ausmPlusUpFlux(W, W, kS, 0.0, par, F);
  EXPECT_EQ(F[0], 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(F[1 + k], 1e5 * kS[k], 1e-9);
  EXPECT_EQ(F[4], 0.0);
  const double WR[5] = {1.2, 0, 0, 0, 0.9e5};
  ausmPlusUpFlux(W, WR, kS, 0.0, par, F);
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(std::isfinite(F[k])) << k;
  EXPECT_GT(F[0], 0.0);
  par.M_cutoff = 0.0;  // the unguarded scheme (what the cut-off prevents)
  ausmPlusUpFlux(W, W, kS, 0.0, par, F);
  EXPECT_TRUE(std::isnan(F[0]));
}
