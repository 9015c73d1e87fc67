"""Shared writer of the FMUs' modelDescription.xml authoring aids (fmu_*/tools/write_*_xml.py).

Each FMU's script lists its variables once through par / inp / out; this module numbers them
(valueReference = index, 1-based) and writes the document: units, log categories, variables and
ModelStructure. What differs between the FMUs (header text, capabilities, output dependencies)
is passed in, so that the XML each script writes stays what it was.
"""
from xml.sax.saxutils import quoteattr


class Variables:
    """The ordered variable list of one FMU: (name, causality, variability, type, start, unit,
    description, extra attributes or output dependencies)."""

    def __init__(self):
        self.V = []

    def par(self, name, start, unit, desc, typ="Real", extra=""):
        self.V.append((name, "parameter", "fixed", typ, start, unit, desc, extra))

    def inp(self, name, unit, desc):
        self.V.append((name, "input", "continuous", "Real", "0", unit, desc, ""))

    def out(self, name, unit, desc, typ="Real", variability="continuous", deps=""):
        self.V.append((name, "output", variability, typ, None, unit, desc, deps))

    def index(self):
        return {v[0]: i + 1 for i, v in enumerate(self.V)}


def write(path, variables, *, header, units, display, log_categories, default_experiment,
          index_comments=False, quote_start=True, output_dependencies=None, initial_dependencies=None):
    """Write modelDescription.xml.

    header: the lines from <?xml ...?> to the closing line of <CoSimulation .../>.
    units: (name, base-unit attributes, (display name, factor) or None); display: unit -> display unit.
    log_categories: (name, description); default_experiment: the attributes of <DefaultExperiment>.
    index_comments: an <!-- index i --> comment before each variable.
    quote_start: start values through quoteattr (escapes) or written as they are.
    output_dependencies(i, v) / initial_dependencies(i, v): the dependencies attribute text of an
    <Unknown> (None: no attribute, i.e. depends on all knowns).
    """
    V = variables.V
    L = list(header)
    w = L.append
    w('  <UnitDefinitions>')
    for name, base, disp in units:
        if disp:
            w(f'    <Unit name="{name}"><BaseUnit {base}/><DisplayUnit name="{disp[0]}" factor="{disp[1]}"/></Unit>')
        else:
            w(f'    <Unit name="{name}"><BaseUnit {base}/></Unit>')
    w('  </UnitDefinitions>')
    w('  <LogCategories>')
    for c, d in log_categories:
        w(f'    <Category name="{c}" description="{d}"/>')
    w('  </LogCategories>')
    w(f'  <DefaultExperiment {default_experiment}/>')
    w('  <ModelVariables>')
    for i, (name, caus, var, typ, start, unit, desc, extra) in enumerate(V, start=1):
        attrs = f'name="{name}" valueReference="{i}" causality="{caus}" variability="{var}"'
        if index_comments:
            w(f'    <!-- index {i} -->')
        w(f'    <ScalarVariable {attrs} description={quoteattr(desc)}>')
        t = f'<{typ}'
        if unit:
            t += f' unit="{unit}"'
            if unit in display:
                t += f' displayUnit="{display[unit]}"'
        if caus != "output" and extra:  # an output's last field is its dependency list
            t += " " + extra
        if start is not None:
            t += f' start={quoteattr(start)}' if quote_start else f' start="{start}"'
        w(f'      {t}/>')
        w('    </ScalarVariable>')
    w('  </ModelVariables>')
    w('  <ModelStructure>')
    outs = [(i, v) for i, v in enumerate(V, start=1) if v[1] == "output"]
    for tag, deps in (("Outputs", output_dependencies), ("InitialUnknowns", initial_dependencies)):
        w(f'    <{tag}>')
        for i, v in outs:
            d = deps(i, v) if deps else None
            w(f'      <Unknown index="{i}"/>' if d is None else f'      <Unknown index="{i}" dependencies="{d}"/>')
        w(f'    </{tag}>')
    w('  </ModelStructure>')
    w('</fmiModelDescription>')
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")
