// The NumPy .npy result format (`flexflight run --format npy`), through the flexflight binary:
// - round trip: the same run written as CSV and as .npy reads back (readResultTable) with the
//   same header, the same rows and bitwise the same values, time included (the CSV time is the
//   exact decimal of the nanosecond clock, the .npy time toSeconds(ticks)); the file's layout is
//   checked byte by byte (NPY 1.0, header padded to 64 bytes, size = header + rows * record);
// - /usr/bin/python3 + numpy, if present: numpy.load reads the files with the same shape, field
//   names and types and bitwise the same values (skipped with a message otherwise);
// - checkpoint / SIGKILL / resume: the resumed results.npy is bitwise the uninterrupted one, the
//   file cut by the kill still loads;
// - a crashing FMU (SIGSEGV, SIGFPE in fmi2DoStep): exit 1, the results.npy left behind is a
//   valid .npy whose header counts exactly the complete records in it;
// - a String column is refused with an error naming the column and the format.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "flexflight/master/checkpoint.hpp"
#include "flexflight/master/error.hpp"
#include "flexflight/master/results.hpp"
#include "rigid_scenario.hpp"
#include "spawn.hpp"

using namespace flexflight::master;
using fftest::Finished;
using fftest::runFlexflight;
using fftest::slurp;
using fftest::waitExit;
namespace fs = std::filesystem;

namespace {

const fs::path kFmus = FLEXFLIGHT_TEST_FMU_DIR;
const char* const kPython = "/usr/bin/python3";

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The crash scenario (rigid_scenario.hpp) with columns of every type: Reals (oscillator.x,
// oscillator.v, buggy.t_reached), an Integer (buggy.steps), a Boolean parameter (buggy.discard =
// fpe).
fs::path writeMixed(const fs::path& dir, double tFail, bool fpe, double stop, double step, double outputInterval) {
  return fftest::writeCrashScenario(
      dir, kFmus, tFail, fpe, stop, step,
      "outputInterval=\"" + fftest::num(outputInterval) +
          "\" outputs=\"oscillator.x,oscillator.v,buggy.t_reached,buggy.steps,buggy.discard\"");
}

const std::vector<std::string> kMixedHeader{"time",        "oscillator.x", "oscillator.v", "buggy.t_reached",
                                            "buggy.steps", "buggy.discard"};
const char* const kMixedDescr =
    "'descr': [('time', '<f8'), ('oscillator.x', '<f8'), ('oscillator.v', '<f8'), ('buggy.t_reached', '<f8'), "
    "('buggy.steps', '<i4'), ('buggy.discard', '|b1')]";
constexpr std::size_t kMixedRecord = 8 + 3 * 8 + 4 + 1;

// An .npy file taken apart without the reader under test.
struct NpyLayout {
  std::string bytes;
  int major = 0, minor = 0;
  std::size_t headerBytes = 0;  // magic .. the dict's newline
  std::string dict;
  long long shapeRows = -1;  // the row count in 'shape': (N,)
};

NpyLayout npyLayout(const fs::path& file) {
  NpyLayout l;
  l.bytes = slurp(file);
  const std::string& b = l.bytes;
  if (b.size() < 10 || b.compare(0, 6, "\x93NUMPY") != 0) return l;
  l.major = static_cast<unsigned char>(b[6]);
  l.minor = static_cast<unsigned char>(b[7]);
  std::size_t len = 0, prefix = 10;
  if (l.major == 1) {
    len = static_cast<unsigned char>(b[8]) | static_cast<std::size_t>(static_cast<unsigned char>(b[9])) << 8;
  } else {
    prefix = 12;
    for (int k = 3; k >= 0; --k) len = len << 8 | static_cast<unsigned char>(b[8 + static_cast<std::size_t>(k)]);
  }
  l.headerBytes = prefix + len;
  if (l.headerBytes > b.size()) return l;
  l.dict = b.substr(prefix, len);
  const auto s = l.dict.find("'shape': (");
  if (s != std::string::npos) {
    char* end = nullptr;
    l.shapeRows = std::strtoll(l.dict.c_str() + s + 10, &end, 10);
    if (std::strncmp(end, ",)", 2) != 0) l.shapeRows = -2;
  }
  return l;
}

template <class T>
T recordField(const NpyLayout& l, std::size_t row, std::size_t offset) {
  T v{};
  std::memcpy(&v, l.bytes.data() + l.headerBytes + row * kMixedRecord + offset, sizeof v);
  return v;
}

void expectSameTables(const ResultTable& a, const ResultTable& b) {
  ASSERT_EQ(a.header, b.header);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  std::size_t differ = 0;
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    ASSERT_EQ(a.rows[r].size(), a.header.size());
    ASSERT_EQ(b.rows[r].size(), b.header.size());
    for (std::size_t c = 0; c < a.header.size(); ++c)
      if (!sameBits(a.rows[r][c], b.rows[r][c]) && differ++ < 5)
        ADD_FAILURE() << "row " << r << " column " << a.header[c] << ": " << a.rows[r][c] << " vs " << b.rows[r][c];
  }
  EXPECT_EQ(differ, 0u) << "cells that differ";
}

bool numpyAvailable() {
  return access(kPython, X_OK) == 0 &&
         std::system((std::string(kPython) + " -c 'import numpy' >/dev/null 2>&1").c_str()) == 0;
}

// numpy.load of `file` through /usr/bin/python3: "rows\nname,...\ntype,...\n" then one line per
// row of repr(float(value)) (shortest round-trip decimals); "FAILED..." if it failed.
std::string numpyDump(const fs::path& file) {
  const std::string cmd = std::string(kPython) +
                          " -c 'import sys, numpy\n"
                          "a = numpy.load(sys.argv[1])\n"
                          "print(a.shape[0])\n"
                          "print(\",\".join(a.dtype.names))\n"
                          "print(\",\".join(a.dtype[n].str for n in a.dtype.names))\n"
                          "for r in a: print(\" \".join(repr(float(v)) for v in r.tolist()))' '" +
                          file.string() + "' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return std::string("FAILED: popen");
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = pclose(p);
  if (rc != 0) return "FAILED (exit " + std::to_string(rc) + "): " + out;
  return out;
}

// numpy.load's view of the file equals readResultTable's: same rows, names, types, bits.
void expectNumpyAgrees(const std::string& dump, const ResultTable& t, const std::string& types) {
  ASSERT_NE(dump.rfind("FAILED", 0), 0u) << dump;
  std::istringstream in(dump);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(std::stoul(line), t.rows.size());
  std::getline(in, line);
  std::string names;
  for (const auto& h : t.header) names += (names.empty() ? "" : ",") + h;
  EXPECT_EQ(line, names);
  std::getline(in, line);
  EXPECT_EQ(line, types);
  std::size_t r = 0, differ = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(r, t.rows.size());
    std::istringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; cells >> cell; ++c) {
      ASSERT_LT(c, t.header.size());
      if (!sameBits(std::strtod(cell.c_str(), nullptr), t.rows[r][c]) && differ++ < 5)
        ADD_FAILURE() << "numpy row " << r << " " << t.header[c] << ": " << cell << " vs " << t.rows[r][c];
    }
    ++r;
  }
  EXPECT_EQ(r, t.rows.size());
  EXPECT_EQ(differ, 0u);
}

}  // namespace

