// info and check subcommands.
#include "flexflight/master/commands.hpp"

#include <cmath>
#include <cstring>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include "flexflight/master/error.hpp"
#include "flexflight/master/fmu_archive.hpp"
#include "flexflight/master/fmu_slave.hpp"
#include "flexflight/master/model_description.hpp"
#include "flexflight/master/validate.hpp"

namespace flexflight::master {

namespace {

std::string yesNo(bool b) {
  return b ? "true" : "false";
}

std::string opt(const std::optional<double>& x) {
  if (!x) return "-";
  std::ostringstream s;
  s << *x;
  return s.str();
}

void table(std::ostream& out, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> w;
  for (const auto& r : rows)
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (w.size() <= i) w.push_back(0);
      w[i] = std::max(w[i], r[i].size());
    }
  for (const auto& r : rows) {
    std::string line = " ";
    for (std::size_t i = 0; i < r.size(); ++i) {
      line += ' ';
      line += r[i];
      if (i + 1 < r.size()) line += std::string(w[i] - r[i].size(), ' ');
    }
    out << line << '\n';
  }
}

}  // namespace

int runInfo(const std::string& fmuPath, std::ostream& out, std::ostream& err) {
  try {
    FmuArchive archive(fmuPath);
    const ModelDescription md = parseModelDescription(archive.modelDescriptionPath());
    out << "FMU:            " << fmuPath << '\n'
        << "modelName:      " << md.modelName << '\n'
        << "fmiVersion:     " << md.fmiVersion << '\n'
        << "GUID:           " << md.guid << '\n';
    if (!md.description.empty()) out << "description:    " << md.description << '\n';
    if (!md.generationTool.empty()) out << "generationTool: " << md.generationTool << '\n';
    if (md.coSimulation) {
      const auto& cs = *md.coSimulation;
      out << "Co-Simulation:  modelIdentifier=" << cs.modelIdentifier << '\n';
      table(out, {{"needsExecutionTool", yesNo(cs.needsExecutionTool)},
                  {"canHandleVariableCommunicationStepSize", yesNo(cs.canHandleVariableCommunicationStepSize)},
                  {"canInterpolateInputs", yesNo(cs.canInterpolateInputs)},
                  {"maxOutputDerivativeOrder", std::to_string(cs.maxOutputDerivativeOrder)},
                  {"canRunAsynchronuously", yesNo(cs.canRunAsynchronuously)},
                  {"canBeInstantiatedOnlyOncePerProcess", yesNo(cs.canBeInstantiatedOnlyOncePerProcess)},
                  {"canNotUseMemoryManagementFunctions", yesNo(cs.canNotUseMemoryManagementFunctions)},
                  {"canGetAndSetFMUstate", yesNo(cs.canGetAndSetFMUstate)},
                  {"canSerializeFMUstate", yesNo(cs.canSerializeFMUstate)},
                  {"providesDirectionalDerivative", yesNo(cs.providesDirectionalDerivative)}});
    } else {
      out << "Co-Simulation:  not supported (no <CoSimulation> element)\n";
    }
    if (md.modelExchange) out << "Model Exchange: modelIdentifier=" << md.modelExchange->modelIdentifier << '\n';
    if (md.defaultExperiment) {
      const auto& d = *md.defaultExperiment;
      out << "DefaultExperiment: startTime=" << opt(d.startTime) << " stopTime=" << opt(d.stopTime)
          << " stepSize=" << opt(d.stepSize) << " tolerance=" << opt(d.tolerance) << '\n';
    }
    if (!md.logCategories.empty()) {
      out << "LogCategories:";
      for (const auto& c : md.logCategories) out << ' ' << c.name;
      out << '\n';
    }
    std::map<Causality, int> counts;
    for (const auto& v : md.variables) ++counts[v.causality];
    out << "Variables: " << md.variables.size();
    for (const auto& [c, n] : counts) out << ", " << n << ' ' << toString(c);
    out << '\n';
    std::vector<std::vector<std::string>> rows{
        {"name", "vr", "type", "causality", "variability", "start", "unit", "description"}};
    for (const auto& v : md.variables)
      rows.push_back({v.name, std::to_string(v.vr), v.typeElement, toString(v.causality), toString(v.variability),
                      v.start.value_or("-"), v.unit.empty() ? "-" : v.unit, v.description});
    table(out, rows);
    return 0;
  } catch (const std::exception& e) {
    err << "flexflight info: " << e.what() << '\n';
    return 1;
  }
}

namespace {

class Checker {
 public:
  Checker(std::ostream& out) : out_(out) {}
  void pass(const std::string& what) {
    out_ << "PASS " << what << '\n';
    ++passed_;
  }
  void fail(const std::string& what, const std::string& why = "") {
    out_ << "FAIL " << what << '\n';
    if (!why.empty()) out_ << "  " << why << '\n';
    ++failed_;
  }
  void skip(const std::string& what) { out_ << "SKIP " << what << '\n'; }
  int failed() const { return failed_; }
  int passed() const { return passed_; }
  std::ostream& out() { return out_; }

