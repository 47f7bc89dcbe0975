#include "satlayout/design/mission.hpp"

#include "satlayout/attitude/maneuver_reader.hpp"
#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/core/name_rule.hpp"
#include "satlayout/core/validation.hpp"
#include "satlayout/io/spec_locate.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/thruster_design/design_reader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace satlayout::design {
namespace {

namespace fs = std::filesystem;

std::string read_whole(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A stage input: a path string (relative to the mission file) or an inline map.
StageSource stage_source(const SpecNode& node, const YAML::Node& raw, const std::string& mission_file) {
  if (node.is_scalar()) {
    const fs::path path = fs::path(mission_file).parent_path() / node.string();
    if (!fs::is_regular_file(path)) node.fail(fmt::format("no such file {}", path.string()));
    // Parse it now so a syntax error names the referenced file, not a later stage.
    (void)load_spec_file(path.string());
    return {read_whole(path), path.string()};
  }
  if (!node.is_map()) node.fail("a path (relative to the mission file) or an inline map");
  YAML::Emitter e;
  e << raw;
  return {std::string(e.c_str()) + "\n", mission_file};
}

const MapDef& thruster_block_fields() {
  static const MapDef def{"mission_thrusters", "a thruster design block without body and com (the bus gives them)",
                          thruster_design::design_file_fields().fields_without({"body", "com"})};
  return def;
}

const MapDef& budget_fields() {
  static const MapDef def{
      "budget",
      "the bus stage's budget",
      {opt("bus_runs", fields::integer().in(1, 1000, "must lie in [1, 1000]"), "detail-layout runs; default 1"),
       opt("bus_iterations", fields::integer().at_least(1, "must be >= 1"),
           "annealing iterations; default the bus file's")}};
  return def;
}

const MapDef& requirements_fields() {
  static const MapDef def{
      "requirements",
      "what the design must meet",
      {req("pointing_after_settling", fields::quantity(dim::angle), "largest pointing error after settling [rad; \"0.1 deg\"]")}};
  return def;
}

FieldType path_or(const MapDef& inline_block) { return fields::one_of({fields::text(), fields::map(inline_block)}); }

}  // namespace

const MapDef& mission_file_fields() {
  static const MapDef def{
      "mission_file",
      "a mission file (satlayout design)",
      {opt("name", fields::text(), "name of the mission; default the file's stem"),
       opt("description", fields::text(), "free text"),
       opt("seed", fields::integer().in(0, 2000000000, "a seed must lie in [0, 2000000000]"), "random seed; default 1"),
       req("bus", path_or(bus::bus_file_fields()), "a bus design file (relative to this file) or the block itself"),
       req("thrusters", path_or(thruster_block_fields()),
           "a thruster design file without body and com (relative to this file) or the block itself"),
       opt("com_points", fields::integer().in(2, 20, "must lie in [2, 20]"), "deployed points on the CoM path; default 4"),
       req("maneuvers",
           fields::list(path_or(attitude::maneuver_file_fields()))
               .items(1, std::nullopt, "a list of manoeuvre files or inline blocks, at least one"),
           "the manoeuvres to simulate: files (relative to this file) or blocks"),
       req("requirements", fields::map(requirements_fields()), "the requirements"),
       opt("budget", fields::map(budget_fields()), "the bus stage's budget")}};
  return def;
}

void validate(const Mission& m) {
  Violations v(m.file);
  if (m.bus.yaml.empty()) v.add("bus", "", "required: a bus design file or an inline block");
  if (m.thrusters.yaml.empty()) v.add("thrusters", "", "required: a thruster design block");
  if (m.bus_runs < 1 || m.bus_runs > 1000) v.add("budget.bus_runs", std::to_string(m.bus_runs), "must lie in [1, 1000]");
  if (m.bus_iterations < 0)
    v.add("budget.bus_iterations", std::to_string(m.bus_iterations), "must be >= 0 (0 = the bus file's)");
  if (m.com_points < 2 || m.com_points > 20) v.add("com_points", std::to_string(m.com_points), "must lie in [2, 20]");
  if (m.maneuvers.empty()) v.add("maneuvers", "", "at least one manoeuvre to simulate");
  if (!(m.pointing_requirement > 0))
    v.add("requirements.pointing_after_settling", fmt::format("{}", m.pointing_requirement), "must be > 0");
  v.throw_if_any();
}

Mission read_mission_file(const std::string& path) {
  const SpecNode root = load_spec_file(path).typed(mission_file_fields());
  root.allow_keys(mission_file_fields());
  const YAML::Node raw = YAML::LoadFile(path);
  Mission m;
  m.file = path;
  m.name = root.string_or("name", fs::path(path).stem().string());
  if (auto s = root.find("seed")) m.seed = static_cast<std::uint64_t>(s->integer());  // bounds: declared
  m.bus = stage_source(root.at("bus"), raw["bus"], path);
  m.thrusters = stage_source(root.at("thrusters"), raw["thrusters"], path);
  {
    // The pipeline sets body and com from the bus: stating them here would be ignored, so it is an error.
    const YAML::Node t = YAML::Load(m.thrusters.yaml);
    for (const char* key : {"body", "com"})
      if (t[key]) root.at("thrusters").fail(fmt::format("`{}` comes from the bus (the pipeline sets it); leave it out", key));
  }
  if (auto c = root.find("com_points")) m.com_points = static_cast<int>(c->integer());
  if (auto b = root.find("budget")) {
    b->allow_keys(budget_fields());
    if (auto r = b->find("bus_runs")) m.bus_runs = static_cast<int>(r->integer());
    if (auto r = b->find("bus_iterations")) m.bus_iterations = static_cast<int>(r->integer());
  }
  const SpecNode man = root.at("maneuvers");
  if (!man.is_sequence() || man.size() == 0) man.fail("a list of manoeuvre files or inline blocks, at least one");
  const auto items = man.items();
  for (std::size_t k = 0; k < items.size(); ++k) {
    ManeuverSource ms;
    ms.source = stage_source(items[k], raw["maneuvers"][k], path);
    // The name becomes the manoeuvre's run folder: a file's stem must be a name too.
    if (items[k].is_scalar()) {
      ms.name = fs::path(items[k].string()).stem().string();
      if (const auto rule = broken_name_rule(ms.name))
        items[k].fail(fmt::format("the file's stem '{}' names the manoeuvre's outputs: {}", ms.name, *rule));
    } else {
      const auto name = items[k].find("name");
      ms.name = name ? name->name() : fmt::format("maneuver-{}", k + 1);
    }
    for (const auto& other : m.maneuvers)
      if (other.name == ms.name) items[k].fail(fmt::format("a second manoeuvre named {}", ms.name));
    m.maneuvers.push_back(ms);
  }
  const SpecNode req = root.at("requirements");
  req.allow_keys(requirements_fields());
  m.pointing_requirement = req.at("pointing_after_settling").quantity(dim::angle);
  check_at_source(root, [&] { validate(m); });
  return m;
}

}  // namespace satlayout::design
