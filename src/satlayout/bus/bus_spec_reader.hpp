#pragma once
// Reading a bus design file (docs/bus-design.md describes the format,
// examples/layout/geo-comsat.yaml is study L's satellite) into a BusSpec.

#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/io/spec_node.hpp"

#include <string>

namespace satlayout::bus {

// The field definitions (io/spec_fields.hpp) of a bus design file.
const MapDef& bus_file_fields();

BusSpec read_bus_spec(const SpecNode& root);
// The text read as a file named `file` in messages; keeps it (BusSpec::input_text).
BusSpec read_bus_spec_text(const std::string& text, const std::string& file);
BusSpec read_bus_spec_file(const std::string& path);

}  // namespace satlayout::bus
