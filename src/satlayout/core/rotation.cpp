#include "satlayout/core/rotation.hpp"

#include <cmath>

namespace satlayout {

Eigen::Matrix2d rotation_2d(double angle) {
  Eigen::Matrix2d R;
  const double c = std::cos(angle), s = std::sin(angle);
  R << c, -s, s, c;
  return R;
}

// The project's one use of Eigen::AngleAxisd.
Eigen::Matrix3d rotation_about_axis(const Eigen::Vector3d& unit_axis, double angle) {
  return Eigen::AngleAxisd(angle, unit_axis).toRotationMatrix();
}

Eigen::Matrix3d rotation_about_z(double angle) { return rotation_about_axis(Eigen::Vector3d::UnitZ(), angle); }

Eigen::Vector3d rotate_by_rotation_vector(const Eigen::Vector3d& v, const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle == 0) return v;
  return rotation_about_axis(rotation_vector / angle, angle) * v;
}

}  // namespace satlayout
