// Running a co-simulation: the time loop (simulate, library flexflight_algorithms) and the whole
// `flexflight run` command (runScenario, library flexflight_run: scenario -> FMUs -> CSV/plot).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "flexflight/master/algorithm.hpp"
#include "flexflight/master/csv_writer.hpp"

namespace flexflight::master {

struct SimulationSettings {
  Ticks start = 0;
  Ticks stop = 0;
  Ticks step = 0;
  Ticks outputInterval = 0;  // 0: a row after every step
};

struct SimulationResult {
  std::uint64_t steps = 0;   // completed macro steps
  Ticks tEnd = 0;            // time reached
  double wallSeconds = 0.0;
  bool ok = true;
  std::string error;         // the first error, if !ok
};

// Initializes the system, writes the t0 row, then steps with `algorithm` until settings.stop
// (the last step is shortened to land on stop exactly), writing rows at every output instant
// and at the end. An Error stops the run: the result carries it; the rows written so far
// stay in the CSV. Slaves are terminated only after a successful run.
SimulationResult simulate(System& system, CouplingAlgorithm& algorithm, const std::vector<StartValue>& starts,
                          const SimulationSettings& settings, CsvWriter& csv);

// Options of `flexflight run` (command-line values override the scenario's).
struct RunOptions {
  std::filesystem::path scenario;
  std::filesystem::path outDir = "flexflight-out";
  std::optional<double> stopTime;
  std::optional<double> step;
  std::optional<std::string> algorithm;
  std::optional<std::filesystem::path> fmuDir;  // fallback folder for FMU files (ScenarioOptions)
  bool plot = true;                             // results.png via scripts/plot_csv.py if possible
};

// The `run` command: returns the process exit code (0 success, 1 scenario or runtime error).
// Writes outDir/results.csv (and results.png); progress and the summary go to out, errors to err.
int runScenario(const RunOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flexflight::master
