#pragma once
// Every kind of input file the tool reads, with the field definitions its
// reader reads through (io/spec_fields.hpp): the list behind
// `satlayout schema --list`, the JSON Schemas of schemas/ and their test.
// A new kind of input is one line in input_kinds.cpp.

#include "satlayout/io/spec_fields.hpp"

#include <span>
#include <string>
#include <string_view>

namespace satlayout::design {

struct InputKind {
  std::string_view name;     //!< "thrusters": schemas/thrusters.schema.json
  std::string_view title;    //!< the schema's title
  std::string_view read_by;  //!< the commands that read it
  const MapDef& (*fields)();
};

std::span<const InputKind> input_kinds();
// The kind of that name; nullptr when there is none.
const InputKind* find_input_kind(std::string_view name);
// Its JSON Schema as the committed file holds it.
std::string input_kind_schema(const InputKind& kind);

}  // namespace satlayout::design
