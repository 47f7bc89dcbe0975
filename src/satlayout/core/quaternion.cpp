#include "satlayout/core/quaternion.hpp"

#include <cmath>
#include <stdexcept>

namespace satlayout {

Quaternion multiply(const Quaternion& a, const Quaternion& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Eigen::Matrix3d rotation_matrix(const Quaternion& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Eigen::Matrix3d R;
  R << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return R;
}

Quaternion axis_angle(const Eigen::Vector3d& axis, double angle) {
  const Eigen::Vector3d u = axis.normalized() * std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), u.x(), u.y(), u.z()};
}

namespace {
int axis_index(char c) {
  switch (c) {
    case 'X': case 'x': case '1': return 0;
    case 'Y': case 'y': case '2': return 1;
    case 'Z': case 'z': case '3': return 2;
    default: return -1;
  }
}
}  // namespace

bool valid_euler_sequence(const std::string& s) {
  if (s.size() != 3) return false;
  for (char c : s)
    if (axis_index(c) < 0) return false;
  return axis_index(s[0]) != axis_index(s[1]) && axis_index(s[1]) != axis_index(s[2]);
}

Quaternion from_euler(const std::string& sequence, const Eigen::Vector3d& angles) {
  if (!valid_euler_sequence(sequence))
    throw std::invalid_argument("Euler sequence '" + sequence + "': three axes (X, Y, Z or 1, 2, 3), no two neighbours equal");
  Quaternion q = identity_quaternion();
  for (int k = 0; k < 3; ++k)
    q = multiply(q, axis_angle(Eigen::Vector3d::Unit(axis_index(sequence[static_cast<std::size_t>(k)])), angles[k]));
  return q;
}

Eigen::Vector3d rotation_vector(const Quaternion& q) {
  const Quaternion e = q[0] < 0 ? Quaternion(-q) : q;  // the shortest way round
  const Eigen::Vector3d v = e.tail<3>();
  const double s = v.norm();
  if (s < 1e-300) return Eigen::Vector3d::Zero();
  return (2 * std::atan2(s, e[0]) / s) * v;
}

}  // namespace satlayout
