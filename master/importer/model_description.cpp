// modelDescription.xml -> ModelDescription with libxml2 (tree API, line numbers kept).
#include "flexflight/master/model_description.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include "flexflight/master/error.hpp"
#include "xml/xml.hpp"

namespace flexflight::master {

namespace {

using xml::attr;

struct Reader {
  std::string file;
  const xml::SourceLines& src;

  int lineOf(const xmlNode* n) const { return src.startLine(n); }

  [[noreturn]] void fail(const xmlNode* n, const std::string& what) const {
    throw Error(file + ":" + std::to_string(lineOf(n)) + ": " + what);
  }

  bool boolean(const xmlNode* n, const char* name, bool dflt) const {
    auto v = attr(n, name);
    if (!v) return dflt;
    if (*v == "true" || *v == "1") return true;
    if (*v == "false" || *v == "0") return false;
    fail(n, std::string("attribute ") + name + "=\"" + *v + "\" is not a boolean (true/false)");
  }

  double real(const xmlNode* n, const char* name, const std::string& v) const {
    char* end = nullptr;
    errno = 0;
    double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0') fail(n, std::string("attribute ") + name + "=\"" + v + "\" is not a number");
    return x;
  }
  std::optional<double> optReal(const xmlNode* n, const char* name) const {
    auto v = attr(n, name);
    if (!v) return std::nullopt;
    return real(n, name, *v);
  }
  double real(const xmlNode* n, const char* name, double dflt) const { return optReal(n, name).value_or(dflt); }

  unsigned long unsignedValue(const xmlNode* n, const char* name, const std::string& v) const {
    char* end = nullptr;
    errno = 0;
    unsigned long x = std::strtoul(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || v[0] == '-' || errno == ERANGE || x > UINT_MAX)
      fail(n, std::string("attribute ") + name + "=\"" + v + "\" is not an unsigned integer");
    return x;
  }
  std::optional<unsigned> optUnsigned(const xmlNode* n, const char* name) const {
    auto v = attr(n, name);
    if (!v) return std::nullopt;
    return static_cast<unsigned>(unsignedValue(n, name, *v));
  }
  int integer(const xmlNode* n, const char* name, int dflt) const {
    auto v = attr(n, name);
    if (!v) return dflt;
    char* end = nullptr;
    errno = 0;
    long x = std::strtol(v->c_str(), &end, 10);
    if (v->empty() || *end != '\0' || errno == ERANGE || x < INT_MIN || x > INT_MAX)
      fail(n, std::string("attribute ") + name + "=\"" + *v + "\" is not an integer");
    return static_cast<int>(x);
  }
  std::string str(const xmlNode* n, const char* name) const { return attr(n, name).value_or(""); }

  Unit unit(const xmlNode* n) const {
    Unit u;
    u.name = str(n, "name");
    u.line = lineOf(n);
    for (const xmlNode* c : xml::children(n)) {
      if (xml::is(c, "BaseUnit")) {
        u.hasBaseUnit = true;
        u.kg = integer(c, "kg", 0);
        u.m = integer(c, "m", 0);
        u.s = integer(c, "s", 0);
        u.A = integer(c, "A", 0);
        u.K = integer(c, "K", 0);
        u.mol = integer(c, "mol", 0);
        u.cd = integer(c, "cd", 0);
        u.rad = integer(c, "rad", 0);
        u.factor = real(c, "factor", 1.0);
        u.offset = real(c, "offset", 0.0);
      } else if (xml::is(c, "DisplayUnit")) {
        u.displayUnits.push_back({str(c, "name"), real(c, "factor", 1.0), real(c, "offset", 0.0), lineOf(c)});
      }
    }
    return u;
  }

  SimpleType simpleType(const xmlNode* n) const {
    SimpleType t;
    t.name = str(n, "name");
    t.description = str(n, "description");
    t.line = lineOf(n);
    for (const xmlNode* c : xml::children(n)) {
      t.typeElement = reinterpret_cast<const char*>(c->name);
      t.quantity = str(c, "quantity");
      t.unit = str(c, "unit");
      t.displayUnit = str(c, "displayUnit");
      t.min = attr(c, "min");
      t.max = attr(c, "max");
      t.nominal = attr(c, "nominal");
      t.relativeQuantity = boolean(c, "relativeQuantity", false);
      t.unbounded = boolean(c, "unbounded", false);
      for (const xmlNode* item : xml::children(c))
        if (xml::is(item, "Item"))
          t.items.push_back({str(item, "name"), integer(item, "value", 0), str(item, "description"), lineOf(item)});
      break;  // exactly one type element per SimpleType
    }
    return t;
  }