TEST(Npy, SameRunAsCsvAndNpyReadsBackBitwiseEqual) {
  const fs::path dir = fftest::tempDir("ff_npy");
  // 2 s in steps of 5 ms, a row every step: 401 rows; t_fail beyond the stop: no crash.
  const fs::path ssd = writeMixed(dir, 100.0, true, 2.0, 0.005, 0.005);
  const Finished csv =
      runFlexflight({"run", ssd.string(), "--out", (dir / "csv").string(), "--no-plot", "--quiet"}, dir / "csv.log");
  ASSERT_EQ(csv.rc, 0) << csv.log;
  const Finished npy =
      runFlexflight({"run", ssd.string(), "--out", (dir / "npy").string(), "--format", "npy", "--no-plot", "--quiet"},
                    dir / "npy.log");
  ASSERT_EQ(npy.rc, 0) << npy.log;
  EXPECT_FALSE(fs::exists(dir / "npy" / "results.csv"));
  EXPECT_FALSE(fs::exists(dir / "csv" / "results.npy"));

  const ResultTable a = readResultTable(dir / "csv" / "results.csv");
  const ResultTable b = readResultTable(dir / "npy" / "results.npy");
  EXPECT_EQ(a.header, kMixedHeader);
  ASSERT_EQ(a.rows.size(), 401u);
  expectSameTables(a, b);
  // The time column is the nanosecond clock: k * 5 ms exactly, as toSeconds gives it.
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    const double t = toSeconds(static_cast<Ticks>(k) * 5'000'000);
    EXPECT_TRUE(sameBits(a.rows[k][0], t)) << "CSV row " << k << ": " << a.rows[k][0];
    EXPECT_TRUE(sameBits(b.rows[k][0], t)) << "npy row " << k << ": " << b.rows[k][0];
  }
  // Real numbers in the columns, not zeros: x = cos t, 400 steps counted, discard = true.
  const auto& last = b.rows.back();
  EXPECT_NEAR(last[b.column("oscillator.x")], std::cos(2.0), 1e-6);
  EXPECT_NEAR(last[b.column("oscillator.v")], -std::sin(2.0), 1e-6);
  EXPECT_EQ(last[b.column("buggy.steps")], 400.0);
  EXPECT_EQ(last[b.column("buggy.t_reached")], 2.0);
  EXPECT_EQ(last[b.column("buggy.discard")], 1.0);

  // The layout, byte by byte.
  const NpyLayout l = npyLayout(dir / "npy" / "results.npy");
  EXPECT_EQ(l.major, 1);
  EXPECT_EQ(l.minor, 0);
  EXPECT_EQ(l.headerBytes % 64, 0u) << l.headerBytes;
  ASSERT_FALSE(l.dict.empty());
  EXPECT_EQ(l.dict.back(), '\n');
  EXPECT_NE(l.dict.find(kMixedDescr), std::string::npos) << l.dict;
  EXPECT_NE(l.dict.find("'fortran_order': False"), std::string::npos) << l.dict;
  EXPECT_EQ(l.shapeRows, 401) << l.dict;
  EXPECT_EQ(l.bytes.size(), l.headerBytes + 401 * kMixedRecord);
  // The last record decoded by hand: time 2, steps 400 (int32 at 32), discard 1 (byte at 36).
  EXPECT_EQ(recordField<double>(l, 400, 0), 2.0);
  EXPECT_TRUE(sameBits(recordField<double>(l, 400, 8), last[1]));
  EXPECT_EQ(recordField<std::int32_t>(l, 400, 32), 400);
  EXPECT_EQ(recordField<std::uint8_t>(l, 400, 36), 1);
  EXPECT_EQ(recordField<std::int32_t>(l, 0, 32), 0);
  std::printf("401 rows: CSV %zu bytes, .npy %zu bytes (header %zu + 401 x %zu); tables bitwise equal\n",
              static_cast<std::size_t>(fs::file_size(dir / "csv" / "results.csv")), l.bytes.size(), l.headerBytes,
              kMixedRecord);
  fs::remove_all(dir);
}

