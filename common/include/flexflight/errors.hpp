// Error kinds that cores throw and FMU glue maps once (no FMI here):
// - StepFailure: the step could not be taken as asked (divergence, negative density or
//   pressure, inverted cell, inner iterations that do not converge). The core has kept the
//   state before the step, so the caller may retry with a smaller step (FMI: fmi2Discard).
// - ConfigurationError: the model cannot run as configured (bad file, unknown marker,
//   non-physical parameter). Retrying does not help (FMI: fmi2Error).
// Anything else (std::bad_alloc, logic errors) is neither and maps to fmi2Error too.
#pragma once

#include <stdexcept>

namespace flexflight {

struct StepFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ConfigurationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace flexflight
