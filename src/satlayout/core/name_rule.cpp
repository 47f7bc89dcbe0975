#include "satlayout/core/name_rule.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace satlayout {

std::optional<std::string> broken_name_rule(std::string_view name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > kMaxNameBytes) return fmt::format("a name must not be longer than {} bytes", kMaxNameBytes);
  // Control characters get their own word: they are invisible in a message.
  if (std::any_of(name.begin(), name.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
    return "a name must not contain control characters";
  const auto allowed = [](unsigned char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
           c == '-';
  };
  if (!std::all_of(name.begin(), name.end(), allowed))
    return "a name holds only letters A-Z and a-z, digits, '_', '.' and '-' (it names output files)";
  if (name.find_first_not_of('.') == std::string_view::npos) return "a name must not be only dots";
  return std::nullopt;
}

}  // namespace satlayout
