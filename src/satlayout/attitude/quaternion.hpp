#pragma once
// Attitude quaternions, scalar first: q = [w, x, y, z], rotating body
// vectors into the inertial frame (v_N = R(q) v_B). Kept as plain 4-vectors so
// the integrator state is a flat array; Eigen::Quaterniond stores x, y, z, w.

#include <Eigen/Dense>

#include <string>

namespace satlayout::attitude {

using Quaternion = Eigen::Vector4d;  //!< [w, x, y, z], unit

inline Quaternion identity_quaternion() { return {1, 0, 0, 0}; }
Quaternion multiply(const Quaternion& a, const Quaternion& b);  //!< a ⊗ b (Hamilton product)
inline Quaternion conjugate(const Quaternion& q) { return {q[0], -q[1], -q[2], -q[3]}; }
// R(q): body to inertial.
Eigen::Matrix3d rotation_matrix(const Quaternion& q);
// Rotation by `angle` [rad] about the unit `axis`.
Quaternion axis_angle(const Eigen::Vector3d& axis, double angle);
// Euler angles [rad] in an intrinsic (body-axis) sequence such as "ZYX" or
// "313": first rotation about the first axis, then about the new second, then
// the new third. Throws std::invalid_argument on a bad sequence.
Quaternion from_euler(const std::string& sequence, const Eigen::Vector3d& angles);
// True for "XYZ", "ZXZ", ... and "123", "313", ...: three axes, no two neighbours equal.
bool valid_euler_sequence(const std::string& sequence);

// Rotation vector [rad] of the attitude q relative to the target t (the
// rotation q_e = t* ⊗ q, shortest way round), in body axes; its norm is the
// pointing error angle.
Eigen::Vector3d attitude_error(const Quaternion& target, const Quaternion& q);
// Angle [rad] of that rotation.
double error_angle(const Quaternion& target, const Quaternion& q);

}  // namespace satlayout::attitude
