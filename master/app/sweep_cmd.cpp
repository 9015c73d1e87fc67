// `flexflight sweep SCENARIO --param comp.var=v1,v2,... [--param ...] [--jobs N] [--out DIR] ...`
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "flexflight/master/error.hpp"
#include "flexflight/master/sweep.hpp"

namespace flexflight::app {

namespace {
constexpr const char* kSweepUsage =
    "usage: flexflight sweep SCENARIO.ssd --param comp.var=v1,v2,... [--param ...] [options]\n"
    "\n"
    "Runs the scenario once for every combination of the parameter values (a grid over all\n"
    "--param lists), each run a `flexflight run` child process in DIR/run_NNNN/ (scenario.ssd,\n"
    "results.csv, log.txt), and collects DIR/sweep.csv: run, parameter values, exit_status and\n"
    "the final value of every results column (or of the --outputs columns).\n"
    "\n"
    "options:\n"
    "  --param comp.var=v1,v2,...  a parameter (or input) and its values (repeatable)\n"
    "  --jobs N           runs in parallel (default 1)\n"
    "  --out DIR          output directory (default ./flexflight-sweep)\n"
    "  --outputs A,B,...  results.csv columns for the table (default: all)\n"
    "  --stop-time T, --step H, --algorithm A, --fmu-dir DIR   passed to every run\n"
    "  -h, --help         this text\n"
    "\n"
    "Exit status: 0 every run succeeded; 1 a run failed or an error; 2 usage error.\n";

int usage(const std::string& msg) {
  std::cerr << "flexflight: " << msg << "\n\n" << kSweepUsage;
  return 2;
}

bool positive(const std::string& s, double& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && errno == 0 && std::isfinite(v) && v > 0;
}
}  // namespace

int sweepCommand(const std::vector<std::string>& args) {
  master::SweepOptions opt;
  bool haveScenario = false;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a == "-h" || a == "--help") {
        std::cout << kSweepUsage;
        return 0;
      }
      const bool takesValue = a == "--param" || a == "--jobs" || a == "--out" || a == "--outputs" ||
                              a == "--stop-time" || a == "--step" || a == "--algorithm" || a == "--fmu-dir";
      if (takesValue && i + 1 >= args.size()) return usage(a + " needs a value");
      if (a == "--param") {
        opt.parameters.push_back(master::parseSweepParameter(args[++i]));
      } else if (a == "--jobs") {
        double n = 0;
        if (!positive(args[++i], n) || n != std::floor(n) || n > 1024)
          return usage("--jobs " + args[i] + ": expected a whole number from 1 to 1024");
        opt.jobs = static_cast<int>(n);
      } else if (a == "--out") {
        opt.outDir = args[++i];
      } else if (a == "--outputs") {
        std::istringstream in(args[++i]);
        for (std::string c; std::getline(in, c, ',');)
          if (!c.empty()) opt.outputs.push_back(c);
      } else if (a == "--stop-time" || a == "--step") {
        double t = 0;
        if (!positive(args[++i], t)) return usage(a + " " + args[i] + ": expected a positive number of seconds");
        (a == "--step" ? opt.step : opt.stopTime) = t;
      } else if (a == "--algorithm") {
        opt.algorithm = args[++i];
      } else if (a == "--fmu-dir") {
        opt.fmuDir = std::filesystem::absolute(args[++i]);
      } else if (a.size() > 1 && a[0] == '-') {
        return usage("sweep: unknown option '" + a + "'");
      } else if (haveScenario) {
        return usage("sweep: more than one scenario given");
      } else {
        opt.scenario = a;
        haveScenario = true;
      }
    }
  } catch (const master::Error& e) {
    return usage(e.what());
  }
  if (!haveScenario) return usage("sweep: no scenario given");
  if (opt.parameters.empty()) return usage("sweep: no --param given");
  // The children are this very executable.
  std::error_code ec;
  opt.binary = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::cerr << "error: cannot find the flexflight executable (/proc/self/exe): " << ec.message() << "\n";
    return 1;
  }
  return master::runSweep(opt, std::cout, std::cerr);
}

}  // namespace flexflight::app
