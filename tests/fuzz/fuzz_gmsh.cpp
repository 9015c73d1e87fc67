// Gmsh MSH 4.1 reader (ASCII and binary) and the load-time mesh checks: any input gives a mesh
// or a MeshError, never another exception, a crash or a sanitizer report.
#include "flexflight/aero/mesh.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::MemFile f(data, size);
  try {
    flexflight::aero::readGmsh(f.path());
  } catch (const flexflight::aero::MeshError&) {
  }
  return 0;
}
