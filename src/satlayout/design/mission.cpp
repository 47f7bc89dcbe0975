#include "satlayout/design/mission.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/io/spec_node.hpp"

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

}  // namespace

void validate(const Mission& m) {
  const auto fail = [&](const std::string& key, const std::string& value, const std::string& rule) {
    throw InputError(SourceLocation{m.file, 0, 0, key}, value, rule);
  };
  if (m.bus.yaml.empty()) fail("bus", "", "required: a bus design file or an inline block");
  if (m.thrusters.yaml.empty()) fail("thrusters", "", "required: a thruster design block");
  if (m.bus_runs < 1 || m.bus_runs > 1000) fail("budget.bus_runs", std::to_string(m.bus_runs), "must lie in [1, 1000]");
  if (m.bus_iterations < 0) fail("budget.bus_iterations", std::to_string(m.bus_iterations), "must be >= 0 (0 = the bus file's)");
  if (m.com_points < 2 || m.com_points > 20) fail("com_points", std::to_string(m.com_points), "must lie in [2, 20]");
  if (m.maneuvers.empty()) fail("maneuvers", "", "at least one manoeuvre to simulate");
  if (!(m.pointing_requirement > 0)) fail("requirements.pointing_after_settling", fmt::format("{}", m.pointing_requirement), "must be > 0");
}

Mission read_mission_file(const std::string& path) {
  const SpecNode root = load_spec_file(path);
  root.allow_keys({"name", "description", "seed", "bus", "thrusters", "com_points", "maneuvers", "requirements", "budget"});
  const YAML::Node raw = YAML::LoadFile(path);
  Mission m;
  m.file = path;
  m.name = root.string_or("name", fs::path(path).stem().string());
  if (auto s = root.find("seed")) {
    if (s->integer() < 0 || s->integer() > 2000000000) s->fail("a seed must lie in [0, 2000000000]");
    m.seed = static_cast<std::uint64_t>(s->integer());
  }
  m.bus = stage_source(root.at("bus"), raw["bus"], path);
  m.thrusters = stage_source(root.at("thrusters"), raw["thrusters"], path);
  {
    // The pipeline sets body and com from the bus: stating them here would be ignored, so it is an error.
    const YAML::Node t = YAML::Load(m.thrusters.yaml);
    for (const char* key : {"body", "com"})
      if (t[key]) root.at("thrusters").fail(fmt::format("`{}` comes from the bus (the pipeline sets it); leave it out", key));
  }
  if (auto c = root.find("com_points")) {
    const long long v = c->integer();
    if (v < 2 || v > 20) c->fail("must lie in [2, 20]");
    m.com_points = static_cast<int>(v);
  }
  if (auto b = root.find("budget")) {
    b->allow_keys({"bus_runs", "bus_iterations"});
    if (auto r = b->find("bus_runs")) {
      if (r->integer() < 1 || r->integer() > 1000) r->fail("must lie in [1, 1000]");
      m.bus_runs = static_cast<int>(r->integer());
    }
    if (auto r = b->find("bus_iterations")) {
      if (r->integer() < 1) r->fail("must be >= 1");
      m.bus_iterations = static_cast<int>(r->integer());
    }
  }
  const SpecNode man = root.at("maneuvers");
  if (!man.is_sequence() || man.size() == 0) man.fail("a list of manoeuvre files or inline blocks, at least one");
  const auto items = man.items();
  for (std::size_t k = 0; k < items.size(); ++k) {
    ManeuverSource ms;
    ms.source = stage_source(items[k], raw["maneuvers"][k], path);
    ms.name = items[k].is_scalar() ? fs::path(items[k].string()).stem().string()
                                   : items[k].string_or("name", fmt::format("maneuver-{}", k + 1));
    for (const auto& other : m.maneuvers)
      if (other.name == ms.name) items[k].fail(fmt::format("a second manoeuvre named {}", ms.name));
    m.maneuvers.push_back(ms);
  }
  const SpecNode req = root.at("requirements");
  req.allow_keys({"pointing_after_settling"});
  m.pointing_requirement = req.at("pointing_after_settling").quantity(dim::angle);
  validate(m);
  return m;
}

}  // namespace satlayout::design