TEST(Npy, NumpyLoadsTheFileWithTheSameRowsNamesAndValues) {
  if (!numpyAvailable()) GTEST_SKIP() << kPython << " or its numpy module is missing: numpy.load not checked";
  const fs::path dir = fftest::tempDir("ff_npy");
  const fs::path ssd = writeMixed(dir, 100.0, true, 2.0, 0.005, 0.005);
  const Finished npy =
      runFlexflight({"run", ssd.string(), "--out", (dir / "npy").string(), "--format", "npy", "--no-plot", "--quiet"},
                    dir / "npy.log");
  ASSERT_EQ(npy.rc, 0) << npy.log;
  const ResultTable t = readResultTable(dir / "npy" / "results.npy");
  ASSERT_EQ(t.rows.size(), 401u);
  expectNumpyAgrees(numpyDump(dir / "npy" / "results.npy"), t, "<f8,<f8,<f8,<f8,<i4,|b1");

  // A file cut by a crash loads too, with the rows before it.
  const fs::path crash = writeMixed(dir, 0.5, false, 1.0, 0.1, 0.1);
  const Finished c = runFlexflight(
      {"run", crash.string(), "--out", (dir / "crash").string(), "--format", "npy", "--no-plot"}, dir / "crash.log");
  ASSERT_EQ(c.rc, 1) << c.log;
  const ResultTable ct = readResultTable(dir / "crash" / "results.npy");
  ASSERT_EQ(ct.rows.size(), 6u);
  expectNumpyAgrees(numpyDump(dir / "crash" / "results.npy"), ct, "<f8,<f8,<f8,<f8,<i4,|b1");
  fs::remove_all(dir);
}

