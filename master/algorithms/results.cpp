#include "flexflight/master/results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "flexflight/master/error.hpp"

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the .npy writer stores native values and declares them little-endian"
#endif

namespace flexflight::master {
namespace {

constexpr std::size_t kBufferBytes = 1 << 20;
constexpr std::size_t kCountDigits = 20;  // .npy: the row count, right-aligned in a fixed field
constexpr char kNpyMagic[] = "\x93NUMPY";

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

// The exact decimal of t ns in seconds ("0.001", "12", "-0.5"): it reads back to toSeconds(t)
// (both correctly rounded) and costs an integer conversion instead of a double's.
void appendTime(std::string& line, Ticks t) {
  char buf[40];
  char* p = buf;
  if (t < 0) {
    *p++ = '-';
    t = -t;
  }
  p = std::to_chars(p, buf + 24, t / kTicksPerSecond).ptr;
  Ticks ns = t % kTicksPerSecond;
  if (ns != 0) {
    char f[9];
    for (int d = 8; d >= 0; --d, ns /= 10) f[d] = static_cast<char>('0' + ns % 10);
    int n = 9;
    while (f[n - 1] == '0') --n;
    *p++ = '.';
    std::memcpy(p, f, static_cast<std::size_t>(n));
    p += n;
  }
  line.append(buf, static_cast<std::size_t>(p - buf));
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

// A Python string literal (the .npy header is a Python dict).
std::string pyString(const std::string& s) {
  std::string o = "'";
  for (char c : s) {
    if (c == '\\' || c == '\'') o += '\\';
    o += c;
  }
  return o + "'";
}

const char* npyType(VarType t) {
  switch (t) {
    case VarType::Real: return "<f8";
    case VarType::Integer: return "<i4";
    case VarType::Boolean: return "|b1";
    case VarType::String: break;
  }
  return nullptr;
}

std::size_t npySize(VarType t) { return t == VarType::Real ? 8 : t == VarType::Integer ? 4 : 1; }

// `rows` right-aligned in kCountDigits characters, without printf (used by a signal handler).
void formatCount(char* out, std::uint64_t rows) {
  for (std::size_t k = kCountDigits; k-- > 0;) {
    out[k] = rows > 0 || k == kCountDigits - 1 ? static_cast<char>('0' + rows % 10) : ' ';
    rows /= 10;
  }
}

}  // namespace

const char* extension(ResultFormat f) { return f == ResultFormat::npy ? ".npy" : ".csv"; }

std::optional<ResultFormat> parseResultFormat(const std::string& s) {
  if (s == "csv") return ResultFormat::csv;
  if (s == "npy") return ResultFormat::npy;
  return std::nullopt;
}

std::string ResultWriter::makeHeader() {
  if (format_ == ResultFormat::csv) {
    std::string h = "time";
    for (const auto& c : columns_) h += ',' + c.header;
    return h + '\n';
  }
  // NPY format 1.0 (2.0 if the header needs more than 64 KiB): magic, version, header length,
  // then the dict, padded with spaces and a newline to a multiple of 64 bytes.
  std::string dict = "{'descr': [('time', '<f8')";
  for (const auto& c : columns_) dict += ", (" + pyString(c.header) + ", '" + npyType(c.type) + "')";
  dict += "], 'fortran_order': False, 'shape': (";
  const std::size_t count = dict.size();
  dict += std::string(kCountDigits, ' ') + ",), }";
  const bool v2 = dict.size() + 1 + 12 > 65535;
  const std::size_t prefix = v2 ? 12 : 10;
  const std::size_t total = (prefix + dict.size() + 1 + 63) / 64 * 64;
  dict.resize(total - prefix - 1, ' ');
  dict += '\n';
  std::string h(kNpyMagic, 6);
  h += static_cast<char>(v2 ? 2 : 1);
  h += '\0';
  const std::size_t len = dict.size();
  for (std::size_t b = 0; b < (v2 ? 4u : 2u); ++b) h += static_cast<char>((len >> (8 * b)) & 0xff);
  h += dict;
  countAt_ = prefix + count;
  return h;
}

void ResultWriter::prepare() {
  if (format_ == ResultFormat::npy) {
    std::set<std::string> seen{"time"};
    for (const auto& c : columns_) {
      if (c.type == VarType::String)
        throw Error(file_.string() + ": column '" + c.header +
                    "' is a String variable: the .npy result format holds numbers only (use --format csv, or leave it out of ff:Output)");
      if (!seen.insert(c.header).second)
        throw Error(file_.string() + ": column '" + c.header + "' appears twice: .npy fields must have distinct names");
    }
    recordBytes_ = 8;
    for (const auto& c : columns_) recordBytes_ += npySize(c.type);
    if (recordBytes_ > kBufferBytes) throw Error(file_.string() + ": " + std::to_string(columns_.size()) + " columns: a .npy row would not fit the 1 MiB buffer");
  }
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

void ResultWriter::open(int flags) {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CLOEXEC | flags, 0644);
  if (fd_ < 0)
    throw Error(file_.string() + ": cannot open for writing (" + std::strerror(errno) +
                "; does the directory exist and is it writable?)");
  // Not value-initialised: zeroing 1 MiB is measurable in a short run's start-up.
  buf_.reset(new char[kBufferBytes]);
  cap_ = kBufferBytes;
  lastFlush_ = coarseNow();
}

ResultWriter::ResultWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns, ResultFormat format)
    : file_(file), format_(format), columns_(std::move(columns)) {
  prepare();
  open(O_CREAT | O_TRUNC);
  const std::string h = makeHeader();
  headerBytes_ = format_ == ResultFormat::npy ? h.size() : 0;
  append(h.data(), h.size());
  bytes_ = h.size();
  flush();
}

ResultWriter::ResultWriter(const std::filesystem::path& file, std::vector<OutputColumn> columns, ResultFormat format,
                           std::uint64_t bytes, std::size_t rows)
    : file_(file), format_(format), columns_(std::move(columns)), rows_(rows), bytes_(bytes) {
  prepare();
  std::string expected = makeHeader();
  {
    std::ifstream in(file, std::ios::binary);
    std::string head(expected.size(), '\0');
    if (!in || !in.read(head.data(), static_cast<std::streamsize>(head.size())))
      throw Error(file.string() + ": cannot resume: the result file of the interrupted run is missing or shorter than its header");
    if (format_ == ResultFormat::npy) std::copy_n(head.begin() + static_cast<std::ptrdiff_t>(countAt_), kCountDigits,
                                                  expected.begin() + static_cast<std::ptrdiff_t>(countAt_));
    if (head != expected)
      throw Error(file.string() + ": cannot resume: its header differs from the scenario's columns (or it is not a " +
                  extension(format_) + " result file)");
  }
  headerBytes_ = format_ == ResultFormat::npy ? expected.size() : 0;
  if (format_ == ResultFormat::npy && bytes != headerBytes_ + rows * recordBytes_)
    throw Error(file.string() + ": cannot resume: the checkpoint's " + std::to_string(bytes) + " bytes are not " +
                std::to_string(rows) + " rows of " + std::to_string(recordBytes_) + " bytes");
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size < bytes)
    throw Error(file.string() + ": cannot resume: the file is shorter (" + std::to_string(size) + " bytes) than at the checkpoint (" +
                std::to_string(bytes) + " bytes)");
  std::filesystem::resize_file(file, bytes, ec);
  if (ec) throw Error(file.string() + ": cannot truncate to the checkpoint's length: " + ec.message());
  // Not O_APPEND: pwrite of the .npy row count must land in the header (Linux appends otherwise).
  open(0);
  if (::lseek(fd_, 0, SEEK_END) < 0) throw Error(file.string() + ": cannot seek to its end (" + std::strerror(errno) + ")");
  if (format_ == ResultFormat::npy) writeRowCount(rows_);
}

