// Timed driver: wall time of `flexflight run` (in-process) on the rigid pair rigid_a + rigid_b
// (4 connections, n_sub = 1 so that the FMUs cost almost nothing), 100 000 macro steps, for
// the algorithms and the state-saving options; prints us per step and per connection-step.
// Usage: bench_master [steps]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "flexflight/master/run.hpp"
#include "rigid_scenario.hpp"

using namespace flexflight::master;

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 100000;
  const double h = 1e-4;
  fftest::Rigid p;
  p.nSub = 1;
  p.m2 = 0.2;  // r = 0.2: linear extrapolation around the algebraic loop is stable only for r < 1/3
  p.k2 = 1;
  struct Case {
    const char* label;
    std::map<std::string, std::string> master;
  };
  const Case cases[] = {
      {"gauss-seidel, no state saving", {{"retryDiscard", "false"}}},
      {"gauss-seidel, states saved per step (discard retry)", {}},
      {"jacobi, no state saving", {{"algorithm", "jacobi"}, {"retryDiscard", "false"}}},
      {"gauss-seidel + linear extrapolation", {{"extrapolation", "linear"}, {"retryDiscard", "false"}}},
      {"implicit iqn-ils", {{"algorithm", "implicit"}, {"relTol", "1e-8"}}},
  };
  std::printf("%-52s %12s %12s %14s %12s\n", "case", "wall [s]", "us/step", "us/conn-step", "it/step");
  for (const auto& c : cases) {
    const auto dir = fftest::tempDir("ff_bench");
    auto m = c.master;
    m["outputInterval"] = "1";  // few rows: measure the coupling, not the CSV
    RunOptions opt;
    opt.scenario = fftest::writeRigidScenario(dir, FLEXFLIGHT_TEST_FMU_DIR, p, m, static_cast<double>(steps) * h, h);
    opt.outDir = dir / "out";
    opt.plot = false;
    std::ostringstream out, err;
    const auto w0 = std::chrono::steady_clock::now();
    const int rc = runScenario(opt, out, err);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    if (rc != 0) {
      std::fprintf(stderr, "%s: failed: %s\n", c.label, err.str().c_str());
      return 1;
    }
    const double it = fftest::jsonValue(opt.outDir / "summary.json", "iterationsPerStep");
    std::printf("%-52s %12.3f %12.3f %14.3f %12.2f\n", c.label, wall, 1e6 * wall / steps, 1e6 * wall / steps / 4.0, it);
    std::filesystem::remove_all(dir);
  }
  return 0;
}
