// Scenario checks that need the FMUs' model descriptions (variable names, types, causality).
#include <map>

#include "flexflight/master/error.hpp"
#include "flexflight/master/model_description.hpp"
#include "flexflight/master/scenario.hpp"

namespace flexflight::master {
namespace {

[[noreturn]] void fail(const SourceLocation& at, const std::string& what) { throw Error(at.str() + ": " + what); }

const std::vector<VariableDescription>& varsOf(const ComponentVariables& all, const std::string& comp,
                                               const SourceLocation& at) {
  auto it = all.find(comp);
  if (it == all.end() || !it->second) fail(at, "no model description loaded for component '" + comp + "'");
  return *it->second;
}

const VariableDescription& need(const ComponentVariables& all, const std::string& comp, const std::string& var,
                                const SourceLocation& at, const std::string& context) {
  const auto* v = findVariable(varsOf(all, comp, at), var);
  if (!v) fail(at, context + "component '" + comp + "' has no variable '" + var + "'");
  return *v;
}

std::string article(Causality c) {
  const std::string s = toString(c);
  return (s[0] == 'i' || s[0] == 'o' ? "an " : "a ") + s;
}

}  // namespace

const VariableDescription* findVariable(const std::vector<VariableDescription>& vars, const std::string& name) {
  for (const auto& v : vars)
    if (v.name == name) return &v;
  return nullptr;
}

void validateScenario(const Scenario& sc, const ComponentVariables& all) {
  for (const auto& c : sc.components) {
    for (const auto& d : c.connectors) {
      const auto& v = need(all, c.name, d.name, d.where, "connector '" + d.name + "': ");
      const std::string kind = toString(v.causality);
      const bool kindOk = d.kind == kind || (d.kind == "inout" && (v.causality == Causality::input || v.causality == Causality::output));
      if (!kindOk)
        fail(d.where, "connector " + c.name + "." + d.name + " is declared kind=\"" + d.kind + "\" but the FMU declares it " + kind);
      if (d.type && *d.type != v.type)
        fail(d.where, "connector " + c.name + "." + d.name + " is declared " + toString(*d.type) + " but the FMU declares it " +
                          toString(v.type));
    }
    for (const auto& p : c.parameters) {
      const auto& v = need(all, c.name, p.variable, p.where, "parameter binding '" + p.variable + "': ");
      const std::string ref = c.name + "." + p.variable;
      if (v.causality != Causality::parameter && v.causality != Causality::input)
        fail(p.where, "parameter binding " + ref + ": the variable is " + article(v.causality) +
                          "; only parameters and inputs can be set");
      if (v.variability == Variability::constant) fail(p.where, "parameter binding " + ref + ": the variable is a constant");
      if (v.type != p.type)
        fail(p.where, "parameter binding " + ref + ": value is ssv:" + toString(p.type) + " but the variable is " + toString(v.type));
    }
  }

  std::map<std::string, const Connection*> inputSource;
  for (const auto& k : sc.connections) {
    const std::string ctx = "connection " + k.str() + ": ";
    const auto& from = need(all, k.startElement, k.startConnector, k.where, ctx);
    const auto& to = need(all, k.endElement, k.endConnector, k.where, ctx);
    if (from.causality != Causality::output && from.causality != Causality::calculatedParameter &&
        from.causality != Causality::parameter)
      fail(k.where, ctx + k.startElement + "." + k.startConnector + " is " + article(from.causality) +
                        ", a connection must start at an output");
    if (to.causality != Causality::input)
      fail(k.where, ctx + k.endElement + "." + k.endConnector + " is " + article(to.causality) +
                        ", not an input; a connection must end at an input");
    if (from.type != to.type)
      fail(k.where, ctx + "type mismatch: " + k.startElement + "." + k.startConnector + " is " + toString(from.type) + ", " +
                        k.endElement + "." + k.endConnector + " is " + toString(to.type));
    const std::string dst = k.endElement + "." + k.endConnector;
    auto [it, fresh] = inputSource.emplace(dst, &k);
    if (!fresh) fail(k.where, ctx + "input " + dst + " is already connected at line " + std::to_string(it->second->where.line));
  }
  for (const auto& o : sc.master.outputs) need(all, o.component, o.variable, sc.master.where, "ff:Master outputs " + o.str() + ": ");
}

}  // namespace flexflight::master
