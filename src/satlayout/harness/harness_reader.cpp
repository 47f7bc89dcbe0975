#include "satlayout/harness/harness_reader.hpp"

#include "satlayout/io/spec_locate.hpp"

namespace satlayout::harness {
namespace {

const MapDef& connection_fields() {
  static const MapDef def{
      "connection",
      "a harness connection between two units",
      {req("from", fields::name(), "a unit"), req("to", fields::name(), "another unit"),
       req("type", fields::choice_of<ConnectionType>(), "power or data"),
       opt("linear_mass", fields::quantity(dim::linear_density).positive(), "mass per metre of the connection [kg/m]"),
       opt("lines", fields::integer().in(1, 10000, "must be an integer in [1, 10000]"), "number of lines (with line_mass)"),
       opt("line_mass", fields::quantity(dim::linear_density).positive(), "mass per line and metre [kg/m]"),
       note_field()}};
  return def;
}

Connection read_connection(const SpecNode& n) {
  n.allow_keys(connection_fields());
  Connection c;
  c.from = n.at("from").name();
  c.to = n.at("to").name();
  c.type = n.at("type").choice_of<ConnectionType>();
  const bool direct = n.has("linear_mass"), counted = n.has("lines") || n.has("line_mass");
  if (direct == counted) n.fail("give either linear_mass or lines with line_mass");
  if (direct) {
    c.linear_mass = n.positive("linear_mass", dim::linear_density);
  } else {
    c.lines = static_cast<int>(n.at("lines").integer());
    c.line_mass = n.positive("line_mass", dim::linear_density);
    c.linear_mass = c.lines * c.line_mass;
  }
  return c;
}

}  // namespace

const MapDef& harness_fields() {
  static const MapDef def{
      "harness",
      "the harness: routing factor and connection list",
      {opt("routing_factor", fields::number().in(1, 3, "must lie in [1, 3]"),
           "routed length / shortest run along the surfaces (slack, bends); default 1.3"),
       req("connections", fields::list(fields::map(connection_fields())), "the connections"), note_field()}};
  return def;
}

HarnessSpec read_harness_block(const SpecNode& n) {
  n.allow_keys(harness_fields());
  HarnessSpec s;
  if (const auto f = n.find("routing_factor")) s.routing_factor = f->number();
  for (const auto& c : n.at("connections").items()) s.connections.push_back(read_connection(c));
  check_at_source(n, [&] { validate(s, ""); });
  return s;
}

HarnessSpec read_harness(const SpecNode& root) { return read_harness_block(root.typed(harness_fields())); }

HarnessSpec read_harness_file(const std::string& path) { return read_harness(load_spec_file(path)); }

}  // namespace satlayout::harness
