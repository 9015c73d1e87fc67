// CSV output of a co-simulation: "time,comp.var,..." then one row per output instant.
// Reals are written with 17 significant digits (round-trip exact), so results can be compared
// bit for bit; every row is flushed, so a run that fails keeps everything computed before.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "flexflight/master/algorithm.hpp"

namespace flexflight::master {

// One CSV column: a variable of a slave of the System.
struct OutputColumn {
  std::size_t slave = 0;
  unsigned vr = 0;
  VarType type = VarType::Real;
  std::string header;  // "component.variable"
};

class CsvWriter {
 public:
  // Creates (truncates) the file and writes the header. Throws Error if it cannot be opened.
  CsvWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns);
  // Resumes a file written before: truncates it to `bytes` (the length at a checkpoint, which
  // held `rows` rows) and appends from there. Throws Error if it is shorter or has another header.
  CsvWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns, std::uint64_t bytes, std::size_t rows);
  // Reads the columns' current values from the system and appends a row at time t.
  void writeRow(System& system, Ticks t);
  // The values of the last row (Reals; Integer/Boolean converted), same order as columns().
  const std::vector<double>& lastValues() const { return last_; }
  const std::vector<OutputColumn>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  std::uint64_t bytes() const { return bytes_; }  // file length so far
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::ofstream out_;
  std::vector<OutputColumn> columns_;
  std::vector<double> last_;
  std::size_t rows_ = 0;
  std::uint64_t bytes_ = 0;
};

// A CSV file read back (tests, tools): header names and numeric rows.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  // Index of a column by name; throws Error if absent.
  std::size_t column(const std::string& name) const;
};
CsvTable readCsv(const std::filesystem::path& file);

}  // namespace flexflight::master
