// `flexflight flutter CONFIG [--out DIR] [--fmu-dir DIR] [--no-plot]` (see docs/flutter.md).
#include <iostream>
#include <string>
#include <vector>

#include "flexflight/master/flutter.hpp"

namespace flexflight::app {

namespace {
constexpr const char* kFlutterUsage =
    "usage: flexflight flutter CONFIG [options]\n"
    "\n"
    "Finds the flutter boundary of a scenario: runs its excited free response at several flow\n"
    "speeds (or dynamic pressures), fits damping ratio and frequency of the response's modes\n"
    "(matrix pencil or logarithmic decrement), brackets the first zero crossing of the selected\n"
    "mode's damping and refines it (Illinois secant). CONFIG is an INI file (docs/flutter.md).\n"
    "\n"
    "options:\n"
    "  --out DIR          output directory (default ./flexflight-flutter): flutter.csv,\n"
    "                     flutter_result.txt, flutter.png, runs/NNN/ (one per run)\n"
    "  --fmu-dir DIR      where to look for FMUs not found relative to the scenario\n"
    "  --no-plot          do not write flutter.png\n"
    "  -h, --help         this text\n"
    "\n"
    "Exit status: 0 flutter point found; 1 not found or an error; 2 usage error.\n";

int usage(const std::string& msg) {
  std::cerr << "flexflight: " << msg << "\n\n" << kFlutterUsage;
  return 2;
}
}  // namespace

int flutterCommand(const std::vector<std::string>& args) {
  master::FlutterOptions opt;
  bool haveConfig = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::cout << kFlutterUsage;
      return 0;
    }
    if (a == "--out" || a == "--fmu-dir") {
      if (i + 1 >= args.size()) return usage(a + " needs a directory");
      (a == "--out" ? opt.outDir : opt.fmuDir.emplace()) = args[++i];
    } else if (a == "--no-plot") {
      opt.plot = false;
    } else if (a.size() > 1 && a[0] == '-') {
      return usage("flutter: unknown option '" + a + "'");
    } else if (haveConfig) {
      return usage("flutter: more than one configuration given");
    } else {
      opt.config = a;
      haveConfig = true;
    }
  }
  if (!haveConfig) return usage("flutter: no configuration file given");
  return master::runFlutter(opt, std::cout, std::cerr);
}

}  // namespace flexflight::app
