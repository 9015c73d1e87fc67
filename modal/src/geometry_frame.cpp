#include "flexflight/modal/geometry_frame.hpp"

#include <Eigen/LU>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace flexflight::modal {

Eigen::Matrix3d parseAxes(const std::string& axes) {
  const std::string where = "geometry.axes = '" + axes + "': ";
  std::istringstream is(axes);
  std::vector<std::string> t;
  for (std::string w; is >> w;) t.push_back(w);
  if (t.size() != 3)
    throw std::invalid_argument(where + "expected three tokens (body x, y, z in geometry axes), e.g. '-x +y -z'");
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  bool used[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    std::string s = t[i];
    double sign = 1.0;
    if (s.size() == 2 && (s[0] == '+' || s[0] == '-')) {
      sign = s[0] == '-' ? -1.0 : 1.0;
      s = s.substr(1);
    }
    if (s.size() != 1 || s[0] < 'x' || s[0] > 'z')
      throw std::invalid_argument(where + "token '" + t[i] + "' is not one of x y z with an optional sign");
    const int a = s[0] - 'x';
    if (used[a]) throw std::invalid_argument(where + "geometry axis " + s + " appears twice");
    used[a] = true;
    A(i, a) = sign;
  }
  if (A.determinant() < 0)
    throw std::invalid_argument(where + "is a reflection (determinant -1); flip the sign of one axis");
  return A;
}

GeometryFrame makeGeometryFrame(const Eigen::Vector3d& origin, const std::string& axes) {
  GeometryFrame f;
  f.origin = origin;
  f.A = parseAxes(axes);
  return f;
}

ModalModel toBodyFrame(const ModalModel& m, const GeometryFrame& f) {
  ModalModel b = m;
  for (int i = 0; i < m.nNodes(); ++i) {
    b.nodes[i] = f.point(m.nodes[i]);
    b.phi.middleRows<3>(6 * i) = f.A * m.phi.middleRows<3>(6 * i);
    b.phi.middleRows<3>(6 * i + 3) = f.A * m.phi.middleRows<3>(6 * i + 3);  // proper rotation: pseudo-vectors too
  }
  for (auto& nm : b.masses) nm.J = f.A * nm.J * f.A.transpose();
  return b;
}

}  // namespace flexflight::modal
