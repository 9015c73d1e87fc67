// Loading real FMUs built by this project: the test FMUs of tests/fmus (mass, faulty) and the
// flight FMU, through Fmu/FmuSlave and the check/info commands.
#include "flexflight/master/fmu_slave.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "flexflight/master/commands.hpp"
#include "flexflight/master/error.hpp"
#include "flexflight/master/fmu_archive.hpp"

namespace ffm = flexflight::master;
namespace fs = std::filesystem;

namespace {

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

struct Collected {
  std::vector<ffm::LogRecord> records;
  ffm::LogSink sink() {
    return [this](const ffm::LogRecord& r) { records.push_back(r); };
  }
};

unsigned vrOf(const ffm::FmuSlave& s, const std::string& name) {
  const ffm::VariableDescription* v = s.find(name);
  if (!v) throw std::runtime_error("no variable " + name);
  return v->vr;
}

double getReal(ffm::FmuSlave& s, const std::string& name) {
  std::vector<double> v;
  s.getReal({vrOf(s, name)}, v);
  return v.at(0);
}

}  // namespace

TEST(FmuSlave, MissingFmuIsAnErrorNamingIt) {
  try {
    ffm::loadFmu("/nonexistent/dir/flight.fmu", "f", {});
    FAIL() << "no exception";
  } catch (const ffm::Error& e) {
    EXPECT_TRUE(contains(e.what(), "/nonexistent/dir/flight.fmu")) << e.what();
  }
  std::ostringstream out, err;
  EXPECT_EQ(ffm::runCheck("/nonexistent/dir/flight.fmu", out, err), 1);
  EXPECT_TRUE(contains(out.str(), "FAIL unpack /nonexistent/dir/flight.fmu")) << out.str();
  EXPECT_EQ(ffm::runInfo("/nonexistent/dir/flight.fmu", out, err), 1);
  EXPECT_TRUE(contains(err.str(), "/nonexistent/dir/flight.fmu: no such FMU file")) << err.str();
}

#ifdef TEST_FMU_MASS
// m x'' = -k0 x with m = 2, k0 = 8: x = x0 cos(2 t), v = -2 x0 sin(2 t).
TEST(FmuSlave, MassOscillatesAsCosine) {
  Collected log;
  auto s = ffm::loadFmu(TEST_FMU_MASS, "mass1", log.sink());
  EXPECT_EQ(s->name(), "mass1");
  EXPECT_EQ(s->variables().size(), 9u);
  ASSERT_NE(s->find("x"), nullptr);
  EXPECT_EQ(s->find("x")->causality, ffm::Causality::output);
  EXPECT_EQ(s->find("nope"), nullptr);
  s->setupExperiment(0.0, 1.0);
  s->setReal({vrOf(*s, "m"), vrOf(*s, "k0"), vrOf(*s, "x0")}, {2.0, 8.0, 0.1});
  s->enterInitialization();
  s->exitInitialization();
  double t = 0;
  const double h = 0.01;
  for (int i = 0; i < 100; ++i, t += h) ASSERT_EQ(s->doStep(t, h), ffm::StepOutcome::ok);
  EXPECT_NEAR(getReal(*s, "x"), 0.1 * std::cos(2.0), 1e-10);
  EXPECT_NEAR(getReal(*s, "v"), -0.2 * std::sin(2.0), 1e-10);
  s->terminate();
  EXPECT_TRUE(log.records.empty());  // loggingOn=false and nothing went wrong
}

TEST(FmuSlave, TwoInstancesOfOneFmuAreIndependent) {
  auto fmu = ffm::Fmu::open(TEST_FMU_MASS);
  Collected log;
  auto a = fmu->instantiate("a", log.sink());
  auto b = fmu->instantiate("b", log.sink());
  for (auto* s : {a.get(), b.get()}) s->setupExperiment(0.0, std::nullopt);
  a->setReal({vrOf(*a, "m"), vrOf(*a, "k0"), vrOf(*a, "x0")}, {2.0, 8.0, 0.1});  // omega 2
  b->setReal({vrOf(*b, "m"), vrOf(*b, "k0"), vrOf(*b, "x0")}, {1.0, 1.0, 0.3});  // omega 1
  for (auto* s : {a.get(), b.get()}) {
    s->enterInitialization();
    s->exitInitialization();
  }
  double t = 0;
  for (int i = 0; i < 50; ++i, t += 0.01) {
    a->doStep(t, 0.01);
    b->doStep(t, 0.01);
  }
  EXPECT_NEAR(getReal(*a, "x"), 0.1 * std::cos(1.0), 1e-10);
  EXPECT_NEAR(getReal(*b, "x"), 0.3 * std::cos(0.5), 1e-10);
  a.reset();  // freeing one instance leaves the other (and the shared .so) usable
  b->doStep(t, 0.01);
  EXPECT_NEAR(getReal(*b, "x"), 0.3 * std::cos(0.51), 1e-10);
}

