// The byte stream of FMU states and checkpoints: empty vectors round-trip (memcpy is never
// given the null data() of an empty vector: UBSan reports it, tests/fuzz replays it), a byte
// other than 0 or 1 is no bool, and counts are bounded by the bytes left.
#include "flexflight/byte_stream.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using flexflight::ByteReader;
using flexflight::ByteWriter;

namespace {
struct Bad : std::runtime_error {
  using std::runtime_error::runtime_error;
};
}  // namespace

TEST(ByteStream, EmptyVectorsAndStringsRoundTrip) {
  ByteWriter w;
  w.put(std::vector<double>{});
  w.put(std::string());
  w.put(std::vector<std::uint8_t>{7, 8});
  ByteReader<Bad> r(w.bytes().data(), w.bytes().size(), "state");
  std::vector<double> v{1.0};
  r.get(v);
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(r.getString(), "");
  EXPECT_EQ(r.getVector<std::uint8_t>(), (std::vector<std::uint8_t>{7, 8}));
  EXPECT_TRUE(r.atEnd());
  // An empty stream (data() of an empty vector is null) reads an empty byte block.
  const std::vector<std::uint8_t> none;
  ByteReader<Bad> e(none.data(), none.size(), "empty state");
  e.getBytes(nullptr, 0);
  EXPECT_TRUE(e.atEnd());
  EXPECT_THROW(e.get<std::uint32_t>(), Bad);
}

TEST(ByteStream, BoolIsZeroOrOne) {
  for (std::uint8_t b : {0, 1, 2, 255}) {
    ByteReader<Bad> r(&b, 1, "state");
    if (b <= 1) {
      EXPECT_EQ(r.get<bool>(), b == 1);
    } else {
      try {
        r.get<bool>();
        ADD_FAILURE() << "byte " << int(b) << " read as a bool";
      } catch (const Bad& e) {
        EXPECT_STREQ(e.what(), "state is truncated or corrupt (byte 0)");
      }
    }
  }
}

TEST(ByteStream, CountsAreBoundedByTheBytesLeft) {
  ByteWriter w;
  w.put<std::uint64_t>(1ull << 61);  // a vector of 2^61 doubles in 8 bytes
  ByteReader<Bad> r(w.bytes().data(), w.bytes().size(), "checkpoint");
  std::vector<double> v;
  EXPECT_THROW(r.get(v), Bad);
  ByteReader<Bad> c(w.bytes().data(), w.bytes().size(), "checkpoint");
  EXPECT_THROW(c.getCount(16), Bad);
}
