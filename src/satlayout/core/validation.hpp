#pragma once
// How a model rejects itself: validate() functions throw InputError with the
// field (a key path such as "thrusters[2].max_thrust"), its value and the
// rule, whoever built the model (a reader, an optimiser, a test). Readers
// catch it and re-throw it at the file location of that key
// (io/spec_locate.hpp), so the message also names file, line and column.

#include "satlayout/core/error.hpp"

#include <Eigen/Dense>

#include <string>

namespace satlayout {

[[noreturn]] void invalid_field(const std::string& field, const std::string& value, const std::string& rule);

std::string value_text(double v);
std::string value_text(const Eigen::Vector3d& v);
std::string value_text(const Eigen::Vector2d& v);

// The common rules, each throwing invalid_field when broken.
void require_finite(const std::string& field, double v);
void require_positive(const std::string& field, double v, const char* unit = "");
void require_non_negative(const std::string& field, double v, const char* unit = "");
void require_finite(const std::string& field, const Eigen::Vector3d& v);
void require_at_least(const std::string& field, long long v, long long lo);

}  // namespace satlayout