ResultWriter::~ResultWriter() {
  try {
    flush();
  } catch (const Error&) {
    // Reported by the explicit flush() of the run; a destructor must not throw.
  }
  if (fd_ >= 0) ::close(fd_);
}

void ResultWriter::writeOut(const char* p, std::size_t n) {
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

void ResultWriter::writeRowCount(std::uint64_t rows) {
  char digits[kCountDigits];
  formatCount(digits, rows);
  if (::pwrite(fd_, digits, kCountDigits, static_cast<off_t>(countAt_)) != static_cast<ssize_t>(kCountDigits))
    throw Error(file_.string() + ": cannot update the row count in the .npy header (" + std::strerror(errno) + ")");
}

void ResultWriter::flush() {
  if (fd_ < 0) return;
  std::size_t done = flushed_.load(std::memory_order_relaxed);
  const std::size_t used = used_.load(std::memory_order_relaxed);
  const bool any = done < used;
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
  // The rows are in the file before the header counts them.
  if (any && format_ == ResultFormat::npy) writeRowCount(rows_);
  lastFlush_ = coarseNow();
}

void ResultWriter::flushAfterCrash() noexcept {
  if (fd_ < 0 || !buf_) return;
  std::size_t done = flushed_.load(std::memory_order_relaxed);
  const std::size_t used = used_.load(std::memory_order_relaxed);
  while (done < used) {
    const ssize_t w = ::write(fd_, buf_.get() + done, used - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) break;
    done += static_cast<std::size_t>(w);
  }
  if (format_ == ResultFormat::npy && recordBytes_ > 0) {
    const off_t size = ::lseek(fd_, 0, SEEK_END);
    if (size < static_cast<off_t>(headerBytes_)) return;
    char digits[kCountDigits];
    formatCount(digits, (static_cast<std::uint64_t>(size) - headerBytes_) / recordBytes_);
    (void)!::pwrite(fd_, digits, kCountDigits, static_cast<off_t>(countAt_));
  }
}

void ResultWriter::append(const char* p, std::size_t n) {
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

void ResultWriter::writeRow(System& system, Ticks t) {
  for (const auto& g : groups_) {
    Slave& s = system.slave(g.slave);
    const std::size_t n = g.vrs.size();
    switch (g.type) {
      case VarType::Real:
        s.getReal(g.vrs, reals_);
        for (std::size_t k = 0; k < n; ++k) last_[g.columns[k]] = reals_[k];
        break;
      case VarType::Integer:
        s.getInteger(g.vrs, ints_);
        for (std::size_t k = 0; k < n; ++k) last_[g.columns[k]] = ints_[k];
        break;
      case VarType::Boolean:
        s.getBoolean(g.vrs, bools_);
        for (std::size_t k = 0; k < n; ++k) last_[g.columns[k]] = bools_[k] ? 1.0 : 0.0;
        break;
      case VarType::String:
        s.getString(g.vrs, strs_);
        for (std::size_t k = 0; k < n; ++k) strings_[g.columns[k]] = strs_[k];
        break;
    }
  }
  if (format_ == ResultFormat::csv) encodeCsv(t);
  else encodeNpy(t);
  ++rows_;
  // The clock every 64 rows: a row can cost less than reading it.
  if ((rows_ & 63) == 0 && secondsBetween(lastFlush_, coarseNow()) >= kFlushSeconds) flush();
}

void ResultWriter::encodeCsv(Ticks t) {
  line_.clear();
  appendTime(line_, t);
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
}

void ResultWriter::encodeNpy(Ticks t) {
  // Straight into the buffer (a record is far smaller than it).
  if (used_.load(std::memory_order_relaxed) + recordBytes_ > cap_) flush();
  const std::size_t used = used_.load(std::memory_order_relaxed);
  char* p = buf_.get() + used;
  const double time = toSeconds(t);
  std::memcpy(p, &time, 8);
  p += 8;
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    switch (columns_[k].type) {
      case VarType::Real: std::memcpy(p, &last_[k], 8); p += 8; break;
      case VarType::Integer: {
        const auto v = static_cast<std::int32_t>(last_[k]);
        std::memcpy(p, &v, 4);
        p += 4;
        break;
      }
      case VarType::Boolean: *p++ = last_[k] != 0.0 ? 1 : 0; break;
      case VarType::String: break;  // refused in prepare()
    }
  }
  // The record is in the buffer before the handler can see the new length.
  std::atomic_signal_fence(std::memory_order_seq_cst);
  used_.store(used + recordBytes_, std::memory_order_relaxed);
  bytes_ += recordBytes_;
}

// --- reading ---------------------------------------------------------------------------------

std::size_t ResultTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string all;
  for (const auto& h : header) all += (all.empty() ? "" : ", ") + h;
  throw Error(file.string() + ": no column '" + name + "' (columns: " + all + ")");
}

