#include "satlayout/mass/part.hpp"

#include <cmath>

namespace satlayout {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
// Clang 14 (the fuzzing build) lacks C++20 aggregate deduction.
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

Eigen::Matrix3d diag(double x, double y, double z) { return Eigen::Vector3d(x, y, z).asDiagonal(); }

}  // namespace

const char* shape_name(const Shape& shape) {
  return std::visit(Overloaded{
                        [](const SolidBox&) { return "box"; },
                        [](const SolidCylinder&) { return "cylinder"; },
                        [](const ThinPanel&) { return "panel"; },
                        [](const HollowCylinder&) { return "hollow_cylinder"; },
                        [](const PointMass&) { return "point"; },
                        [](const GivenInertia&) { return "given"; },
                    },
                    shape);
}

Eigen::Matrix3d own_inertia_P(const Part& part) {
  const double m = part.mass;
  return std::visit(
      Overloaded{
          [m](const SolidBox& s) {
            const double a2 = s.size.x() * s.size.x(), b2 = s.size.y() * s.size.y(), h2 = s.size.z() * s.size.z();
            return diag(m * (b2 + h2) / 12, m * (a2 + h2) / 12, m * (a2 + b2) / 12);
          },
          [m](const SolidCylinder& s) {
            const double r2 = s.radius * s.radius, h2 = s.height * s.height;
            const double jt = m * (3 * r2 + h2) / 12;
            return diag(jt, jt, m * r2 / 2);
          },
          [m](const ThinPanel& s) {
            const double a2 = s.size.x() * s.size.x(), b2 = s.size.y() * s.size.y();
            return diag(m * b2 / 12, m * a2 / 12, m * (a2 + b2) / 12);
          },
          [m](const HollowCylinder& s) {
            const double rr = s.outer_radius * s.outer_radius + s.inner_radius * s.inner_radius;
            const double h2 = s.height * s.height;
            const double jt = m * (3 * rr + h2) / 12;
            return diag(jt, jt, m * rr / 2);
          },
          [](const PointMass&) -> Eigen::Matrix3d { return Eigen::Matrix3d::Zero(); },
          [](const GivenInertia& s) -> Eigen::Matrix3d { return s.inertia_P; },
      },
      part.shape);
}

Eigen::Matrix3d own_inertia_B(const Part& part) {
  return part.dcm_BP * own_inertia_P(part) * part.dcm_BP.transpose();
}

}  // namespace satlayout
