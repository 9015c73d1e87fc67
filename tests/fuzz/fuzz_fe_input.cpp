// The FE model input reader (flexflight modes MODEL): a model or a FileError "file:line: ...".
#include "flexflight/structure/fe_input.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::MemFile f(data, size);
  try {
    flexflight::structure::readFeInput(f.path());
  } catch (const flexflight::structure::FileError&) {
  }
  return 0;
}
