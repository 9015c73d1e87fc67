// FMU state deserialization of the slave framework (fmi2DeSerializeFMUstate, then
// fmi2SetFMUstate and a step) on the probe test FMU, whose variables are of every type:
// any bytes give fmi2OK or fmi2Error, never a crash or a sanitizer report.
#include <cstdint>

#include "fmi2/fmi2Functions.h"
#include "probe_variables.hpp"

namespace {
void quiet(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...) {}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fmi2CallbackFunctions cb{quiet, nullptr, nullptr, nullptr, nullptr};
  fmi2Component c =
      fmi2Instantiate("fuzz", fmi2CoSimulation, flexflight::fmu::probe::vr::kGuid, "", &cb, fmi2False, fmi2False);
  if (!c) __builtin_trap();
  fmi2FMUstate state = nullptr;
  if (fmi2DeSerializeFMUstate(c, reinterpret_cast<const fmi2Byte*>(data), size, &state) == fmi2OK) {
    if (fmi2SetFMUstate(c, state) == fmi2OK) {
      fmi2DoStep(c, 0.0, 0.1, fmi2True);
      fmi2Real y = 0;
      const fmi2ValueReference vr = flexflight::fmu::probe::vr::y;
      fmi2GetReal(c, &vr, 1, &y);
    }
    fmi2FreeFMUstate(c, &state);
  }
  fmi2FreeInstance(c);
  return 0;
}
