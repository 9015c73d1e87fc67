// `flexflight export`: the flexible-wing scenario as a complete SSP archive. The archive is what
// other SSP tools import, so it must hold everything (FMUs, parameter file) and only standard
// connections; run by this master it must give the scenario's results bit for bit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "flexflight/master/error.hpp"
#include "flexflight/master/run.hpp"
#include "flexflight/master/scenario.hpp"
#include "flexflight/master/ssp_archive.hpp"

namespace fs = std::filesystem;
using namespace flexflight::master;

namespace {

const fs::path kWing = fs::path(FLEXFLIGHT_SOURCE_DIR) / "examples" / "flexible_wing" / "wing.ssd";

class SspExport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ff_ssp_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    options_.fmuDir = fs::path(FLEXFLIGHT_FMU_DIR);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string run(const fs::path& scenario, const std::string& name) {
    RunOptions opt;
    opt.scenario = scenario;
    opt.outDir = dir_ / name;
    opt.stopTime = 0.05;
    opt.fmuDir = options_.fmuDir;
    opt.plot = false;
    std::ostringstream log, err;
    EXPECT_EQ(runScenario(opt, log, err), 0) << err.str();
    std::ifstream in(opt.outDir / "results.csv", std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  fs::path dir_;
  ScenarioOptions options_;
};

}  // namespace

TEST_F(SspExport, ArchiveIsCompleteAndRunsBitwiseLikeTheScenario) {
  const fs::path ssp = dir_ / "wing.ssp";
  exportSsp(kWing, options_, ssp);
  {
    SspArchive archive(ssp);
    // Read without the FMU directory: every reference must resolve inside the archive.
    const Scenario sc = readScenario(archive.ssd());
    EXPECT_TRUE(sc.vectorConnections.empty());
    // 24 scalar connections of the .ssd + 63 elements of its 8 vector connections.
    EXPECT_EQ(sc.connections.size(), 87u);
    ASSERT_EQ(sc.components.size(), 3u);
    for (const auto& c : sc.components) {
      EXPECT_EQ(c.fmuPath.parent_path().filename(), "resources") << c.fmuPath;
      EXPECT_EQ(c.fmuPath.parent_path().parent_path(), archive.ssd().parent_path()) << c.fmuPath;
    }
    EXPECT_EQ(sc.find("aero")->parameters.size(), 9u);  // wing.ssv's aero.* values came along
  }
  const std::string direct = run(kWing, "direct"), archived = run(ssp, "archived");
  EXPECT_GT(direct.size(), 1000u);
  EXPECT_EQ(direct, archived);
}

TEST_F(SspExport, BadInputIsNamedAndWritesNothing) {
  const fs::path ssp = dir_ / "broken.ssp";
  // A scenario whose FMU is missing: the error names it, and no archive is left behind.
  std::ifstream in(kWing);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("source=\"aero.fmu\""), 17, "source=\"aeroX.fmu\"");
  const fs::path ssd = dir_ / "wing.ssd";
  std::ofstream(ssd) << text;
  fs::copy_file(kWing.parent_path() / "wing.ssv", dir_ / "wing.ssv");
  try {
    exportSsp(ssd, options_, ssp);
    FAIL() << "no error for a missing FMU";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("aeroX.fmu"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(ssp));
  EXPECT_FALSE(fs::exists(ssp.string() + ".tmp"));

  // Not a zip; a zip without SystemStructure.ssd (an FMU).
  std::ofstream(dir_ / "text.ssp") << "not a zip";
  EXPECT_THROW(
      try { SspArchive a(dir_ / "text.ssp"); } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not an SSP archive"), std::string::npos) << e.what();
        throw;
      },
      Error);
  const fs::path fmuAsSsp = dir_ / "flight.ssp";
  fs::copy_file(fs::path(FLEXFLIGHT_FMU_DIR) / "flight.fmu", fmuAsSsp);
  EXPECT_THROW(
      try { SspArchive a(fmuAsSsp); } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no SystemStructure.ssd"), std::string::npos) << e.what();
        throw;
      },
      Error);
}
