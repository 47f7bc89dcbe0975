#pragma once
// How a model rejects itself. A validate() function collects every broken
// rule in a Violations (the field as a key path such as
// "thrusters[2].max_thrust", its value and the rule) and throws them at once
// as one InputError, whoever built the model (a reader, an optimiser, a
// test). Readers re-throw it with every issue at the file location of its key
// (io/spec_locate.hpp), so each line also names file, line and column.
//
//   Violations v;
//   v.require_positive("control.period", c.control_period, "s");
//   if (bad) v.add("com", value_text(c.com), "must lie inside the body");
//   v.throw_if_any();

#include "satlayout/core/error.hpp"

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <vector>

namespace satlayout {

class Violations {
 public:
  Violations() = default;
  // Issues named by a field get `file` as their file (a model that knows
  // its file but not the line, e.g. the mission).
  explicit Violations(std::string file) : file_(std::move(file)) {}

  void add(const std::string& field, const std::string& value, const std::string& rule);
  void add(SourceLocation where, std::string value, std::string rule);

  // The common rules; each records an issue when broken and returns whether
  // the rule held, so that a check depending on it can be skipped.
  bool require_finite(const std::string& field, double v);
  bool require_positive(const std::string& field, double v, const char* unit = "");
  bool require_non_negative(const std::string& field, double v, const char* unit = "");
  bool require_finite(const std::string& field, const Eigen::Vector3d& v);
  bool require_at_least(const std::string& field, long long v, long long lo);

  // Runs a check that throws InputError (another model's validate()) and
  // keeps its issues instead.
  void absorb(const std::function<void()>& check);

  bool empty() const { return issues_.empty(); }
  const std::vector<InputIssue>& issues() const { return issues_; }
  // Throws one InputError holding every issue, in the order they were found.
  void throw_if_any() const;

 private:
  std::string file_;
  std::vector<InputIssue> issues_;
};

[[noreturn]] void invalid_field(const std::string& field, const std::string& value, const std::string& rule);

std::string value_text(double v);
std::string value_text(const Eigen::Vector3d& v);
std::string value_text(const Eigen::Vector2d& v);

// The common rules for code that stops at the first broken one; each throws
// invalid_field when broken (the same rules as Violations').
void require_finite(const std::string& field, double v);
void require_positive(const std::string& field, double v, const char* unit = "");
void require_non_negative(const std::string& field, double v, const char* unit = "");
void require_finite(const std::string& field, const Eigen::Vector3d& v);
void require_at_least(const std::string& field, long long v, long long lo);

}  // namespace satlayout
