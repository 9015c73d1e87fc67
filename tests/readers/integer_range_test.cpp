// Integer values reach FMUs as fmi2Integer (32-bit): the scenario reader, the coupling settings
// and the start values refuse what does not fit instead of narrowing it (-2147483649 became
// 2147483647 and hung the run; 4294967297 became 1).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "flexflight/master/algorithm.hpp"
#include "flexflight/master/coupling.hpp"
#include "flexflight/master/error.hpp"
#include "flexflight/master/scenario.hpp"
#include "flexflight/parse_number.hpp"
#include "mock_slave.hpp"

namespace fs = std::filesystem;
using namespace flexflight::master;

namespace {
fs::path scenarioWith(const fs::path& dir, const std::string& value) {
  std::ofstream(dir / "mass.fmu") << "not opened by the reader";
  const fs::path ssd = dir / "s.ssd";
  std::ofstream(ssd) << R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="s"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="sys">
    <ssd:Elements>
      <ssd:Component name="m" source="mass.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="n_sub"><ssv:Integer value=")"
                     << value << R"("/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
)";
  return ssd;
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "ff_int_XXXXXX").string();
    if (mkdtemp(t.data())) path = t;
  }
  ~TempDir() { fs::remove_all(path); }
};

// Records the Integer values set.
class IntegerSink : public fftest::MockSlave {
 public:
  IntegerSink() : MockSlave("m", {}) {}
  StepOutcome doStep(double, double) override { return StepOutcome::ok; }
  void getReal(const std::vector<unsigned>& vrs, std::vector<double>& v) override { v.assign(vrs.size(), 0.0); }
  void setReal(const std::vector<unsigned>&, const std::vector<double>&) override {}
  void setInteger(const std::vector<unsigned>&, const std::vector<int>& v) override {
    got.insert(got.end(), v.begin(), v.end());
  }
  bool canSaveState() const override { return false; }
  std::unique_ptr<SlaveState> saveState() override { return nullptr; }
  void restoreState(const SlaveState&) override {}
  std::vector<std::uint8_t> serializeState(const SlaveState&) override { return {}; }
  std::unique_ptr<SlaveState> deserializeState(const std::vector<std::uint8_t>&) override { return nullptr; }
  std::vector<int> got;
};
}  // namespace

TEST(IntegerRange, ParseInteger) {
  EXPECT_EQ(flexflight::parseInteger("2147483647"), 2147483647);
  EXPECT_EQ(flexflight::parseInteger(" -2147483648 "), -2147483648LL);
  for (const char* bad : {"2147483648", "-2147483649", "4294967297", "99999999999999999999", "", "1.5", "0x10", "7 8"})
    EXPECT_FALSE(flexflight::parseInteger(bad)) << bad;
  EXPECT_FALSE(
      flexflight::parseInteger(std::string("1\0"
                                           "8",
                                           3)))
      << "embedded NUL";
  EXPECT_FALSE(flexflight::parseFiniteReal(std::string("1\0.8", 4))) << "embedded NUL";
  EXPECT_FALSE(flexflight::parseFiniteReal("inf"));
  EXPECT_FALSE(flexflight::parseFiniteReal("1e400"));
  EXPECT_EQ(flexflight::parseFiniteReal("8.62"), 8.62);
}

TEST(IntegerRange, ScenarioRefusesValuesOutsideFmi2Integer) {
  TempDir d;
  ASSERT_FALSE(d.path.empty());
  for (const char* v : {"-2147483649", "4294967297", "2147483648"}) {
    try {
      readScenario(scenarioWith(d.path, v));
      ADD_FAILURE() << v << " accepted";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find((d.path / "s.ssd").string() + ":10: parameter 'n_sub' = \"" + v + "\""), std::string::npos) << m;
      EXPECT_NE(m.find("-2147483648 to 2147483647"), std::string::npos) << m;
    }
  }
  const Scenario sc = readScenario(scenarioWith(d.path, "-2147483648"));
  EXPECT_EQ(sc.components.at(0).parameters.at(0).value, "-2147483648");
}

TEST(IntegerRange, StartValuesAreNotNarrowed) {
  IntegerSink m;
  System ok({&m}, {});
  ok.initialize({{0, 5, VarType::Integer, "2147483647", "m.n_sub"}}, 0, std::nullopt);
  EXPECT_EQ(m.got, (std::vector<int>{2147483647}));
  IntegerSink n;
  System bad({&n}, {});
  try {
    bad.initialize({{0, 5, VarType::Integer, "4294967297", "m.n_sub (s.ssd:10)"}}, 0, std::nullopt);
    ADD_FAILURE() << "4294967297 set as " << (n.got.empty() ? 0 : n.got[0]);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("m.n_sub (s.ssd:10) = 4294967297"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(n.got.empty());
}

TEST(IntegerRange, CouplingIntegersFitInt) {
  for (const char* v : {"4294967297", "2147483648", "99999999999999999999"}) {
    try {
      parseCouplingSettings("implicit", {{"maxIterations", v}}, "s.ssd:12");
      ADD_FAILURE() << "maxIterations=" << v << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("maxIterations"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(parseCouplingSettings("implicit", {{"maxIterations", "2147483647"}}, "s.ssd:12").maxIterations, 2147483647);
}
