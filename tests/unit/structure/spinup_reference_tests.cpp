// The spin-up beam of Kane, Ryan & Banerjee (1987) (KaneSpinUp, beam_fixture.hpp) through the
// structure FMU's core (4 modes, prescribed hub motion, RK4 at 1 ms) against the geometrically
// nonlinear CalculiX reference tests/data/calculix/spinup_tip.csv (B32 beams, *DYNAMIC with
// NLGEOM, the hub's rotation prescribed at the clamped root; tests/calculix/ccx_reference.py,
// rerun by the opt-in ctest label calculix). Compared: the tip deflection relative to the root
// tangent (the hub frame's y at the tip) over the 20 s. Without geometric stiffening the linear
// modal model diverges above the first bending frequency (shown, not asserted as a feature).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "beam_fixture.hpp"
#include "flexflight/structure/elastic_dynamics.hpp"
#include "flexflight/structure/modal_integrals.hpp"
#include "reference_csv.hpp"

using namespace flexflight::structure;
using namespace flexflight::structure::test;

TEST(SpinUpBeam, StiffenedModalModelMatchesTheNonlinearCalculixReference) {
  const flexflight::test::ReferenceCsv ref =
      flexflight::test::readReferenceCsv(FLEXFLIGHT_SOURCE_DIR "/tests/data/calculix/spinup_tip.csv");
  const std::vector<double>&t = ref["t"], &w = ref["w_tip"];
  ASSERT_NEAR(t.back(), 20.0, 1e-9);
  const int n = 4;
  ModalModel m = KaneSpinUp::model(n);
  const Eigen::RowVectorXd phiTip = m.phi.block(6 * KaneSpinUp::kElements + 1, 0, 1, n);
  const ModalIntegrals Is(m, n);
  m.geometric_stiffness.clear();
  const ModalIntegrals I0(m, n);

  const double h = 1e-3;
  double maxRef = 0;
  for (double v : w) maxRef = std::max(maxRef, std::fabs(v));
  double rms[2] = {0, 0}, maxErr[2] = {0, 0}, maxTip[2] = {0, 0}, tEnd[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    ElasticDynamics d(on ? Is : I0, ElasticIntegrator::RK4, 1);
    long k = 0;
    double sum = 0;
    std::size_t j = 0;
    for (; j < t.size(); ++j) {
      for (; k * h < t[j] - 1e-9; ++k) d.step(k * h, h, KaneSpinUp::motion);
      const double tip = phiTip * d.eta;
      if (!std::isfinite(tip) || std::fabs(tip) > 100) break;  // diverged
      sum += (tip - w[j]) * (tip - w[j]);
      maxErr[on] = std::max(maxErr[on], std::fabs(tip - w[j]));
      maxTip[on] = std::max(maxTip[on], std::fabs(tip));
    }
    rms[on] = std::sqrt(sum / std::max<std::size_t>(j, 1));
    tEnd[on] = j < t.size() ? t[j] : t.back();
  }
  std::printf(
      "spin-up beam (Kane et al. 1987), 4 modes, against CalculiX NLGEOM over 20 s: max |w_tip| reference %.4f m\n",
      maxRef);
  std::printf("  stiffening on:  max |w_tip| %.4f m, RMS error %.3e m (%.2f %% of max), max error %.3e m (%.2f %%)\n",
              maxTip[1], rms[1], 100 * rms[1] / maxRef, maxErr[1], 100 * maxErr[1] / maxRef);
  std::printf("  stiffening off: |w_tip| > 100 m (diverged) at t = %.2f s (RMS error up to then %.3g m)\n", tEnd[0],
              rms[0]);
  EXPECT_GT(maxRef, 0.1);  // the case bends the beam
  // Measured 0.23 % (RMS) and 0.72 % (max) of the peak (docs/validation.md); asserted at 2x.
  EXPECT_LE(rms[1], 0.005 * maxRef);
  EXPECT_LE(maxErr[1], 0.015 * maxRef);
  EXPECT_LT(tEnd[0], t.back());  // the linear model runs away (shown, not a feature)
}
