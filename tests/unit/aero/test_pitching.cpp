// Unsteady moving-body accuracy: a thin (3 %) biconvex section pitching harmonically by 0.5 deg
// about mid-chord at M 2 on a rigidly rotating grid (one layer of prisms), first harmonic of
// lift and moment against the linear theory of the oscillating flat plate in supersonic flow
// (Garrick & Rubinow 1946, in the form of Miles: upper-surface potential
//   phi(x) = -(1/beta) int_0^x w(xi) exp(-i mu (x - xi)) J0(kappa (x - xi)) dxi,
//   mu = omega M^2 / (U beta^2), kappa = omega M / (U beta^2),
// w the surface's upward velocity, evaluated here by quadrature); quasi-steady limit against the
// steady solution at the same incidence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;
using cplx = std::complex<double>;

namespace {
std::string meshPath(const std::string& name) {
  return std::string(AERO_MESH_DIR) + "/" + name;
}

constexpr double kMach = 2.0, kU = 2.0, kChord = 1.0, kPivot = 0.5, kSpan = 0.02;  // c_inf = rho_inf = 1
constexpr double kAmplitude = 0.5 * M_PI / 180;

struct Coefficients {
  cplx CL, CM;  ///< per unit pitch (e^{i omega t}); CM nose-up about the pivot
};

// Linear theory: lift and nose-up moment coefficients per unit pitch amplitude.
Coefficients flatPlateTheory(double k) {
  const double beta = std::sqrt(kMach * kMach - 1), omega = k * kU / (0.5 * kChord);
  const double mu = omega * kMach * kMach / (kU * beta * beta), kappa = omega * kMach / (kU * beta * beta);
  const cplx I(0, 1);
  // Upward surface velocity of the plate z = -(x - x_p) alpha(t) for unit alpha.
  auto w = [&](double xi) { return -(kU + I * omega * (xi - kPivot)); };
  auto phi = [&](double x) {
    const int n = 400;  // Simpson, smooth integrand
    cplx s = 0;
    for (int j = 0; j <= n; ++j) {
      const double xi = x * j / n, r = x - xi;
      const double wt = (j == 0 || j == n) ? 1 : (j % 2 ? 4 : 2);
      s += wt * w(xi) * std::exp(-I * mu * r) * std::cyl_bessel_j(0.0, kappa * r);
    }
    return -s * (x / (3.0 * n)) / beta;
  };
  const int m = 200;
  cplx P = 0, Px = 0;  // int phi dx, int phi (x - x_p) dx
  for (int j = 0; j <= m; ++j) {
    const double x = kChord * j / m, wt = ((j == 0 || j == m) ? 1 : (j % 2 ? 4 : 2)) * kChord / (3.0 * m);
    const cplx f = phi(x);
    P += wt * f;
    Px += wt * f * (x - kPivot);
  }
  const cplx phic = phi(kChord);
  const double rho = 1, q = 0.5 * rho * kU * kU;
  // Pressure jump p_lower - p_upper = 2 rho (i omega phi + U phi_x).
  const cplx L = 2 * rho * (I * omega * P + kU * phic);
  const cplx M = -2 * rho * (I * omega * Px + kU * (phic * (kChord - kPivot) - P));
  return {L / (q * kChord), M / (q * kChord * kChord)};
}

// Inner iterations of the dual-time steps: LU-SGS, 40 per step (about one decade at k = 0.1), or
// the block-implicit solver converged five decades (about 25 per step).
enum class Inner { LuSgs, Converged };

Solver airfoil(const std::string& mesh = "airfoil.msh", Inner inner = Inner::LuSgs) {
  SolverOptions opt;
  if (inner == Inner::Converged) opt.linear_solver = LinearSolverKind::BlockImplicit;
  opt.cfl = 5;
  opt.cfl_max = 500;
  opt.cfl_growth = 1.2;
  opt.cfl_inner = 1e3;
  FreeStream inf;
  inf.rho = 1;
  inf.p = 1 / 1.4;
  inf.V = {kU, 0, 0};
  Solver s(readGmsh(meshPath(mesh)), opt, inf);
  s.setBoundary("inflow", BoundaryKind::SupersonicInflow);
  s.setBoundary("outflow", BoundaryKind::SupersonicOutflow);
  s.setBoundary("farfield", BoundaryKind::FarField);
  s.setBoundary("wall", BoundaryKind::SlipWall);
  s.setBoundary("symmetry", BoundaryKind::Symmetry);
  return s;
}

// Lift and nose-up moment coefficients of the wall (per unit span).
std::pair<double, double> liftAndMoment(const Solver& s) {
  const Loads L = s.loads({"wall"}, {kPivot, 0, 0}, s.freeStream().p);
  const double q = 0.5 * kU * kU;
  return {L.force[1] / (kSpan * q * kChord), -L.moment[2] / (kSpan * q * kChord * kChord)};
}

// Steady lift and moment slopes of the section (Euler, same mesh) at the amplitude's incidence.
Coefficients steadySlopes(const std::string& mesh = "airfoil.msh") {
  Solver s = airfoil(mesh);
  std::vector<double> x = s.geometry().x();
  const RigidTransform T = RigidTransform::about({kPivot, 0, 0}, {0, 0, 1}, -kAmplitude);
  for (std::size_t i = 0; i < x.size() / 3; ++i) {
    const Vec3 y = T.apply({x[3 * i], x[3 * i + 1], x[3 * i + 2]});
    for (int k = 0; k < 3; ++k) x[3 * i + k] = y[k];
  }
  s.setNodePositions(x);
  EXPECT_TRUE(s.solveSteady(800, 8).converged);
  const auto [cl, cm] = liftAndMoment(s);
  return {cl / kAmplitude, cm / kAmplitude};
}

// First harmonic of lift and moment per unit pitch, alpha = alpha_0 sin(omega t) from the steady
// solution at zero incidence, `per` steps per period, fitted over the last period.
Coefficients pitchingRun(double k, double periods, int per, const std::string& mesh = "airfoil.msh",
                         Inner inner_solver = Inner::LuSgs) {
  Solver s = airfoil(mesh, inner_solver);
  const auto st = s.solveSteady(500, 5);
  EXPECT_TRUE(st.converged);
  const double omega = k * kU / (0.5 * kChord), T = 2 * M_PI / omega;
  const int n_steps = static_cast<int>(std::lround(periods * per));
  const double dt = T / per;
  s.startUnsteady();
  cplx a = 0, l = 0, m = 0;
  int inner = 0;
  double worst = 0;
  for (int n = 1; n <= n_steps; ++n) {
    const double t = n * dt, alpha = kAmplitude * std::sin(omega * t);
    // Nose up = clockwise about +z (x downstream, y up).
    s.setNextRigidTransform(RigidTransform::about({kPivot, 0, 0}, {0, 0, 1}, -alpha));
    const auto r = inner_solver == Inner::Converged ? s.step(dt, 40, 5) : s.step(dt, 40, 4);
    inner += r.inner;
    worst = std::max(worst, r.residual / r.residual0);
    if (n > n_steps - per) {
      const cplx e = std::exp(cplx(0, -omega * t));
      const auto [cl, cm] = liftAndMoment(s);
      a += alpha * e;
      l += cl * e;
      m += cm * e;
    }
  }
  std::printf("k = %.2f: %d steps, %.1f inner iterations per step, worst residual drop %.1e\n", k, n_steps,
              double(inner) / n_steps, worst);
  return {l / a, m / a};
}

double phaseDeg(cplx z) {
  return std::arg(z) * 180 / M_PI;
}

// Lift against the theory, and the moment's unsteady part: its amplitude when `moment`, its phase
// too when `moment_phase` (see the k = 0.1 tests).
void compare(double k, double periods, bool moment, bool moment_phase = true, const std::string& mesh = "airfoil.msh",
             Inner inner = Inner::LuSgs) {
  const Coefficients th = flatPlateTheory(k), cfd = pitchingRun(k, periods, 40, mesh, inner), st = steadySlopes(mesh);
  // Busemann's second-order thickness term moves the steady centre of pressure of the 3 % section
  // (in-phase moment 4 C2 tau / 3 per unit pitch about mid-chord; lift unchanged to that order).
  const double beta2 = kMach * kMach - 1;
  const double C2 = (2.4 * std::pow(kMach, 4) - 4 * beta2) / (4 * beta2 * beta2);
  std::printf("k = %.2f: CL/alpha theory %.4f at %.2f deg, Euler %.4f at %.2f deg (%.2f %%, %.2f deg)\n", k,
              std::abs(th.CL), phaseDeg(th.CL), std::abs(cfd.CL), phaseDeg(cfd.CL),
              100 * (std::abs(cfd.CL) / std::abs(th.CL) - 1), phaseDeg(cfd.CL / th.CL));
  std::printf(
      "  CM/alpha theory %.4f at %.2f deg, Euler %.4f at %.2f deg; steady Euler slopes CL %.4f, CM %.4f "
      "(Busemann thickness term %.4f)\n",
      std::abs(th.CM), phaseDeg(th.CM), std::abs(cfd.CM), phaseDeg(cfd.CM), st.CL.real(), st.CM.real(),
      4 * C2 * 0.03 / 3);
  const cplx dth = th.CM - flatPlateTheory(1e-6).CM, dcfd = cfd.CM - st.CM;
  std::printf(
      "  unsteady part of CM/alpha (minus the steady slope): theory %.4f at %.2f deg, Euler %.4f at %.2f "
      "deg (%.2f %%, %.2f deg)\n",
      std::abs(dth), phaseDeg(dth), std::abs(dcfd), phaseDeg(dcfd), 100 * (std::abs(dcfd) / std::abs(dth) - 1),
      phaseDeg(dcfd / dth));
  EXPECT_NEAR(std::abs(cfd.CL) / std::abs(th.CL), 1.0, 0.05);
  EXPECT_NEAR(phaseDeg(cfd.CL / th.CL), 0.0, 3.0);
  if (!moment) return;
  EXPECT_NEAR(std::abs(dcfd) / std::abs(dth), 1.0, 0.05);
  if (moment_phase) {
    EXPECT_NEAR(phaseDeg(dcfd / dth), 0.0, 3.0);
  }
}
}  // namespace

