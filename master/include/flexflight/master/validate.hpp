// Checks of a modelDescription.xml: (a) the FMI 2.0 XML schema, (b) the standard's prose rules
// that a schema cannot express (FMI 2.0.x sections 2.2.1-2.2.8 and 4.3.1).
#pragma once

#include <string>
#include <vector>

#include "flexflight/master/model_description.hpp"

namespace flexflight::master {

// One finding: where (line in the XML), about what (a variable name or an element such as
// "ModelStructure/Outputs"), and what is wrong / what to fix.
struct Violation {
  int line = 0;
  std::string subject;
  std::string what;
  // A deviation that common tools accept and that cannot mislead an importer (e.g. a dependency
  // on a tunable parameter, as the Reference-FMUs list): reported, but the check still passes.
  bool warning = false;
  // "<file>:<line>: <subject>: <what>"
  std::string toString(const std::string& file) const;
};

// Directory holding fmi2ModelDescription.xsd: $FLEXFLIGHT_SCHEMA_DIR if set, else the
// project's fmi2/schema compiled in.
std::string schemaDirectory();

// Validates an XML file (or text) against fmi2ModelDescription.xsd. Returns the schema errors
// (subject: the element name); empty means valid. Throws Error if the schema cannot be loaded.
std::vector<Violation> validateSchema(const std::string& xmlPath, const std::string& schemaDir = schemaDirectory());
std::vector<Violation> validateSchemaString(const std::string& xml, const std::string& schemaDir = schemaDirectory());

// The prose rules on a parsed description; empty means all rules hold.
std::vector<Violation> checkRules(const ModelDescription& md);

// True if s is a valid C identifier (modelIdentifier, which names the .so and may prefix functions).
bool isCIdentifier(const std::string& s);

// What is wrong with name under FMI 2.0's structured naming convention (section 2.2.9); empty
// if it is a structured name.
std::string structuredNameError(const std::string& name);

}  // namespace flexflight::master
