// One co-simulation of the flexible pendulum through the master library (flexflight run), its
// CSV and summary; shared by the pendulum tests (against the oracle and against CalculiX).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "flexflight/master/results.hpp"
#include "flexflight/master/run.hpp"

namespace flexflight::test {

// A number of summary.json: the first "key": after the object "section":.
inline double jsonNumber(const std::filesystem::path& file, const std::string& section, const std::string& key) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const auto sec = s.find("\"" + section + "\":");
  const auto p = sec == std::string::npos ? sec : s.find("\"" + key + "\":", sec);
  if (p == std::string::npos) throw std::runtime_error(file.string() + ": no " + section + "." + key);
  return std::strtod(s.c_str() + p + key.size() + 3, nullptr);
}

inline std::filesystem::path makeTempDir(const std::string& stem) {
  std::string t = (std::filesystem::temp_directory_path() / (stem + "_XXXXXX")).string();
  if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
  return t;
}

struct MasterRun {
  master::ResultTable csv;
  double iterationsPerStep = 0, maxIterations = 0, wallSeconds = 0;
};

inline MasterRun runThroughMaster(const std::filesystem::path& ssd) {
  const std::filesystem::path out = makeTempDir("ff_pendulum");
  master::RunOptions opt;
  opt.scenario = ssd;
  opt.outDir = out;
  opt.fmuDir = FLEXFLIGHT_FMU_DIR;
  opt.plot = false;
  std::ostringstream log, err;
  if (master::runScenario(opt, log, err) != 0) throw std::runtime_error("flexflight run failed: " + err.str());
  MasterRun r;
  r.csv = master::readResultTable(out / "results.csv");
  r.iterationsPerStep = jsonNumber(out / "summary.json", "convergence", "iterationsPerStep");
  r.maxIterations = jsonNumber(out / "summary.json", "convergence", "maxIterations");
  r.wallSeconds = jsonNumber(out / "summary.json", "result", "wallSeconds");
  std::cout << log.str();
  std::filesystem::remove_all(out);
  return r;
}

}  // namespace flexflight::test
