#include "satlayout/core/units.hpp"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace satlayout {
namespace {

using NamedUnit = KnownUnit;

constexpr double kDeg = std::numbers::pi / 180.0;

// Base and derived units. Units that take SI prefixes are marked; the
// prefixed form is tried only when the exact name is not found, so "min",
// "mm" and "ms" resolve unambiguously.
constexpr std::array kUnits{
    NamedUnit{"m", 1.0, dim::length, true},
    NamedUnit{"g", 1e-3, dim::mass, true},
    NamedUnit{"t", 1e3, dim::mass, false},
    NamedUnit{"s", 1.0, dim::time, true},
    NamedUnit{"min", 60.0, dim::time, false},
    NamedUnit{"h", 3600.0, dim::time, false},
    NamedUnit{"day", 86400.0, dim::time, false},
    NamedUnit{"days", 86400.0, dim::time, false},
    // The Julian year (365.25 days), for lifetimes and yearly drift rates.
    NamedUnit{"yr", 365.25 * 86400.0, dim::time, false},
    NamedUnit{"year", 365.25 * 86400.0, dim::time, false},
    NamedUnit{"years", 365.25 * 86400.0, dim::time, false},
    NamedUnit{"rad", 1.0, dim::angle, true},
    NamedUnit{"deg", kDeg, dim::angle, false},
    NamedUnit{"arcmin", kDeg / 60.0, dim::angle, false},
    NamedUnit{"arcsec", kDeg / 3600.0, dim::angle, false},
    NamedUnit{"rev", 2.0 * std::numbers::pi, dim::angle, false},
    NamedUnit{"N", 1.0, dim::force, true},
    NamedUnit{"J", 1.0, dim::torque, true},
    NamedUnit{"W", 1.0, dim::power, true},
    NamedUnit{"Pa", 1.0, dim::pressure, true},
    NamedUnit{"bar", 1e5, dim::pressure, false},
    NamedUnit{"Hz", 1.0, dim::frequency, true},
    NamedUnit{"L", 1e-3, dim::volume, true},
    NamedUnit{"l", 1e-3, dim::volume, true},
    NamedUnit{"K", 1.0, dim::temperature, true},
    NamedUnit{"degC", 1.0, dim::temperature, false, 273.15},
};

struct Prefix {
  std::string_view symbol;
  double factor;
};
constexpr std::array kPrefixes{
    Prefix{"G", 1e9}, Prefix{"M", 1e6}, Prefix{"k", 1e3}, Prefix{"h", 1e2},
    Prefix{"d", 1e-1}, Prefix{"c", 1e-2}, Prefix{"m", 1e-3}, Prefix{"u", 1e-6},
    Prefix{"\xc2\xb5", 1e-6}, Prefix{"n", 1e-9},
};

std::optional<UnitValue> lookup(std::string_view name) {
  for (const auto& u : kUnits)
    if (u.name == name) return UnitValue{u.factor, u.dimension, u.offset};
  for (const auto& p : kPrefixes) {
    if (name.size() <= p.symbol.size() || name.substr(0, p.symbol.size()) != p.symbol) continue;
    const auto rest = name.substr(p.symbol.size());
    for (const auto& u : kUnits)
      if (u.takes_prefix && u.name == rest) return UnitValue{p.factor * u.factor, u.dimension, u.offset};
  }
  return std::nullopt;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

constexpr std::array<std::string_view, kPrefixes.size()> kPrefixSymbols = [] {
  std::array<std::string_view, kPrefixes.size()> out{};
  for (std::size_t i = 0; i < kPrefixes.size(); ++i) out[i] = kPrefixes[i].symbol;
  return out;
}();

}  // namespace

std::span<const KnownUnit> known_units() { return kUnits; }
std::span<const std::string_view> unit_prefixes() { return kPrefixSymbols; }

std::string to_string(const Dimension& d) {
  std::string out;
  auto add = [&out](std::string_view sym, int e) {
    if (e == 0) return;
    if (!out.empty()) out += "*";
    out += sym;
    if (e != 1) out += fmt::format("^{}", e);
  };
  add("m", d.length);
  add("kg", d.mass);
  add("s", d.time);
  add("rad", d.angle);
  add("K", d.temperature);
  return out.empty() ? "1" : out;
}

std::string si_unit_name(const Dimension& d) {
  struct Named {
    Dimension d;
    std::string_view name;
  };
  static const std::array kNames{
      Named{dim::none, "(no unit)"},     Named{dim::length, "m"},
      Named{dim::mass, "kg"},            Named{dim::time, "s"},
      Named{dim::angle, "rad"},          Named{dim::area, "m^2"},
      Named{dim::volume, "m^3"},         Named{dim::force, "N"},
      Named{dim::torque, "N*m"},         Named{dim::impulse, "N*s"},
      Named{dim::mass_flow, "kg/s"},     Named{dim::specific_impulse, "N*s/kg"},
      Named{dim::inertia, "kg*m^2"},     Named{dim::angular_rate, "rad/s"},
      Named{dim::frequency, "Hz"},       Named{dim::density, "kg/m^3"},
      Named{dim::pressure, "Pa"},        Named{dim::torque_per_angle, "N*m/rad"},
      Named{dim::torque_per_rate, "N*m*s/rad"}, Named{dim::angular_momentum, "N*m*s"},
      Named{dim::temperature, "K"},      Named{dim::power, "W"},
      Named{dim::heat_flux, "W/m^2"},    Named{dim::thermal_conductance, "W/K"},
      Named{dim::linear_density, "kg/m"},
  };
  for (const auto& n : kNames)
    if (n.d == d) return std::string(n.name);
  return to_string(d);
}

UnitValue parse_unit(std::string_view text) {
  text = trim(text);
  if (text.empty()) return {};
  UnitValue total;
  int sign = +1;  // +1 after '*' (or at start), -1 after '/'
  while (!text.empty()) {
    const auto end = text.find_first_of("*/");
    std::string_view term = trim(text.substr(0, end));
    if (term.empty()) throw std::invalid_argument(fmt::format("malformed unit expression near '{}'", text));
    int power = 1;
    if (const auto caret = term.find('^'); caret != std::string_view::npos) {
      const auto exp_text = trim(term.substr(caret + 1));
      const auto* first = exp_text.data();
      const auto* last = exp_text.data() + exp_text.size();
      if (!exp_text.empty() && *first == '+') ++first;
      auto [ptr, ec] = std::from_chars(first, last, power);
      if (ec != std::errc{} || ptr != last)
        throw std::invalid_argument(fmt::format("bad power '{}' in unit '{}'", exp_text, term));
      term = trim(term.substr(0, caret));
    }
    const auto unit = lookup(term);
    if (!unit) throw std::invalid_argument(fmt::format("unknown unit '{}'", term));
    if (unit->offset != 0 && (power != 1 || end != std::string_view::npos || total.dimension != dim::none))
      throw std::invalid_argument(fmt::format(
          "'{}' is a scale with an offset and must stand alone (a temperature such as \"20 {}\"); "
          "in a product, a quotient or a power write K",
          term, term));
    total.offset = unit->offset;
    total.factor *= std::pow(unit->factor, sign * power);
    total.dimension = total.dimension * unit->dimension.pow(sign * power);
    if (end == std::string_view::npos) break;
    sign = text[end] == '/' ? -1 : +1;
    text = text.substr(end + 1);
    if (trim(text).empty()) throw std::invalid_argument("unit expression ends with an operator");
  }
  return total;
}

std::size_t parse_decimal_prefix(std::string_view text, double& value) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const char* start = first != last && *first == '+' ? first + 1 : first;  // from_chars takes no '+'
  const char* digits = start != last && *start == '-' ? start + 1 : start;
  if (digits == last || !(std::isdigit(static_cast<unsigned char>(*digits)) || *digits == '.')) return 0;
  if (last - digits > 1 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) return 0;
  const auto [end, ec] = std::from_chars(start, last, value, std::chars_format::general);
  if (ec == std::errc::invalid_argument) return 0;
  if (ec == std::errc::result_out_of_range)  // strtod says which way: +-inf, 0 or a subnormal
    value = std::strtod(std::string(start, end).c_str(), nullptr);
  return static_cast<std::size_t>(end - first);
}

double parse_quantity(std::string_view text, const Dimension& expected) {
  const std::string_view s = trim(text);
  // The number is the longest prefix in decimal notation.
  double number = 0;
  const std::size_t used = parse_decimal_prefix(s, number);
  if (used == 0)
    throw std::invalid_argument(fmt::format("'{}' is not a number with an optional unit (expected {})",
                                            s, si_unit_name(expected)));
  if (!std::isfinite(number)) throw std::invalid_argument(fmt::format("'{}' is not finite", s));
  const std::string_view unit_text = s.substr(used);
  if (trim(unit_text).empty()) return number;
  UnitValue unit;
  try {
    unit = parse_unit(unit_text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{} (expected a unit of {})", e.what(), si_unit_name(expected)));
  }
  if (!(unit.dimension == expected))
    throw std::invalid_argument(fmt::format("unit '{}' has dimension {}, expected {} ({})", trim(unit_text),
                                            to_string(unit.dimension), si_unit_name(expected),
                                            to_string(expected)));
  return number * unit.factor + unit.offset;
}

}  // namespace satlayout
