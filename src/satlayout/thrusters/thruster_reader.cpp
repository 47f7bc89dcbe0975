#include "satlayout/thrusters/thruster_reader.hpp"

#include "satlayout/io/spec_locate.hpp"
#include "satlayout/core/input_file.hpp"
#include "satlayout/core/physical_limits.hpp"
#include "satlayout/core/vector_math.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

namespace satlayout::thrusters {
namespace {

// F_max, Isp or mass flow, t_min: of a thruster or of thruster_defaults.
std::vector<Field> thruster_property_fields(const char* fallback) {
  return {opt("max_thrust", fields::quantity(dim::force).positive(), std::string("F_max [N]") + fallback),
          opt("isp", fields::quantity(dim::specific_impulse).positive(),
              std::string("specific impulse [N*s/kg = m/s]; or mass_flow") + fallback),
          opt("mass_flow", fields::quantity(dim::mass_flow).positive(),
              std::string("mass flow at full thrust [kg/s]; or isp") + fallback),
          opt("min_on_time", fields::quantity(dim::time).non_negative(), std::string("minimum on-time [s]") + fallback)};
}

std::vector<Field> with(std::vector<Field> a, const std::vector<Field>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const MapDef& thruster_fields() {
  static const MapDef def{
      "thruster", "one thruster: position, direction (or study T's angles), performance",
      with({req("name", fields::name(), "unique name of the thruster"),
            req("position", fields::vec3(dim::length), "nozzle position in body axes [x, y, z] [m]"),
            opt("direction", fields::vec3(dim::none), "thrust direction in body axes (normalised; not 0); or alpha, beta"),
            opt("alpha", fields::quantity(dim::angle), "study T's angle out of the XZ plane toward +Y [rad; \"10 deg\"]"),
            opt("beta", fields::quantity(dim::angle), "study T's angle in the XZ plane from +X [rad; \"10 deg\"]")},
           thruster_property_fields("; default: thruster_defaults'"))};
  return def;
}

const MapDef& thruster_defaults_fields() {
  static const MapDef def{"thruster_defaults", "the performance every thruster has unless it says otherwise",
                          thruster_property_fields("")};
  return def;
}

const MapDef& body_fields() {
  static const MapDef def{
      "body",
      "the body box",
      {req("size", fields::vec3(dim::length).above(0, "every edge of the body box must be positive (m)"),
           "edges of the body box along X, Y, Z [m]"),
       req("frame_origin", fields::choice_of<FrameOrigin>(),
           "body_centre (box centred on the origin) or interface_centre (box spans z in [0, size_z])")}};
  return def;
}

const MapDef& control_fields() {
  static const MapDef def{"control",
                          "the attitude controller's period and gain",
                          {opt("period", fields::quantity(dim::time).positive(), "control period t_s [s]; default 0.2 s"),
                           opt("gain", fields::quantity(dim::torque_per_angle).positive(),
                               "proportional gain K [N*m/rad]; default 600")}};
  return def;
}

const MapDef& appendage_fields() {
  static const MapDef def{"appendage",
                          "a flat appendage (solar array) as a rectangle",
                          {req("name", fields::name(), "unique name of the appendage"),
                           req("center", fields::vec3(dim::length), "centre of the rectangle in body axes [m]"),
                           req("half_edge_u", fields::vec3(dim::length), "half edge vector u [m] (not 0)"),
                           req("half_edge_v", fields::vec3(dim::length), "half edge vector v [m] (not 0, not parallel to u)")}};
  return def;
}

const MapDef& mass_properties_fields() {
  static const MapDef def{
      "mass_properties",
      "the satellite's mass properties: inline or the file `satlayout massprops` wrote",
      {opt("mass", fields::quantity(dim::mass).positive(), "mass [kg]"),
       opt("com", fields::vec3(dim::length), "CoM in body axes [m]"),
       opt("inertia", fields::mat3(dim::inertia), "inertia about the CoM in body axes, 3 rows [kg*m^2]"),
       opt("file", fields::text(), "a `satlayout massprops` JSON file, relative to this file; or mass, com, inertia")}};
  return def;
}

FieldType com_type() {
  return fields::one_of({fields::vec3(dim::length),
                         fields::list(fields::vec3(dim::length))
                             .items(1, std::nullopt, "must be a point [x, y, z] or a non-empty list of points")});
}

}  // namespace

std::vector<Field> shared_block_fields() {
  return {opt("name", fields::text(), "name of the configuration"),
          opt("source", fields::text(), "where the data come from"),
          req("body", fields::map(body_fields()), "the body box"),
          opt("com", com_type(),
              "CoM [x, y, z] [m], or a list of CoMs (the first is the nominal one); default: mass_properties' CoM"),
          opt("control", fields::map(control_fields()), "control period and gain"),
          opt("plume_half_angle",
              fields::quantity(dim::angle).in_open_right(0, 0.5 * std::numbers::pi, "must be in [0, 90) deg"),
              "half angle of the plume cone [rad; \"15 deg\"], in [0, 90) deg"),
          opt("appendages", fields::list(fields::map(appendage_fields())), "flat appendages (solar arrays)")};
}

const MapDef& thruster_file_fields() {
  static const MapDef def{
      "thrusters_file", "a thruster configuration (satlayout thrusters analyze, allocate, simulate)",
      with(shared_block_fields(),
           {opt("thruster_defaults", fields::map(thruster_defaults_fields()), "performance shared by the thrusters"),
            req("thrusters", fields::list(fields::map(thruster_fields()))
                                 .items(1, kMaxThrusters,
                                        fmt::format("must be a non-empty list of at most {} thrusters", kMaxThrusters)),
                "the thrusters, names unique"),
            opt("mass_properties", fields::map(mass_properties_fields()), "mass, CoM, inertia (closed-loop simulation)")})};
  return def;
}

Field thruster_defaults_field(bool required) {
  Field f = opt("thruster_defaults", fields::map(thruster_defaults_fields()),
                "performance of the thrusters: max_thrust, isp or mass_flow, min_on_time");
  f.required = required;
  return f;
}

namespace {

// Thruster properties that may come from `thruster_defaults`.
struct ThrusterDefaults {
  std::optional<SpecNode> max_thrust, isp, mass_flow, min_on_time;
};

std::optional<SpecNode> pick(const SpecNode& t, std::string_view key, const std::optional<SpecNode>& fallback) {
  auto n = t.find(key);
  return n ? n : fallback;
}

Eigen::Vector3d read_direction(const SpecNode& t) {
  const auto dir = t.find("direction");
  const auto alpha = t.find("alpha");
  const auto beta = t.find("beta");
  if (dir) {
    if (alpha || beta) (alpha ? *alpha : *beta).fail("give either direction or alpha and beta, not both");
    const auto d = safe_normalized(dir->vec3(dim::none), 1e-9);
    if (!d) dir->fail("the thrust direction must not be a zero-length vector");
    return *d;
  }
  if (!alpha || !beta) {
    if (alpha || beta) (alpha ? *alpha : *beta).fail("alpha and beta must be given together");
    t.fail("a thruster needs `direction` (unit vector) or `alpha` and `beta` (study T's angles)");
  }
  return direction_from_angles(alpha->quantity(dim::angle), beta->quantity(dim::angle));
}

// F_max, Isp (or mass flow) and t_min of node t, falling back to the defaults.
Thruster read_thruster_properties(const SpecNode& t, const ThrusterDefaults& defaults) {
  Thruster th;
  const auto f = pick(t, "max_thrust", defaults.max_thrust);
  if (!f) t.fail("max_thrust is required (here or in thruster_defaults)");
  th.max_thrust = f->quantity(dim::force);

  const auto isp = pick(t, "isp", t.has("mass_flow") ? std::nullopt : defaults.isp);
  const auto mdot = pick(t, "mass_flow", t.has("isp") ? std::nullopt : defaults.mass_flow);
  if (isp && mdot) mdot->fail("give either isp or mass_flow, not both");
  if (!isp && !mdot) t.fail("isp or mass_flow is required (here or in thruster_defaults)");
  if (isp) {
    th.isp = isp->quantity(dim::specific_impulse);
  } else {
    const double m = mdot->quantity(dim::mass_flow);  // positive: its declared bound
    th.isp = th.max_thrust / m;  // mass flow at full thrust: mdot = F_max / Isp
    if (!(th.isp <= kMaxOtherQuantity))
      mdot->fail(fmt::format("gives an Isp of {:g} N*s/kg, beyond the bound of {:g}", th.isp, kMaxOtherQuantity));
  }

  const auto tmin = pick(t, "min_on_time", defaults.min_on_time);
  if (!tmin) t.fail("min_on_time is required (here or in thruster_defaults)");
  th.min_on_time = tmin->quantity(dim::time);
  return th;
}

Thruster read_thruster(const SpecNode& t, const ThrusterDefaults& defaults) {
  t.allow_keys(thruster_fields());
  Thruster th = read_thruster_properties(t, defaults);
  th.name = t.at("name").name();
  th.position_B = t.at("position").vec3(dim::length);
  th.direction_B = read_direction(t);
  return th;
}

Appendage read_appendage(const SpecNode& a) {
  a.allow_keys(appendage_fields());
  Appendage ap;
  ap.name = a.at("name").name();
  ap.center_B = a.at("center").vec3(dim::length);
  ap.half_edge_u_B = a.at("half_edge_u").vec3(dim::length);
  ap.half_edge_v_B = a.at("half_edge_v").vec3(dim::length);
  return ap;
}

std::vector<Eigen::Vector3d> read_coms(const SpecNode& n) {
  if (!n.is_sequence() || n.size() == 0) n.fail("must be a point [x, y, z] or a non-empty list of points");
  const auto items = n.items();
  if (!items.front().is_sequence()) return {n.vec3(dim::length)};
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : items) out.push_back(p.vec3(dim::length));
  return out;
}


ThrusterDefaults read_defaults(const SpecNode& root) {
  ThrusterDefaults defaults;
  if (const auto d = root.find("thruster_defaults")) {
    d->allow_keys(thruster_defaults_fields());
    defaults = {d->find("max_thrust"), d->find("isp"), d->find("mass_flow"), d->find("min_on_time")};
    if (defaults.isp && defaults.mass_flow) defaults.mass_flow->fail("give either isp or mass_flow, not both");
  }
  return defaults;
}

void read_appendages(const SpecNode& root, ThrusterConfig& c) {
  if (const auto apps = root.find("appendages")) {
    if (!apps->is_sequence()) apps->fail("must be a list of appendages");
    for (const auto& a : apps->items()) c.appendages.push_back(read_appendage(a));
  }
}

// A physical inertia tensor about the CoM: symmetric, positive definite and
// its principal moments obey the triangle inequality. Returns the broken rule.
std::string inertia_rule_broken(const Eigen::Matrix3d& I) {
  if (!I.allFinite()) return "the inertia tensor must be finite";
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * I.cwiseAbs().maxCoeff())
    return "the inertia tensor must be symmetric (kg*m^2; off-diagonal terms are -Ixy, -Iyz, -Ixz)";
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  if (!(m.minCoeff() > 0)) return "the inertia tensor must be positive definite (kg*m^2)";
  if (m[0] + m[1] < m[2] * (1 - 1e-9)) return "the principal moments must obey I1 + I2 >= I3 (triangle inequality)";
  return {};
}

// Mass properties given inline or as the path of a `satlayout massprops` JSON
// file (relative to the configuration file).
MassProperties read_mass_properties(const SpecNode& n) {
  n.allow_keys(mass_properties_fields());
  double mass = 0;
  Eigen::Vector3d com;
  Eigen::Matrix3d inertia;
  if (const auto file = n.find("file")) {
    for (const char* k : {"mass", "com", "inertia"})
      if (n.has(k)) n.at(k).fail("give either `file` or mass, com and inertia, not both");
    std::filesystem::path path = file->string();
    if (path.is_relative()) path = std::filesystem::path(n.file()).parent_path() / path;
    // Through core/input_file: a regular file of bounded size (never /dev/zero, a FIFO or a folder).
    std::string text;
    try {
      text = read_input_file(path.string());
    } catch (const InputError& e) {
      file->fail(fmt::format("the mass-properties file '{}': {}", path.string(), e.rule()));
    }
    const auto j = nlohmann::json::parse(text, nullptr, false);
    const auto bad = [&](const std::string& key, const std::string& rule) -> InputError {
      return InputError(SourceLocation{path.string(), 0, 0, key}, j.is_object() && j.contains(key) ? j[key].dump() : "",
                        rule);
    };
    if (j.is_discarded() || !j.is_object()) throw bad("", "must be a JSON object as written by `satlayout massprops`");
    try {
      mass = j.at("mass").get<double>();
      const auto c = j.at("com").get<std::vector<double>>();
      const auto rows = j.at("inertia").get<std::vector<std::vector<double>>>();
      if (c.size() != 3) throw bad("com", "must be [x, y, z] in m");
      if (rows.size() != 3) throw bad("inertia", "must be 3 rows of 3 values (kg*m^2)");
      for (int r = 0; r < 3; ++r) {
        if (rows[static_cast<std::size_t>(r)].size() != 3) throw bad("inertia", "must be 3 rows of 3 values (kg*m^2)");
        com[r] = c[static_cast<std::size_t>(r)];
        for (int k = 0; k < 3; ++k) inertia(r, k) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)];
      }
    } catch (const nlohmann::json::exception& e) {
      throw bad("", fmt::format("needs numbers `mass`, `com` [x, y, z] and `inertia` (3x3): {}", e.what()));
    }
    if (!(mass > 0) || !std::isfinite(mass)) throw bad("mass", "must be positive (kg)");
    if (mass > kMaxMass) throw bad("mass", fmt::format("must not exceed {:g} kg", kMaxMass));
    if (!com.allFinite()) throw bad("com", "must be finite (m)");
    if (com.cwiseAbs().maxCoeff() > kMaxLength) throw bad("com", fmt::format("must not exceed {:g} m", kMaxLength));
    if (!inertia.allFinite() || inertia.cwiseAbs().maxCoeff() > kMaxInertia)
      throw bad("inertia", fmt::format("must be finite and not exceed {:g} kg*m^2", kMaxInertia));
    if (const auto rule = inertia_rule_broken(inertia); !rule.empty()) throw bad("inertia", rule);
  } else {
    mass = n.positive("mass", dim::mass);
    com = n.at("com").vec3(dim::length);
    inertia = n.at("inertia").mat3(dim::inertia);
    if (const auto rule = inertia_rule_broken(inertia); !rule.empty()) n.at("inertia").fail(rule);
  }
  return mass_properties_from(mass, com, inertia);
}

}  // namespace

