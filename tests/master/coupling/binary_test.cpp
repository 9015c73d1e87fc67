// Through the flexflight binary:
// - checkpoint / SIGKILL / resume: a run killed (SIGKILL) after a checkpoint exists and resumed
//   with `run --resume DIR` gives a results.csv bitwise identical to an uninterrupted run
//   (implicit coupling with IQN-ILS reuse, so the master's own state matters too);
// - an FMU that crashes (SIGSEGV, SIGFPE) inside fmi2DoStep: exit 1, the component and time
//   named, the rows before the crash in the CSV.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "flexflight/master/checkpoint.hpp"
#include "flexflight/master/results.hpp"
#include "rigid_scenario.hpp"
#include "spawn.hpp"

using namespace flexflight::master;
using fftest::slurp;
using fftest::spawn;
using fftest::waitExit;
namespace fs = std::filesystem;

namespace {

const fs::path kFmus = FLEXFLIGHT_TEST_FMU_DIR;

}  // namespace

TEST(Checkpoint, KilledAndResumedRunGivesTheSameCsvBitwise) {
  const fs::path dir = fftest::tempDir();
  const std::map<std::string, std::string> master{{"algorithm", "implicit"},  {"acceleration", "iqn-ils"},
                                                  {"extrapolation", "linear"}, {"relTol", "1e-9"},
                                                  {"outputInterval", "0.01"},  {"checkpointSteps", "2000"}};
  const fs::path ssd = fftest::writeRigidScenario(dir, kFmus, fftest::heavy(4), master, 60.0, 0.001);

  // uninterrupted reference
  const pid_t ref = spawn({"run", ssd.string(), "--out", (dir / "ref").string(), "--no-plot", "--quiet"}, dir / "ref.log");
  ASSERT_GT(ref, 0);
  ASSERT_EQ(waitExit(ref), 0) << slurp(dir / "ref.log");

  // killed once a checkpoint exists (and well before the end)
  const fs::path out = dir / "run";
  const pid_t pid = spawn({"run", ssd.string(), "--out", out.string(), "--no-plot", "--quiet"}, dir / "run.log");
  ASSERT_GT(pid, 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(out / kCheckpointFile) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  std::this_thread::sleep_for(std::chrono::milliseconds(60));  // let it run past the checkpoint
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  bool signaled = false;
  waitExit(pid, &signaled);
  ASSERT_TRUE(signaled) << "the run finished before it could be killed; make it longer\n" << slurp(dir / "run.log");
  const Checkpoint c = readCheckpoint(out / kCheckpointFile);
  EXPECT_GT(c.t, 0);
  EXPECT_LT(c.t, 60LL * 1'000'000'000);
  EXPECT_EQ(c.steps % 2000, 0u);
  const auto killedSize = fs::file_size(out / "results.csv");
  EXPECT_GE(killedSize, c.csvBytes);  // rows after the checkpoint that the resume must drop

  const pid_t res = spawn({"run", "--resume", out.string(), "--no-plot", "--quiet"}, dir / "resume.log");
  ASSERT_EQ(waitExit(res), 0) << slurp(dir / "resume.log");
  EXPECT_NE(slurp(dir / "resume.log").find("resuming from"), std::string::npos);
  const std::string a = slurp(dir / "ref" / "results.csv"), b = slurp(out / "results.csv");
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "resumed CSV differs from the uninterrupted run";
  EXPECT_EQ(readResultTable(out / "results.csv").rows.size(), 6001u);
  std::printf("killed at a checkpoint at t = %.3f s (CSV %zu bytes, %llu at the checkpoint); resumed CSV identical: %s\n",
              toSeconds(c.t), static_cast<std::size_t>(killedSize), static_cast<unsigned long long>(c.csvBytes), a == b ? "yes" : "no");
  fs::remove_all(dir);
}

TEST(Checkpoint, ResumeWithoutCheckpointIsAClearError) {
  const fs::path dir = fftest::tempDir();
  const pid_t pid = spawn({"run", "--resume", dir.string()}, dir / "log");
  EXPECT_EQ(waitExit(pid), 1);
  EXPECT_NE(slurp(dir / "log").find("checkpoint.ffc: no checkpoint here"), std::string::npos) << slurp(dir / "log");
  fs::remove_all(dir);
}

namespace {
fs::path writeCrashy(const fs::path& dir, bool fpe) {
  std::ofstream f(dir / "crash.ssd");
  f << R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="crash_run"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:ff="http://flexflight.org/master">
  <ssd:System name="crash_run">
    <ssd:Elements>
      <ssd:Component name="oscillator" source=")"
    << (kFmus / "mass.fmu").string() << R"("/>
      <ssd:Component name="buggy" source=")"
    << (kFmus / "crashy.fmu").string() << R"("/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="oscillator" startConnector="x" endElement="buggy" endConnector="u"/>
    </ssd:Connections>
    <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
      <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
        <ssv:Parameter name="oscillator.k0"><ssv:Real value="1"/></ssv:Parameter>
        <ssv:Parameter name="oscillator.x0"><ssv:Real value="1"/></ssv:Parameter>
        <ssv:Parameter name="buggy.t_fail"><ssv:Real value="0.5"/></ssv:Parameter>
        <ssv:Parameter name="buggy.discard"><ssv:Boolean value=")"
    << (fpe ? "true" : "false") << R"("/></ssv:Parameter>
      </ssv:Parameters></ssv:ParameterSet>
    </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1">
    <ssd:Annotations><ssc:Annotation type="org.flexflight.master">
      <ff:Master stepSize="0.1"/>
    </ssc:Annotation></ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
)";
  return dir / "crash.ssd";
}
}  // namespace

TEST(Crash, FmuCrashingInDoStepIsNamedAndTheRowsAreKept) {
  for (bool fpe : {false, true}) {
    const fs::path dir = fftest::tempDir();
    const pid_t pid = spawn({"run", writeCrashy(dir, fpe).string(), "--out", (dir / "out").string(), "--no-plot"}, dir / "log");
    EXPECT_EQ(waitExit(pid), 1);
    const std::string log = slurp(dir / "log");
    EXPECT_NE(log.find(std::string("error: component 'buggy' crashed (") + (fpe ? "SIGFPE" : "SIGSEGV") +
                       ") in fmi2DoStep from t = 0.500000000 s"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("the results computed before the crash are in " + (dir / "out" / "results.csv").string()), std::string::npos) << log;
    const ResultTable t = readResultTable(dir / "out" / "results.csv");
    ASSERT_EQ(t.rows.size(), 6u);  // t = 0 .. 0.5
    EXPECT_NEAR(t.rows.back()[0], 0.5, 1e-15);
    EXPECT_NEAR(t.rows.back()[t.column("oscillator.x")], std::cos(0.5), 1e-6);
    fs::remove_all(dir);
  }
}
