#!/usr/bin/env python3
"""Writes the broken model descriptions in rules/, one per FMI 2.0 prose rule.

Each case is a small modelDescription whose offending line carries the marker '@@'; the
marker is removed and its line number is written into the file's first comment:
  <!-- expect: LINE | SUBJECT | TEXT | SCHEMA -->
(SCHEMA: 'valid' if the file passes the XSD, i.e. only the prose rule catches it).
importer_tests reads that comment. Run this script again after editing a case.
"""
import os

HEAD = '''<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: {expect} -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{guid}">
  <CoSimulation modelIdentifier="{mid}"/>
'''
TAIL = '</fmiModelDescription>\n'


def sv(name, vr, typ="Real", attrs="", tattrs="", mark=False):
    m = "@@" if mark else ""
    return f'    <ScalarVariable name="{name}" valueReference="{vr}"{attrs}>{m}<{typ}{tattrs}/></ScalarVariable>\n'


def doc(body_vars, outputs=(), initial=(), derivatives=(), pre="", guid="{00000000-0000-0000-0000-000000000001}",
        mid="t", cosim=True, structure_extra=None, naming=None):
    s = pre + "  <ModelVariables>\n" + "".join(body_vars) + "  </ModelVariables>\n  <ModelStructure>\n"
    def lst(tag, items):
        if not items:
            return ""
        out = f"    <{tag}>\n"
        for it in items:
            out += f"      {it}\n" if it.startswith("<") else f'      <Unknown index="{it}"/>\n'
        return out + f"    </{tag}>\n"
    s += lst("Outputs", outputs) + lst("Derivatives", derivatives) + lst("InitialUnknowns", initial)
    s += "  </ModelStructure>\n"
    return s, guid, mid, cosim, naming


OUT = ' causality="output"'
PAR = ' causality="parameter" variability="fixed"'
CASES = {}

CASES["dup_name"] = ("x", "duplicate variable name", "valid",
    doc([sv("x", 1, attrs=OUT), sv("x", 2, mark=True)], outputs=["1"], initial=["1"]))
CASES["two_settable_aliases"] = ("p2", "two settable aliases", "valid",
    doc([sv("p1", 1, attrs=PAR, tattrs=' start="1"'), sv("p2", 1, attrs=PAR, tattrs=' start="2"', mark=True)]))
CASES["alias_two_starts"] = ("b", "only one variable of an alias set may have start", "valid",
    doc([sv("a", 1, attrs=' initial="exact"', tattrs=' start="1"'),
         sv("b", 1, attrs=' initial="exact"', tattrs=' start="2"', mark=True)]))
CASES["alias_of_constant"] = ("y", "aliases a constant", "valid",
    doc([sv("c", 1, attrs=' variability="constant"', tattrs=' start="1"'), sv("y", 1, mark=True)]))
CASES["parameter_continuous"] = ("p", "variability=continuous is illegal", "valid",
    doc([sv("p", 1, attrs=' causality="parameter"', tattrs=' start="1"', mark=True)]))
CASES["input_fixed"] = ("u", "causality=input with variability=fixed is illegal", "valid",
    doc([sv("u", 1, attrs=' causality="input" variability="fixed"', tattrs=' start="0"', mark=True)]))
CASES["constant_input"] = ("u", "a constant cannot be a parameter or an input", "valid",
    doc([sv("u", 1, attrs=' causality="input" variability="constant"', tattrs=' start="0"', mark=True)]))
CASES["constant_without_start"] = ("c", "start value required (a constant)", "valid",
    doc([sv("c", 1, attrs=' causality="output" variability="constant"', mark=True)], outputs=["1"]))
CASES["input_without_start"] = ("u", "start value required (an input)", "valid",
    doc([sv("u", 1, attrs=' causality="input"', mark=True)]))
CASES["calculated_with_start"] = ("y", "initial=calculated", "valid",
    doc([sv("y", 1, attrs=OUT, tattrs=' start="3"', mark=True)], outputs=["1"], initial=["1"]))
CASES["exact_without_start"] = ("z", "start value required (initial=exact)", "valid",
    doc([sv("z", 1, attrs=' initial="exact"', mark=True)]))
CASES["parameter_initial_calculated"] = ("p", "initial=calculated is illegal for causality=parameter", "valid",
    doc([sv("p", 1, attrs=PAR + ' initial="calculated"', mark=True)]))
CASES["two_independent"] = ("t2", "only one is allowed", "valid",
    doc([sv("t1", 1, attrs=' causality="independent"'), sv("t2", 2, attrs=' causality="independent"', mark=True)]))
CASES["independent_with_start"] = ("time", "independent variable must not have a start", "valid",
    doc([sv("time", 1, attrs=' causality="independent"', tattrs=' start="0"', mark=True)]))
CASES["continuous_integer"] = ("n", "only allowed for Real", "valid",
    doc([sv("n", 1, typ="Integer", attrs=' variability="continuous"', mark=True)]))
