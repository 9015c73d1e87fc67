#!/usr/bin/env python3
"""Generates an FMU's value-reference table from its modelDescription.xml.

The model description is the single source of truth: this writes
  <out>.hpp  enum of value references, named after the variables ("Fa.x" -> Fa_x, "eta[3]" -> eta_3)
  <out>.cpp  flexflight::fmi2::modelInfo(): names, types, causality, variability, initial, start,
             log categories and GUID, for the slave framework.
Usage: generate_variables.py modelDescription.xml OUT_BASENAME NAMESPACE
"""
import re
import sys
import xml.etree.ElementTree as ET

TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration")


def ident(name):
    s = re.sub(r"[^A-Za-z0-9_]", "_", name.replace("]", ""))
    s = re.sub(r"_+", "_", s).strip("_")
    if s[0].isdigit():
        s = "v_" + s
    return s


def default_initial(causality, variability):
    # FMI 2.0 section 2.2.7, table of default "initial" values.
    if variability == "constant":
        return "exact" if causality in ("output", "local") else "none"
    if causality in ("parameter",):
        return "exact"
    if causality == "calculatedParameter":
        return "calculated"
    if causality in ("output", "local"):
        return "calculated"
    return "none"  # input, independent


def cstr(s):
    if s is None:
        return "nullptr"
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def main():
    xml_path, out_base, namespace = sys.argv[1:4]
    root = ET.parse(xml_path).getroot()
    model_id = root.find("CoSimulation").get("modelIdentifier")
    guid = root.get("guid")
    cats = [c.get("name") for c in root.findall("LogCategories/Category")]
    rows = []
    seen = set()
    for sv in root.findall("ModelVariables/ScalarVariable"):
        name = sv.get("name")
        vr = int(sv.get("valueReference"))
        if not 0 <= vr < 1 << 20:
            # The framework indexes its tables by value reference: keep them dense.
            sys.exit(f"{xml_path}: variable '{name}': valueReference {vr} is not in 0 .. 2^20 - 1 (number them densely)")
        typ = next(c for c in sv if c.tag in TYPES)
        t = "Integer" if typ.tag == "Enumeration" else typ.tag
        caus = sv.get("causality", "local")
        var = sv.get("variability", "continuous" if t == "Real" else "discrete")
        ini = sv.get("initial") or default_initial(caus, var)
        idn = ident(name)
        if idn in seen:
            sys.exit(f"{xml_path}: variable '{name}' maps to duplicate identifier '{idn}'")
        seen.add(idn)
        rows.append((idn, name, vr, t, caus, var, ini, typ.get("start")))

    with open(out_base + ".hpp", "w") as h:
        h.write(f"// Generated from {xml_path.split('/')[-1]} by fmi2/tools/generate_variables.py. Do not edit.\n")
        h.write("#pragma once\n\nnamespace " + namespace + " {\n")
        h.write("enum Vr : unsigned {\n")
        for r in rows:
            h.write(f"  {r[0]} = {r[2]},  // {r[1]} ({r[3]}, {r[4]})\n")
        h.write("};\n")
        h.write(f"inline constexpr const char* kModelIdentifier = {cstr(model_id)};\n")
        h.write(f"inline constexpr const char* kGuid = {cstr(guid)};\n")
        h.write(f"inline constexpr unsigned kNumVariables = {len(rows)};\n")
        h.write("}  // namespace " + namespace + "\n")

    with open(out_base + ".cpp", "w") as c:
        c.write(f"// Generated from {xml_path.split('/')[-1]} by fmi2/tools/generate_variables.py. Do not edit.\n")
        c.write('#include "fmi2/slave.hpp"\n\nnamespace flexflight::fmi2 {\nnamespace {\n')
        c.write("const VariableInfo kVariables[] = {\n")
        for idn, name, vr, t, caus, var, ini, start in rows:
            c.write(f"    {{{cstr(name)}, {vr}, Type::{t}, Causality::{caus}, Variability::{var}, "
                    f"Initial::{ini}, {cstr(start)}}},\n")
        c.write("};\n")
        c.write("const char* const kCategories[] = {" + ", ".join(cstr(x) for x in cats) + "};\n")
        c.write("}  // namespace\n\nconst ModelInfo& modelInfo() {\n")
        c.write(f"  static const ModelInfo info{{{cstr(model_id)}, {cstr(guid)}, kVariables, {len(rows)}, "
                f"kCategories, {len(cats)}}};\n  return info;\n}}\n}}  // namespace flexflight::fmi2\n")


if __name__ == "__main__":
    main()
