// Geometry -> body frame mapping (docs/conventions.md): geometry.axes parsing and the modal
// model in body axes.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "flexflight/modal/geometry_frame.hpp"

using namespace flexflight::modal;

namespace {
void expectRefused(const std::string& axes, const std::string& what) {
  try {
    parseAxes(axes);
    FAIL() << "expected '" << axes << "' to be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("geometry.axes = '" + axes + "'"), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(GeometryFrame, AxesAreASignedPermutation) {
  // docs/conventions.md's example: geometry x nose->tail, y right, z up.
  Eigen::Matrix3d expected;
  expected << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  EXPECT_EQ(parseAxes("-x +y -z"), expected);
  EXPECT_EQ(parseAxes("x y z"), Eigen::Matrix3d::Identity());
  expected << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  EXPECT_EQ(parseAxes("  +z +x +y "), expected);
  expectRefused("-x +y +z", "reflection");
  expectRefused("+x +x +z", "appears twice");
  expectRefused("+x +y", "three tokens");
  expectRefused("+x +y +w", "token '+w'");
  expectRefused("+x +y --z", "token '--z'");
}

TEST(GeometryFrame, ModalModelInBodyAxes) {
  ModalModel m;
  m.node_ids = {1, 2};
  m.nodes = {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-1, 0.5, 4)};
  NodalMass nm;
  nm.m = 2.0;
  nm.J << 1, 0.1, 0.2, 0.1, 2, 0.3, 0.2, 0.3, 3;
  m.masses = {nm, nm};
  m.has_rotations = true;
  m.phi = Eigen::MatrixXd::Zero(12, 1);
  m.phi.col(0) << 0.1, 0.2, 0.3, 0.01, 0.02, 0.03, -0.1, 0.4, 0.0, 0.0, -0.05, 0.06;
  m.frequency_hz = Eigen::VectorXd::Constant(1, 3.0);
  m.generalized_mass = Eigen::VectorXd::Constant(1, 1.0);
  m.generalized_stiffness = Eigen::VectorXd::Constant(1, std::pow(6 * M_PI, 2));
  m.damping_ratio = Eigen::VectorXd::Zero(1);
  const GeometryFrame f = makeGeometryFrame(Eigen::Vector3d(0.5, 1, 2), "-x +y -z");
  const ModalModel b = toBodyFrame(m, f);
  // Node 1 at (1, 2, 3) - (0.5, 1, 2) = (0.5, 1, 1) in geometry axes: body (-0.5, 1, -1).
  EXPECT_EQ(b.nodes[0], Eigen::Vector3d(-0.5, 1, -1));
  EXPECT_EQ(b.nodes[1], Eigen::Vector3d(1.5, -0.5, -2));
  Eigen::VectorXd phi(12);
  phi << -0.1, 0.2, -0.3, -0.01, 0.02, -0.03, 0.1, 0.4, 0.0, 0.0, -0.05, -0.06;
  EXPECT_EQ(b.phi.col(0), phi);
  Eigen::Matrix3d J;  // I_xy and I_yz change sign with x and z flipped, I_xz does not
  J << 1, -0.1, 0.2, -0.1, 2, -0.3, 0.2, -0.3, 3;
  EXPECT_EQ(b.masses[1].J, J);
  EXPECT_EQ(b.generalized_stiffness, m.generalized_stiffness);
}
