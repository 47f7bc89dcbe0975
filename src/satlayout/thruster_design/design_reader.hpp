#pragma once
// Reads a thruster design file (YAML, docs/thruster-design.md) into a
// DesignSpec: the blocks shared with a thruster file (read by the thruster
// reader) plus `design`. Paths of initial/reference configurations are
// relative to the design file. Every broken rule is an InputError naming
// file, line, key, value and rule.

#include "satlayout/io/spec_node.hpp"
#include "satlayout/thruster_design/design_spec.hpp"

#include <string>

namespace satlayout::thruster_design {

// The field definitions (io/spec_fields.hpp) of a thruster design file.
const MapDef& design_file_fields();

DesignSpec read_design_spec(const SpecNode& root);
DesignSpec read_design_spec_file(const std::string& path);

}  // namespace satlayout::thruster_design
