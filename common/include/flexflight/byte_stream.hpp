// Byte streams of saved states: FMU-state snapshots (fmi2 framework, models' saveState /
// loadState) and the master's checkpoints and engine state. Trivially copyable values are
// stored raw (the same binary on the same platform reads them back, as FMI 2.0 allows for
// serialized FMU states); vectors and strings as a uint64 count and their elements.
// Header-only and free of FMI: both sides of the FMI boundary use it.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace flexflight {

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "put() takes trivially copyable values");
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>, "put() takes vectors of trivially copyable values");
    put<std::uint64_t>(v.size());
    const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(T));
  }
  void put(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void putBytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + n);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

// Reads what ByteWriter wrote; a read past the end, a count larger than the bytes left or a
// bool byte other than 0 or 1 throws Error(what + " is truncated or corrupt (byte N)").
template <class Error>
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size, std::string what)
      : begin_(data), p_(data), end_(data + size), what_(std::move(what)) {}
  template <class T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "get() takes trivially copyable values");
    need(sizeof(T));
    if constexpr (std::is_same_v<T, bool>) {
      // A byte other than 0 or 1 is no bool (loading it as one is undefined behaviour).
      if (*p_ > 1) fail();
      v = *p_ != 0;
    } else {
      std::memcpy(&v, p_, sizeof(T));
    }
    p_ += sizeof(T);
  }
  template <class T>
  T get() {
    T v;
    get(v);
    return v;
  }
  template <class T>
  void get(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>, "get() takes vectors of trivially copyable values");
    static_assert(!std::is_same_v<T, bool>, "vector<bool> is not a contiguous array");
    std::uint64_t n = 0;
    get(n);
    if (n > remaining() / (sizeof(T) ? sizeof(T) : 1)) fail();
    v.resize(n);
    // memcpy must not be given the null data() of an empty vector, even for 0 bytes.
    if (n) std::memcpy(v.data(), p_, n * sizeof(T));
    p_ += n * sizeof(T);
  }
  template <class T>
  std::vector<T> getVector() {
    std::vector<T> v;
    get(v);
    return v;
  }
  std::string getString() {
    std::string s;
    get(s);
    return s;
  }
  void get(std::string& s) {
    std::uint64_t n = 0;
    get(n);
    need(n);
    s.assign(reinterpret_cast<const char*>(p_), n);
    p_ += n;
  }
  void getBytes(void* data, std::size_t n) {
    need(n);
    if (n) std::memcpy(data, p_, n);
    p_ += n;
  }
  // A count of items that follow, each at least bytesEach long, bounded by the bytes left
  // before anything is allocated for them.
  std::uint64_t getCount(std::size_t bytesEach) {
    const auto n = get<std::uint64_t>();
    if (n > remaining() / (bytesEach ? bytesEach : 1)) fail();
    return n;
  }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
  bool atEnd() const { return p_ == end_; }

 private:
  void need(std::uint64_t n) const {
    if (remaining() < n) fail();
  }
  [[noreturn]] void fail() const {
    throw Error(what_ + " is truncated or corrupt (byte " + std::to_string(p_ - begin_) + ")");
  }
  const std::uint8_t* begin_;
  const std::uint8_t* p_;
  const std::uint8_t* end_;
  std::string what_;
};

}  // namespace flexflight