CASES["real_start_unparseable"] = ("p", "start=\"fast\" is not a valid Real", "invalid",
    doc([sv("p", 1, attrs=PAR, tattrs=' start="fast"', mark=True)]))
CASES["integer_start_unparseable"] = ("n", "start=\"1.5\" is not a valid Integer", "invalid",
    doc([sv("n", 1, typ="Integer", attrs=PAR, tattrs=' start="1.5"', mark=True)]))
CASES["boolean_start_unparseable"] = ("flag", "not a Boolean", "invalid",
    doc([sv("flag", 1, typ="Boolean", attrs=PAR, tattrs=' start="yes"', mark=True)]))
CASES["start_above_max"] = ("p", "start=5 is above max=2", "valid",
    doc([sv("p", 1, attrs=PAR, tattrs=' start="5" max="2"', mark=True)]))
CASES["start_below_min"] = ("n", "start=-1 is below min=0", "valid",
    doc([sv("n", 1, typ="Integer", attrs=PAR, tattrs=' start="-1" min="0"', mark=True)]))
CASES["min_greater_than_max"] = ("y", "min=3 is greater than max=1", "valid",
    doc([sv("y", 1, tattrs=' min="3" max="1"', mark=True)]))
ENUM_TYPES = '''  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="free" value="1"/><Item name="clamped" value="2"/></Enumeration></SimpleType>
    <SimpleType name="Length"><Real unit="m"/></SimpleType>
  </TypeDefinitions>
'''
UNITS = '''  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
  </UnitDefinitions>
'''
CASES["enumeration_start_not_item"] = ("mode", "start=7 is not an Item value of 'Mode'", "valid",
    doc([sv("mode", 1, typ="Enumeration", attrs=PAR, tattrs=' declaredType="Mode" start="7"', mark=True)],
        pre=UNITS + ENUM_TYPES))
CASES["unit_not_declared"] = ("x", "unit 'm' is not declared in UnitDefinitions", "valid",
    doc([sv("x", 1, tattrs=' unit="m"', mark=True)]))
CASES["display_unit_not_declared"] = ("x", "displayUnit 'mm' is not a DisplayUnit of unit 'm'", "valid",
    doc([sv("x", 1, tattrs=' unit="m" displayUnit="mm"', mark=True)], pre=UNITS))
CASES["declared_type_missing"] = ("x", "declaredType 'Position' is not defined", "valid",
    doc([sv("x", 1, tattrs=' declaredType="Position"', mark=True)]))
CASES["declared_type_kind"] = ("n", "is a Real type but the variable is Integer", "valid",
    doc([sv("n", 1, typ="Integer", tattrs=' declaredType="Length"', mark=True)], pre=UNITS + ENUM_TYPES))
CASES["output_not_in_outputs"] = ("y2", "not listed in ModelStructure/Outputs", "valid",
    doc([sv("y1", 1, attrs=OUT), sv("y2", 2, attrs=OUT, mark=True)], outputs=["1"], initial=["1", "2"]))
CASES["outputs_lists_local"] = ("ModelStructure/Outputs", "only outputs belong in Outputs", "valid",
    doc([sv("y", 1, attrs=OUT), sv("l", 2)], outputs=["1", '<Unknown index="2"/>@@'], initial=["1"]))
CASES["outputs_twice"] = ("ModelStructure/Outputs", "listed twice", "valid",
    doc([sv("y", 1, attrs=OUT)], outputs=["1", '<Unknown index="1"/>@@'], initial=["1"]))
CASES["outputs_index_out_of_range"] = ("ModelStructure/Outputs", "index=\"5\" is out of range", "valid",
    doc([sv("y", 1, attrs=OUT)], outputs=["1", '<Unknown index="5"/>@@'], initial=["1"]))
CASES["derivatives_lists_non_derivative"] = ("ModelStructure/Derivatives", "has no derivative attribute", "valid",
    doc([sv("x", 1, attrs=' initial="exact"', tattrs=' start="0"'), sv("l", 2)], derivatives=['<Unknown index="2"/>@@']))
CASES["derivative_not_listed"] = ("der(x)", "not listed in ModelStructure/Derivatives", "valid",
    doc([sv("x", 1, attrs=' initial="exact"', tattrs=' start="0"'), sv("der(x)", 2, tattrs=' derivative="1"', mark=True)]))
CASES["derivative_index_out_of_range"] = ("der(x)", "derivative=\"9\" is not a ModelVariables index", "valid",
    doc([sv("x", 1, attrs=' initial="exact"', tattrs=' start="0"'), sv("der(x)", 2, tattrs=' derivative="9"', mark=True)],
        derivatives=["2"], initial=["2"]))
CASES["initial_unknown_missing"] = ("y2", "must be listed in ModelStructure/InitialUnknowns", "valid",
    doc([sv("y1", 1, attrs=OUT), sv("y2", 2, attrs=OUT, mark=True)], outputs=["1", "2"], initial=["1"]))
