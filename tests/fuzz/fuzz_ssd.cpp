// SSP .ssd scenario reader: the input is the .ssd; the FMU files a.fmu, b.fmu and the
// parameter file p.ssv beside it exist (the reader checks that FMU files exist, it does not
// open them).
#include "flexflight/master/error.hpp"
#include "flexflight/master/scenario.hpp"
#include "fuzz_input.hpp"

namespace {
const char kSsv[] =
    "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" "
    "name=\"p\"><ssv:Parameters><ssv:Parameter name=\"m\"><ssv:Real value=\"2\"/></ssv:Parameter>"
    "</ssv:Parameters></ssv:ParameterSet>\n";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = [] {
    fuzz::writeFile("a.fmu", reinterpret_cast<const std::uint8_t*>("x"), 1);
    fuzz::writeFile("b.fmu", reinterpret_cast<const std::uint8_t*>("x"), 1);
    fuzz::writeFile("p.ssv", reinterpret_cast<const std::uint8_t*>(kSsv), sizeof kSsv - 1);
    return true;
  }();
  (void)ready;
  const auto ssd = fuzz::writeFile("s.ssd", data, size);
  try {
    flexflight::master::readScenario(ssd);
  } catch (const flexflight::master::Error&) {
  }
  return 0;
}
