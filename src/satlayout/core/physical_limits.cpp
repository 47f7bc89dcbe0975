#include "satlayout/core/physical_limits.hpp"

namespace satlayout {

std::optional<double> magnitude_limit(const Dimension& d) {
  if (d == dim::none) return std::nullopt;
  if (d == dim::length) return kMaxLength;
  if (d == dim::mass) return kMaxMass;
  if (d == dim::time) return kMaxTime;
  if (d == dim::angle) return kMaxAngle;
  if (d == dim::force) return kMaxForce;
  if (d == dim::torque) return kMaxTorque;
  if (d == dim::inertia) return kMaxInertia;
  if (d == dim::temperature) return kMaxTemperature;
  if (d == dim::area) return kMaxLength * kMaxLength;
  if (d == dim::volume) return kMaxLength * kMaxLength * kMaxLength;
  return kMaxOtherQuantity;
}

}  // namespace satlayout
