// The ISA 1976 atmosphere lives in common/ (flexflight/atmosphere.hpp, shared with the aero
// core); the flight core's names for it.
#pragma once

#include "flexflight/atmosphere.hpp"

namespace flexflight::flight {
namespace isa = flexflight::isa;
using flexflight::Atmosphere;
using flexflight::geopotentialAltitude;
using flexflight::isa1976;
using flexflight::isaAtGeopotential;
}  // namespace flexflight::flight
