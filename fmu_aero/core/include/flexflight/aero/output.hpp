#pragma once
// ParaView-readable output (VTU XML, ASCII) and CSV histories.
#include <fstream>
#include <string>
#include <vector>

#include "flexflight/aero/solver.hpp"

namespace flexflight::aero {

/// Volume solution: density, velocity, pressure, Cp, Mach at the nodes of the original cells.
void writeVolumeVtu(const Solver& s, const std::string& path);
/// Boundary faces with their marker index (cell data) and the same point fields.
void writeSurfaceVtu(const Solver& s, const std::string& path);

/// Append-only CSV with a header line; one row per record.
class CsvHistory {
 public:
  CsvHistory(const std::string& path, const std::vector<std::string>& columns);
  void row(const std::vector<double>& values);

 private:
  std::ofstream out_;
  std::size_t n_;
  std::string path_;
};

}  // namespace flexflight::aero
