#include "satlayout/core/error.hpp"

#include <fmt/format.h>

namespace satlayout {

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

InputError::InputError(SourceLocation where, std::string value, std::string rule)
    : std::runtime_error(format_input_error(where, value, rule)),
      where_(std::move(where)),
      value_(std::move(value)),
      rule_(std::move(rule)) {}

OutputFolderError::OutputFolderError(std::string folder, const std::string& reason)
    : std::runtime_error(fmt::format("{}: cannot create the output folder ({})", folder, reason)),
      folder_(std::move(folder)) {}

}  // namespace satlayout