CASES["initial_unknown_extra"] = ("ModelStructure/InitialUnknowns", "does not belong in InitialUnknowns", "valid",
    doc([sv("y", 1, attrs=OUT), sv("p", 2, attrs=PAR, tattrs=' start="1"')], outputs=["1"],
        initial=["1", '<Unknown index="2"/>@@']))
CASES["initial_unknowns_unsorted"] = ("ModelStructure/InitialUnknowns", "must be sorted by ascending index", "valid",
    doc([sv("y1", 1, attrs=OUT), sv("y2", 2, attrs=OUT)], outputs=["1", "2"], initial=["2", '<Unknown index="1"/>@@']))
CASES["dependency_out_of_range"] = ("ModelStructure/Outputs", "dependency 9 is out of range", "valid",
    doc([sv("y", 1, attrs=OUT), sv("u", 2, attrs=' causality="input"', tattrs=' start="0"')],
        outputs=['<Unknown index="1" dependencies="2 9"/>@@'], initial=["1"]))
CASES["dependency_on_local"] = ("ModelStructure/Outputs", "depends on 2 ('l'), which is not an input", "valid",
    doc([sv("y", 1, attrs=OUT), sv("l", 2)], outputs=['<Unknown index="1" dependencies="2"/>@@'], initial=["1"]))
CASES["dependencies_kind_count"] = ("ModelStructure/Outputs", "2 dependencies but 1 dependenciesKind", "valid",
    doc([sv("y", 1, attrs=OUT), sv("u", 2, attrs=' causality="input"', tattrs=' start="0"'),
         sv("w", 3, attrs=' causality="input"', tattrs=' start="0"')],
        outputs=['<Unknown index="1" dependencies="2 3" dependenciesKind="dependent"/>@@'], initial=["1"]))
CASES["log_category_duplicate"] = ("LogCategories/Category 'logAll'", "duplicate log category", "valid",
    doc([sv("x", 1)], pre='  <LogCategories>\n    <Category name="logAll"/>\n    <Category name="logAll"/>@@\n  </LogCategories>\n'))
CASES["default_experiment_stop_before_start"] = ("DefaultExperiment", "is not after startTime", "valid",
    doc([sv("x", 1)], pre='  <DefaultExperiment startTime="2" stopTime="1"/>@@\n'))
CASES["model_identifier_invalid"] = ("CoSimulation", "is not a valid C identifier", "valid",
    doc([sv("x", 1)], mid="1bad-id"))
CASES["guid_empty"] = ("fmiModelDescription", "guid is empty", "valid", doc([sv("x", 1)], guid=""))
# Structured names (FMI 2.0 section 2.2.9): a blank outside quotes, an empty path element, a
# name that starts with a digit.
CASES["structured_name_blank"] = ("x y", "not a structured name", "valid",
    doc([sv("x y", 1, mark=True)], naming="structured"))
CASES["structured_name_empty_part"] = ("a..b", "not a structured name", "valid",
    doc([sv("a..b", 1, mark=True)], naming="structured"))
CASES["structured_name_digits"] = ("4294967296", "not a structured name", "valid",
    doc([sv("4294967296", 1, mark=True)], naming="structured"))
CASES["structured_name_index_range"] = ("x[4294967296]", "array index", "valid",
    doc([sv("x[4294967296]", 1, mark=True)], naming="structured"))
CASES["no_cosimulation"] = ("fmiModelDescription", "no <CoSimulation> element", "valid", doc([sv("x", 1)], cosim=False))


def render(name, subject, text, schema, parts):
    body, guid, mid, cosim, naming = parts
    head = HEAD.format(expect="{expect}", guid=guid, mid=mid)
    if naming:
        head = head.replace(f'guid="{guid}"', f'guid="{guid}" variableNamingConvention="{naming}"')
    if not cosim:
        head = head.replace(f'  <CoSimulation modelIdentifier="{mid}"/>\n',
                            f'  <ModelExchange modelIdentifier="{mid}"/>\n')
    if mid != "t" or guid == "" or not cosim:  # mark the element that is wrong
        key = "<CoSimulation" if mid != "t" else "<fmiModelDescription"
        head = head.replace(key, "@@" + key)
    text_all = head + body + TAIL
    lines = text_all.split("\n")
    marked = [i + 1 for i, l in enumerate(lines) if "@@" in l]
    assert len(marked) == 1, (name, marked)
    text_all = text_all.replace("@@", "")
    return text_all.replace("{expect}", f"{marked[0]} | {subject} | {text} | {schema}")


def main():
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "rules")
    os.makedirs(here, exist_ok=True)
    for f in os.listdir(here):
        if f.endswith(".xml"):
            os.remove(os.path.join(here, f))
    for name, (subject, text, schema, parts) in CASES.items():
        with open(os.path.join(here, name + ".xml"), "w") as f:
            f.write(render(name, subject, text, schema, parts))


if __name__ == "__main__":
    main()
