#include "flexflight/master/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "flexflight/master/error.hpp"

namespace flexflight::master {
namespace {

constexpr std::size_t kBufferBytes = 1 << 20;

// Shortest decimal that reads back to the same double (round-trip exact, as %.17g, but shorter
// and without printf's cost).
void appendReal(std::string& line, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

void appendInt(std::string& line, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

void appendQuoted(std::string& line, const std::string& s) {
  line += '"';
  for (char c : s) {
    if (c == '"') line += '"';
    line += c;
  }
  line += '"';
}

timespec coarseNow() {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC_COARSE, &t);
  return t;
}

double secondsBetween(const timespec& a, const timespec& b) {
  return static_cast<double>(b.tv_sec - a.tv_sec) + 1e-9 * static_cast<double>(b.tv_nsec - a.tv_nsec);
}

std::string headerOf(const std::vector<OutputColumn>& columns) {
  std::string header = "time";
  for (const auto& c : columns) header += ',' + c.header;
  return header;
}

}  // namespace

void CsvWriter::open(int flags) {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CLOEXEC | flags, 0644);
  if (fd_ < 0)
    throw Error(file_.string() + ": cannot open for writing (" + std::strerror(errno) +
                "; does the directory exist and is it writable?)");
  buf_ = std::make_unique<char[]>(kBufferBytes);
  cap_ = kBufferBytes;
  lastFlush_ = coarseNow();
  // One get call per slave and type, in column order within the group.
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const auto& c = columns_[k];
    Group* g = nullptr;
    for (auto& h : groups_)
      if (h.slave == c.slave && h.type == c.type) g = &h;
    if (!g) g = &groups_.emplace_back(Group{c.slave, c.type, {}, {}});
    g->vrs.push_back(c.vr);
    g->columns.push_back(k);
  }
  last_.assign(columns_.size(), 0.0);
  strings_.assign(columns_.size(), std::string());
}

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns)
    : file_(file), columns_(std::move(columns)) {
  open(O_CREAT | O_TRUNC);
  const std::string header = headerOf(columns_) + '\n';
  append(header.data(), header.size());
  flush();
  bytes_ = header.size();
}

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns, std::uint64_t bytes,
                     std::size_t rows)
    : file_(file), columns_(std::move(columns)), rows_(rows), bytes_(bytes) {
  const std::string header = headerOf(columns_);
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
  open(O_APPEND);
}

CsvWriter::~CsvWriter() {
  try {
    flush();
  } catch (const Error&) {
    // Reported by the explicit flush() of the run; a destructor must not throw.
  }
  if (fd_ >= 0) ::close(fd_);
}

void CsvWriter::writeOut(const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw Error(file_.string() + ": write failed (" + std::strerror(errno) + "; disk full?)");
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

void CsvWriter::flush() {
  if (fd_ < 0) return;
  std::size_t done = flushed_.load(std::memory_order_relaxed);
  const std::size_t used = used_.load(std::memory_order_relaxed);
  while (done < used) {
    const ssize_t w = ::write(fd_, buf_.get() + done, used - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw Error(file_.string() + ": write failed (" + std::strerror(errno) + "; disk full?)");
    }
    done += static_cast<std::size_t>(w);
    flushed_.store(done, std::memory_order_relaxed);
    std::atomic_signal_fence(std::memory_order_seq_cst);
  }
  // used_ first: the handler writes [flushed_, used_) and must never see used_ > 0 with old rows.
  used_.store(0, std::memory_order_relaxed);
  std::atomic_signal_fence(std::memory_order_seq_cst);
  flushed_.store(0, std::memory_order_relaxed);
  lastFlush_ = coarseNow();
}

void CsvWriter::flushAfterCrash() noexcept {
  if (fd_ < 0 || !buf_) return;
  std::size_t done = flushed_.load(std::memory_order_relaxed);
  const std::size_t used = used_.load(std::memory_order_relaxed);
  while (done < used) {
    const ssize_t w = ::write(fd_, buf_.get() + done, used - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return;
    done += static_cast<std::size_t>(w);
  }
}

void CsvWriter::append(const char* p, std::size_t n) {
  if (used_.load(std::memory_order_relaxed) + n > cap_) flush();
  if (n > cap_) {
    writeOut(p, n);
    return;
  }
  const std::size_t used = used_.load(std::memory_order_relaxed);
  std::memcpy(buf_.get() + used, p, n);
  // The row's bytes are in the buffer before the handler can see the new length.
  std::atomic_signal_fence(std::memory_order_seq_cst);
  used_.store(used + n, std::memory_order_relaxed);
}

void CsvWriter::writeRow(System& system, Ticks t) {
  for (const auto& g : groups_) {
    Slave& s = system.slave(g.slave);
    const std::size_t n = g.vrs.size();
    switch (g.type) {
      case VarType::Real:
        s.getReal(g.vrs, reals_);
        for (std::size_t k = 0; k < n; ++k) last_[g.columns[k]] = reals_.at(k);
        break;
      case VarType::Integer:
        s.getInteger(g.vrs, ints_);
        for (std::size_t k = 0; k < n; ++k) last_[g.columns[k]] = ints_.at(k);
        break;
      case VarType::Boolean:
        s.getBoolean(g.vrs, bools_);
        for (std::size_t k = 0; k < n; ++k) last_[g.columns[k]] = bools_.at(k) ? 1.0 : 0.0;
        break;
      case VarType::String:
        s.getString(g.vrs, strs_);
        for (std::size_t k = 0; k < n; ++k) strings_[g.columns[k]] = strs_.at(k);
        break;
    }
  }
  line_.clear();
  appendReal(line_, toSeconds(t));
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    line_ += ',';
    switch (columns_[k].type) {
      case VarType::Real: appendReal(line_, last_[k]); break;
      case VarType::Integer: appendInt(line_, static_cast<long long>(last_[k])); break;
      case VarType::Boolean: line_ += last_[k] != 0.0 ? '1' : '0'; break;
      case VarType::String: appendQuoted(line_, strings_[k]); break;
    }
  }
  line_ += '\n';
  append(line_.data(), line_.size());
  bytes_ += line_.size();
  ++rows_;
  if (secondsBetween(lastFlush_, coarseNow()) >= kFlushSeconds) flush();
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