TEST(Npy, KilledAndResumedRunGivesTheSameNpyBitwise) {
  const fs::path dir = fftest::tempDir("ff_npy");
  const fs::path ssd = fftest::writeCheckpointedScenario(dir, kFmus);

  const Finished ref =
      runFlexflight({"run", ssd.string(), "--out", (dir / "ref").string(), "--format", "npy", "--no-plot", "--quiet"},
                    dir / "ref.log");
  ASSERT_EQ(ref.rc, 0) << ref.log;

  const fs::path out = dir / "run";
  ASSERT_NO_FATAL_FAILURE(
      fftest::killAfter({"run", ssd.string(), "--out", out.string(), "--format", "npy", "--no-plot", "--quiet"},
                        out / kCheckpointFile, dir / "run.log"));
  const Checkpoint c = fftest::readMidRunCheckpoint(out);

  // The file cut by the kill loads: its header counts rows that are in it, at least the
  // checkpoint's (flushed before the checkpoint was written).
  constexpr std::size_t record = 8 + 4 * 8;  // time, a.x, a.v, a.a, b.F
  const NpyLayout killed = npyLayout(out / "results.npy");
  ASSERT_GT(killed.headerBytes, 0u);
  const std::size_t recordsInFile = (killed.bytes.size() - killed.headerBytes) / record;
  EXPECT_GE(killed.shapeRows, static_cast<long long>(c.csvRows));
  EXPECT_LE(killed.shapeRows, static_cast<long long>(recordsInFile));
  EXPECT_EQ(c.csvBytes, killed.headerBytes + c.csvRows * record);
  EXPECT_EQ(readResultTable(out / "results.npy").rows.size(), static_cast<std::size_t>(killed.shapeRows));

  // --format is the checkpoint's: giving it again is refused before anything is touched.
  const Finished twice = runFlexflight({"run", "--resume", out.string(), "--format", "npy"}, dir / "twice.log");
  EXPECT_EQ(twice.rc, 2) << twice.log;

  const Finished res = runFlexflight({"run", "--resume", out.string(), "--no-plot", "--quiet"}, dir / "resume.log");
  ASSERT_EQ(res.rc, 0) << res.log;
  EXPECT_NE(res.log.find("resuming from"), std::string::npos) << res.log;
  EXPECT_FALSE(fs::exists(out / "results.csv")) << "the resume must keep the checkpoint's format";
  const std::string a = slurp(dir / "ref" / "results.npy"), b = slurp(out / "results.npy");
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "resumed .npy differs from the uninterrupted run";
  const NpyLayout done = npyLayout(out / "results.npy");
  EXPECT_EQ(done.shapeRows, 6001);
  EXPECT_EQ(done.bytes.size(), done.headerBytes + 6001 * record);
  EXPECT_EQ(readResultTable(out / "results.npy").rows.size(), 6001u);
  std::printf(
      "killed after a checkpoint at t = %.3f s (%llu rows at the checkpoint, %lld counted in the killed file, %zu "
      "records in it); "
      "resumed .npy identical: %s\n",
      toSeconds(c.t), static_cast<unsigned long long>(c.csvRows), killed.shapeRows, recordsInFile,
      a == b ? "yes" : "no");
  fs::remove_all(dir);
}

