// Attitude kinematics. Quaternion q = [q0, q1, q2, q3] (scalar first), unit norm, rotating body
// components into inertial components: v_G = C_gb(q) v_b. Euler angles follow the 3-2-1
// (yaw psi, pitch theta, roll phi) sequence: C_gb = Rz(psi) Ry(theta) Rx(phi).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace flexflight::flight {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Vector4d;  // [q0 (scalar), q1, q2, q3]

// a~ : skew(a) b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

// Direction cosine matrix body -> inertial of a unit quaternion.
inline Mat3 dcmBodyToInertial(const Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Mat3 c;
  c << 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y), 2.0 * (x * y + w * z),
      1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x), 2.0 * (x * z - w * y), 2.0 * (y * z + w * x),
      1.0 - 2.0 * (x * x + y * y);
  return c;
}

// Quaternion of the 3-2-1 Euler angles.
inline Quat quatFromEuler321(double psi, double theta, double phi) {
  const double cy = std::cos(0.5 * psi), sy = std::sin(0.5 * psi);
  const double cp = std::cos(0.5 * theta), sp = std::sin(0.5 * theta);
  const double cr = std::cos(0.5 * phi), sr = std::sin(0.5 * phi);
  return Quat(cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr, cy * sp * cr + sy * cp * sr,
              sy * cp * cr - cy * sp * sr);
}

// 3-2-1 Euler angles (phi, theta, psi) of a unit quaternion; theta in [-pi/2, pi/2]
// (at |theta| = pi/2 phi and psi are not unique: the quaternion stays the attitude state).
inline Vec3 euler321FromQuat(const Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double s = std::clamp(2.0 * (w * y - x * z), -1.0, 1.0);
  return Vec3(std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y)), std::asin(s),
              std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)));
}

// q_dot = 1/2 q (x) [0, omega], omega in body axes.
inline Quat quatRate(const Quat& q, const Vec3& omega) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return 0.5 * Quat(-x * omega.x() - y * omega.y() - z * omega.z(), w * omega.x() + y * omega.z() - z * omega.y(),
                    w * omega.y() + z * omega.x() - x * omega.z(), w * omega.z() + x * omega.y() - y * omega.x());
}

// Inertia tensor from moments and products of inertia, products defined positive as
// I_xy = int x y dm (so the tensor carries -I_xy off the diagonal).
inline Mat3 inertiaTensor(double Ixx, double Iyy, double Izz, double Ixy, double Ixz, double Iyz) {
  Mat3 j;
  j << Ixx, -Ixy, -Ixz, -Ixy, Iyy, -Iyz, -Ixz, -Iyz, Izz;
  return j;
}

}  // namespace flexflight::flight