 private:
  std::ostream& out_;
  int passed_ = 0, failed_ = 0;
};

struct AllVariables {
  std::vector<unsigned> real, integer, boolean, string;
};

bool sameBits(const std::vector<double>& a, const std::vector<double>& b, std::string& diff,
              const std::vector<unsigned>& vrs, const ModelDescription& md) {
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0 && !(std::isnan(a[i]) && std::isnan(b[i]))) {
      const ModelVariable* v = md.byValueReference(VarType::Real, vrs[i]);
      std::ostringstream s;
      s << std::setprecision(17) << (v ? v->name : "vr " + std::to_string(vrs[i])) << ": " << a[i] << " vs " << b[i];
      diff = s.str();
      return false;
    }
  return a.size() == b.size();
}

// Steps 4-6: the runtime part, on a loaded FMU.
void runtimeChecks(Checker& c, const std::shared_ptr<const Fmu>& fmu) {
  const ModelDescription& md = fmu->modelDescription();
  const auto& cs = *md.coSimulation;
  std::ostream& out = c.out();
  std::unique_ptr<FmuSlave> slave;
  try {
    slave = fmu->instantiate(cs.modelIdentifier, streamLogSink(out));
    c.pass("instantiate '" + cs.modelIdentifier + "' (GUID " + md.guid + ")");
  } catch (const std::exception& e) {
    c.fail("instantiate", e.what());
    return;
  }

  const double t0 = md.defaultExperiment && md.defaultExperiment->startTime ? *md.defaultExperiment->startTime : 0.0;
  const double h = md.defaultExperiment && md.defaultExperiment->stepSize ? *md.defaultExperiment->stepSize : 1e-3;
  AllVariables all;
  for (const auto& v : md.variables) {
    auto& list = v.type == VarType::Real      ? all.real
                 : v.type == VarType::Integer ? all.integer
                 : v.type == VarType::Boolean ? all.boolean
                                              : all.string;
    list.push_back(v.vr);
  }
  std::string step = "setup, enter/exit initialization at t=" + opt(t0);
  try {
    slave->setupExperiment(t0, md.defaultExperiment ? md.defaultExperiment->stopTime : std::nullopt);
    // Set the start values the environment may set before initialization (FMI 2.0 section 4.2.4:
    // inputs and non-constant variables with initial exact or approx).
    int nSet = 0;
    for (const auto& v : md.variables) {
      if (!v.start || v.variability == Variability::constant) continue;
      if (!(v.causality == Causality::input || v.initial == Initial::exact || v.initial == Initial::approx)) continue;
      switch (v.type) {
        case VarType::Real: slave->setReal({v.vr}, {std::strtod(v.start->c_str(), nullptr)}); break;
        case VarType::Integer:
          slave->setInteger({v.vr}, {static_cast<int>(std::strtol(v.start->c_str(), nullptr, 10))});
          break;
        case VarType::Boolean: slave->setBoolean({v.vr}, {*v.start == "true" || *v.start == "1"}); break;
        case VarType::String: slave->setString({v.vr}, {*v.start}); break;
      }
      ++nSet;
    }
    step += " (" + std::to_string(nSet) + " start values set)";
    slave->enterInitialization();
    slave->exitInitialization();
    c.pass(step);
  } catch (const std::exception& e) {
    c.fail(step, e.what());
    return;
  }

  std::vector<double> r1;
  try {
    if (slave->doStep(t0, h) == StepOutcome::discard) {
      c.fail("doStep(t=" + opt(t0) + ", h=" + opt(h) + ")", "the FMU discarded the default step");
      return;
    }
    c.pass("doStep(t=" + opt(t0) + ", h=" + opt(h) + ")");
  } catch (const std::exception& e) {
    c.fail("doStep(t=" + opt(t0) + ", h=" + opt(h) + ")", e.what());
    return;
  }
  try {
    std::vector<int> iv;
    std::vector<bool> bv;
    std::vector<std::string> sv;
    slave->getReal(all.real, r1);
    slave->getInteger(all.integer, iv);
    slave->getBoolean(all.boolean, bv);
    slave->getString(all.string, sv);
    std::string nonFinite;
    for (std::size_t i = 0; i < r1.size(); ++i)
      if (!std::isfinite(r1[i]))
        nonFinite += (nonFinite.empty() ? "" : ", ") + md.byValueReference(VarType::Real, all.real[i])->name;
    const std::string what = "get all variables (" + std::to_string(all.real.size()) + " Real, " +
                             std::to_string(all.integer.size()) + " Integer, " + std::to_string(all.boolean.size()) +
                             " Boolean, " + std::to_string(all.string.size()) + " String)";
    if (nonFinite.empty())
      c.pass(what);
    else
      c.fail(what, "not finite after one step: " + nonFinite);
  } catch (const std::exception& e) {
    c.fail("get all variables", e.what());
    return;
  }

  if (!cs.canGetAndSetFMUstate) {
    c.skip("FMU state get/set (canGetAndSetFMUstate=false)");
  } else {
    const std::string what = "FMU state: save, step, restore, step again gives bitwise the same Reals";
    try {
      const double t1 = t0 + h;
      auto s1 = slave->saveState();
      std::vector<double> a, b;
      slave->doStep(t1, h);
      slave->getReal(all.real, a);
      slave->restoreState(*s1);
      slave->doStep(t1, h);
      slave->getReal(all.real, b);
      std::string diff;
      if (sameBits(a, b, diff, all.real, md))
        c.pass(what);
      else
        c.fail(what, "after restore: " + diff);
      if (!cs.canSerializeFMUstate) {
        c.skip("FMU state serialization (canSerializeFMUstate=false)");
      } else {
        const std::string swhat = "FMU state: serialize, deserialize, restore, step gives bitwise the same Reals";
        auto bytes = slave->serializeState(*s1);
        auto s2 = slave->deserializeState(bytes);
        slave->restoreState(*s2);
        slave->doStep(t1, h);
        std::vector<double> d;
        slave->getReal(all.real, d);
        if (sameBits(a, d, diff, all.real, md))
          c.pass(swhat + " (" + std::to_string(bytes.size()) + " bytes)");
        else
          c.fail(swhat, "after deserialize: " + diff);
      }
    } catch (const std::exception& e) {
      c.fail(what, e.what());
      return;
    }
  }

  try {
    slave->terminate();
    slave.reset();
    c.pass("terminate and free");
  } catch (const std::exception& e) {
    c.fail("terminate and free", e.what());
  }
}

}  // namespace

