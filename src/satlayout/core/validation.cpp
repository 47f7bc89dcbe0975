#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <cmath>

namespace satlayout {

void invalid_field(const std::string& field, const std::string& value, const std::string& rule) {
  throw InputError(SourceLocation{"", 0, 0, field}, value, rule);
}

std::string value_text(double v) { return fmt::format("{}", v); }
std::string value_text(const Eigen::Vector3d& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }
std::string value_text(const Eigen::Vector2d& v) { return fmt::format("[{}, {}]", v.x(), v.y()); }

namespace {
std::string with_unit(const char* rule, const char* unit) {
  return *unit ? fmt::format("{} ({})", rule, unit) : std::string(rule);
}
}  // namespace

void require_finite(const std::string& field, double v) {
  if (!std::isfinite(v)) invalid_field(field, value_text(v), "must be a finite number");
}
void require_positive(const std::string& field, double v, const char* unit) {
  if (!(v > 0) || !std::isfinite(v)) invalid_field(field, value_text(v), with_unit("must be positive", unit));
}
void require_non_negative(const std::string& field, double v, const char* unit) {
  if (!(v >= 0) || !std::isfinite(v)) invalid_field(field, value_text(v), with_unit("must not be negative", unit));
}
void require_finite(const std::string& field, const Eigen::Vector3d& v) {
  if (!v.allFinite()) invalid_field(field, value_text(v), "must be finite");
}
void require_at_least(const std::string& field, long long v, long long lo) {
  if (v < lo) invalid_field(field, std::to_string(v), fmt::format("must be at least {}", lo));
}

}  // namespace satlayout
