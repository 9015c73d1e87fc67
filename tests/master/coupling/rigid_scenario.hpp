// Scenario files for the coupling tests, written into a temporary directory: the rigidly
// coupled pair rigid_a (mass m1, spring k1, force input F; outputs x, v, a) + rigid_b (mass
// m2 attached rigidly, spring k2, damper c2; output F = -(m2 a + c2 v + k2 x)). Monolithic
// model: (m1 + m2) x'' + c2 x' + (k1 + k2) x = F0 cos(w t). Also the mass oscillator driving
// the crashy FMU (writeCrashScenario).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "flexflight/master/checkpoint.hpp"

namespace fftest {

namespace fs = std::filesystem;

inline fs::path tempDir(const char* tag = "ff_coupling") {
  std::string t = (fs::temp_directory_path() / (std::string(tag) + "_XXXXXX")).string();
  if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
  return t;
}

struct Rigid {
  double m1 = 1, k1 = 10, m2 = 0.5, k2 = 5, c2 = 0, F0 = 0, w = 0, x0 = 1, v0 = 0;
  int nSub = 20;
};

// Mass ratio r = m2/m1 = 2: explicit coupling of this pair is unstable, implicit must converge.
inline Rigid heavy(int nSub = 20) {
  Rigid p;
  p.m1 = 1;
  p.m2 = 2;
  p.k1 = 10;
  p.k2 = 20;
  p.c2 = 0.3;
  p.F0 = 5;
  p.w = 2;
  p.nSub = nSub;
  return p;
}

inline std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// The start of an SSD file up to its <ssd:System name="name">, with the namespaces the scenarios
// use.
inline std::string ssdBegin(const std::string& name) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name=")" +
         name + R"("
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:ff="http://flexflight.org/master">
  <ssd:System name=")" +
         name + R"(">
)";
}

// The end of an SSD file from </ssd:System>: the default experiment from 0 to stop, with the
// ff:Master attributes `master` (e.g. stepSize="0.1").
inline std::string ssdEnd(double stop, const std::string& master) {
  return R"(  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime=")" +
         num(stop) + R"(">
    <ssd:Annotations><ssc:Annotation type="org.flexflight.master">
      <ff:Master )" +
         master + R"(/>
    </ssc:Annotation></ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
)";
}

// master: extra ff:Master attributes, e.g. {{"algorithm","implicit"},{"acceleration","aitken"}}.
inline fs::path writeRigidScenario(const fs::path& dir, const fs::path& fmuDir, const Rigid& p,
                                   std::map<std::string, std::string> master, double stop, double step,
                                   const std::string& name = "rigid.ssd") {
  std::ostringstream m;
  if (!master.count("algorithm")) master["algorithm"] = "gauss-seidel";
  for (const auto& [k, v] : master) m << ' ' << k << "=\"" << v << '"';
  auto par = [](const std::string& n, double v) {
    return "<ssv:Parameter name=\"" + n + "\"><ssv:Real value=\"" + num(v) + "\"/></ssv:Parameter>\n";
  };
  std::ofstream f(dir / name);
  f << ssdBegin("rigid_pair") << R"(    <ssd:Elements>
      <ssd:Component name="a" source=")"
    << (fmuDir / "rigid_a.fmu").string() << R"("/>
      <ssd:Component name="b" source=")"
    << (fmuDir / "rigid_b.fmu").string() << R"("/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="x" endElement="b" endConnector="x"/>
      <ssd:Connection startElement="a" startConnector="v" endElement="b" endConnector="v"/>
      <ssd:Connection startElement="a" startConnector="a" endElement="b" endConnector="a"/>
      <ssd:Connection startElement="b" startConnector="F" endElement="a" endConnector="F"/>
    </ssd:Connections>
    <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
      <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
)" << par("a.m1", p.m1)
    << par("a.k1", p.k1) << par("a.F0", p.F0) << par("a.w", p.w) << par("a.x0", p.x0) << par("a.v0", p.v0)
    << "<ssv:Parameter name=\"a.n_sub\"><ssv:Integer value=\"" << p.nSub << "\"/></ssv:Parameter>\n"
    << par("b.m2", p.m2) << par("b.k2", p.k2) << par("b.c2", p.c2) << R"(      </ssv:Parameters></ssv:ParameterSet>
    </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
)" << ssdEnd(stop, "stepSize=\"" + num(step) + '"' + m.str() + " outputs=\"a.x,a.v,a.a,b.F\"");
  return dir / name;
}