TEST(FmuSlave, StateSaveRestoreAndSerializeAreExact) {
  auto s = ffm::loadFmu(TEST_FMU_MASS, "m", {});
  ASSERT_TRUE(s->canSaveState());
  s->setupExperiment(0.0, std::nullopt);
  s->setReal({vrOf(*s, "k0"), vrOf(*s, "x0")}, {4.0, 1.0});
  s->enterInitialization();
  s->exitInitialization();
  s->doStep(0.0, 0.1);
  auto saved = s->saveState();
  const auto bytes = s->serializeState(*saved);
  EXPECT_GT(bytes.size(), 0u);
  s->doStep(0.1, 0.1);
  const double x2 = getReal(*s, "x");
  s->doStep(0.2, 0.1);
  s->restoreState(*saved);
  s->doStep(0.1, 0.1);
  EXPECT_EQ(getReal(*s, "x"), x2);  // bitwise
  auto restored = s->deserializeState(bytes);
  s->doStep(0.2, 0.1);
  s->restoreState(*restored);
  s->doStep(0.1, 0.1);
  EXPECT_EQ(getReal(*s, "x"), x2);
  EXPECT_NEAR(x2, std::cos(0.4), 1e-9);  // omega = 2, t = 0.2

  // A state belongs to its instance; one that outlives its instance is harmless.
  auto other = ffm::loadFmu(TEST_FMU_MASS, "other", {});
  EXPECT_THROW(other->restoreState(*saved), ffm::Error);
  s.reset();
  restored.reset();
  saved.reset();
}

TEST(FmuSlave, WrongGuidIsRejectedByInstantiate) {
  auto good = ffm::Fmu::open(TEST_FMU_MASS);
  auto md = std::make_shared<ffm::ModelDescription>(good->modelDescription());
  md->guid = "{00000000-0000-0000-0000-00000000dead}";
  md->buildIndex();
  auto archive = std::make_shared<const ffm::FmuArchive>(TEST_FMU_MASS);
  auto fmu = ffm::Fmu::load(archive, md);
  Collected log;
  try {
    fmu->instantiate("g", log.sink());
    FAIL() << "no exception";
  } catch (const ffm::Error& e) {
    EXPECT_TRUE(contains(e.what(), "g: fmi2Instantiate(guid=\"{00000000-0000-0000-0000-00000000dead}\"")) << e.what();
    EXPECT_TRUE(contains(e.what(), "does not match")) << e.what();
  }
  ASSERT_FALSE(log.records.empty());
  EXPECT_EQ(log.records.back().instance, "g");
  EXPECT_EQ(log.records.back().level, ffm::LogLevel::error);
}

TEST(FmuSlave, ErrorsNameInstanceCallAndVariable) {
  auto s = ffm::loadFmu(TEST_FMU_MASS, "mass7", [](const ffm::LogRecord&) {});
  // Setting an output before initialization is illegal (FMI 2.0 section 4.2.4).
  try {
    s->setReal({vrOf(*s, "x")}, {1.0});
    FAIL() << "no exception";
  } catch (const ffm::Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mass7: fmi2SetReal(vr=[7 x]) returned fmi2Error: ", 0), 0u) << e.what();
  }
}

TEST(FmuSlave, UnknownLogCategoryFailsInstantiationCleanly) {
  auto fmu = ffm::Fmu::open(TEST_FMU_MASS);
  Collected log;
  ffm::FmuSlaveOptions o;
  o.loggingOn = true;
  o.logCategories = {"logStatusError", "noSuchCategory"};
  try {
    fmu->instantiate("dbg", log.sink(), o);
    FAIL() << "no exception";
  } catch (const ffm::Error& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "dbg: fmi2SetDebugLogging returned fmi2Error: fmi2SetDebugLogging: unknown log category 'noSuchCategory'");
  }
  o.logCategories = {"logStatusError"};
  auto s = fmu->instantiate("dbg2", log.sink(), o);  // the FMU is still usable after the failed one
  EXPECT_EQ(s->name(), "dbg2");
}

