#pragma once
// Rotations shared by every subsystem. Convention (one for the project):
// a rotation matrix maps vectors of the rotated frame into the reference
// frame (v_ref = R v_local; body to inertial for attitudes, part to body for
// parts, part to face for layout footprints); positive angles turn
// counter-clockwise about the axis (right-hand rule). Quaternions are
// scalar-first [w, x, y, z] with the same meaning (core/quaternion.hpp).

#include <Eigen/Dense>

namespace satlayout {

// Rotation by `angle` [rad] in the plane: [[c, -s], [s, c]].
Eigen::Matrix2d rotation_2d(double angle);

// Rotation by `angle` [rad] about the unit vector `unit_axis` (not normalised
// here: callers hold a unit axis already, and normalising again would change
// the last bits of their results).
Eigen::Matrix3d rotation_about_axis(const Eigen::Vector3d& unit_axis, double angle);

// Rotation by `angle` [rad] about the Z axis (the 3-D form of rotation_2d).
Eigen::Matrix3d rotation_about_z(double angle);

// v turned by the rotation vector (axis times angle [rad]; Rodrigues); v
// itself for the zero vector.
Eigen::Vector3d rotate_by_rotation_vector(const Eigen::Vector3d& v, const Eigen::Vector3d& rotation_vector);

}  // namespace satlayout
