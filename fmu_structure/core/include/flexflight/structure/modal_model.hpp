// The modal model: structural nodes (body frame), lumped masses, frequencies, generalized masses
// and stiffnesses, damping ratios, mode shapes. One text file format (docs/structure.md), written
// by the preprocessor and read by the structure and aero FMUs.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "flexflight/structure/fe_model.hpp"
#include "flexflight/structure/modal_analysis.hpp"

namespace flexflight::structure {

// A file error: what() reads "<file>:<line>: <what is wrong>".
struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ModalModel {
  std::string title;
  std::vector<long> node_ids;             // user ids, in file order
  std::vector<Eigen::Vector3d> nodes;     // body frame, m
  std::vector<NodalMass> masses;          // empty: no mass data (importers without masses)
  Eigen::VectorXd frequency_hz;           // per mode
  Eigen::VectorXd generalized_mass;       // phi_k^T M phi_k
  Eigen::VectorXd generalized_stiffness;  // phi_k^T K phi_k
  Eigen::VectorXd damping_ratio;          // zeta_k
  bool has_rotations = false;
  Eigen::MatrixXd phi;                    // 6 N x n: ux uy uz rx ry rz per node (rotations 0 if absent)

  int nNodes() const { return static_cast<int>(nodes.size()); }
  int nModes() const { return static_cast<int>(phi.cols()); }
  bool hasMasses() const { return !masses.empty(); }
  // Keeps the first n modes.
  ModalModel truncated(int n) const;
  // Throws std::invalid_argument naming what is inconsistent.
  void validate() const;
};

// Modal model of an FE model's modal analysis (nodal lumped masses from the FE model).
ModalModel makeModalModel(const FeModel& fe, const ModalResult& modes, double damping_ratio = 0.0,
                          const std::string& title = "");

void writeModalModel(const ModalModel& m, const std::string& path);
ModalModel readModalModel(const std::string& path);  // throws FileError "file:line: ..."

}  // namespace flexflight::structure
