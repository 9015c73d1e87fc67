// modelDescription.xml of an FMI 2.0 FMU, parsed with libxml2 into plain structs. The parser
// reads what is there (attributes as written plus the standard's defaults); it does not judge:
// validate.hpp checks the schema and the standard's prose rules.
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "flexflight/master/slave.hpp"

namespace flexflight::master {

enum class Initial { none, exact, approx, calculated };  // none: not applicable (inputs, independent)

// One ScalarVariable. The VariableDescription part is what the coupling algorithms see.
struct ModelVariable : VariableDescription {
  int line = 0;                     // line of <ScalarVariable> in the XML
  unsigned index = 0;               // 1-based position in ModelVariables (ModelStructure uses it)
  bool isEnumeration = false;       // type == Integer then
  std::string typeElement;          // "Real", "Integer", "Boolean", "String", "Enumeration"
  std::string causalityText;        // as written (empty: default "local")
  std::string variabilityText;      // as written (empty: default)
  std::string initialText;          // as written (empty: default from the standard's table)
  Initial initial = Initial::none;  // effective (written or default)
  std::string declaredType;
  std::string quantity;
  std::string displayUnit;
  std::optional<std::string> min, max, nominal;
  std::optional<unsigned> derivative;  // 1-based index of the state this is the derivative of
  bool relativeQuantity = false;
  bool unbounded = false;
  bool reinit = false;
  std::optional<bool> canHandleMultipleSetPerTimeInstant;
};

struct DisplayUnit {
  std::string name;
  double factor = 1.0;
  double offset = 0.0;
  int line = 0;
};

struct Unit {
  std::string name;
  bool hasBaseUnit = false;
  int kg = 0, m = 0, s = 0, A = 0, K = 0, mol = 0, cd = 0, rad = 0;
  double factor = 1.0, offset = 0.0;
  std::vector<DisplayUnit> displayUnits;
  int line = 0;
};

struct EnumerationItem {
  std::string name;
  int value = 0;
  std::string description;
  int line = 0;
};

struct SimpleType {
  std::string name;
  std::string description;
  std::string typeElement;  // "Real", "Integer", "Boolean", "String", "Enumeration"
  std::string quantity, unit, displayUnit;
  std::optional<std::string> min, max, nominal;
  bool relativeQuantity = false, unbounded = false;
  std::vector<EnumerationItem> items;
  int line = 0;
};

struct LogCategory {
  std::string name;
  std::string description;
  int line = 0;
};

struct DefaultExperiment {
  std::optional<double> startTime, stopTime, tolerance, stepSize;
  int line = 0;
};

struct CoSimulationCapabilities {
  std::string modelIdentifier;
  bool needsExecutionTool = false;
  bool canHandleVariableCommunicationStepSize = false;
  bool canInterpolateInputs = false;
  unsigned maxOutputDerivativeOrder = 0;
  bool canRunAsynchronuously = false;  // sic: the standard's spelling
  bool canBeInstantiatedOnlyOncePerProcess = false;
  bool canNotUseMemoryManagementFunctions = false;
  bool canGetAndSetFMUstate = false;
  bool canSerializeFMUstate = false;
  bool providesDirectionalDerivative = false;
  std::vector<std::string> sourceFiles;
  int line = 0;
};

struct ModelExchangeCapabilities {
  std::string modelIdentifier;
  int line = 0;
};

// <Unknown index=".." dependencies=".." dependenciesKind=".."/> of ModelStructure.
struct Unknown {
  unsigned index = 0;                                 // 1-based into ModelVariables
  std::optional<std::vector<unsigned>> dependencies;  // absent: depends on everything
  std::vector<std::string> dependenciesKind;
  bool hasDependenciesKind = false;
  int line = 0;
};

struct ModelStructure {
  std::vector<Unknown> outputs, derivatives, initialUnknowns;
  int line = 0;
};

struct ModelDescription {
  std::string fileName = "modelDescription.xml";  // for messages ("<fileName>:<line>: ...")
  std::string fmiVersion, modelName, guid, description, author, version, generationTool, generationDateAndTime,
      variableNamingConvention = "flat";
  std::optional<unsigned> numberOfEventIndicators;
  int rootLine = 0;
  std::optional<CoSimulationCapabilities> coSimulation;
  std::optional<ModelExchangeCapabilities> modelExchange;
  std::vector<Unit> units;
  std::vector<SimpleType> typeDefinitions;
  std::vector<LogCategory> logCategories;
  std::optional<DefaultExperiment> defaultExperiment;
  std::vector<ModelVariable> variables;
  ModelStructure modelStructure;

  // nullptr if absent.
  const ModelVariable* find(const std::string& name) const;
  const Unit* findUnit(const std::string& name) const;
  const SimpleType* findType(const std::string& name) const;
  // Variable at a 1-based ModelStructure index; nullptr if out of range.
  const ModelVariable* at(unsigned index) const;
  // The variable a value reference of a type refers to (the first of its alias set).
  const ModelVariable* byValueReference(VarType type, unsigned vr) const;

  void buildIndex();  // called by the parsers; call again after editing `variables`
 private:
  std::unordered_map<std::string, std::size_t> byName_;
};

// Throws Error("<path>: ...") if the file is missing or not well-formed XML (with its line), or
// if an attribute cannot be read at all (an unknown causality, a non-numeric index...).
ModelDescription parseModelDescription(const std::string& path);
ModelDescription parseModelDescriptionString(const std::string& xml,
                                             const std::string& fileName = "modelDescription.xml");

const char* toString(VarType);
const char* toString(Causality);
const char* toString(Variability);
const char* toString(Initial);

}  // namespace flexflight::master
