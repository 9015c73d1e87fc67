#include "flexflight/master/csv_writer.hpp"

#include <cstdio>
#include <sstream>

#include "flexflight/master/error.hpp"

namespace flexflight::master {
namespace {

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string csvQuoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns)
    : file_(file), out_(file, std::ios::trunc), columns_(std::move(columns)) {
  if (!out_) throw Error(file.string() + ": cannot open for writing (does the directory exist and is it writable?)");
  std::string header = "time";
  for (const auto& c : columns_) header += ',' + c.header;
  header += '\n';
  out_ << header;
  out_.flush();
  bytes_ = header.size();
}

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns, std::uint64_t bytes,
                     std::size_t rows)
    : file_(file), columns_(std::move(columns)), rows_(rows), bytes_(bytes) {
  std::string header = "time";
  for (const auto& c : columns_) header += ',' + c.header;
  {
    std::ifstream in(file);
    std::string first;
    if (!in || !std::getline(in, first))
      throw Error(file.string() + ": cannot resume: the CSV of the interrupted run is missing or empty");
    if (first != header) throw Error(file.string() + ": cannot resume: its header differs from the scenario's columns");
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size < bytes)
    throw Error(file.string() + ": cannot resume: the CSV is shorter (" + std::to_string(size) + " bytes) than at the checkpoint (" +
                std::to_string(bytes) + " bytes)");
  std::filesystem::resize_file(file, bytes, ec);
  if (ec) throw Error(file.string() + ": cannot truncate to the checkpoint's length: " + ec.message());
  out_.open(file, std::ios::app);
  if (!out_) throw Error(file.string() + ": cannot open for appending");
  last_.assign(columns_.size(), 0.0);
}

void CsvWriter::writeRow(System& system, Ticks t) {
  std::string line = fmt(toSeconds(t));
  last_.assign(columns_.size(), 0.0);
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const auto& c = columns_[k];
    Slave& s = system.slave(c.slave);
    line += ',';
    switch (c.type) {
      case VarType::Real: {
        std::vector<double> v;
        s.getReal({c.vr}, v);
        last_[k] = v.at(0);
        line += fmt(v.at(0));
        break;
      }
      case VarType::Integer: {
        std::vector<int> v;
        s.getInteger({c.vr}, v);
        last_[k] = v.at(0);
        line += std::to_string(v.at(0));
        break;
      }
      case VarType::Boolean: {
        std::vector<bool> v;
        s.getBoolean({c.vr}, v);
        last_[k] = v.at(0) ? 1.0 : 0.0;
        line += v.at(0) ? "1" : "0";
        break;
      }
      case VarType::String: {
        std::vector<std::string> v;
        s.getString({c.vr}, v);
        line += csvQuoted(v.at(0));
        break;
      }
    }
  }
  line += '\n';
  out_ << line;
  out_.flush();
  bytes_ += line.size();
  if (!out_) throw Error(file_.string() + ": write failed (disk full?)");
  ++rows_;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw Error("CSV has no column '" + name + "'");
}

CsvTable readCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open");
  CsvTable t;
  std::string line, cell;
  if (!std::getline(in, line)) throw Error(file.string() + ": empty CSV");
  std::istringstream h(line);
  while (std::getline(h, cell, ',')) t.header.push_back(cell);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::istringstream r(line);
    while (std::getline(r, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace flexflight::master