TEST(Commands, CheckPassesOnMassFmu) {
  std::ostringstream out, err;
  EXPECT_EQ(ffm::runCheck(TEST_FMU_MASS, out, err), 0) << out.str() << err.str();
  const std::string o = out.str();
  EXPECT_FALSE(contains(o, "FAIL")) << o;
  for (const char* step :
       {"PASS schema", "PASS FMI 2.0 rules: 9 variables", "PASS load binaries/linux64/ff_test_mass.so and resolve 34",
        "PASS instantiate", "PASS doStep(t=0, h=0.01)", "PASS get all variables (8 Real, 1 Integer",
        "PASS FMU state: save", "PASS FMU state: serialize", "PASS terminate and free", "check passed: 11 checks"})
    EXPECT_TRUE(contains(o, step)) << "missing '" << step << "' in\n" << o;
}

// An unpacked copy of mass.fmu in a scratch directory, to break on purpose.
class BrokenMass : public ::testing::Test {
 protected:
  void SetUp() override {
    ffm::FmuArchive a(TEST_FMU_MASS);
    std::string templ = (fs::temp_directory_path() / "ff-broken-mass-XXXXXX").string();
    ASSERT_NE(mkdtemp(templ.data()), nullptr);
    dir_ = templ;
    fs::copy(a.directory(), dir_, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string xml() const {
    std::ifstream in(dir_ / "modelDescription.xml");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  void setXml(const std::string& text) const { std::ofstream(dir_ / "modelDescription.xml") << text; }
  int lineOf(const std::string& text, const std::string& part) const {
    const std::size_t p = text.find(part);
    return p == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + p, '\n'));
  }
  fs::path dir_;
};

TEST_F(BrokenMass, CheckReportsTheRuleViolationAndFails) {
  std::string text = xml();
  const std::string entry = "<Unknown index=\"9\" dependencies=\"\"/>";
  const std::size_t p = text.find(entry);  // first occurrence: in <Outputs>
  ASSERT_NE(p, std::string::npos);
  text.erase(p, entry.size());
  setXml(text);
  const int line = lineOf(text, "<ScalarVariable name=\"v\"");
  std::ostringstream out, err;
  EXPECT_EQ(ffm::runCheck(dir_.string(), out, err), 1);
  const std::string o = out.str();
  EXPECT_TRUE(contains(o, "PASS schema")) << o;
  EXPECT_TRUE(contains(o, "FAIL FMI 2.0 rules (1 violation)")) << o;
  EXPECT_TRUE(contains(o, "  modelDescription.xml:" + std::to_string(line) +
                              ": v: causality=output but not listed in ModelStructure/Outputs\n"))
      << o;
  EXPECT_TRUE(contains(o, "PASS terminate and free")) << o;  // the runtime checks still run
  EXPECT_TRUE(contains(o, "check FAILED: 1 of 11 checks failed")) << o;
}

TEST_F(BrokenMass, MissingBinaryIsNamed) {
  fs::remove(dir_ / "binaries/linux64/ff_test_mass.so");
  std::ostringstream out, err;
  EXPECT_EQ(ffm::runCheck(dir_.string(), out, err), 1);
  EXPECT_TRUE(contains(out.str(), "binaries/linux64/ff_test_mass.so not found (binaries present: linux64)"))
      << out.str();
  try {
    ffm::loadFmu(dir_.string(), "m", {});
    FAIL() << "no exception";
  } catch (const ffm::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              dir_.string() + ": binaries/linux64/ff_test_mass.so not found (binaries present: linux64)");
  }
}

TEST_F(BrokenMass, SchemaErrorIsReportedWithLine) {
  std::string text = xml();
  const std::string from = "causality=\"input\"";
  const std::size_t p = text.find(from);
  ASSERT_NE(p, std::string::npos);
  text.replace(p, from.size(), "causality=\"inlet\"");
  setXml(text);
  const int line = lineOf(text, "causality=\"inlet\"");
  std::ostringstream out, err;
  EXPECT_EQ(ffm::runCheck(dir_.string(), out, err), 1);
  EXPECT_TRUE(contains(out.str(), "FAIL schema")) << out.str();
  EXPECT_TRUE(contains(out.str(), "  modelDescription.xml:" + std::to_string(line) + ": ScalarVariable: "))
      << out.str();
  EXPECT_TRUE(contains(out.str(), "FAIL parse modelDescription.xml")) << out.str();
}

