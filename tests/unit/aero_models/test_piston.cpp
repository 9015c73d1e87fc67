// Piston theory on a flat plate against the closed-form piston formulas: lift slopes (classical
// 4/M, Van Dyke 4/sqrt(M^2-1)), the second- and third-order terms at finite incidence, and the
// aerodynamic damping of a plunging plate.
#include <gtest/gtest.h>

#include <cmath>

#include "flexflight/aero/piston.hpp"
#include "plate.hpp"

namespace ae = flexflight::aero;
using fftest::plateConfig;
using fftest::plateMesh;

namespace {

ae::AeroOutputs steady(double M, double alpha, int order, bool van_dyke, bool upper = true) {
  const ae::AeroConfig c = plateConfig(M, alpha, order, van_dyke);
  ae::AeroConfig cc = c;
  if (!upper) cc.wall.markers = {"lower"};
  ae::PistonModel model(cc, std::make_shared<const ae::Wall>(plateMesh(4, upper, true), cc.wall));
  return model.initialize(0.0, fftest::rest());
}

}  // namespace

// Linear piston theory: C_N = 4 sin(alpha) k / M with k = 1 (classical) or M / sqrt(M^2 - 1) (Van Dyke).
TEST(Piston, LiftSlopeClassicalAndVanDyke) {
  const double alpha = 1e-4;
  for (double M : {2.0, 3.0}) {
    const double classical = steady(M, alpha, 3, false).loads.C_L / alpha;
    const double vandyke = steady(M, alpha, 3, true).loads.C_L / alpha;
    EXPECT_NEAR(classical, 4 / M, 5e-3 * 4 / M) << "M = " << M;
    EXPECT_NEAR(vandyke, 4 / std::sqrt(M * M - 1), 5e-3 * 4 / std::sqrt(M * M - 1)) << "M = " << M;
    // Far tighter than the 0.5 %: the only departures are alpha^2 terms.
    EXPECT_NEAR(classical, 4 / M, 1e-7) << "M = " << M;
    EXPECT_NEAR(vandyke, 4 / std::sqrt(M * M - 1), 1e-7) << "M = " << M;
  }
}

// At 10 deg the quadratic and cubic terms are large; each face has M_w = +-M sin(alpha) exactly.
TEST(Piston, FiniteIncidenceMatchesTheClosedForm) {
  const double g = 1.4, alpha = 10 * M_PI / 180;
  for (double M : {2.0, 3.0}) {
    for (int order : {1, 2, 3}) {
      for (bool vd : {false, true}) {
        const double k = vd ? M / std::sqrt(M * M - 1) : 1.0;
        const double Mw = M * std::sin(alpha);
        // Cp of the windward (lower) face: 2/(gamma M^2) (p - p_inf)/p_inf.
        const auto cp = [&](double mw) {
          double s = k * mw;
          if (order >= 2) s += (g + 1) / 4 * mw * mw;
          if (order >= 3) s += (g + 1) / 12 * mw * mw * mw;
          return 2 / (M * M) * s;
        };
        // Both faces: the quadratic term cancels in the normal force, the cubic adds.
        const double CN2 = cp(Mw) - cp(-Mw);
        const ae::AeroOutputs two = steady(M, alpha, order, vd);
        EXPECT_NEAR(two.loads.C_L, CN2 * std::cos(alpha), 1e-12) << M << " " << order << " " << vd;
        EXPECT_NEAR(two.loads.C_D, CN2 * std::sin(alpha), 1e-12) << M << " " << order << " " << vd;
        // The lower face alone: every term of its pressure shows.
        const ae::AeroOutputs one = steady(M, alpha, order, vd, false);
        EXPECT_NEAR(one.loads.C_L, cp(Mw) * std::cos(alpha), 1e-12) << M << " " << order << " " << vd;
        // Centre of pressure at mid-chord. Body x points to the nose, so x = 1 is the leading
        // edge and O_b (x = 0) the trailing edge: C_m about it = +C_N / 2 (nose up).
        EXPECT_NEAR(one.loads.C_m, 0.5 * cp(Mw), 1e-12) << M << " " << order << " " << vd;
      }
    }
  }
  // The third-order term is visible at this incidence (not a test that passes without it).
  EXPECT_GT(std::abs(steady(3, alpha, 3, false).loads.C_L - steady(3, alpha, 2, false).loads.C_L), 1e-3);
}

// A plate plunging at h_dot (the modal path: a rigid z-translation mode with eta_dot = h_dot)
// feels -2 k rho a h_dot per unit area on its two faces: Q = -c h_dot, c = 2 k rho a S.
TEST(Piston, PlungeDampingIsTheAnalyticValue) {
  for (bool vd : {false, true}) {
    const double M = 2.5;
    ae::AeroConfig c = plateConfig(M, 0.0, 3, vd);
    c.wall.modal_file = fftest::rigidModesFile("plunge");
    c.wall.n_modes = 3;
    ae::PistonModel model(c, std::make_shared<const ae::Wall>(plateMesh(6), c.wall));
    const ae::Air air = c.air();
    ae::AeroInputs in = fftest::rest(3);
    model.initialize(0.0, in);
    const double hdot = 0.05;
    in.eta_dot[0] = hdot;
    const ae::AeroOutputs o = model.evaluate(in);
    const double k = vd ? M / std::sqrt(M * M - 1) : 1.0;
    const double damping = 2 * k * air.rho * air.a * 1.0;
    EXPECT_NEAR(-o.loads.Q[0] / hdot, damping, 1e-2 * damping) << vd;  // the bound
    // The departure is the cubic term's, (gamma+1)/12 (h_dot/a)^2 / k ~ 4e-9.
    EXPECT_NEAR(-o.loads.Q[0] / hdot, damping, 2e-8 * damping) << vd;
    // Plunging down (+z) is the same normal-wash as a nose-up incidence: Q_1 = F_z.
    EXPECT_NEAR(o.loads.Q[0], o.loads.F[2], 1e-12 * std::abs(o.loads.F[2]));
  }
}

// Van Dyke's factor is left out (with a warning) at M <= 1, and piston theory warns below 1.3.
TEST(Piston, WarnsOnceBelowMach13) {
  ae::AeroConfig c = plateConfig(1.2, 0.01, 3, true);
  ae::PistonModel model(c, std::make_shared<const ae::Wall>(plateMesh(2), c.wall));
  model.initialize(0.0, fftest::rest());
  const auto w = model.takeWarnings();
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("1.3"), std::string::npos) << w[0];
  model.step(0.0, 0.1, fftest::rest());
  EXPECT_TRUE(model.takeWarnings().empty());
}
