// Numbers in the master's messages and settings summaries (private to master/algorithms).
#pragma once

#include <cstdio>
#include <sstream>
#include <string>

namespace flexflight::master {

// 10 significant digits: times and step sizes in messages.
inline std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// 3 significant digits: tolerances, residuals.
inline std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

}  // namespace flexflight::master
