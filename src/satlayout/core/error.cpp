#include "satlayout/core/error.hpp"

#include <fmt/format.h>

namespace satlayout {
namespace {

std::string format_all(const std::vector<InputIssue>& issues) {
  if (issues.empty()) throw std::logic_error("InputError without an issue");
  std::string out;
  for (const auto& issue : issues) {
    if (!out.empty()) out += '\n';
    out += format_input_error(issue);
  }
  return out;
}

}  // namespace

std::string format_input_error(const SourceLocation& where, const std::string& value,
                               const std::string& rule) {
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.line > 0) out += fmt::format(":{}:{}", where.line, where.column);
    out += ": ";
  }
  if (!where.key.empty()) {
    out += where.key;
    if (!value.empty()) out += fmt::format(" = {}", value);
    out += ": ";
  } else if (!value.empty()) {
    out += fmt::format("'{}': ", value);
  }
  out += rule;
  return out;
}

std::string format_input_error(const InputIssue& issue) {
  return format_input_error(issue.where, issue.value, issue.rule);
}

InputError::InputError(SourceLocation where, std::string value, std::string rule)
    : InputError(std::vector<InputIssue>{{std::move(where), std::move(value), std::move(rule)}}) {}

InputError::InputError(std::vector<InputIssue> issues)
    : std::runtime_error(format_all(issues)), issues_(std::move(issues)) {}

}  // namespace satlayout
