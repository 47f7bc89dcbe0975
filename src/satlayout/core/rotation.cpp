#include "satlayout/core/rotation.hpp"

#include <cmath>

namespace satlayout {

Eigen::Matrix2d rotation_2d(double angle) {
  Eigen::Matrix2d R;
  const double c = std::cos(angle), s = std::sin(angle);
  R << c, -s, s, c;
  return R;
}

Eigen::Matrix3d rotation_about_z(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace satlayout
