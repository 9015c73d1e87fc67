#pragma once
// What the aero benchmark drivers read about their own process: CPU time, memory, the machine's
// load, and comma-separated option lists. The machine is shared, so CPU time (user + sys of the
// process, all threads) is compared, never wall time, and the load is printed beside it.
#include <sys/resource.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace flexflight::bench {

/// User + sys CPU seconds of the process, all threads.
inline double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// A kB field of /proc/self/status ("VmRSS:", "VmHWM:"); 0 if absent.
inline long statusKiB(const char* field) {
  std::ifstream f("/proc/self/status");
  std::string key;
  long v = 0;
  while (f >> key) {
    if (key == field) {
      f >> v;
      return v;
    }
    f.ignore(1 << 12, '\n');
  }
  return 0;
}

/// The 1, 5 and 15 minute load averages.
inline std::string loadAverage() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

/// "1,2" -> {"1", "2"}.
inline std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string t;
  while (std::getline(ss, t, ',')) out.push_back(t);
  return out;
}

}  // namespace flexflight::bench