TEST(AeroPitching, TheoryReducesToAckeretWhenSteady) {
  const Coefficients c = flatPlateTheory(1e-6);
  EXPECT_NEAR(c.CL.real(), 4 / std::sqrt(3.0), 1e-5);
  EXPECT_NEAR(std::abs(c.CM), 0.0, 1e-5);  // centre of pressure at mid-chord
}

TEST(AeroPitching, FlatPlateTheoryAtK05) {
  compare(0.5, 2.0, true);
}

// At k = 0.1 the flat plate's unsteady moment about mid-chord is small (0.026 per radian, mostly
// pitch damping, -84 deg) and lags the motion by the flow's convection over the chord: 40 LU-SGS
// inner iterations (one decade) leave the flow behind the grid and give 0.018 at -61 deg; the
// inner iterations are converged here. The 3 % section's moment then has the plate's amplitude but
// leads it by 8 deg, a thickness effect (the 0.75 % section below: 2.5 deg, and the difference
// scales with the thickness; docs/theory.md): the phase is asserted on the thin section.
TEST(AeroPitching, FlatPlateTheoryAtK01) {
  compare(0.1, 1.25, true, false, "airfoil.msh", Inner::Converged);
}

TEST(AeroPitching, ThinSectionMomentAtK01) {
  compare(0.1, 1.25, true, true, "airfoil_thin.msh", Inner::Converged);
}