namespace {

std::vector<std::string> splitCells(const std::string& s) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(s);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!s.empty() && s.back() == ',') out.emplace_back();
  return out;
}

ResultTable readResultTable(const std::filesystem::path& file, std::istream& in) {
  ResultTable t;
  t.file = file;
  std::string line;
  if (!std::getline(in, line)) throw Error(file.string() + ": empty file (no header)");
  t.header = splitCells(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    for (const auto& cell : splitCells(line)) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      row.push_back(!cell.empty() && *end == '\0' ? v : std::numeric_limits<double>::quiet_NaN());
    }
    row.resize(t.header.size(), std::numeric_limits<double>::quiet_NaN());
    t.rows.push_back(std::move(row));
  }
  return t;
}

// The structured arrays written above (and any 1-D structured .npy of little-endian f8/f4/i8/
// i4/b1 fields); the header dict is parsed just enough for that.
ResultTable readNpyTable(const std::filesystem::path& file, std::istream& in) {
  auto bad = [&](const std::string& what) { return Error(file.string() + ": not a readable result .npy: " + what); };
  char pre[8];
  if (!in.read(pre, 8)) throw bad("truncated");
  const int major = static_cast<unsigned char>(pre[6]);
  std::size_t len = 0;
  unsigned char l[4] = {0, 0, 0, 0};
  if (!in.read(reinterpret_cast<char*>(l), major == 1 ? 2 : 4)) throw bad("truncated");
  for (int b = 3; b >= 0; --b) len = len << 8 | l[b];
  std::string dict(len, '\0');
  if (!in.read(dict.data(), static_cast<std::streamsize>(len))) throw bad("truncated header");
  if (dict.find("'fortran_order': False") == std::string::npos) throw bad("fortran_order is not False");
  const auto d = dict.find("'descr': [");
  const auto s = dict.find("'shape': (");
  if (d == std::string::npos || s == std::string::npos) throw bad("no structured 'descr' list or no 'shape'");
  ResultTable t;
  t.file = file;
  std::vector<std::pair<char, std::size_t>> fields;  // kind, size
  std::size_t p = d + 10;
  while (true) {
    const auto open = dict.find("('", p);
    const auto close = dict.find(']', p);
    if (open == std::string::npos || (close != std::string::npos && close < open)) break;
    std::string name;
    std::size_t q = open + 2;
    for (; q < dict.size() && dict[q] != '\''; ++q) {
      if (dict[q] == '\\' && q + 1 < dict.size()) ++q;
      name += dict[q];
    }
    const auto ts = dict.find('\'', q + 1), te = dict.find('\'', ts + 1);
    if (ts == std::string::npos || te == std::string::npos) throw bad("malformed descr");
    const std::string type = dict.substr(ts + 1, te - ts - 1);
    if (type.size() != 3 || (type[0] != '<' && type[0] != '|')) throw bad("field '" + name + "' has type " + type);
    const char kind = type[1];
    const std::size_t size = static_cast<std::size_t>(type[2] - '0');
    const bool ok = (kind == 'f' && (size == 8 || size == 4)) || (kind == 'i' && (size == 8 || size == 4)) || (kind == 'b' && size == 1);
    if (!ok) throw bad("field '" + name + "' has type " + type);
    t.header.push_back(name);
    fields.emplace_back(kind, size);
    p = dict.find(')', te) + 1;
  }
  if (fields.empty()) throw bad("no fields");
  const std::uint64_t rows = std::strtoull(dict.c_str() + s + 10, nullptr, 10);
  std::size_t record = 0;
  for (const auto& f : fields) record += f.second;
  std::vector<char> buf(record);
  for (std::uint64_t r = 0; r < rows; ++r) {
    if (!in.read(buf.data(), static_cast<std::streamsize>(record))) throw bad("shorter than its " + std::to_string(rows) + " rows");
    std::vector<double> row;
    const char* c = buf.data();
    for (const auto& [kind, size] : fields) {
      double v = 0;
      if (kind == 'f' && size == 8) { std::memcpy(&v, c, 8); }
      else if (kind == 'f') { float x; std::memcpy(&x, c, 4); v = x; }
      else if (kind == 'i' && size == 8) { std::int64_t x; std::memcpy(&x, c, 8); v = static_cast<double>(x); }
      else if (kind == 'i') { std::int32_t x; std::memcpy(&x, c, 4); v = x; }
      else v = *c ? 1.0 : 0.0;
      row.push_back(v);
      c += size;
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace

ResultTable readResultTable(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open");
  char magic[6] = {};
  in.read(magic, 6);
  const bool npy = in.gcount() == 6 && std::memcmp(magic, kNpyMagic, 6) == 0;
  in.clear();
  in.seekg(0);
  return npy ? readNpyTable(file, in) : readResultTable(file, in);
}

}  // namespace flexflight::master