TEST(Npy, FmuCrashLeavesAValidNpyWithItsCompleteRows) {
  struct Case {
    bool fpe;
    double tFail, step;
    std::size_t rows;  // t = 0 .. t_fail
  };
  // 6 rows (all still buffered when the crash comes) and 40001 rows (1.4 MB: past the 1 MiB
  // buffer, so part of the file was written and counted before the crash).
  for (const Case& k : {Case{false, 0.5, 0.1, 6}, Case{true, 4.0, 1e-4, 40001}}) {
    const fs::path dir = fftest::tempDir("ff_npy");
    const fs::path ssd = writeMixed(dir, k.tFail, k.fpe, k.tFail + 1.0, k.step, k.step);
    const Finished r = runFlexflight(
        {"run", ssd.string(), "--out", (dir / "out").string(), "--format", "npy", "--no-plot"}, dir / "log");
    EXPECT_EQ(r.rc, 1) << r.log;
    char when[64];
    std::snprintf(when, sizeof when, "%.9f", k.tFail);
    EXPECT_NE(r.log.find(std::string("error: component 'buggy' crashed (") + (k.fpe ? "SIGFPE" : "SIGSEGV") +
                         ") in fmi2DoStep from t = " + when + " s"),
              std::string::npos)
        << r.log;
    const fs::path file = dir / "out" / "results.npy";
    EXPECT_NE(r.log.find("the results computed before the crash are in " + file.string()), std::string::npos) << r.log;

    const NpyLayout l = npyLayout(file);
    ASSERT_GT(l.headerBytes, 0u) << "not an .npy";
    EXPECT_EQ(l.headerBytes % 64, 0u);
    const std::size_t payload = l.bytes.size() - l.headerBytes;
    EXPECT_EQ(payload % kMixedRecord, 0u) << "a partial record at the end";
    EXPECT_EQ(l.shapeRows, static_cast<long long>(payload / kMixedRecord))
        << "the header does not count the records in the file";
    EXPECT_EQ(l.shapeRows, static_cast<long long>(k.rows));
    const ResultTable t = readResultTable(file);
    ASSERT_EQ(t.rows.size(), k.rows);
    ASSERT_GT(t.rows.size(), 0u);
    EXPECT_EQ(t.header, kMixedHeader);
    const auto& last = t.rows.back();
    EXPECT_TRUE(sameBits(last[0], toSeconds(toTicks(k.tFail, "t_fail"))));
    EXPECT_NEAR(last[t.column("oscillator.x")], std::cos(k.tFail), 1e-6);
    EXPECT_EQ(last[t.column("buggy.steps")], static_cast<double>(k.rows - 1));
    EXPECT_EQ(last[t.column("buggy.discard")], k.fpe ? 1.0 : 0.0);
    std::printf("crash (%s) at t = %g s: exit %d, .npy %zu bytes = header %zu + %lld records of %zu\n",
                k.fpe ? "SIGFPE" : "SIGSEGV", k.tFail, r.rc, l.bytes.size(), l.headerBytes, l.shapeRows, kMixedRecord);
    fs::remove_all(dir);
  }
}

