// Gmsh reader: header counts are bounded by the file's size before anything is allocated and
// checked against what the blocks hold, in ASCII and binary files; each bad file gives one
// MeshError naming the file and the byte offset. The inputs are the reproducers committed in
// tests/fuzz/corpus/gmsh (also replayed under ASan + UBSan there).
#include <gtest/gtest.h>

#include <string>

#include "flexflight/aero/mesh.hpp"

using flexflight::aero::MeshError;
using flexflight::aero::readGmsh;

namespace {
std::string corpus(const std::string& name) {
  return std::string(FUZZ_CORPUS_DIR) + "/gmsh/" + name;
}

// The MeshError of reading `name` (fails the test if there is none or another exception).
std::string errorOf(const std::string& name) {
  try {
    readGmsh(corpus(name));
  } catch (const MeshError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " was accepted";
  return "";
}
}  // namespace

TEST(GmshCounts, SeedsRead) {
  for (const char* f : {"pyramids.msh", "pyramids_bin.msh"}) {
    const auto m = readGmsh(corpus(f));
    EXPECT_EQ(m.nNodes(), 9) << f;
    EXPECT_EQ(m.nCells(), 6) << f;
    EXPECT_EQ(m.nFaces(), 6) << f;
  }
}

TEST(GmshCounts, HugeCountsAreRefusedBeforeAllocation) {
  struct Case {
    const char* file;
    const char* fragment;
  };
  for (const Case& c : {Case{"nodes_2pow31.msh", "declares 2147483648 nodes, more than the"},
                        Case{"nodes_99999999999.msh", "declares 99999999999 nodes"},
                        Case{"block_nodes_huge.msh", "declares 2147483648 nodes in a block"},
                        Case{"element_blocks_huge.msh", "declares 4294967296 element blocks"},
                        Case{"bin_nodes_2pow31.msh", "declares 2147483648 nodes"},
                        Case{"bin_nodes_2pow63.msh", "size 9223372036854775813 is out of range"},
                        Case{"bin_element_blocks_huge.msh", "declares 1099511627776 element blocks"}}) {
    const std::string e = errorOf(c.file);
    EXPECT_NE(e.find(corpus(c.file) + " (byte "), std::string::npos) << e;
    EXPECT_NE(e.find(c.fragment), std::string::npos) << e;
  }
}

TEST(GmshCounts, CountsDisagreeingWithTheBlocksAreRefused) {
  struct Case {
    const char* file;
    const char* fragment;
  };
  for (const Case& c :
       {Case{"nodes_minus1.msh", "negative size -1"}, Case{"nodes_doubled.msh", "declares 18 nodes, the blocks hold 9"},
        Case{"elements_negative.msh", "negative size -12"},
        Case{"bin_nodes_doubled.msh", "declares 18 nodes, the blocks hold 9"},
        Case{"bin_elements_minus1.msh", "size 18446744073709551615 is out of range"},
        Case{"nul_in_number.msh", "expected a finite number, found '0.5\\x00'"}}) {
    const std::string e = errorOf(c.file);
    EXPECT_NE(e.find(corpus(c.file) + " (byte "), std::string::npos) << e;
    EXPECT_NE(e.find(c.fragment), std::string::npos) << e;
  }
}
