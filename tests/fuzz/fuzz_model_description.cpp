// modelDescription.xml parser and the FMI 2.0 prose rules (flexflight check; the XML schema
// part is libxml2's and not fuzzed here): a description and violations, or an Error.
#include <string>

#include "flexflight/master/error.hpp"
#include "flexflight/master/model_description.hpp"
#include "flexflight/master/validate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto md =
        flexflight::master::parseModelDescriptionString(std::string(reinterpret_cast<const char*>(data), size));
    flexflight::master::checkRules(md);
  } catch (const flexflight::master::Error&) {
  }
  return 0;
}
