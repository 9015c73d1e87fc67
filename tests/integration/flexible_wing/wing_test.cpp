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
#include <regex>
#include <sstream>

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

WingRun runWing(const std::string& algorithm, double stop) {
  const fs::path out = fs::temp_directory_path() / ("ff_wing_" + algorithm + "_" + std::to_string(getpid()));
  fs::remove_all(out);
  RunOptions opt;
  opt.scenario = fs::path(FLEXFLIGHT_SOURCE_DIR) / "examples" / "flexible_wing" / "wing.ssd";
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
  if (std::regex_search(json, m, std::regex("\"iterationsPerStep\": ([0-9.eE+-]+)"))) r.iterationsPerStep = std::stod(m[1]);
  fs::remove_all(out);
  return r;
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
    const double dGs = relativeDifference(gs.table, implicit.table, c), dJ = relativeDifference(jacobi.table, implicit.table, c);
    std::cout << c << ": max difference to implicit, relative to its amplitude: Gauss-Seidel " << dGs << ", Jacobi " << dJ
              << "\n";
    EXPECT_LT(dGs, 0.01) << c;
    EXPECT_LT(dJ, 0.02) << c;
    EXPECT_GT(dJ, 1e-6) << c;  // different schemes, different (first-order) coupling errors
  }
}
