// The flexible-wing example (examples/flexible_wing/wing.ssd, the README's main job): structure,
// flight and aero (piston theory) in a closed loop through the master, with each coupling
// algorithm. Checked: the loads at t0 are classical piston theory's (C_L = 4 alpha / beta with
// Van Dyke's linear term), the first response has the sign the physics says (lift up, tip up),
// and Gauss-Seidel (the paper's sequence: aero loads at t_n -> structure and flight -> aero at
// t_n+1), Jacobi and implicit coupling (IQN-ILS, iterating) give the same motion up to their
// coupling errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <utility>
#include <vector>

#include "flexflight/master/results.hpp"
#include "flexflight/master/run.hpp"

namespace fs = std::filesystem;
using namespace flexflight::master;

namespace {

struct WingRun {
  ResultTable table;
  double iterationsPerStep = 0;
  std::string log;
};

// The example (or a copy whose wing.ssv has `edits` applied: text replacements) with this algorithm.
WingRun runWing(const std::string& algorithm, double stop,
                const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  const fs::path out = fs::temp_directory_path() / ("ff_wing_" + algorithm + "_" + std::to_string(getpid()));
  fs::remove_all(out);
  RunOptions opt;
  const fs::path example = fs::path(FLEXFLIGHT_SOURCE_DIR) / "examples" / "flexible_wing";
  opt.scenario = example / "wing.ssd";
  const fs::path copy = fs::temp_directory_path() / ("ff_wing_copy_" + std::to_string(getpid()));
  if (!edits.empty()) {
    fs::remove_all(copy);
    fs::create_directories(copy);
    fs::copy_file(example / "wing.ssd", copy / "wing.ssd");
    std::ifstream in(example / "wing.ssv");
    std::string ssv((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const auto& [from, to] : edits) {
      const auto at = ssv.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) ssv.replace(at, from.size(), to);
    }
    std::ofstream(copy / "wing.ssv") << ssv;
    opt.scenario = copy / "wing.ssd";
  }
  opt.outDir = out;
  opt.stopTime = stop;
  opt.algorithm = algorithm;
  opt.fmuDir = fs::path(FLEXFLIGHT_FMU_DIR);
  opt.plot = false;
  std::ostringstream log, err;
  EXPECT_EQ(runScenario(opt, log, err), 0) << err.str();
  WingRun r;
  r.log = log.str();
  r.table = readResultTable(out / "results.csv");
  std::ifstream in(out / "summary.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::smatch m;
  if (std::regex_search(json, m, std::regex("\"iterationsPerStep\": ([0-9.eE+-]+)")))
    r.iterationsPerStep = std::stod(m[1]);
  fs::remove_all(out);
  fs::remove_all(copy);
  return r;
}

// Mean ratio of successive peak-to-peak amplitudes of a column per half cycle (after the first).
double halfCycleRatio(const ResultTable& t, const std::string& column) {
  const std::size_t k = t.column(column);
  std::vector<double> ext;
  for (std::size_t i = 1; i + 1 < t.rows.size(); ++i)
    if ((t.rows[i][k] - t.rows[i - 1][k]) * (t.rows[i + 1][k] - t.rows[i][k]) < 0) ext.push_back(t.rows[i][k]);
  EXPECT_GE(ext.size(), 5u);
  double log_sum = 0;
  int n = 0;
  for (std::size_t i = 2; i + 1 < ext.size(); ++i, ++n)
    log_sum += std::log(std::abs(ext[i + 1] - ext[i]) / std::abs(ext[i] - ext[i - 1]));
  return std::exp(log_sum / n);
}

// max |a - b| over the rows of one column, relative to max |b|.
double relativeDifference(const ResultTable& a, const ResultTable& b, const std::string& column) {
  const std::size_t k = b.column(column);
  double diff = 0, amplitude = 0;
  EXPECT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < std::min(a.rows.size(), b.rows.size()); ++i) {
    diff = std::max(diff, std::fabs(a.rows[i][k] - b.rows[i][k]));
    amplitude = std::max(amplitude, std::fabs(b.rows[i][k]));
  }
  return diff / amplitude;
}

}  // namespace

TEST(FlexibleWing, LoadsAtStartAreClassicalPistonTheory) {
  const WingRun r = runWing("gauss-seidel", 0.1);
  // 12 + 12 scalar connections and 8 vector connections (3 + 16 + 16 + 16 + 3 + 3 + 3 + 3 elements).
  EXPECT_NE(r.log.find("(3 components, 87 connections)"), std::string::npos) << r.log;
  const auto& t0 = r.table.rows.front();
  const double alpha = t0[r.table.column("flight.theta")], M = t0[r.table.column("aero.Mach")];
  EXPECT_NEAR(alpha, 3.14159265358979323846 / 180, 1e-15);
  EXPECT_EQ(M, 2.0);
  // Flat-plate lift of linear piston theory with Van Dyke's factor (Ackeret); the 4 % diamond
  // and the second- and third-order terms change it by < 0.5 %.
  EXPECT_NEAR(t0[r.table.column("aero.C_L")] / (4 * alpha / std::sqrt(M * M - 1)), 1.0, 0.005);
  // Lift up (F_aero.z < 0 in body axes, z down), nose-down moment about the pivot (it is ahead
  // of the centre of pressure at mid-chord), and the first bending response lifts the tip.
  EXPECT_LT(t0[r.table.column("aero.F_aero.z")], 0);
  EXPECT_LT(t0[r.table.column("aero.M_aero.y")], 0);
  double firstPeak = 0;
  for (const auto& row : r.table.rows)
    if (row[0] <= 0.08) firstPeak = std::min(firstPeak, row[r.table.column("structure.monitor[1].dz")]);
  EXPECT_LT(firstPeak, -0.01);  // m, up
}