  static Causality causality(const std::string& s, bool& ok) {
    ok = true;
    if (s.empty() || s == "local") return Causality::local;
    if (s == "parameter") return Causality::parameter;
    if (s == "calculatedParameter") return Causality::calculatedParameter;
    if (s == "input") return Causality::input;
    if (s == "output") return Causality::output;
    if (s == "independent") return Causality::independent;
    ok = false;
    return Causality::local;
  }
  static Variability variability(const std::string& s, bool& ok) {
    ok = true;
    if (s == "constant") return Variability::constant;
    if (s == "fixed") return Variability::fixed;
    if (s == "tunable") return Variability::tunable;
    if (s == "discrete") return Variability::discrete;
    if (s == "continuous") return Variability::continuous;
    ok = false;
    return Variability::continuous;
  }

  ModelVariable variable(const xmlNode* n, unsigned index) const {
    ModelVariable v;
    v.line = lineOf(n);
    v.index = index;
    v.name = str(n, "name");
    v.description = str(n, "description");
    auto vr = attr(n, "valueReference");
    if (!vr) fail(n, "ScalarVariable '" + v.name + "' has no valueReference");
    v.vr = static_cast<unsigned>(unsignedValue(n, "valueReference", *vr));
    v.causalityText = str(n, "causality");
    v.variabilityText = str(n, "variability");
    v.initialText = str(n, "initial");
    if (auto h = attr(n, "canHandleMultipleSetPerTimeInstant"))
      v.canHandleMultipleSetPerTimeInstant = *h == "true" || *h == "1";
    bool ok = true;
    v.causality = causality(v.causalityText, ok);
    if (!ok) fail(n, v.name + ": unknown causality \"" + v.causalityText + "\"");

    const xmlNode* typeNode = nullptr;
    for (const xmlNode* c : xml::children(n))
      if (!xml::is(c, "Annotations")) {
        typeNode = c;
        break;
      }
    if (!typeNode) fail(n, v.name + ": no type element (Real, Integer, Boolean, String or Enumeration)");
    v.typeElement = reinterpret_cast<const char*>(typeNode->name);
    if (v.typeElement == "Real")
      v.type = VarType::Real;
    else if (v.typeElement == "Integer")
      v.type = VarType::Integer;
    else if (v.typeElement == "Enumeration")
      v.type = VarType::Integer, v.isEnumeration = true;
    else if (v.typeElement == "Boolean")
      v.type = VarType::Boolean;
    else if (v.typeElement == "String")
      v.type = VarType::String;
    else
      fail(typeNode, v.name + ": unknown type element <" + v.typeElement + ">");

    // The schema's default "continuous" is illegal for non-Real types; like FMPy and the
    // generator (fmi2/tools/generate_variables.py) we take "discrete" for them.
    if (v.variabilityText.empty())
      v.variability = v.type == VarType::Real ? Variability::continuous : Variability::discrete;
    else {
      v.variability = variability(v.variabilityText, ok);
      if (!ok) fail(n, v.name + ": unknown variability \"" + v.variabilityText + "\"");
    }
    if (v.initialText.empty())
      v.initial = defaultInitial(v.causality, v.variability);
    else if (v.initialText == "exact")
      v.initial = Initial::exact;
    else if (v.initialText == "approx")
      v.initial = Initial::approx;
    else if (v.initialText == "calculated")
      v.initial = Initial::calculated;
    else
      fail(n, v.name + ": unknown initial \"" + v.initialText + "\"");

    v.declaredType = str(typeNode, "declaredType");
    v.quantity = str(typeNode, "quantity");
    v.unit = str(typeNode, "unit");
    v.displayUnit = str(typeNode, "displayUnit");
    v.start = attr(typeNode, "start");
    v.min = attr(typeNode, "min");
    v.max = attr(typeNode, "max");
    v.nominal = attr(typeNode, "nominal");
    v.derivative = optUnsigned(typeNode, "derivative");
    v.relativeQuantity = boolean(typeNode, "relativeQuantity", false);
    v.unbounded = boolean(typeNode, "unbounded", false);
    v.reinit = boolean(typeNode, "reinit", false);
    return v;
  }

