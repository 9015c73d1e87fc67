// The FE input (flexflight modes MODEL) and modal model file readers: every real is finite and
// in its physical range, a NUL byte inside a number is an error (it was a silent end of the
// number), ids and counts do not overflow, and `flexflight modes` writes nothing for a rejected
// model. The inputs are the reproducers in tests/fuzz/corpus (replayed under ASan + UBSan).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "flexflight/modal/modal_model.hpp"
#include "flexflight/structure/fe_input.hpp"

namespace fs = std::filesystem;
using flexflight::modal::FileError;

namespace {
std::string corpus(const std::string& name) {
  return std::string(FUZZ_CORPUS_DIR) + "/" + name;
}

template <class Read>
std::string errorOf(Read read, const std::string& name) {
  try {
    read(corpus(name));
  } catch (const FileError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " was accepted";
  return "";
}

struct Case {
  const char* file;
  int line;
  const char* fragment;
};
}  // namespace

TEST(StructureInputs, FeInputRefusesBadNumbersAndRanges) {
  const auto read = [](const std::string& p) { flexflight::structure::readFeInput(p); };
  for (const Case& c :
       {Case{"fe_input/nul_in_length.fe", 9, "bad number '1\\x00.8' for x2 (a finite real)"},
        Case{"fe_input/damping_inf.fe", 14, "bad number 'inf' for damping ratio (a finite real)"},
        Case{"fe_input/damping_1e400.fe", 14, "bad number '1e400' for damping ratio"},
        Case{"fe_input/line_id_overflow.fe", 9, "exceed the largest node id 9223372036854775807"},
        Case{"fe_input/modes_2pow32_plus1.fe", 13, "number of modes 4294967297 is out of range (1 to 2147483647)"},
        Case{"fe_input/line_elements_huge.fe", 9, "number of elements 400000000 is out of range (1 to 1000000)"},
        Case{"fe_input/nu_minus1.fe", 6, "Poisson's ratio nu must be in (-1, 0.5]"}}) {
    const std::string e = errorOf(read, c.file);
    EXPECT_NE(e.find(corpus(c.file) + ":" + std::to_string(c.line) + ": "), std::string::npos) << e;
    EXPECT_NE(e.find(c.fragment), std::string::npos) << e;
  }
  for (const char* ok : {"fe_input/pendulum.fe", "fe_input/small.fe"})
    EXPECT_NO_THROW(flexflight::structure::readFeInput(corpus(ok))) << ok;
}

TEST(StructureInputs, ModalFileRefusesBadNumbersAndRanges) {
  const auto read = [](const std::string& p) { flexflight::modal::readModalModel(p); };
  for (const Case& c : {Case{"modal_model/damping_inf.modal", 12, "bad number 'inf' for damping ratio (a finite real)"},
                        Case{"modal_model/damping_2.modal", 12, "damping ratio 2 must be in [0, 1]"},
                        Case{"modal_model/nul_in_frequency.modal", 12, "bad number '8\\x00.62' for frequency"},
                        Case{"modal_model/stiffness_nan.modal", 12, "bad number 'nan' for generalized stiffness"},
                        Case{"modal_model/modes_huge.modal", 11, "mode count 1000000000 is more than a"},
                        Case{"modal_model/nodes_huge.modal", 4, "node count 9999999999 is more than a"}}) {
    const std::string e = errorOf(read, c.file);
    EXPECT_NE(e.find(corpus(c.file) + ":" + std::to_string(c.line) + ": "), std::string::npos) << e;
    EXPECT_NE(e.find(c.fragment), std::string::npos) << e;
  }
  const auto m = flexflight::modal::readModalModel(corpus("modal_model/two_nodes.modal"));
  EXPECT_EQ(m.nModes(), 2);
  EXPECT_DOUBLE_EQ(m.frequency_hz(0), 8.62);
}

// The pendulum's first frequency is 8.62 Hz (docs/validation.md); with the NUL its length read
// as 1 m and the run went on at 27.9 Hz. Now the model is refused and no .modal is written.
TEST(StructureInputs, ModesWritesNothingForARejectedModel) {
  const fs::path out = fs::temp_directory_path() / ("ff_modes_" + std::to_string(getpid()) + ".modal");
  fs::remove(out);
  for (const char* bad : {"fe_input/nul_in_length.fe", "fe_input/damping_inf.fe"}) {
    std::ostringstream o, e;
    EXPECT_EQ(flexflight::structure::modesCommand({corpus(bad), "-o", out.string()}, o, e), 1) << bad;
    EXPECT_NE(e.str().find(corpus(bad) + ":"), std::string::npos) << e.str();
    EXPECT_FALSE(fs::exists(out)) << bad;
    EXPECT_FALSE(fs::exists(out.string() + ".tmp")) << bad;
  }
  std::ostringstream o, e;
  ASSERT_EQ(
      flexflight::structure::modesCommand({corpus("fe_input/pendulum.fe"), "-o", out.string(), "--modes", "1"}, o, e),
      0)
      << e.str();
  EXPECT_NEAR(flexflight::modal::readModalModel(out.string()).frequency_hz(0), 8.62, 0.01);
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
  for (const char* opt : {"--modes=0", "--stiffness-scale=inf"}) {
    const std::string o2(opt);
    const auto eq = o2.find('=');
    std::ostringstream a, b;
    EXPECT_EQ(flexflight::structure::modesCommand(
                  {corpus("fe_input/pendulum.fe"), "-o", out.string(), o2.substr(0, eq), o2.substr(eq + 1)}, a, b),
              2)
        << opt;
  }
  fs::remove(out);
}
