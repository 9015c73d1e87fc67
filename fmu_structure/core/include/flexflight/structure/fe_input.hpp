// The FE model input file (text, docs/structure.md) and the modes preprocessor:
// `flexflight modes MODEL -o FILE` reads an FE model, runs the modal analysis and writes the
// modal model file.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "flexflight/structure/fe_model.hpp"
#include "flexflight/structure/modal_analysis.hpp"

namespace flexflight::structure {

struct FeInput {
  std::string title;
  FeModel model;
  std::vector<long> node_ids;  // user ids of model.nodes
  ModalOptions modal;          // 'modes', 'normalization', 'stiffness_scale' lines
  double damping_ratio = 0.0;  // 'damping' line
};

FeInput readFeInput(const std::string& path);  // throws FileError "file:line: ..."

// Modal analysis of an FE input and the modal model to write (node ids from the input).
ModalModel modesOf(const FeInput& in);

// The `modes` command: args without the program and command names, e.g. {"MODEL", "-o", "FILE",
// "--modes", "8", "--stiffness-scale", "0.5"}. Returns the exit status; messages go to out/err.
int modesCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace flexflight::structure