// The run the checkpoint / SIGKILL / resume tests kill and resume: the heavy pair, implicit with
// IQN-ILS reuse (so that the master's own state matters too) and linear extrapolation, 60 s in
// steps of 1 ms, a row every 10 ms (6001 rows), a checkpoint every 2000 steps.
inline fs::path writeCheckpointedScenario(const fs::path& dir, const fs::path& fmuDir) {
  const std::map<std::string, std::string> master{{"algorithm", "implicit"},   {"acceleration", "iqn-ils"},
                                                  {"extrapolation", "linear"}, {"relTol", "1e-9"},
                                                  {"outputInterval", "0.01"},  {"checkpointSteps", "2000"}};
  return writeRigidScenario(dir, fmuDir, heavy(4), master, 60.0, 0.001);
}

// The checkpoint that a run of writeCheckpointedScenario, killed, left in `out`: written mid-run,
// at a multiple of 2000 steps.
inline flexflight::master::Checkpoint readMidRunCheckpoint(const fs::path& out) {
  const flexflight::master::Checkpoint c =
      flexflight::master::readCheckpoint(out / flexflight::master::kCheckpointFile);
  EXPECT_GT(c.t, 0);
  EXPECT_LT(c.t, 60LL * 1'000'000'000);
  EXPECT_EQ(c.steps % 2000, 0u);
  return c;
}

// The mass oscillator (x = cos t: m 1, k0 1, x0 1) driving the crashy FMU, which crashes in the
// step that would pass t_fail (SIGFPE if fpe, else SIGSEGV). master: further ff:Master
// attributes, e.g. outputs="...".
inline fs::path writeCrashScenario(const fs::path& dir, const fs::path& fmuDir, double tFail, bool fpe, double stop,
                                   double step, const std::string& master = "") {
  std::ofstream f(dir / "crash.ssd");
  f << ssdBegin("crash_run") << R"(    <ssd:Elements>
      <ssd:Component name="oscillator" source=")"
    << (fmuDir / "mass.fmu").string() << R"("/>
      <ssd:Component name="buggy" source=")"
    << (fmuDir / "crashy.fmu").string() << R"("/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="oscillator" startConnector="x" endElement="buggy" endConnector="u"/>
    </ssd:Connections>
    <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
      <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
        <ssv:Parameter name="oscillator.k0"><ssv:Real value="1"/></ssv:Parameter>
        <ssv:Parameter name="oscillator.x0"><ssv:Real value="1"/></ssv:Parameter>
        <ssv:Parameter name="buggy.t_fail"><ssv:Real value=")"
    << num(tFail) << R"("/></ssv:Parameter>
        <ssv:Parameter name="buggy.discard"><ssv:Boolean value=")"
    << (fpe ? "true" : "false") << R"("/></ssv:Parameter>
      </ssv:Parameters></ssv:ParameterSet>
    </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
)" << ssdEnd(stop, "stepSize=\"" + num(step) + '"' + (master.empty() ? "" : " " + master));
  return dir / "crash.ssd";
}

// A number from summary.json: the value after "key": (first occurrence).
inline double jsonValue(const fs::path& file, const std::string& key) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const auto p = s.find("\"" + key + "\":");
  if (p == std::string::npos) throw std::runtime_error(file.string() + ": no key " + key);
  return std::strtod(s.c_str() + p + key.size() + 3, nullptr);
}

}  // namespace fftest