  static Initial defaultInitial(Causality c, Variability v) {
    // FMI 2.0 section 2.2.7, default of "initial" per causality/variability (cases A-G).
    if (v == Variability::constant)
      return (c == Causality::output || c == Causality::local) ? Initial::exact : Initial::none;
    switch (c) {
      case Causality::parameter: return Initial::exact;
      case Causality::calculatedParameter:
      case Causality::output:
      case Causality::local: return Initial::calculated;
      default: return Initial::none;
    }
  }

  std::vector<Unknown> unknowns(const xmlNode* list) const {
    std::vector<Unknown> out;
    for (const xmlNode* c : xml::children(list)) {
      if (!xml::is(c, "Unknown")) continue;
      Unknown u;
      u.line = lineOf(c);
      auto idx = attr(c, "index");
      if (!idx) fail(c, "Unknown without index");
      u.index = static_cast<unsigned>(unsignedValue(c, "index", *idx));
      if (auto d = attr(c, "dependencies")) {
        std::vector<unsigned> deps;
        std::istringstream in(*d);
        std::string tok;
        while (in >> tok) deps.push_back(static_cast<unsigned>(unsignedValue(c, "dependencies", tok)));
        u.dependencies = deps;
      }
      if (auto k = attr(c, "dependenciesKind")) {
        u.hasDependenciesKind = true;
        std::istringstream in(*k);
        std::string tok;
        while (in >> tok) u.dependenciesKind.push_back(tok);
      }
      out.push_back(std::move(u));
    }
    return out;
  }

