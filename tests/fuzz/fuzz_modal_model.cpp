// The modal model file reader (flexflight_modal: the structure and aero cores' resource): a
// model or a FileError "file:line: ...".
#include "flexflight/modal/modal_model.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::MemFile f(data, size);
  try {
    flexflight::modal::readModalModel(f.path());
  } catch (const flexflight::modal::FileError&) {
  }
  return 0;
}
