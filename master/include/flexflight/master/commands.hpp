// `flexflight info FMU` and `flexflight check FMU`; the CLI main calls these. They return the
// process exit code (0: success) and never throw.
#pragma once

#include <iosfwd>
#include <string>

namespace flexflight::master {

// Model name, GUID, capabilities, default experiment and the variable table.
int runInfo(const std::string& fmuPath, std::ostream& out, std::ostream& err);

// Schema, prose rules, load + resolve, instantiate + initialize, one doStep, get all variables,
// FMU state round trip, terminate + free: one "PASS/FAIL <what>" line each. 0 only if all pass.
int runCheck(const std::string& fmuPath, std::ostream& out, std::ostream& err);

}  // namespace flexflight::master
