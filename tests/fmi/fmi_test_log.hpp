// The importer side of an FMU API test: a logger callback that records every message the FMU
// sends (formatted), so tests can assert that an error names the variable or call at fault.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>
#include <vector>

#include "fmi2/fmi2Functions.h"

namespace flexflight::test {

struct Log {
  std::vector<std::string> messages;
  std::vector<fmi2Status> statuses;
  bool contains(const std::string& s) const {
    for (const auto& m : messages)
      if (m.find(s) != std::string::npos) return true;
    return false;
  }
  std::string all() const {
    std::string r;
    for (const auto& m : messages) r += m + "\n";
    return r;
  }
};

// fmi2CallbackLogger; componentEnvironment must point to a Log.
inline void logger(fmi2ComponentEnvironment env, fmi2String, fmi2Status status, fmi2String, fmi2String message, ...) {
  char buf[4096];
  va_list args;
  va_start(args, message);
  std::vsnprintf(buf, sizeof buf, message, args);
  va_end(args);
  auto* log = static_cast<Log*>(env);
  log->messages.emplace_back(buf);
  log->statuses.push_back(status);
}

}  // namespace flexflight::test
