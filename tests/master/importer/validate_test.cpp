// Schema validation and the FMI 2.0 prose rules: the valid description passes both; each file in
// data/rules breaks exactly one rule and must be reported with the right line and subject.
#include "flexflight/master/validate.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "flexflight/master/error.hpp"
#include "flexflight/master/model_description.hpp"

namespace ffm = flexflight::master;
namespace fs = std::filesystem;

namespace {

const std::string kData = IMPORTER_TEST_DATA;

std::string joined(const std::vector<ffm::Violation>& v, const std::string& file) {
  std::string s;
  for (const auto& x : v) s += "\n  " + x.toString(file);
  return s;
}

struct Expectation {
  int line = 0;
  std::string subject, text;
  bool schemaValid = true;
};

Expectation expectationOf(const std::string& path) {
  std::ifstream in(path);
  std::string l1, l2;
  std::getline(in, l1);
  std::getline(in, l2);
  // <!-- expect: LINE | SUBJECT | TEXT | valid|invalid -->
  const std::string open = "<!-- expect: ", close = " -->";
  if (l2.rfind(open, 0) != 0 || l2.size() < open.size() + close.size())
    throw std::runtime_error(path + ": second line is not an expect comment");
  std::vector<std::string> f;
  std::string body = l2.substr(open.size(), l2.size() - open.size() - close.size());
  for (std::size_t p; (p = body.find(" | ")) != std::string::npos; body = body.substr(p + 3))
    f.push_back(body.substr(0, p));
  f.push_back(body);
  if (f.size() != 4) throw std::runtime_error(path + ": expect comment needs 4 fields");
  return {std::stoi(f[0]), f[1], f[2], f[3] == "valid"};
}

std::vector<std::string> ruleFiles() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(kData + "/rules"))
    if (e.path().extension() == ".xml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(Schema, ValidDescriptionPasses) {
  auto v = ffm::validateSchema(kData + "/valid.xml");
  EXPECT_TRUE(v.empty()) << joined(v, "valid.xml");
}

TEST(Schema, MissingAttributeAndBadEnumerationAreReportedWithLines) {
  auto v = ffm::validateSchema(kData + "/schema_invalid.xml");
  ASSERT_EQ(v.size(), 2u) << joined(v, "schema_invalid.xml");
  EXPECT_EQ(v[0].line, 7);
  EXPECT_EQ(v[0].subject, "ScalarVariable");
  EXPECT_NE(v[0].what.find("'valueReference' is required"), std::string::npos) << v[0].what;
  EXPECT_EQ(v[1].line, 9);
  EXPECT_NE(v[1].what.find("'sensor'"), std::string::npos) << v[1].what;
  EXPECT_EQ(v[0].toString("modelDescription.xml").rfind("modelDescription.xml:7: ScalarVariable: ", 0), 0u);
}

TEST(Schema, MalformedXmlIsOneViolationWithItsLine) {
  auto v = ffm::validateSchema(kData + "/malformed.xml");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].line, 6);
}

TEST(Schema, EnvironmentOverridesTheSchemaDirectory) {
  const char* old = std::getenv("FLEXFLIGHT_SCHEMA_DIR");
  const std::string saved = old ? old : "";
  unsetenv("FLEXFLIGHT_SCHEMA_DIR");
  const std::string builtIn = ffm::schemaDirectory();
  EXPECT_EQ(builtIn.substr(builtIn.size() - 12), "/fmi2/schema") << builtIn;
  EXPECT_TRUE(fs::exists(builtIn + "/fmi2ModelDescription.xsd")) << builtIn;
  setenv("FLEXFLIGHT_SCHEMA_DIR", "/nonexistent/schema", 1);
  EXPECT_EQ(ffm::schemaDirectory(), "/nonexistent/schema");
  try {
    ffm::validateSchema(kData + "/valid.xml");
    ADD_FAILURE() << "no exception for a missing schema";
  } catch (const ffm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/schema/fmi2ModelDescription.xsd"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("FLEXFLIGHT_SCHEMA_DIR"), std::string::npos) << e.what();
  }
  if (old)
    setenv("FLEXFLIGHT_SCHEMA_DIR", saved.c_str(), 1);
  else
    unsetenv("FLEXFLIGHT_SCHEMA_DIR");
}

