#pragma once
// The last guard before an output is written: a JSON document that holds a
// non-finite number (which nlohmann would print as null) is refused, naming
// the field. With the input checks in place it should never fire; when it
// does, it is a bug (std::logic_error, exit 1), not a user error.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace satlayout {

// The path ("inertia_C[1][2]") of the first non-finite number in j, or nullopt.
std::optional<std::string> first_non_finite_field(const nlohmann::json& j);

// Throws std::logic_error naming `what` and the field when j holds a non-finite number.
void require_finite_json(const nlohmann::json& j, const std::string& what);

// j.dump(2) + "\n" after require_finite_json.
std::string dump_checked_json(const nlohmann::json& j, const std::string& what);

}  // namespace satlayout