int runCheck(const std::string& fmuPath, std::ostream& out, std::ostream& err) {
  try {
    Checker c(out);
    std::shared_ptr<const FmuArchive> archive;
    try {
      archive = std::make_shared<const FmuArchive>(fmuPath);
      c.pass("unpack " + fmuPath);
    } catch (const std::exception& e) {
      c.fail("unpack " + fmuPath, e.what());
      out << "check FAILED: " << fmuPath << '\n';
      return 1;
    }
    const std::string mdPath = archive->modelDescriptionPath();

    // (1) schema
    try {
      auto v = validateSchema(mdPath);
      if (v.empty())
        c.pass("schema: modelDescription.xml is valid against the FMI 2.0 XSD");
      else {
        c.fail("schema: modelDescription.xml is not valid against the FMI 2.0 XSD (" + std::to_string(v.size()) +
               (v.size() == 1 ? " error)" : " errors)"));
        for (const auto& x : v) out << "  " << x.toString("modelDescription.xml") << '\n';
      }
    } catch (const std::exception& e) {
      c.fail("schema", e.what());
    }

    // (2) prose rules
    std::shared_ptr<const ModelDescription> md;
    try {
      md = std::make_shared<const ModelDescription>(parseModelDescription(mdPath));
    } catch (const std::exception& e) {
      c.fail("parse modelDescription.xml", e.what());
    }
    if (md) {
      auto v = checkRules(*md);
      std::size_t errors = 0;
      for (const auto& x : v) errors += x.warning ? 0 : 1;
      if (errors == 0)
        c.pass("FMI 2.0 rules: " + std::to_string(md->variables.size()) + " variables, ModelStructure, units, types" +
               (v.empty() ? "" : " (" + std::to_string(v.size()) + (v.size() == 1 ? " warning)" : " warnings)")));
      else
        c.fail("FMI 2.0 rules (" + std::to_string(errors) + (errors == 1 ? " violation)" : " violations)"));
      for (const auto& x : v) out << "  " << x.toString(md->fileName) << '\n';
    }

    // (3) load and resolve; (4)-(6) run
    if (md && md->coSimulation) {
      std::shared_ptr<const Fmu> fmu;
      try {
        fmu = Fmu::load(archive, md);
        c.pass("load binaries/linux64/" + md->coSimulation->modelIdentifier + ".so and resolve " +
               std::to_string(fmu->functionCount()) + " fmi2 functions");
      } catch (const std::exception& e) {
        c.fail("load binary", e.what());
      }
      if (fmu) runtimeChecks(c, fmu);
    } else if (md) {
      c.fail("load binary", "no <CoSimulation> element: nothing to load");
    }

    if (c.failed() == 0)
      out << "check passed: " << c.passed() << " checks, " << fmuPath << '\n';
    else
      out << "check FAILED: " << c.failed() << " of " << (c.failed() + c.passed()) << " checks failed, " << fmuPath
          << '\n';
    return c.failed() == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    err << "flexflight check: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace flexflight::master