Eigen::Vector3d direction_from_angles(double alpha, double beta) {
  return {std::cos(alpha) * std::cos(beta), std::sin(alpha), std::cos(alpha) * std::sin(beta)};
}

ThrusterConfig read_shared_blocks(const SpecNode& root) {
  if (!root.is_map()) root.fail("a thruster configuration must be a map");
  ThrusterConfig c;
  c.name = root.string_or("name", "");
  c.source = root.string_or("source", "");

  const auto body = root.at("body");
  body.allow_keys(body_fields());
  c.body_size = body.at("size").vec3(dim::length);
  c.frame_origin = body.at("frame_origin").choice_of<FrameOrigin>();
  c.body_center_B = c.frame_origin == FrameOrigin::body_centre ? Eigen::Vector3d::Zero()
                                                                : Eigen::Vector3d(0, 0, 0.5 * c.body_size.z());

  // The nominal CoM is one quantity: with a mass_properties block, `com` may
  // be left out, and when given its first point must be that CoM.
  if (root.declares("mass_properties"))
    if (const auto mp = root.find("mass_properties")) c.mass_properties = read_mass_properties(*mp);
  if (const auto com = root.find("com")) {
    c.com_B = read_coms(*com);
    if (c.mass_properties && (c.com_B.front() - c.mass_properties->com_B).norm() > 1e-6)
      com->fail(fmt::format("the nominal (first) CoM must equal mass_properties' CoM [{}, {}, {}] m",
                            c.mass_properties->com_B.x(), c.mass_properties->com_B.y(), c.mass_properties->com_B.z()));
  } else if (c.mass_properties) {
    c.com_B = {c.mass_properties->com_B};
  } else {
    root.at("com");  // required without mass_properties: fails naming the key
  }

  if (const auto com = root.find("com"))
    for (std::size_t k = 0; k < c.com_B.size(); ++k)
      if (const auto rule = com_rule_violation(c, c.com_B[k]))
        (com->items().front().is_sequence() ? com->items()[k] : *com).fail(*rule);


  if (const auto ctl = root.find("control")) {
    ctl->allow_keys(control_fields());
    if (ctl->has("period")) c.control_period = ctl->positive("period", dim::time);
    if (ctl->has("gain")) c.gain = ctl->positive("gain", dim::torque_per_angle);
  }
  if (const auto psi = root.find("plume_half_angle")) c.plume_half_angle = psi->quantity(dim::angle);
  read_appendages(root, c);
  return c;
}

Thruster read_default_thruster(const SpecNode& root) {
  const auto d = root.find("thruster_defaults");
  if (!d) root.fail("thruster_defaults (max_thrust, isp or mass_flow, min_on_time) is required");
  const ThrusterDefaults defaults = read_defaults(root);
  // The defaults block read as one thruster, so the same rules apply.
  return read_thruster_properties(*d, defaults);
}

ThrusterConfig read_thruster_config(const SpecNode& file_root) {
  const SpecNode root = file_root.typed(thruster_file_fields());
  if (!root.is_map()) root.fail("a thruster configuration must be a map");
  root.allow_keys(thruster_file_fields());
  ThrusterConfig c = read_shared_blocks(root);
  const ThrusterDefaults defaults = read_defaults(root);

  const auto list = root.at("thrusters");
  if (!list.is_sequence()) list.fail("must be a non-empty list of thrusters");
  for (const auto& t : list.items()) c.thrusters.push_back(read_thruster(t, defaults));

  // The model's rules, reported at the line of the offending key.
  check_at_source(root, [&] { validate(c); });
  return c;
}

ThrusterConfig read_thruster_config_file(const std::string& path) { return read_thruster_config(load_spec_file(path)); }

}  // namespace satlayout::thrusters
