#pragma once
// The JSON Schema (draft 2020-12) of an input kind, generated from the field
// definitions its reader reads through (io/spec_fields.hpp), so schema and
// reader cannot drift apart. docs/input-files.md, "JSON Schemas", says what
// the schema checks and what only the reader can (rules across fields,
// bounds of a quantity written with a unit, a compound unit's dimension).

#include "satlayout/core/units.hpp"
#include "satlayout/io/spec_fields.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace satlayout {

// The schema of a file whose top level is the map `root`.
nlohmann::ordered_json json_schema(const MapDef& root, std::string_view title);
// The same as text: two-space indents, a final newline (the committed files).
std::string json_schema_text(const MapDef& root, std::string_view title);

// The pattern a quantity string of dimension d must match: a number, then
// nothing (SI) or one unit term of exactly that dimension ("mm", "kN",
// "m^2", "s^-1"), or a product or quotient of known unit terms ("N*m/rad"),
// whose dimension the pattern does not check (the reader does).
std::string quantity_pattern(const Dimension& d);
// A plain number as text (what the reader accepts where a number is due).
std::string number_pattern();

}  // namespace satlayout
