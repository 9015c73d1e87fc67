// `flexflight run`: scenario -> FMUs -> validated system -> time loop -> CSV, summary, plot.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <memory>

#include "flexflight/master/error.hpp"
#include "flexflight/master/fmu_slave.hpp"
#include "flexflight/master/run.hpp"
#include "flexflight/master/scenario.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace flexflight::master {
namespace {

// scripts/plot_csv.py: $FLEXFLIGHT_PLOT_SCRIPT, else the source tree compiled in.
fs::path plotScript() {
  if (const char* env = std::getenv("FLEXFLIGHT_PLOT_SCRIPT")) return env;
  return fs::path(FLEXFLIGHT_SOURCE_DIR) / "scripts" / "plot_csv.py";
}

// Runs `python plot_csv.py CSV PNG`; returns its exit status (127: could not start).
int spawnPlot(std::string python, const fs::path& script, const fs::path& csv, const fs::path& png, bool quiet) {
  std::string s = script.string(), c = csv.string(), p = png.string();
  char* argv[] = {python.data(), s.data(), c.data(), p.data(), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, python.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return 127;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// python3 from PATH first; if it lacks matplotlib (exit 3: e.g. a pyenv interpreter), the
// system's /usr/bin/python3, where Debian's python3-matplotlib lives.
int runPlot(const fs::path& script, const fs::path& csv, const fs::path& png) {
  const bool fallback = fs::exists("/usr/bin/python3");
  int rc = spawnPlot("python3", script, csv, png, fallback);
  if ((rc == 3 || rc == 127) && fallback) rc = spawnPlot("/usr/bin/python3", script, csv, png, false);
  return rc;
}

std::string seconds(double t) {
  std::ostringstream s;
  s << std::setprecision(10) << t << " s";
  return s.str();
}

// Only the FMUs' own warnings and discards go to the console: an error's message travels in the
// Error the slave throws, and the importer's restatements (category "flexflight") of a warning
// or discard repeat what the FMU said.
LogSink warningSink(std::ostream& err) {
  return [&err](const LogRecord& r) {
    if ((r.level == LogLevel::warning || r.level == LogLevel::discard) && r.category != "flexflight")
      err << "[" << r.instance << "] " << toString(r.level) << " " << r.category << ": " << r.message << "\n";
  };
}

// Logging on for the problem categories the FMU declares, so that a warning or a discarded step
// carries the FMU's reason; informational categories stay off (cost, noise).
FmuSlaveOptions problemLogging(const ModelDescription& md) {
  FmuSlaveOptions o;
  for (const auto& c : md.logCategories)
    if (c.name == "logStatusWarning" || c.name == "logStatusDiscard" || c.name == "logStatusError" ||
        c.name == "logStatusFatal")
      o.logCategories.push_back(c.name);
  o.loggingOn = !o.logCategories.empty();
  return o;
}

}  // namespace

int runScenario(const RunOptions& opt, std::ostream& out, std::ostream& err) {
  std::vector<std::unique_ptr<FmuSlave>> slaves;
  try {
    ScenarioOptions so;
    so.fmuDir = opt.fmuDir ? *opt.fmuDir : fs::path(FLEXFLIGHT_DEFAULT_FMU_DIR);
    const Scenario sc = readScenario(opt.scenario, so);

    // One unpacked FMU per file, one instance per component.
    std::map<fs::path, std::shared_ptr<Fmu>> fmus;
    ComponentVariables vars;
    for (const auto& c : sc.components) {
      auto& fmu = fmus[c.fmuPath];
      try {
        if (!fmu) fmu = Fmu::open(c.fmuPath.string());
        slaves.push_back(fmu->instantiate(c.name, warningSink(err), problemLogging(fmu->modelDescription())));
      } catch (const Error& e) {
        throw Error(c.where.str() + ": component '" + c.name + "': " + e.what());
      }
      vars[c.name] = &slaves.back()->variables();
    }
    validateScenario(sc, vars);

    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < sc.components.size(); ++i) index[sc.components[i].name] = i;
    std::vector<Coupling> couplings;
    for (const auto& k : sc.connections) {
      const std::size_t a = index.at(k.startElement), b = index.at(k.endElement);
      const auto* from = findVariable(slaves[a]->variables(), k.startConnector);
      const auto* to = findVariable(slaves[b]->variables(), k.endConnector);
      couplings.push_back({a, b, from->vr, to->vr, from->type, k.str()});
    }
    std::vector<StartValue> starts;
    for (std::size_t i = 0; i < sc.components.size(); ++i)
      for (const auto& p : sc.components[i].parameters) {
        const auto* v = findVariable(slaves[i]->variables(), p.variable);
        starts.push_back({i, v->vr, v->type, p.value, sc.components[i].name + "." + p.variable + " (" + p.where.str() + ")"});
      }
    std::vector<OutputColumn> columns;
    if (sc.master.outputs.empty()) {
      for (std::size_t i = 0; i < slaves.size(); ++i)
        for (const auto& v : slaves[i]->variables())
          if (v.causality == Causality::output) columns.push_back({i, v.vr, v.type, sc.components[i].name + "." + v.name});
    } else {
      for (const auto& o : sc.master.outputs) {
        const std::size_t i = index.at(o.component);
        const auto* v = findVariable(slaves[i]->variables(), o.variable);
        columns.push_back({i, v->vr, v->type, o.str()});
      }
    }

    const std::optional<double> h = opt.step ? opt.step : sc.master.stepSize;
    if (!h) throw Error(sc.file.string() + ": no step size: set stepSize in the ff:Master annotation or pass --step");
    const std::optional<double> stop = opt.stopTime ? opt.stopTime : sc.stopTime;
    if (!stop) throw Error(sc.file.string() + ": no stop time: set stopTime in ssd:DefaultExperiment or pass --stop-time");
    if (*stop <= sc.startTime)
      throw Error("stop time " + seconds(*stop) + " must be greater than the start time " + seconds(sc.startTime));
    if (*h <= 0) throw Error("step size " + seconds(*h) + " must be > 0");
    SimulationSettings ss;
    ss.start = toTicks(sc.startTime, "startTime");
    ss.stop = toTicks(*stop, "stop time");
    ss.step = toTicks(*h, "step size");
    if (sc.master.outputInterval) {
      ss.outputInterval = toTicks(*sc.master.outputInterval, "outputInterval");
      if (ss.outputInterval % ss.step != 0)
        throw Error(sc.master.where.str() + ": outputInterval " + seconds(*sc.master.outputInterval) +
                    " is not a multiple of the step size " + seconds(*h));
    }
    auto algorithm = makeAlgorithm(opt.algorithm ? *opt.algorithm : sc.master.algorithm);

    std::vector<Slave*> order;
    for (auto& s : slaves) order.push_back(s.get());
    System system(order, couplings);
    std::error_code ec;
    fs::create_directories(opt.outDir, ec);
    if (ec) throw Error(opt.outDir.string() + ": cannot create the output directory: " + ec.message());
    const fs::path csvPath = opt.outDir / "results.csv";
    CsvWriter csv(csvPath, columns);

    out << "flexflight run: " << sc.file.string() << " (" << sc.components.size() << " components, "
        << sc.connections.size() << " connections), " << algorithm->name() << ", h = " << seconds(*h) << ", t = "
        << seconds(sc.startTime) << " .. " << seconds(*stop) << "\n";
    const SimulationResult r = simulate(system, *algorithm, starts, ss, csv);

    out << (r.ok ? "completed" : "FAILED") << ": " << r.steps << " steps to t = " << seconds(toSeconds(r.tEnd)) << " in "
        << std::setprecision(3) << r.wallSeconds << " s wall time; " << csv.rows() << " rows in " << csvPath.string() << "\n";
    if (csv.rows() > 0) {
      const std::size_t n = std::min<std::size_t>(columns.size(), 12);
      out << "final values:\n";
      for (std::size_t k = 0; k < n; ++k)
        if (columns[k].type != VarType::String)
          out << "  " << std::left << std::setw(28) << columns[k].header << " " << std::setprecision(10) << csv.lastValues()[k] << "\n";
      if (n < columns.size()) out << "  ... (" << columns.size() - n << " more columns in the CSV)\n";
    }
    if (!r.ok) {
      err << "error: " << r.error << "\n";
      err << "the results computed up to t = " << seconds(toSeconds(r.tEnd)) << " are in " << csvPath.string() << "\n";
      return 1;
    }
    if (opt.plot) {
      const fs::path script = plotScript();
      const fs::path png = opt.outDir / "results.png";
      if (!fs::exists(script)) {
        out << "plot skipped: " << script.string() << " not found (set FLEXFLIGHT_PLOT_SCRIPT)\n";
      } else {
        out.flush();  // the script writes to the same terminal
        const int rc = runPlot(script, csvPath, png);
        if (rc == 0) out << "plot: " << png.string() << "\n";
        else if (rc == 127) out << "plot skipped: python3 not found\n";
        else out << "plot skipped: " << script.string() << " failed (exit " << rc << "; is python3-matplotlib installed?)\n";
      }
    }
    return 0;
  } catch (const Error& e) {
    err << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace flexflight::master
