// The result file of a co-simulation: a time column and one column per output variable, one row
// per output instant, as CSV (default: text, "time,comp.var,...") or NumPy .npy (a structured
// array with one field per column, what FMPy's simulate_fmu returns; numpy.load reads it).
//
// CSV reals are the shortest string that reads back to the same double (std::to_chars), the time
// the exact decimal of the integer-nanosecond clock, so results compare bit for bit. .npy rows are
// the raw little-endian values (time and Reals float64, Integers int32, Booleans bool): no
// formatting at all, which is what a cheap FMU's long run spends most of its time on with CSV.
//
// Rows are buffered (one write(2) per 1 MiB or per kFlushSeconds of wall time); flush() writes
// them out and must be called at the end of a run, on its error paths and before a checkpoint
// records bytes(); flushAfterCrash() does it from a signal handler. An .npy header's row count is
// rewritten after every flush, so a file cut by a crash or a kill still loads (its rows so far).
#pragma once

#include <atomic>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flexflight/master/algorithm.hpp"

namespace flexflight::master {

enum class ResultFormat { csv, npy };
const char* extension(ResultFormat);  // ".csv", ".npy"
// "csv" | "npy"; nullopt otherwise.
std::optional<ResultFormat> parseResultFormat(const std::string&);

// One result column: a variable of a slave of the System.
struct OutputColumn {
  std::size_t slave = 0;
  unsigned vr = 0;
  VarType type = VarType::Real;
  std::string header;  // "component.variable"
};

class ResultWriter {
 public:
  static constexpr double kFlushSeconds = 0.5;  // buffered rows reach the file at least this often
  // Creates (truncates) the file and writes the header. Throws Error if it cannot be opened, or
  // for .npy if a column is a String (.npy holds numbers only).
  ResultWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns, ResultFormat format = ResultFormat::csv);
  // Resumes a file written before: truncates it to `bytes` (the length at a checkpoint, which
  // held `rows` rows) and appends from there. Throws Error if it is shorter or has another header.
  ResultWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns, ResultFormat format, std::uint64_t bytes,
               std::size_t rows);
  ~ResultWriter();  // flushes (errors ignored: call flush() to see them)
  ResultWriter(const ResultWriter&) = delete;
  ResultWriter& operator=(const ResultWriter&) = delete;
  // Reads the columns' current values from the system and appends a row at time t.
  void writeRow(System& system, Ticks t);
  // Writes the buffered rows to the file. Throws Error if the write fails.
  void flush();
  // flush() for a signal handler (a crash in an FMU): write(2)/pwrite(2) of the complete rows
  // buffered, no allocation, no exceptions. A row being read when the crash came is not written.
  void flushAfterCrash() noexcept;
  // The values of the last row (Reals; Integer/Boolean converted), same order as columns().
  const std::vector<double>& lastValues() const { return last_; }
  const std::vector<OutputColumn>& columns() const { return columns_; }
  ResultFormat format() const { return format_; }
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
  void prepare();  // column groups; .npy: checks the columns, record size
  void open(int flags);
  std::string makeHeader();  // the file's header (.npy: blank row count; sets countAt_)
  void append(const char* p, std::size_t n);
  void writeOut(const char* p, std::size_t n);
  void writeRowCount(std::uint64_t rows);  // .npy: the shape in the header
  void encodeCsv(Ticks t);
  void encodeNpy(Ticks t);

  std::filesystem::path file_;
  ResultFormat format_;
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
  std::size_t headerBytes_ = 0;  // .npy: header length (the rows follow)
  std::size_t countAt_ = 0;      // .npy: offset of the row count's digits in the header
  std::size_t recordBytes_ = 0;  // .npy: bytes per row
  // buf_[flushed_, used_) is written, complete rows only; atomics (lock-free, relaxed) so that
  // the signal handler sees the values stored before the signal.
  std::unique_ptr<char[]> buf_;
  std::size_t cap_ = 0;
  std::atomic<std::size_t> used_{0}, flushed_{0};
  timespec lastFlush_{};
  std::size_t rows_ = 0;
  std::uint64_t bytes_ = 0;
};

// A result file read back (tests, the sweep table, the flutter fit): a numeric CSV with a header
// line (results.csv, sweep.csv; non-numeric cells become NaN) or a results .npy (recognised by
// its magic bytes; Integer and Boolean fields converted to double).
struct ResultTable {
  std::filesystem::path file;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  // Column index by header; throws Error naming the file and listing the columns if absent.
  std::size_t column(const std::string& name) const;
};
// Throws Error naming the file if it cannot be read or is malformed.
ResultTable readResultTable(const std::filesystem::path& file);

}  // namespace flexflight::master
