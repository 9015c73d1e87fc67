// Import of mode shapes computed elsewhere: a documented CSV format (node coordinates and
// modal translations per mode, plus per-mode properties and optional lumped masses) and
// CalculiX ccx .frd ASCII results of a *FREQUENCY step. See docs/structure.md.
#pragma once

#include <string>
#include <vector>

#include "flexflight/structure/fe_model.hpp"

namespace flexflight::structure {

struct ImportResult {
  ModalModel model;
  std::vector<std::string> warnings;  // e.g. missing lumped masses
};

struct CsvModeFiles {
  std::string shapes;  // id, x, y, z, dX_mode1, dY_mode1, dZ_mode1, ... [rX_mode1, rY_mode1, rZ_mode1 per mode]
  std::string modal;   // per-mode table with a header (columns named below)
  std::string masses;  // optional: id, m [, Jxx, Jyy, Jzz, Jxy, Jxz, Jyz]
  std::string frequency_column = "frequency_Hz";
  std::string mass_column = "generalized_mass";
  std::string stiffness_column = "generalized_stiffness";
  std::string damping_column = "damping_ratio";
};

ImportResult importCsvModes(const CsvModeFiles& files);
// Writes the three CSV files with the default column names (masses only if the model has them).
void writeCsvModes(const ModalModel& m, const std::string& shapes, const std::string& modal, const std::string& masses);

// ccx modes are normalised to unit modal mass: generalized mass 1, stiffness omega^2.
// Node masses are not in the .frd: give a masses CSV (same format as above) or get a warning.
ImportResult importFrd(const std::string& frd_path, const std::string& masses_csv = "");

// Lumped masses of the nodes of m from a masses CSV (every node must appear).
void readMassesCsv(const std::string& path, ModalModel& m);

// The message importers give when node masses are missing.
std::string missingMassesMessage(const std::string& source);

}  // namespace flexflight::structure
