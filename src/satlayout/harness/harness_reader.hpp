#pragma once
// Reads a connection list (docs/harness.md, "Input"): the routing factor
// and the connections (from, to, power or data, a linear mass or a number
// of lines with a mass per line). The same map is the bus design file's
// `harness` block and the standalone `harness` kind. Every rule broken is
// an InputError at file:line:column.

#include "satlayout/harness/harness.hpp"
#include "satlayout/io/spec_node.hpp"

#include <string>

namespace satlayout::harness {

const MapDef& harness_fields();

// The block's keys, from a node read as harness_fields() (validated at source).
HarnessSpec read_harness_block(const SpecNode& block);
HarnessSpec read_harness(const SpecNode& root);
HarnessSpec read_harness_file(const std::string& path);

}  // namespace satlayout::harness
