#include "satlayout/attitude/attitude_error.hpp"

namespace satlayout::attitude {

Eigen::Vector3d attitude_error(const Quaternion& target, const Quaternion& q) {
  return rotation_vector(multiply(conjugate(target), q));
}

double error_angle(const Quaternion& target, const Quaternion& q) { return attitude_error(target, q).norm(); }

}  // namespace satlayout::attitude
