#pragma once
// Physical quantities in input files. A bare number is SI; a string such as
// "1700 mm", "3.5 g/s", "600 N*m/rad" is converted to SI after checking its
// dimension against the one the key expects. Angle is kept as its own base
// dimension so that "90 deg" cannot be given where a length is expected.
// Temperature is a base dimension too; "20 degC" is an absolute temperature
// (293.15 K): a unit with an offset stands alone, never in a product or a
// quotient ("W/degC" is refused; write "W/K", a kelvin being a degree Celsius
// as a difference).

#include <span>
#include <string>
#include <string_view>

namespace satlayout {

struct Dimension {
  int length = 0;
  int mass = 0;
  int time = 0;
  int angle = 0;
  int temperature = 0;

  friend bool operator==(const Dimension&, const Dimension&) = default;
  Dimension operator*(const Dimension& o) const {
    return {length + o.length, mass + o.mass, time + o.time, angle + o.angle, temperature + o.temperature};
  }
  Dimension operator/(const Dimension& o) const {
    return {length - o.length, mass - o.mass, time - o.time, angle - o.angle, temperature - o.temperature};
  }
  Dimension pow(int e) const { return {length * e, mass * e, time * e, angle * e, temperature * e}; }
};

namespace dim {
inline constexpr Dimension none{};
inline constexpr Dimension length{1, 0, 0, 0};
inline constexpr Dimension mass{0, 1, 0, 0};
inline constexpr Dimension time{0, 0, 1, 0};
inline constexpr Dimension angle{0, 0, 0, 1};
inline constexpr Dimension area{2, 0, 0, 0};
inline constexpr Dimension volume{3, 0, 0, 0};
inline constexpr Dimension force{1, 1, -2, 0};
inline constexpr Dimension torque{2, 1, -2, 0};
inline constexpr Dimension impulse{1, 1, -1, 0};
inline constexpr Dimension mass_flow{0, 1, -1, 0};
inline constexpr Dimension specific_impulse{1, 0, -1, 0};  // N*s/kg = m/s
inline constexpr Dimension inertia{2, 1, 0, 0};
inline constexpr Dimension angular_rate{0, 0, -1, 1};
inline constexpr Dimension frequency{0, 0, -1, 0};
inline constexpr Dimension density{-3, 1, 0, 0};
inline constexpr Dimension pressure{-1, 1, -2, 0};
inline constexpr Dimension torque_per_angle{2, 1, -2, -1};       // N*m/rad
inline constexpr Dimension torque_per_rate{2, 1, -1, -1};        // N*m*s/rad
inline constexpr Dimension angular_momentum{2, 1, -1, 0};        // N*m*s
inline constexpr Dimension velocity = specific_impulse;           // m/s (= N*s/kg)
inline constexpr Dimension temperature{0, 0, 0, 0, 1};            // K
inline constexpr Dimension power{2, 1, -3, 0};                    // W
inline constexpr Dimension heat_flux{0, 1, -3, 0};                // W/m^2
inline constexpr Dimension thermal_conductance{2, 1, -3, 0, -1};  // W/K
inline constexpr Dimension linear_density{-1, 1, 0, 0};           // kg/m
}  // namespace dim

// "m^2*kg/s^2"-style text for a dimension; "1" for a pure number.
std::string to_string(const Dimension& d);

// The SI unit an engineer would write for a dimension ("N*m/rad"), or the
// base-unit form when it has no common name.
std::string si_unit_name(const Dimension& d);

// The unit names a quantity may carry and the SI prefixes of those that take
// one ("kg" is "k" + "g"): what parse_unit knows, for the JSON Schema's
// pattern of a quantity.
struct KnownUnit {
  std::string_view name;
  double factor;  //!< SI value of one of this unit
  Dimension dimension;
  bool takes_prefix;
  double offset = 0;  //!< SI value of zero of this unit (degC: 273.15 K); such a unit stands alone
};
std::span<const KnownUnit> known_units();
std::span<const std::string_view> unit_prefixes();

struct UnitValue {
  double factor = 1.0;  // SI value of one of this unit
  Dimension dimension;
  double offset = 0;    // SI value of zero of this unit (only a lone unit has one)
};

// Parses a unit expression: names joined by '*' and '/', each with an optional
// integer power ("N*s/kg", "kg*m^2", "m/s^2"). Throws std::invalid_argument
// with a readable reason for an unknown unit, a malformed expression or a
// unit with an offset (degC) that does not stand alone.
UnitValue parse_unit(std::string_view text);

// Reads the longest prefix of `text` in decimal notation ([+-]digits[.digits]
// [e[+-]digits]) into `value` and returns its length, 0 when there is none:
// no hexadecimal, no "inf" or "nan" (what strtod would also take). A value
// beyond the double range reads as +-inf, for the caller's "finite" rule.
std::size_t parse_decimal_prefix(std::string_view text, double& value);

// Parses "<number> [unit]" to SI (number * factor + offset), requiring the
// expected dimension. An empty unit means SI of that dimension. Throws std::invalid_argument whose message
// states the expected dimension and what was found.
double parse_quantity(std::string_view text, const Dimension& expected);

}  // namespace satlayout
