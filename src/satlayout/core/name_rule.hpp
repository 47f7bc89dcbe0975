#pragma once
// The rule every name of a thing the tool writes files for follows: units,
// parts, tanks, thrusters, appendages, faces, manoeuvres. Names become file
// and folder names in the outputs, so they hold only characters that are
// safe in a path on every system, and never "." or "..".
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace satlayout {

inline constexpr std::size_t kMaxNameBytes = 64;
// The same rule as a regular expression (ECMA-262 and Python), for the JSON Schemas.
inline constexpr std::string_view kNamePattern = R"(^(?!\.+$)[A-Za-z0-9_.-]{1,64}$)";

// The rule `name` breaks, worded for an error message, or nullopt when it is a name.
std::optional<std::string> broken_name_rule(std::string_view name);

}  // namespace satlayout
