// Parsing a hand-written model description (data/valid.xml): every value read back as written.
#include "flexflight/master/model_description.hpp"

#include <gtest/gtest.h>

#include "flexflight/master/error.hpp"

namespace ffm = flexflight::master;

namespace {
const std::string kData = IMPORTER_TEST_DATA;
}

TEST(ModelDescription, ParsesHeaderCapabilitiesUnitsTypesCategoriesExperiment) {
  const ffm::ModelDescription md = ffm::parseModelDescription(kData + "/valid.xml");
  EXPECT_EQ(md.fileName, "valid.xml");
  EXPECT_EQ(md.fmiVersion, "2.0");
  EXPECT_EQ(md.modelName, "oscillator");
  EXPECT_EQ(md.guid, "{8c4e810f-3df3-4a00-8276-176fa3c9f0a1}");
  EXPECT_EQ(md.version, "1.2");
  EXPECT_EQ(md.variableNamingConvention, "structured");
  ASSERT_TRUE(md.numberOfEventIndicators.has_value());
  EXPECT_EQ(*md.numberOfEventIndicators, 0u);
  EXPECT_EQ(md.rootLine, 4);

  ASSERT_TRUE(md.coSimulation.has_value());
  const auto& cs = *md.coSimulation;
  EXPECT_EQ(cs.modelIdentifier, "oscillator");
  EXPECT_FALSE(cs.needsExecutionTool);
  EXPECT_TRUE(cs.canHandleVariableCommunicationStepSize);
  EXPECT_TRUE(cs.canInterpolateInputs);
  EXPECT_EQ(cs.maxOutputDerivativeOrder, 1u);
  EXPECT_TRUE(cs.canGetAndSetFMUstate);
  EXPECT_TRUE(cs.canSerializeFMUstate);
  EXPECT_FALSE(cs.providesDirectionalDerivative);
  EXPECT_FALSE(cs.canBeInstantiatedOnlyOncePerProcess);
  ASSERT_EQ(cs.sourceFiles.size(), 1u);
  EXPECT_EQ(cs.sourceFiles[0], "oscillator.c");
  EXPECT_FALSE(md.modelExchange.has_value());

  ASSERT_EQ(md.units.size(), 8u);
  const ffm::Unit* m = md.findUnit("m");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->m, 1);
  EXPECT_EQ(m->line, 13);
  ASSERT_EQ(m->displayUnits.size(), 1u);
  EXPECT_EQ(m->displayUnits[0].name, "mm");
  EXPECT_DOUBLE_EQ(m->displayUnits[0].factor, 1000.0);
  const ffm::Unit* omega = md.findUnit("rad/s");
  ASSERT_NE(omega, nullptr);
  EXPECT_EQ(omega->s, -1);
  EXPECT_EQ(omega->rad, 1);
  EXPECT_DOUBLE_EQ(omega->displayUnits.at(0).factor, 57.29577951308232);

  ASSERT_EQ(md.typeDefinitions.size(), 2u);
  const ffm::SimpleType* pos = md.findType("Position");
  ASSERT_NE(pos, nullptr);
  EXPECT_EQ(pos->typeElement, "Real");
  EXPECT_EQ(pos->unit, "m");
  EXPECT_EQ(pos->displayUnit, "mm");
  EXPECT_EQ(pos->min.value_or(""), "-10");
  EXPECT_EQ(pos->max.value_or(""), "10");
  const ffm::SimpleType* mode = md.findType("Mode");
  ASSERT_NE(mode, nullptr);
  ASSERT_EQ(mode->items.size(), 2u);
  EXPECT_EQ(mode->items[1].name, "clamped");
  EXPECT_EQ(mode->items[1].value, 2);

  ASSERT_EQ(md.logCategories.size(), 2u);
  EXPECT_EQ(md.logCategories[0].name, "logStatusError");
  EXPECT_EQ(md.logCategories[0].description, "errors");
  EXPECT_EQ(md.logCategories[1].line, 28);

  ASSERT_TRUE(md.defaultExperiment.has_value());
  EXPECT_DOUBLE_EQ(md.defaultExperiment->startTime.value(), 0.0);
  EXPECT_DOUBLE_EQ(md.defaultExperiment->stopTime.value(), 10.0);
  EXPECT_DOUBLE_EQ(md.defaultExperiment->tolerance.value(), 1e-6);
  EXPECT_DOUBLE_EQ(md.defaultExperiment->stepSize.value(), 0.01);
}