  ModelDescription document(const xmlNode* root) const {
    ModelDescription md;
    md.fileName = file;
    if (!root || !xml::is(root, "fmiModelDescription")) fail(root, "root element is not <fmiModelDescription>");
    md.rootLine = lineOf(root);
    md.fmiVersion = str(root, "fmiVersion");
    md.modelName = str(root, "modelName");
    md.guid = str(root, "guid");
    md.description = str(root, "description");
    md.author = str(root, "author");
    md.version = str(root, "version");
    md.generationTool = str(root, "generationTool");
    md.generationDateAndTime = str(root, "generationDateAndTime");
    if (auto c = attr(root, "variableNamingConvention")) md.variableNamingConvention = *c;
    md.numberOfEventIndicators = optUnsigned(root, "numberOfEventIndicators");

    for (const xmlNode* e : xml::children(root)) {
      if (xml::is(e, "CoSimulation")) {
        CoSimulationCapabilities cs;
        cs.line = lineOf(e);
        cs.modelIdentifier = str(e, "modelIdentifier");
        cs.needsExecutionTool = boolean(e, "needsExecutionTool", false);
        cs.canHandleVariableCommunicationStepSize = boolean(e, "canHandleVariableCommunicationStepSize", false);
        cs.canInterpolateInputs = boolean(e, "canInterpolateInputs", false);
        cs.maxOutputDerivativeOrder = optUnsigned(e, "maxOutputDerivativeOrder").value_or(0);
        cs.canRunAsynchronuously = boolean(e, "canRunAsynchronuously", false);
        cs.canBeInstantiatedOnlyOncePerProcess = boolean(e, "canBeInstantiatedOnlyOncePerProcess", false);
        cs.canNotUseMemoryManagementFunctions = boolean(e, "canNotUseMemoryManagementFunctions", false);
        cs.canGetAndSetFMUstate = boolean(e, "canGetAndSetFMUstate", false);
        cs.canSerializeFMUstate = boolean(e, "canSerializeFMUstate", false);
        cs.providesDirectionalDerivative = boolean(e, "providesDirectionalDerivative", false);
        for (const xmlNode* sf : xml::children(e))
          if (xml::is(sf, "SourceFiles"))
            for (const xmlNode* f : xml::children(sf)) cs.sourceFiles.push_back(str(f, "name"));
        md.coSimulation = cs;
      } else if (xml::is(e, "ModelExchange")) {
        md.modelExchange = ModelExchangeCapabilities{str(e, "modelIdentifier"), lineOf(e)};
      } else if (xml::is(e, "UnitDefinitions")) {
        for (const xmlNode* u : xml::children(e))
          if (xml::is(u, "Unit")) md.units.push_back(unit(u));
      } else if (xml::is(e, "TypeDefinitions")) {
        for (const xmlNode* t : xml::children(e))
          if (xml::is(t, "SimpleType")) md.typeDefinitions.push_back(simpleType(t));
      } else if (xml::is(e, "LogCategories")) {
        for (const xmlNode* c : xml::children(e))
          if (xml::is(c, "Category")) md.logCategories.push_back({str(c, "name"), str(c, "description"), lineOf(c)});
      } else if (xml::is(e, "DefaultExperiment")) {
        DefaultExperiment d;
        d.line = lineOf(e);
        d.startTime = optReal(e, "startTime");
        d.stopTime = optReal(e, "stopTime");
        d.tolerance = optReal(e, "tolerance");
        d.stepSize = optReal(e, "stepSize");
        md.defaultExperiment = d;
      } else if (xml::is(e, "ModelVariables")) {
        unsigned index = 0;
        for (const xmlNode* sv : xml::children(e))
          if (xml::is(sv, "ScalarVariable")) md.variables.push_back(variable(sv, ++index));
      } else if (xml::is(e, "ModelStructure")) {
        md.modelStructure.line = lineOf(e);
        for (const xmlNode* l : xml::children(e)) {
          if (xml::is(l, "Outputs"))
            md.modelStructure.outputs = unknowns(l);
          else if (xml::is(l, "Derivatives"))
            md.modelStructure.derivatives = unknowns(l);
          else if (xml::is(l, "InitialUnknowns"))
            md.modelStructure.initialUnknowns = unknowns(l);
        }
      }
    }
    md.buildIndex();
    return md;
  }
};

}  // namespace

void ModelDescription::buildIndex() {
  byName_.clear();
  for (std::size_t i = 0; i < variables.size(); ++i) byName_.emplace(variables[i].name, i);  // first wins
}

const ModelVariable* ModelDescription::find(const std::string& name) const {
  auto it = byName_.find(name);
  return it == byName_.end() ? nullptr : &variables[it->second];
}

const Unit* ModelDescription::findUnit(const std::string& name) const {
  for (const auto& u : units)
    if (u.name == name) return &u;
  return nullptr;
}

const SimpleType* ModelDescription::findType(const std::string& name) const {
  for (const auto& t : typeDefinitions)
    if (t.name == name) return &t;
  return nullptr;
}

const ModelVariable* ModelDescription::at(unsigned index) const {
  return index >= 1 && index <= variables.size() ? &variables[index - 1] : nullptr;
}

const ModelVariable* ModelDescription::byValueReference(VarType type, unsigned vr) const {
  for (const auto& v : variables)
    if (v.type == type && v.vr == vr) return &v;
  return nullptr;
}

ModelDescription parseModelDescription(const std::string& path) {
  return parseModelDescriptionString(xml::readTextFile(path), std::filesystem::path(path).filename().string());
}

ModelDescription parseModelDescriptionString(const std::string& text, const std::string& fileName) {
  xml::DocPtr doc = xml::parseMemory(text, fileName);
  const xml::SourceLines src(text);
  Reader r{fileName, src};
  return r.document(xmlDocGetRootElement(doc.get()));
}

const char* toString(VarType t) {
  switch (t) {
    case VarType::Real: return "Real";
    case VarType::Integer: return "Integer";
    case VarType::Boolean: return "Boolean";
    case VarType::String: return "String";
  }
  return "?";
}
const char* toString(Causality c) {
  switch (c) {
    case Causality::parameter: return "parameter";
    case Causality::calculatedParameter: return "calculatedParameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    case Causality::local: return "local";
    case Causality::independent: return "independent";
  }
  return "?";
}
const char* toString(Variability v) {
  switch (v) {
    case Variability::constant: return "constant";
    case Variability::fixed: return "fixed";
    case Variability::tunable: return "tunable";
    case Variability::discrete: return "discrete";
    case Variability::continuous: return "continuous";
  }
  return "?";
}
const char* toString(Initial i) {
  switch (i) {
    case Initial::none: return "none";
    case Initial::exact: return "exact";
    case Initial::approx: return "approx";
    case Initial::calculated: return "calculated";
  }
  return "?";
}

}  // namespace flexflight::master