TEST(FlexibleWing, GaussSeidelJacobiAndImplicitAgree) {
  const WingRun gs = runWing("gauss-seidel", 0.4), jacobi = runWing("jacobi", 0.4), implicit = runWing("implicit", 0.4);
  EXPECT_EQ(gs.iterationsPerStep, 1.0);
  EXPECT_GT(implicit.iterationsPerStep, 1.5);  // it iterates the loads of the later components
  for (const char* c : {"structure.monitor[1].dz", "flight.theta", "aero.Q[1]", "aero.M_aero.y"}) {
    const double dGs = relativeDifference(gs.table, implicit.table, c),
                 dJ = relativeDifference(jacobi.table, implicit.table, c);
    std::cout << c << ": max difference to implicit, relative to its amplitude: Gauss-Seidel " << dGs << ", Jacobi "
              << dJ << "\n";
    EXPECT_LT(dGs, 0.01) << c;
    EXPECT_LT(dJ, 0.02) << c;
    EXPECT_GT(dJ, 1e-6) << c;  // different schemes, different (first-order) coupling errors
  }
}

// The pitch oscillation of the example grows (about 1.4 % per half cycle): physics, not the
// coupling. Converged (implicit) coupling grows as much as Gauss-Seidel; the same wing with the
// aero FMU blind to the elastic modes (aero.n_modes = 0: rigid aerodynamics, the structure still
// inertially coupled) decays at the rate of its own aerodynamic pitch damping, fitted from the run
// (M_aero.y = a theta + b q, zeta = -b / (2 sqrt(-a I_yy))). The growth is the pitch-bending
// coupling (docs/scenarios.md): the bending that follows the pitch-induced lift adds a plunge
// velocity whose lift, behind the pivot, gives a nose-up moment in phase with the pitch rate.
TEST(FlexibleWing, PitchGrowthIsTheBendingCouplingNotTheCouplingScheme) {
  const WingRun gs = runWing("gauss-seidel", 4.0), implicit = runWing("implicit", 4.0);
  const double r_gs = halfCycleRatio(gs.table, "flight.theta"), r_imp = halfCycleRatio(implicit.table, "flight.theta");
  const std::vector<std::pair<std::string, std::string>> rigid_aero = {
      {R"(<ssv:Parameter name="aero.n_modes"><ssv:Integer value="4"/>)",
       R"(<ssv:Parameter name="aero.n_modes"><ssv:Integer value="0"/>)"}};
  const WingRun rigid = runWing("implicit", 4.0, rigid_aero), rigid_gs = runWing("gauss-seidel", 4.0, rigid_aero);
  const double r_rigid = halfCycleRatio(rigid.table, "flight.theta"),
               r_rigid_gs = halfCycleRatio(rigid_gs.table, "flight.theta");
  // Least-squares fit of the aerodynamic pitch moment of the rigid-aero run.
  const std::size_t kt = rigid.table.column("flight.theta"), kq = rigid.table.column("flight.q"),
                    km = rigid.table.column("aero.M_aero.y");
  double s11 = 0, s12 = 0, s22 = 0, b1 = 0, b2 = 0;
  for (const auto& row : rigid.table.rows) {
    const double th = row[kt], q = row[kq], M = row[km];
    s11 += th * th, s12 += th * q, s22 += q * q, b1 += th * M, b2 += q * M;
  }
  const double det = s11 * s22 - s12 * s12, a = (s22 * b1 - s12 * b2) / det, b = (s11 * b2 - s12 * b1) / det;
  const double I_yy = 10, zeta = -b / (2 * std::sqrt(-a * I_yy)),
               r_theory = std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));
  std::cout << "pitch amplitude ratio per half cycle: flexible " << r_imp << " (implicit), " << r_gs
            << " (Gauss-Seidel); rigid aerodynamics " << r_rigid << " (implicit), " << r_rigid_gs
            << " (Gauss-Seidel); aerodynamic pitch damping of the rigid wing: M = " << a << " theta + " << b
            << " q, zeta " << zeta << ", ratio " << r_theory << "\n";
  EXPECT_GT(r_imp, 1.005);
  EXPECT_LT(r_imp, 1.03);
  EXPECT_NEAR(r_gs, r_imp, 0.002);  // the coupling scheme's share is small
  EXPECT_LT(b, 0.0);                // the rigid wing's aerodynamics damp the pitch
  EXPECT_NEAR(r_rigid, r_theory, 3e-4);
  EXPECT_GT(r_rigid_gs, r_rigid);  // Gauss-Seidel's half-step lag of the loads eats part of it
  EXPECT_LT(r_rigid_gs, 1.0);
  // The bending mode alone (pitch clamped) is aerodynamically damped, beyond its 1 % structural
  // damping (exp(-0.01 pi) = 0.969 per half cycle): the elastic normal-wash has the right sign.
  const WingRun clamped = runWing("implicit", 1.0,
                                  {{R"(<ssv:Parameter name="flight.dof_mode"><ssv:Integer value="2"/>)",
                                    R"(<ssv:Parameter name="flight.dof_mode"><ssv:Integer value="5"/>)"}});
  const double r_bend = halfCycleRatio(clamped.table, "structure.eta[1]");
  std::cout << "bending, pitch clamped: ratio per half cycle " << r_bend << "\n";
  EXPECT_LT(r_bend, 0.9);
  EXPECT_GT(r_bend, 0.75);
}
