// The one exception type of the master. Messages say what is wrong and where: file:line for
// scenario/model-description problems, FMU instance, variable and fmi2 call for runtime failures.
#pragma once

#include <stdexcept>

namespace flexflight::master {

struct Error : std::runtime_error {
  using runtime_error::runtime_error;
};

}  // namespace flexflight::master
