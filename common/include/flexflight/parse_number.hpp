// Whole-text number parses for the readers: the text is one number and nothing else (blanks
// around it allowed; an embedded NUL byte, trailing junk or a value outside the range is no
// number). std::strtol/strtod alone stop silently at the first byte they cannot use.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace flexflight {

// fmi2Integer is a 32-bit int (FMI 2.0 fmi2TypesPlatform.h).
inline constexpr long long kFmiIntegerMin = INT32_MIN;
inline constexpr long long kFmiIntegerMax = INT32_MAX;

namespace detail {
inline std::string trimBlanks(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  std::size_t b = 0, e = s.size();
  while (b < e && blank(s[b])) ++b;
  while (e > b && blank(s[e - 1])) --e;
  return std::string(s.substr(b, e - b));
}
}  // namespace detail

// Bytes of a bad token as text a terminal shows: NUL and other control bytes as \xNN.
inline std::string printable(std::string_view w) {
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned char c : w) {
    if (c >= 0x20 && c < 0x7f) {
      s += static_cast<char>(c);
    } else {
      s += "\\x";
      s += hex[c >> 4];
      s += hex[c & 15];
    }
  }
  return s;
}

// An integer in [lo, hi] (default: the fmi2Integer range).
inline std::optional<long long> parseInteger(std::string_view text, long long lo = kFmiIntegerMin,
                                             long long hi = kFmiIntegerMax) {
  const std::string s = detail::trimBlanks(text);
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE || v < lo || v > hi) return std::nullopt;
  return v;
}

// A finite real: no inf, nan or overflow (which strtod returns as inf); an underflow reads as
// the nearest subnormal or 0.
inline std::optional<double> parseFiniteReal(std::string_view text) {
  const std::string s = detail::trimBlanks(text);
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace flexflight
