// CSV output of a co-simulation: "time,comp.var,..." then one row per output instant.
// Reals are written as the shortest string that reads back to the same double (std::to_chars),
// so results can be compared bit for bit. Rows are buffered (one write(2) per 1 MiB or per
// kFlushSeconds of wall time, not per row: that was most of the master's cost per step); flush()
// writes them out and must be called at the end of a run, on its error paths and before a
// checkpoint records bytes(); flushAfterCrash() does it from a signal handler.
#pragma once

#include <atomic>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <memory>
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
  static constexpr double kFlushSeconds = 0.5;  // buffered rows reach the file at least this often
  // Creates (truncates) the file and writes the header. Throws Error if it cannot be opened.
  CsvWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns);
  // Resumes a file written before: truncates it to `bytes` (the length at a checkpoint, which
  // held `rows` rows) and appends from there. Throws Error if it is shorter or has another header.
  CsvWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns, std::uint64_t bytes, std::size_t rows);
  ~CsvWriter();  // flushes (errors ignored: call flush() to see them)
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  // Reads the columns' current values from the system and appends a row at time t.
  void writeRow(System& system, Ticks t);
  // Writes the buffered rows to the file. Throws Error if the write fails.
  void flush();
  // flush() for a signal handler (a crash in an FMU): write(2) of the complete rows buffered, no
  // allocation, no exceptions. A row being read when the crash came is not written.
  void flushAfterCrash() noexcept;
  // The values of the last row (Reals; Integer/Boolean converted), same order as columns().
  const std::vector<double>& lastValues() const { return last_; }
  const std::vector<OutputColumn>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  std::uint64_t bytes() const { return bytes_; }  // file length so far
  const std::filesystem::path& file() const { return file_; }

 private:
  // Columns of one slave and type, read with one get call.
  struct Group {
    std::size_t slave;
    VarType type;
    std::vector<unsigned> vrs;
    std::vector<std::size_t> columns;
  };
  void open(int flags);
  void append(const char* p, std::size_t n);
  void writeOut(const char* p, std::size_t n);

  std::filesystem::path file_;
  int fd_ = -1;
  std::vector<OutputColumn> columns_;
  std::vector<Group> groups_;
  std::vector<double> last_;
  std::vector<std::string> strings_;  // String columns' values of the row being written
  std::vector<double> reals_;         // scratch for the get calls
  std::vector<int> ints_;
  std::vector<bool> bools_;
  std::vector<std::string> strs_;
  std::string line_;
  // buf_[flushed_, used_) is written, complete rows only; atomics (lock-free, relaxed) so that
  // the signal handler sees the values stored before the signal.
  std::unique_ptr<char[]> buf_;
  std::size_t cap_ = 0;
  std::atomic<std::size_t> used_{0}, flushed_{0};
  timespec lastFlush_{};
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
