// Minimal reader of the reference CSV files in ../shared/data (header row + rows, no quoted commas
// in the columns the tests use).
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace flexflight::test {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    throw std::runtime_error("CSV has no column '" + name + "'");
  }
  // Value of column `value` in the row whose column `key` equals `k`.
  double lookup(const std::string& key, const std::string& k, const std::string& value) const {
    const int ik = column(key), iv = column(value);
    for (const auto& r : rows)
      if (static_cast<int>(r.size()) > iv && r[ik] == k) return std::stod(r[iv]);
    throw std::runtime_error("CSV has no row with " + key + " = " + k);
  }
};

inline Csv readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open reference data " + path);
  Csv csv;
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::string cell;
    bool quoted = false;
    for (char c : l) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted) {
        out.push_back(cell);
        cell.clear();
      } else
        cell += c;
    }
    out.push_back(cell);
    return out;
  };
  if (std::getline(in, line)) csv.header = split(line);
  while (std::getline(in, line))
    if (!line.empty()) csv.rows.push_back(split(line));
  return csv;
}

inline std::string dataPath(const std::string& rel) {
  return std::string(FLEXFLIGHT_SHARED_DATA) + "/" + rel;
}

}  // namespace flexflight::test