TEST(Commands, InfoListsCapabilitiesAndVariables) {
  std::ostringstream out, err;
  ASSERT_EQ(ffm::runInfo(TEST_FMU_MASS, out, err), 0) << err.str();
  const std::string o = out.str();
  EXPECT_TRUE(contains(o, "modelName:      mass")) << o;
  EXPECT_TRUE(contains(o, "{5b0f4d2e-7c1a-4f3e-9a61-0d7e3c1a0001}")) << o;
  EXPECT_TRUE(contains(o, "modelIdentifier=ff_test_mass")) << o;
  EXPECT_TRUE(contains(o, "  canGetAndSetFMUstate                   true\n")) << o;
  EXPECT_TRUE(contains(o, "DefaultExperiment: startTime=0 stopTime=2 stepSize=0.01")) << o;
  EXPECT_TRUE(contains(o, "Variables: 9, 6 parameter, 1 input, 2 output")) << o;
  EXPECT_TRUE(
      contains(o, "  n_sub 5  Integer parameter fixed       20    -     RK4 sub-steps per communication step\n"))
      << o;
}
#endif

#ifdef TEST_FMU_FAULTY
TEST(FmuSlave, FmuErrorQuotesTheLoggedMessage) {
  Collected log;
  auto s = ffm::loadFmu(TEST_FMU_FAULTY, "faulty1", log.sink());
  s->setupExperiment(0.0, std::nullopt);
  s->setReal({vrOf(*s, "t_fail")}, {0.05});
  s->enterInitialization();
  s->exitInitialization();
  double t = 0;
  for (int i = 0; i < 5; ++i, t += 0.01) ASSERT_EQ(s->doStep(t, 0.01), ffm::StepOutcome::ok);
  try {
    s->doStep(t, 0.01);
    FAIL() << "no exception";
  } catch (const ffm::Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("faulty1: fmi2DoStep(t=0.05, h=0.01) returned fmi2Error: ", 0), 0u) << m;
    EXPECT_TRUE(contains(m, "deliberate failure")) << m;
  }
  ASSERT_FALSE(log.records.empty());
  EXPECT_EQ(log.records.back().level, ffm::LogLevel::error);
  EXPECT_EQ(log.records.back().instance, "faulty1");
}

TEST(FmuSlave, DiscardIsAStepOutcome) {
  auto s = ffm::loadFmu(TEST_FMU_FAULTY, "faulty2", [](const ffm::LogRecord&) {});
  s->setupExperiment(0.0, std::nullopt);
  s->setReal({vrOf(*s, "t_fail")}, {0.05});
  s->setBoolean({vrOf(*s, "discard")}, {true});
  s->enterInitialization();
  s->exitInitialization();
  auto before = s->saveState();
  EXPECT_EQ(s->doStep(0.0, 0.1), ffm::StepOutcome::discard);
  s->restoreState(*before);  // as a master does: roll back, retry smaller
  EXPECT_EQ(s->doStep(0.0, 0.05), ffm::StepOutcome::ok);
  std::vector<int> steps;
  s->getInteger({vrOf(*s, "steps")}, steps);
  EXPECT_EQ(steps.at(0), 1);
}
#endif

#ifdef FLIGHT_FMU
TEST(FlightFmu, CheckPasses) {
  std::ostringstream out, err;
  EXPECT_EQ(ffm::runCheck(FLIGHT_FMU, out, err), 0) << out.str() << err.str();
  EXPECT_FALSE(contains(out.str(), "FAIL")) << out.str();
}

TEST(FlightFmu, TwoInstancesInterleavedGiveIdenticalResults) {
  auto fmu = ffm::Fmu::open(FLIGHT_FMU);
  const auto& md = fmu->modelDescription();
  const double h = md.defaultExperiment && md.defaultExperiment->stepSize ? *md.defaultExperiment->stepSize : 1e-3;
  Collected log;
  auto a = fmu->instantiate("flight_a", log.sink());
  auto b = fmu->instantiate("flight_b", log.sink());
  std::vector<unsigned> reals;
  for (const auto& v : md.variables)
    if (v.type == ffm::VarType::Real) reals.push_back(v.vr);
  for (auto* s : {a.get(), b.get()}) {
    s->setupExperiment(0.0, std::nullopt);
    s->enterInitialization();
    s->exitInitialization();
  }
  double t = 0;
  for (int i = 0; i < 10; ++i, t += h) {
    ASSERT_EQ(a->doStep(t, h), ffm::StepOutcome::ok);
    ASSERT_EQ(b->doStep(t, h), ffm::StepOutcome::ok);
  }
  std::vector<double> ra, rb;
  a->getReal(reals, ra);
  b->getReal(reals, rb);
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i)
    EXPECT_TRUE(ra[i] == rb[i] || (std::isnan(ra[i]) && std::isnan(rb[i])))
        << md.byValueReference(ffm::VarType::Real, reals[i])->name;
  a->terminate();
  b->terminate();
}
#endif
