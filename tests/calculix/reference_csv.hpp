// Reader of the CalculiX reference CSVs in tests/data/calculix (written by ccx_reference.py):
// '#' provenance lines, one header line of column names, rows of numbers. Throws naming file
// and line on anything else.
#pragma once

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace flexflight::test {

struct ReferenceCsv {
  std::map<std::string, std::vector<double>> columns;
  const std::vector<double>& operator[](const std::string& name) const {
    const auto it = columns.find(name);
    if (it == columns.end()) throw std::runtime_error("reference CSV has no column '" + name + "'");
    return it->second;
  }
};

inline ReferenceCsv readReferenceCsv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open");
  std::vector<std::string> names;
  ReferenceCsv csv;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (names.empty()) {
      names = cells;
      continue;
    }
    if (cells.size() != names.size())
      throw std::runtime_error(file + ":" + std::to_string(lineno) + ": " + std::to_string(cells.size()) +
                               " values, expected " + std::to_string(names.size()));
    for (std::size_t k = 0; k < cells.size(); ++k) {
      char* end = nullptr;
      const double v = std::strtod(cells[k].c_str(), &end);
      if (end == cells[k].c_str() || *end != '\0')
        throw std::runtime_error(file + ":" + std::to_string(lineno) + ": '" + cells[k] + "' is not a number");
      csv.columns[names[k]].push_back(v);
    }
  }
  if (names.empty() || csv.columns[names[0]].size() < 2) throw std::runtime_error(file + ": no data rows");
  return csv;
}

}  // namespace flexflight::test
