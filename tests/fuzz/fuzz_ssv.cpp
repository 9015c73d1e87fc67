// SSP .ssv parameter set reader: the input is p.ssv, bound by a fixed .ssd (component a,
// FMU a.fmu beside it).
#include "flexflight/master/error.hpp"
#include "flexflight/master/scenario.hpp"
#include "fuzz_input.hpp"

namespace {
const char kSsd[] =
    "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" "
    "version=\"1.0\" name=\"s\"><ssd:System name=\"sys\"><ssd:Elements>"
    "<ssd:Component name=\"a\" source=\"a.fmu\"><ssd:ParameterBindings>"
    "<ssd:ParameterBinding source=\"p.ssv\"/></ssd:ParameterBindings></ssd:Component>"
    "</ssd:Elements></ssd:System></ssd:SystemStructureDescription>\n";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path ssd = [] {
    fuzz::writeFile("a.fmu", reinterpret_cast<const std::uint8_t*>("x"), 1);
    return fuzz::writeFile("binding.ssd", reinterpret_cast<const std::uint8_t*>(kSsd), sizeof kSsd - 1);
  }();
  fuzz::writeFile("p.ssv", data, size);
  try {
    flexflight::master::readScenario(ssd);
  } catch (const flexflight::master::Error&) {
  }
  return 0;
}
