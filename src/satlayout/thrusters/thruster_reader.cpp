#include "satlayout/thrusters/thruster_reader.hpp"

#include "satlayout/core/physical_limits.hpp"
#include "satlayout/core/vector_math.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

namespace satlayout::thrusters {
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

Thruster read_thruster(const SpecNode& t, const ThrusterDefaults& defaults) {
  t.allow_keys({"name", "position", "direction", "alpha", "beta", "max_thrust", "isp", "mass_flow", "min_on_time"});
  Thruster th;
  th.name = t.at("name").name();
  if (th.name.empty()) t.at("name").fail("must not be empty");
  th.position_B = t.at("position").vec3(dim::length);
  th.direction_B = read_direction(t);

  const auto f = pick(t, "max_thrust", defaults.max_thrust);
  if (!f) t.fail("max_thrust is required (here or in thruster_defaults)");
  th.max_thrust = f->quantity(dim::force);
  if (!(th.max_thrust > 0)) f->fail("must be positive (N)");

  const auto isp = pick(t, "isp", t.has("mass_flow") ? std::nullopt : defaults.isp);
  const auto mdot = pick(t, "mass_flow", t.has("isp") ? std::nullopt : defaults.mass_flow);
  if (isp && mdot) mdot->fail("give either isp or mass_flow, not both");
  if (!isp && !mdot) t.fail("isp or mass_flow is required (here or in thruster_defaults)");
  if (isp) {
    th.isp = isp->quantity(dim::specific_impulse);
    if (!(th.isp > 0)) isp->fail("must be positive (N*s/kg)");
  } else {
    const double m = mdot->quantity(dim::mass_flow);
    if (!(m > 0)) mdot->fail("must be positive (kg/s)");
    th.isp = th.max_thrust / m;  // mass flow at full thrust: mdot = F_max / Isp
    if (!(th.isp <= kMaxOtherQuantity))
      mdot->fail(fmt::format("gives an Isp of {:g} N*s/kg, beyond the bound of {:g}", th.isp, kMaxOtherQuantity));
  }

  const auto tmin = pick(t, "min_on_time", defaults.min_on_time);
  if (!tmin) t.fail("min_on_time is required (here or in thruster_defaults)");
  th.min_on_time = tmin->quantity(dim::time);
  if (!(th.min_on_time >= 0)) tmin->fail("must not be negative (s)");
  return th;
}

Appendage read_appendage(const SpecNode& a) {
  a.allow_keys({"name", "center", "half_edge_u", "half_edge_v"});
  Appendage ap;
  ap.name = a.at("name").name();
  ap.center_B = a.at("center").vec3(dim::length);
  ap.half_edge_u_B = a.at("half_edge_u").vec3(dim::length);
  ap.half_edge_v_B = a.at("half_edge_v").vec3(dim::length);
  if (!(ap.half_edge_u_B.norm() > 0)) a.at("half_edge_u").fail("must not be a zero-length vector");
  if (!(ap.half_edge_v_B.norm() > 0)) a.at("half_edge_v").fail("must not be a zero-length vector");
  if (!(ap.half_edge_u_B.cross(ap.half_edge_v_B).norm() > 1e-9 * ap.half_edge_u_B.norm() * ap.half_edge_v_B.norm()))
    a.at("half_edge_v").fail("the two half edges must not be parallel");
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

}  // namespace

Eigen::Vector3d direction_from_angles(double alpha, double beta) {
  return {std::cos(alpha) * std::cos(beta), std::sin(alpha), std::cos(alpha) * std::sin(beta)};
}

ThrusterConfig read_thruster_config(const SpecNode& root) {
  if (!root.is_map()) root.fail("a thruster configuration must be a map");
  root.allow_keys({"name", "source", "body", "com", "control", "plume_half_angle", "thruster_defaults", "thrusters",
                   "appendages"});
  ThrusterConfig c;
  c.name = root.string_or("name", "");
  c.source = root.string_or("source", "");

  const auto body = root.at("body");
  body.allow_keys({"size", "frame_origin"});
  const auto size_node = body.at("size");
  c.body_size = size_node.vec3(dim::length);
  if (!(c.body_size.minCoeff() > 0)) size_node.fail("every edge of the body box must be positive (m)");
  const std::string origin = body.at("frame_origin").choice({"body_centre", "interface_centre"});
  c.frame_origin = origin == "body_centre" ? FrameOrigin::body_centre : FrameOrigin::interface_centre;
  c.body_center_B = c.frame_origin == FrameOrigin::body_centre ? Eigen::Vector3d::Zero()
                                                                : Eigen::Vector3d(0, 0, 0.5 * c.body_size.z());

  c.com_B = read_coms(root.at("com"));
  for (std::size_t k = 0; k < c.com_B.size(); ++k)
    if (const auto rule = com_rule_violation(c, c.com_B[k])) {
      const auto com_node = root.at("com");
      (com_node.items().front().is_sequence() ? com_node.items()[k] : com_node).fail(*rule);
    }

  if (const auto ctl = root.find("control")) {
    ctl->allow_keys({"period", "gain"});
    if (ctl->has("period")) c.control_period = ctl->positive("period", dim::time);
    if (ctl->has("gain")) c.gain = ctl->positive("gain", dim::torque_per_angle);
  }
  if (const auto psi = root.find("plume_half_angle")) {
    c.plume_half_angle = psi->quantity(dim::angle);
    if (!(c.plume_half_angle >= 0 && c.plume_half_angle < 0.5 * std::numbers::pi))
      psi->fail("must be in [0, 90) deg");
  }

  ThrusterDefaults defaults;
  if (const auto d = root.find("thruster_defaults")) {
    d->allow_keys({"max_thrust", "isp", "mass_flow", "min_on_time"});
    defaults = {d->find("max_thrust"), d->find("isp"), d->find("mass_flow"), d->find("min_on_time")};
    if (defaults.isp && defaults.mass_flow) defaults.mass_flow->fail("give either isp or mass_flow, not both");
  }

  const auto list = root.at("thrusters");
  if (!list.is_sequence() || list.size() == 0) list.fail("must be a non-empty list of thrusters");
  if (list.size() > static_cast<std::size_t>(kMaxThrusters))
    list.fail(fmt::format("at most {} thrusters are supported", kMaxThrusters));
  std::set<std::string> names;
  const Eigen::Vector3d half = 0.5 * c.body_size;
  for (const auto& t : list.items()) {
    Thruster th = read_thruster(t, defaults);
    if (!names.insert(th.name).second) t.at("name").fail("duplicate thruster name");
    const Eigen::Vector3d rel = (th.position_B - c.body_center_B).cwiseAbs();
    if ((rel - half).maxCoeff() > kBoxTolerance)
      t.at("position").fail(fmt::format("the thruster lies outside the {} x {} x {} m body box by more than {} m",
                                        c.body_size.x(), c.body_size.y(), c.body_size.z(), kBoxTolerance));
    c.thrusters.push_back(std::move(th));
  }

  if (const auto apps = root.find("appendages")) {
    if (!apps->is_sequence()) apps->fail("must be a list of appendages");
    std::set<std::string> app_names;
    for (const auto& a : apps->items()) {
      Appendage ap = read_appendage(a);
      if (!app_names.insert(ap.name).second) a.at("name").fail("duplicate appendage name");
      c.appendages.push_back(std::move(ap));
    }
  }
  return c;
}

ThrusterConfig read_thruster_config_file(const std::string& path) { return read_thruster_config(load_spec_file(path)); }

}  // namespace satlayout::thrusters