TEST(Npy, StringColumnIsRefusedNamingTheColumn) {
  // The writer itself (no test FMU has a String output): the .npy holds numbers only; the CSV
  // takes the same columns.
  const fs::path dir = fftest::tempDir("ff_npy");
  const std::vector<OutputColumn> columns{{0, 1, VarType::Real, "s.x"}, {0, 6, VarType::String, "s.integrator"}};
  try {
    ResultWriter w(dir / "results.npy", columns, ResultFormat::npy);
    ADD_FAILURE() << "a String column was accepted for .npy";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'s.integrator'"), std::string::npos) << m;
    EXPECT_NE(m.find("String"), std::string::npos) << m;
    EXPECT_NE(m.find(".npy"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(ResultWriter(dir / "results.csv", columns, ResultFormat::csv));
  fs::remove_all(dir);
}

#ifdef FLEXFLIGHT_STRUCTURE_FMU
TEST(Npy, StringOutputOfARunIsRefusedWithExitOne) {
  // The structure FMU's String parameter `integrator` chosen as a column (ff:Master outputs).
  const fs::path dir = fftest::tempDir("ff_npy");
  {
    std::ofstream f(dir / "string.ssd");
    f << fftest::ssdBegin("string_column") << R"(    <ssd:Elements>
      <ssd:Component name="s" source=")"
      << FLEXFLIGHT_STRUCTURE_FMU << R"("/>
    </ssd:Elements>
)" << fftest::ssdEnd(0.01, R"(stepSize="0.001" outputs="s.integrator")");
  }
  const Finished npy = runFlexflight(
      {"run", (dir / "string.ssd").string(), "--out", (dir / "npy").string(), "--format", "npy", "--no-plot"},
      dir / "npy.log");
  EXPECT_EQ(npy.rc, 1) << npy.log;
  EXPECT_NE(npy.log.find("column 's.integrator' is a String variable"), std::string::npos) << npy.log;
  EXPECT_NE(npy.log.find(".npy"), std::string::npos) << npy.log;
  EXPECT_FALSE(fs::exists(dir / "npy" / "results.npy")) << "nothing written for a refused column";
  // the same scenario as CSV runs and writes the String
  const Finished csv = runFlexflight(
      {"run", (dir / "string.ssd").string(), "--out", (dir / "csv").string(), "--no-plot", "--quiet"}, dir / "csv.log");
  EXPECT_EQ(csv.rc, 0) << csv.log;
  EXPECT_NE(slurp(dir / "csv" / "results.csv").find("0.001,\"rk4\""), std::string::npos)
      << slurp(dir / "csv" / "results.csv");
  fs::remove_all(dir);
}
#endif

// A write that fails in the middle of a run (a full disk; here a file size limit, RLIMIT_FSIZE:
// write(2) fails with EFBIG once the file would pass it) ends the run with exit 1 and a message
// naming the file, and leaves a file that ends at its last complete row: no half CSV line, no
// .npy records shifted against the header's count, no gap in the rows.
TEST(ResultFile, FailedWriteLeavesTheRowsBeforeItIntact) {
  const fs::path dir = fftest::tempDir("ff_efbig");
  // The limit holds for every file the run writes, the unpacked FMU binaries too: a sanitized
  // build's (4 MB) pass it before the run starts. Limits and run then grow by whole MiB past them.
  std::uintmax_t so_bytes = 0;
  for (const char* fmu : {"rigid_a", "rigid_b"})
    for (const auto& e : fs::recursive_directory_iterator(kFmus / fmu / "binaries"))
      if (e.is_regular_file()) so_bytes = std::max(so_bytes, e.file_size());
  const rlim_t extra_mib = so_bytes > 1'000'000 ? (so_bytes >> 20) + 1 : 0;
  // 60001 rows (a row every step) of 5 columns: .npy 40 B a row, 1 MiB chunks of ~26000 rows.
  const fs::path ssd =
      fftest::writeRigidScenario(dir, kFmus, fftest::heavy(4),
                                 {{"algorithm", "implicit"}, {"acceleration", "iqn-ils"}, {"extrapolation", "linear"}},
                                 60.0 + 30.0 * static_cast<double>(extra_mib), 0.001);
  for (const char* format : {"npy", "csv"}) {
    const fs::path out = dir / format;
    const rlim_t limit = (std::string(format) == "npy" ? 1'600'000 : 2'500'000) +
                         (extra_mib << 20);  // past the first chunk, short of the second
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const rlimit rl{limit, limit};
      setrlimit(RLIMIT_FSIZE, &rl);
      const int fd = ::open((dir / (std::string(format) + ".log")).c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1);
      dup2(fd, 2);
      const std::string bin = FLEXFLIGHT_BINARY;
      execl(bin.c_str(), bin.c_str(), "run", ssd.c_str(), "--out", out.c_str(), "--format", format, "--no-plot",
            "--quiet", nullptr);
      _exit(127);
    }
    bool signaled = false;
    const int rc = waitExit(pid, &signaled);
    const std::string log = slurp(dir / (std::string(format) + ".log"));
    EXPECT_FALSE(signaled) << format << ": killed by a signal (SIGXFSZ not ignored?)\n" << log;
    EXPECT_EQ(rc, 1) << format << "\n" << log;
    EXPECT_NE(log.find("write failed"), std::string::npos) << log;
    EXPECT_NE(log.find((out / (std::string("results.") + format)).string()), std::string::npos) << log;
    const fs::path file = out / (std::string("results.") + format);
    const std::string bytes = slurp(file);
    ASSERT_LE(bytes.size(), limit);
    if (std::string(format) == "npy") {
      const NpyLayout l = npyLayout(file);
      ASSERT_GT(l.headerBytes, 0u);
      EXPECT_EQ(bytes.size(), l.headerBytes + static_cast<std::size_t>(l.shapeRows) * 40)
          << "records shifted or partial";
      EXPECT_GT(l.shapeRows, 10000) << "the first chunk should be in the file";
    } else {
      ASSERT_FALSE(bytes.empty());
      EXPECT_EQ(bytes.back(), '\n') << "a half line is left at the end";
    }
    const ResultTable t = readResultTable(file);
    ASSERT_GT(t.rows.size(), 10000u) << format;
    EXPECT_LT(t.rows.size(), 60001u + 30000u * extra_mib) << format;  // the run's rows
    for (std::size_t k = 0; k < t.rows.size(); ++k)
      ASSERT_EQ(t.rows[k][0], toSeconds(static_cast<Ticks>(k) * 1'000'000))
          << format << ": row " << k << " out of sequence";
    std::printf("%s with a %llu-byte file limit: exit %d, %zu complete rows kept (%zu bytes); %s", format,
                static_cast<unsigned long long>(limit), rc, t.rows.size(), bytes.size(),
                log.substr(log.find("error:")).c_str());
  }
  fs::remove_all(dir);
}