TEST(Rules, ValidDescriptionHasNoViolation) {
  const auto md = ffm::parseModelDescription(kData + "/valid.xml");
  auto v = ffm::checkRules(md);
  EXPECT_TRUE(v.empty()) << joined(v, md.fileName);
}

TEST(Rules, EachBrokenFileIsReportedOnceWithLineAndSubject) {
  const auto files = ruleFiles();
  ASSERT_GE(files.size(), 40u);
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    const Expectation e = expectationOf(f);
    const auto md = ffm::parseModelDescription(f);
    const auto v = ffm::checkRules(md);
    ASSERT_EQ(v.size(), 1u) << joined(v, md.fileName);
    EXPECT_EQ(v[0].line, e.line) << v[0].toString(md.fileName);
    EXPECT_EQ(v[0].subject, e.subject) << v[0].toString(md.fileName);
    EXPECT_NE(v[0].what.find(e.text), std::string::npos)
        << v[0].toString(md.fileName) << "\n  expected text: " << e.text;
    const auto s = ffm::validateSchema(f);
    EXPECT_EQ(s.empty(), e.schemaValid) << joined(s, md.fileName);
  }
}

TEST(Rules, CIdentifier) {
  EXPECT_TRUE(ffm::isCIdentifier("ff_flight"));
  EXPECT_TRUE(ffm::isCIdentifier("_x9"));
  EXPECT_FALSE(ffm::isCIdentifier("9x"));
  EXPECT_FALSE(ffm::isCIdentifier("a-b"));
  EXPECT_FALSE(ffm::isCIdentifier("../x"));
  EXPECT_FALSE(ffm::isCIdentifier(""));
}

// The flight FMU's model description (written by the flight engineer) must pass both checks.
TEST(Rules, FlightModelDescriptionPassesSchemaAndRules) {
  const std::string path = FLIGHT_XML;
  if (!fs::exists(path)) GTEST_SKIP() << path << " does not exist yet";
  auto s = ffm::validateSchema(path);
  EXPECT_TRUE(s.empty()) << joined(s, "flight.xml");
  const auto md = ffm::parseModelDescription(path);
  auto v = ffm::checkRules(md);
  EXPECT_TRUE(v.empty()) << joined(v, md.fileName);
  EXPECT_GT(md.variables.size(), 20u);
}

// The Reference-FMUs list parameters among a derivative's dependencies, which FMI 2.0 section
// 2.2.8 does not name as knowns: a warning that does not fail the check (a local there is still
// a violation: rules/dependency_on_local.xml).
TEST(Rules, DependencyOnParameterIsAWarning) {
  auto xml = [](const char* variability) {
    return std::string(
               "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"t\" "
               "guid=\"{00000000-0000-0000-0000-000000000001}\">\n<CoSimulation modelIdentifier=\"t\"/>\n"
               "<ModelVariables>\n<ScalarVariable name=\"y\" valueReference=\"1\" causality=\"output\"><Real/>"
               "</ScalarVariable>\n<ScalarVariable name=\"g\" valueReference=\"2\" causality=\"parameter\" "
               "variability=\"") +
           variability +
           "\"><Real start=\"9.81\"/></ScalarVariable>\n</ModelVariables>\n<ModelStructure>\n<Outputs>\n"
           "<Unknown index=\"1\" dependencies=\"2\"/>\n</Outputs>\n<InitialUnknowns>\n<Unknown index=\"1\" "
           "dependencies=\"2\"/>\n</InitialUnknowns>\n</ModelStructure>\n</fmiModelDescription>\n";
  };
  const auto tunable = ffm::checkRules(ffm::parseModelDescriptionString(xml("tunable"), "tunable.xml"));
  ASSERT_EQ(tunable.size(), 1u) << joined(tunable, "tunable.xml");
  EXPECT_TRUE(tunable[0].warning);
  EXPECT_EQ(tunable[0].line, 10);
  EXPECT_NE(tunable[0].what.find("a parameter"), std::string::npos) << tunable[0].what;
  const auto fixed = ffm::checkRules(ffm::parseModelDescriptionString(xml("fixed"), "fixed.xml"));
  ASSERT_EQ(fixed.size(), 1u) << joined(fixed, "fixed.xml");
  EXPECT_TRUE(fixed[0].warning);
}
