#pragma once
// The pointing error the controller acts on, in the project's quaternion
// convention (core/quaternion.hpp: scalar first, body to inertial).

#include "satlayout/core/quaternion.hpp"

#include <Eigen/Dense>

namespace satlayout::attitude {

// Rotation vector [rad] of the attitude q relative to the target t (the
// rotation q_e = t* ⊗ q, shortest way round), in body axes; its norm is the
// pointing error angle.
Eigen::Vector3d attitude_error(const Quaternion& target, const Quaternion& q);
// Angle [rad] of that rotation.
double error_angle(const Quaternion& target, const Quaternion& q);

}  // namespace satlayout::attitude
