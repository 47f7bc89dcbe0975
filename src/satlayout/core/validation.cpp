#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <cmath>

namespace satlayout {
namespace {

std::string with_unit(const char* rule, const char* unit) {
  return *unit ? fmt::format("{} ({})", rule, unit) : std::string(rule);
}

// Runs one Violations rule and throws what it found.
template <class Rule>
void throw_broken(Rule rule) {
  Violations v;
  rule(v);
  v.throw_if_any();
}

}  // namespace

void Violations::add(const std::string& field, const std::string& value, const std::string& rule) {
  issues_.push_back({SourceLocation{file_, 0, 0, field}, value, rule});
}

void Violations::add(SourceLocation where, std::string value, std::string rule) {
  issues_.push_back({std::move(where), std::move(value), std::move(rule)});
}

bool Violations::require_finite(const std::string& field, double v) {
  if (std::isfinite(v)) return true;
  add(field, value_text(v), "must be a finite number");
  return false;
}

bool Violations::require_positive(const std::string& field, double v, const char* unit) {
  if (v > 0 && std::isfinite(v)) return true;
  add(field, value_text(v), with_unit("must be positive", unit));
  return false;
}

bool Violations::require_non_negative(const std::string& field, double v, const char* unit) {
  if (v >= 0 && std::isfinite(v)) return true;
  add(field, value_text(v), with_unit("must not be negative", unit));
  return false;
}

bool Violations::require_finite(const std::string& field, const Eigen::Vector3d& v) {
  if (v.allFinite()) return true;
  add(field, value_text(v), "must be finite");
  return false;
}

bool Violations::require_at_least(const std::string& field, long long v, long long lo) {
  if (v >= lo) return true;
  add(field, std::to_string(v), fmt::format("must be at least {}", lo));
  return false;
}

void Violations::absorb(const std::function<void()>& check) {
  try {
    check();
  } catch (const InputError& e) {
    issues_.insert(issues_.end(), e.issues().begin(), e.issues().end());
  }
}

void Violations::throw_if_any() const {
  if (!issues_.empty()) throw InputError(issues_);
}

void invalid_field(const std::string& field, const std::string& value, const std::string& rule) {
  throw InputError(SourceLocation{"", 0, 0, field}, value, rule);
}

std::string value_text(double v) { return fmt::format("{}", v); }
std::string value_text(const Eigen::Vector3d& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }
std::string value_text(const Eigen::Vector2d& v) { return fmt::format("[{}, {}]", v.x(), v.y()); }

void require_finite(const std::string& field, double v) {
  throw_broken([&](Violations& x) { x.require_finite(field, v); });
}
void require_positive(const std::string& field, double v, const char* unit) {
  throw_broken([&](Violations& x) { x.require_positive(field, v, unit); });
}
void require_non_negative(const std::string& field, double v, const char* unit) {
  throw_broken([&](Violations& x) { x.require_non_negative(field, v, unit); });
}
void require_finite(const std::string& field, const Eigen::Vector3d& v) {
  throw_broken([&](Violations& x) { x.require_finite(field, v); });
}
void require_at_least(const std::string& field, long long v, long long lo) {
  throw_broken([&](Violations& x) { x.require_at_least(field, v, lo); });
}

}  // namespace satlayout
