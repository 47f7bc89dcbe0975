#pragma once
// Rigid parts of a satellite and their own inertia (SPEC §1).

#include <Eigen/Dense>
#include "satlayout/core/rotation.hpp"  // rotation_about_z, used with dcm_BP

#include <string>
#include <variant>

namespace satlayout {

struct SolidBox {
  Eigen::Vector3d size;  //!< [m] a along x, b along y, h along z (part axes)
};
struct SolidCylinder {
  double radius = 0;  //!< [m]
  double height = 0;  //!< [m] axis along the part's z
};
// Thin rectangular panel: size[0] x size[1] in the part's xy plane; its
// thickness size[2] is kept for geometry but neglected in the inertia.
struct ThinPanel {
  Eigen::Vector3d size;  //!< [m]
};
struct HollowCylinder {
  double outer_radius = 0;  //!< [m]
  double inner_radius = 0;  //!< [m] 0 <= inner < outer
  double height = 0;        //!< [m]
};
struct PointMass {};
// Explicit inertia about the part's own CoM, in part axes (tensor form).
struct GivenInertia {
  Eigen::Matrix3d inertia_P = Eigen::Matrix3d::Zero();  //!< [kg*m^2]
};

using Shape = std::variant<SolidBox, SolidCylinder, ThinPanel, HollowCylinder, PointMass, GivenInertia>;

struct Part {
  std::string name;
  Shape shape = PointMass{};
  double mass = 0;                                          //!< [kg]
  Eigen::Vector3d position_B = Eigen::Vector3d::Zero();     //!< [m] the part's CoM in body axes
  Eigen::Matrix3d dcm_BP = Eigen::Matrix3d::Identity();     //!< part axes -> body axes
};

// Shape keyword as written in input files ("box", "cylinder", ...).
const char* shape_name(const Shape& shape);

// Inertia tensor about the part's CoM in its own axes.
Eigen::Matrix3d own_inertia_P(const Part& part);

// Inertia tensor about the part's CoM in body axes: R J Rᵀ.
Eigen::Matrix3d own_inertia_B(const Part& part);

}  // namespace satlayout
