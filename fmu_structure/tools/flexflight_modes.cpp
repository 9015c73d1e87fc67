// Stand-alone front end of the modes preprocessor (the master's `flexflight modes` does the same).
#include <iostream>
#include <string>
#include <vector>

#include "flexflight/structure/fe_input.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return flexflight::structure::modesCommand(args, std::cout, std::cerr);
}