#ifdef AERO_PITCHING_FINE
// Opt-in (-DFLEXFLIGHT_AERO_PITCHING_FINE=ON, about two CPU minutes): the thin section on the grid
// refined twice (airfoil spacing 0.01, far field 0.04) comes closer to the plate.
TEST(AeroPitching, ThinSectionMomentAtK01FineGrid) {
  const Coefficients th = flatPlateTheory(0.1),
                     cfd = pitchingRun(0.1, 1.25, 40, "airfoil_thin_fine.msh", Inner::Converged),
                     st = steadySlopes("airfoil_thin_fine.msh");
  const cplx dth = th.CM - flatPlateTheory(1e-6).CM, dcfd = cfd.CM - st.CM;
  std::printf("fine grid, 0.75 %% section, k = 0.1: CL %.2f %%, %.2f deg; unsteady CM %.2f %%, %.2f deg\n",
              100 * (std::abs(cfd.CL) / std::abs(th.CL) - 1), phaseDeg(cfd.CL / th.CL),
              100 * (std::abs(dcfd) / std::abs(dth) - 1), phaseDeg(dcfd / dth));
  EXPECT_NEAR(std::abs(cfd.CL) / std::abs(th.CL), 1.0, 0.02);
  EXPECT_NEAR(phaseDeg(cfd.CL / th.CL), 0.0, 1.0);
  EXPECT_NEAR(std::abs(dcfd) / std::abs(dth), 1.0, 0.03);
  EXPECT_NEAR(phaseDeg(dcfd / dth), 0.0, 2.0);
}
#endif

TEST(AeroPitching, QuasiSteadyLiftSlopeAtK001) {
  const Coefficients st = steadySlopes();
  const Coefficients q = pitchingRun(0.01, 1.0, 80);
  std::printf("steady lift slope %.4f (Ackeret 4/beta = %.4f), k = 0.01: |CL/alpha| %.4f (%.2f %%), phase %.2f deg\n",
              st.CL.real(), 4 / std::sqrt(3.0), std::abs(q.CL), 100 * (std::abs(q.CL) / st.CL.real() - 1),
              phaseDeg(q.CL));
  EXPECT_NEAR(std::abs(q.CL) / st.CL.real(), 1.0, 0.01);
  EXPECT_NEAR(st.CL.real() / (4 / std::sqrt(3.0)), 1.0, 0.03);
}