TEST(ModelDescription, ParsesVariablesWithDefaultsAndLines) {
  const ffm::ModelDescription md = ffm::parseModelDescription(kData + "/valid.xml");
  ASSERT_EQ(md.variables.size(), 15u);

  const ffm::ModelVariable* t = md.find("time");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->index, 1u);
  EXPECT_EQ(t->line, 32);
  EXPECT_EQ(t->causality, ffm::Causality::independent);
  EXPECT_EQ(t->initial, ffm::Initial::none);
  EXPECT_FALSE(t->start.has_value());

  const ffm::ModelVariable* x = md.find("x");
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->index, 2u);
  EXPECT_EQ(x->line, 34);
  EXPECT_EQ(x->vr, 1u);
  EXPECT_EQ(x->type, ffm::VarType::Real);
  EXPECT_EQ(x->causality, ffm::Causality::output);
  EXPECT_EQ(x->variability, ffm::Variability::continuous);  // default for Real
  EXPECT_EQ(x->initial, ffm::Initial::exact);
  EXPECT_EQ(x->initialText, "exact");
  EXPECT_EQ(x->start.value_or(""), "0.1");
  EXPECT_EQ(x->declaredType, "Position");
  EXPECT_EQ(x->description, "position");

  const ffm::ModelVariable* dv = md.find("der(v)");
  ASSERT_NE(dv, nullptr);
  EXPECT_EQ(dv->causality, ffm::Causality::local);   // default
  EXPECT_EQ(dv->initial, ffm::Initial::calculated);  // default for a continuous local
  EXPECT_EQ(dv->derivative.value_or(0), 3u);
  EXPECT_EQ(dv->unit, "m/s2");

  const ffm::ModelVariable* om = md.find("omega");
  ASSERT_NE(om, nullptr);
  EXPECT_EQ(om->causality, ffm::Causality::calculatedParameter);
  EXPECT_EQ(om->initial, ffm::Initial::calculated);
  EXPECT_EQ(om->displayUnit, "deg/s");

  const ffm::ModelVariable* mode = md.find("mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->type, ffm::VarType::Integer);
  EXPECT_TRUE(mode->isEnumeration);
  EXPECT_EQ(mode->typeElement, "Enumeration");
  EXPECT_EQ(mode->start.value_or(""), "2");

  const ffm::ModelVariable* steps = md.find("steps");
  ASSERT_NE(steps, nullptr);
  EXPECT_EQ(steps->line, 52);
  EXPECT_EQ(steps->type, ffm::VarType::Integer);
  EXPECT_EQ(steps->variability, ffm::Variability::discrete);
  EXPECT_EQ(steps->initial, ffm::Initial::calculated);

  EXPECT_EQ(md.find("verbose")->type, ffm::VarType::Boolean);
  EXPECT_EQ(md.find("label")->type, ffm::VarType::String);
  EXPECT_EQ(md.find("label")->start.value_or(""), "osc");
  const ffm::ModelVariable* g = md.find("g");
  EXPECT_EQ(g->variability, ffm::Variability::constant);
  EXPECT_EQ(g->initial, ffm::Initial::exact);  // default for a constant local
  EXPECT_EQ(md.find("nonexistent"), nullptr);

  // Value-reference lookup per type: x_alias shares Real vr 1 with x (x comes first).
  EXPECT_EQ(md.byValueReference(ffm::VarType::Real, 1), x);
  EXPECT_EQ(md.byValueReference(ffm::VarType::Integer, 1), steps);
  EXPECT_EQ(md.byValueReference(ffm::VarType::Boolean, 0)->name, "verbose");
  EXPECT_EQ(md.at(15), g);
  EXPECT_EQ(md.at(0), nullptr);
  EXPECT_EQ(md.at(16), nullptr);
}

TEST(ModelDescription, ParsesModelStructure) {
  const ffm::ModelDescription md = ffm::parseModelDescription(kData + "/valid.xml");
  const auto& ms = md.modelStructure;
  ASSERT_EQ(ms.outputs.size(), 3u);
  EXPECT_EQ(ms.outputs[2].index, 11u);
  ASSERT_TRUE(ms.outputs[0].dependencies.has_value());
  EXPECT_TRUE(ms.outputs[0].dependencies->empty());  // dependencies="" : depends on nothing

  ASSERT_EQ(ms.derivatives.size(), 2u);
  const ffm::Unknown& d = ms.derivatives[1];
  EXPECT_EQ(d.index, 5u);
  EXPECT_EQ(d.line, 71);
  ASSERT_TRUE(d.dependencies.has_value());
  EXPECT_EQ(*d.dependencies, (std::vector<unsigned>{2, 9}));
  EXPECT_EQ(d.dependenciesKind, (std::vector<std::string>{"fixed", "dependent"}));

  ASSERT_EQ(ms.initialUnknowns.size(), 4u);
  std::vector<unsigned> idx;
  for (const auto& u : ms.initialUnknowns) idx.push_back(u.index);
  EXPECT_EQ(idx, (std::vector<unsigned>{4, 5, 8, 11}));
  EXPECT_EQ(*ms.initialUnknowns[1].dependencies, (std::vector<unsigned>{2, 6, 7, 9}));
}

TEST(ModelDescription, MissingFileAndMalformedXmlNameTheFileAndLine) {
  try {
    ffm::parseModelDescription(kData + "/no_such_file.xml");
    FAIL() << "no exception";
  } catch (const ffm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_file.xml: no such file"), std::string::npos) << e.what();
  }
  try {
    ffm::parseModelDescription(kData + "/malformed.xml");
    FAIL() << "no exception";
  } catch (const ffm::Error& e) {
    // </ModelVariable> closes <ModelVariables> on line 6.
    EXPECT_NE(std::string(e.what()).find("malformed.xml:6:"), std::string::npos) << e.what();
  }
}

TEST(ModelDescription, UnreadableAttributeIsAnErrorWithLine) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"t\" guid=\"{1}\">\n"
      "  <ModelVariables>\n"
      "    <ScalarVariable name=\"a\" valueReference=\"-3\"><Real/></ScalarVariable>\n"
      "  </ModelVariables>\n"
      "</fmiModelDescription>\n";
  try {
    ffm::parseModelDescriptionString(xml, "inline.xml");
    FAIL() << "no exception";
  } catch (const ffm::Error& e) {
    EXPECT_EQ(std::string(e.what()), "inline.xml:4: attribute valueReference=\"-3\" is not an unsigned integer");
  }
}
