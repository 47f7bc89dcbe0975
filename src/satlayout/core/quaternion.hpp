#pragma once
// Quaternions, the one convention of the project (core/rotation.hpp states
// the same for matrices):
//  - scalar first, q = [w, x, y, z], unit; kept as a plain 4-vector so an
//    integrator state stays a flat array (Eigen::Quaterniond stores x, y, z, w);
//  - q describes a rotated frame (body, part) in a reference frame (inertial,
//    body): R(q) maps coordinates of the rotated frame into the reference
//    frame, v_ref = R(q) v_local (for attitudes body to inertial,
//    v_N = R(q) v_B); equivalently, R(q) actively turns the reference axes
//    onto the rotated ones; its transpose maps the other way;
//  - Hamilton product, R(a ⊗ b) = R(a) R(b): b is a rotation in a's frame.

#include <Eigen/Dense>

#include <string>

namespace satlayout {

using Quaternion = Eigen::Vector4d;  //!< [w, x, y, z], unit

inline Quaternion identity_quaternion() { return {1, 0, 0, 0}; }
Quaternion multiply(const Quaternion& a, const Quaternion& b);  //!< a ⊗ b (Hamilton product)
inline Quaternion conjugate(const Quaternion& q) { return {q[0], -q[1], -q[2], -q[3]}; }
// R(q): rotated frame to reference frame (body to inertial).
Eigen::Matrix3d rotation_matrix(const Quaternion& q);
// Rotation by `angle` [rad] about `axis` (normalised here; must not be zero).
Quaternion axis_angle(const Eigen::Vector3d& axis, double angle);
// Euler angles [rad] in an intrinsic (body-axis) sequence such as "ZYX" or
// "313": first rotation about the first axis, then about the new second, then
// the new third. Throws std::invalid_argument on a bad sequence.
Quaternion from_euler(const std::string& sequence, const Eigen::Vector3d& angles);
// True for "XYZ", "ZXZ", ... and "123", "313", ...: three axes, no two neighbours equal.
bool valid_euler_sequence(const std::string& sequence);
// Rotation vector [rad] of the unit quaternion q, the shortest way round
// (q and -q are one rotation): axis times angle, angle in [0, pi].
Eigen::Vector3d rotation_vector(const Quaternion& q);

}  // namespace satlayout
