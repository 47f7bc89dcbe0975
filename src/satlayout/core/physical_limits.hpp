#pragma once
// The largest magnitudes an input quantity may have, by dimension. They are
// far beyond any satellite (a 1 km body, a 1000 t mass) yet small enough that
// products such as m * r^2 or r x F stay many orders below overflow, so no
// input value can drive the numerics to inf or NaN. docs/hardening.md lists
// them and why.

#include "satlayout/core/units.hpp"

#include <optional>

namespace satlayout {

inline constexpr double kMaxLength = 1e3;             //!< [m]
inline constexpr double kMaxMass = 1e6;               //!< [kg]
inline constexpr double kMaxTime = 1e9;               //!< [s] about 30 years
inline constexpr double kMaxAngle = 3600 * 0.017453292519943295;  //!< [rad] ten turns
inline constexpr double kMaxForce = 1e6;              //!< [N]
inline constexpr double kMaxTorque = kMaxForce * kMaxLength;  //!< [N*m]
inline constexpr double kMaxInertia = kMaxMass * kMaxLength * kMaxLength;  //!< [kg*m^2]
inline constexpr double kMaxTemperature = 1e4;         //!< [K] (T^4 terms stay far from overflow)
// Any other dimensioned quantity (rates, gains, densities, Isp, ...).
inline constexpr double kMaxOtherQuantity = 1e12;

// The bound on |value| for a quantity of this dimension; nullopt for a pure
// number (its meaning decides its range, e.g. a direction component that is
// normalised safely).
std::optional<double> magnitude_limit(const Dimension& d);

}  // namespace satlayout
