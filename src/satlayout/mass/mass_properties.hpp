#pragma once
// System mass properties of a list of parts (SPEC §1).
//
// Products of inertia use the positive-sum convention Ixy = Σ m x y (about
// the CoM); the tensor carries them negated off the diagonal:
// I = [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]].

#include "satlayout/mass/part.hpp"

#include <Eigen/Dense>

#include <span>

namespace satlayout {

inline constexpr const char* kProductsConvention =
    "Ixy = sum(m*x*y) about the CoM (positive-sum); the tensor holds -Ixy, -Iyz, -Ixz off the diagonal";

struct Products {
  double xy = 0;  //!< [kg*m^2]
  double yz = 0;  //!< [kg*m^2]
  double xz = 0;  //!< [kg*m^2]
};

struct MassProperties {
  double mass = 0;                                          //!< [kg]
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();          //!< [m]
  Eigen::Matrix3d inertia_C = Eigen::Matrix3d::Zero();      //!< [kg*m^2] about the CoM, body axes
  // Principal moments in ascending order and their axes (columns, unit,
  // right-handed). principal_of_body_axis[k] is the column matched to body
  // axis k, and inertia_angles_rad[k] the angle between them.
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();      //!< [kg*m^2]
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3i principal_of_body_axis{0, 1, 2};
  Eigen::Vector3d inertia_angles_rad = Eigen::Vector3d::Zero();     //!< [rad]
  Products products;

  Eigen::Vector3d moments() const { return inertia_C.diagonal(); }
};

// Throws std::invalid_argument when the parts have no mass in total.
MassProperties compute_mass_properties(std::span<const Part> parts);

// Derived quantities from a mass, CoM and inertia tensor about the CoM.
MassProperties mass_properties_from(double mass, const Eigen::Vector3d& com_B, const Eigen::Matrix3d& inertia_C);

// Steiner term m (|d|² E − d dᵀ): inertia of a point mass m at offset d.
Eigen::Matrix3d point_inertia(double mass, const Eigen::Vector3d& offset);

// Products in the positive-sum convention from a tensor.
Products products_of(const Eigen::Matrix3d& inertia);

}  // namespace satlayout
