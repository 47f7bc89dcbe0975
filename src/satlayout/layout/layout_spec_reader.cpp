#include "satlayout/layout/layout_spec_reader.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/io/spec_locate.hpp"
#include "satlayout/mass/parts_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

namespace satlayout::layout {
namespace {

Eigen::Vector2d vec2(const SpecNode& n, const Dimension& d) {
  if (!n.is_sequence() || n.size() != 2) n.fail("must be a list of 2 values [x, y]");
  const auto v = n.quantities(d);
  return {v[0], v[1]};
}

Footprint read_footprint(const SpecNode& n) {
  if (!n.is_map()) n.fail("must be a map {shape: circle|rectangle, ...}");
  const std::string shape = n.at("shape").choice({"circle", "rectangle"});
  if (shape == "circle") {
    n.allow_keys({"shape", "radius", "center", "note"});
    Circle c;
    c.radius = n.positive("radius", dim::length);
    if (const auto cn = n.find("center")) c.center = vec2(*cn, dim::length);
    return c;
  }
  n.allow_keys({"shape", "size", "center", "rotation_deg", "note"});
  Rect r;
  const auto sn = n.at("size");
  const Eigen::Vector2d size = vec2(sn, dim::length);
  if (!(size.x() > 0 && size.y() > 0)) sn.fail("both sides must be positive (m)");
  r.half_size = 0.5 * size;
  if (const auto cn = n.find("center")) r.center = vec2(*cn, dim::length);
  if (const auto an = n.find("rotation_deg")) r.angle = an->angle_deg();
  return r;
}

Domain read_domain(const SpecNode& n) {
  if (!n.is_map()) n.fail("each domain must be a map");
  n.allow_keys({"face", "z", "side", "outline", "keep_outs", "note"});
  Domain d;
  d.face = n.at("face").name();
  if (d.face.empty() || d.face.find_first_of("/\\ ") != std::string::npos)
    n.at("face").fail("must be a non-empty name without spaces or slashes (it names the SVG file)");
  d.z_B = n.quantity("z", dim::length);
  d.normal_sign = n.at("side").choice({"above", "below"}) == "above" ? +1 : -1;
  d.outline = read_footprint(n.at("outline"));
  if (const auto k = n.find("keep_outs")) {
    if (!k->is_sequence()) k->fail("must be a list of circles or rectangles");
    for (const auto& item : k->items()) d.keep_outs.push_back(read_footprint(item));
  }
  return d;
}

Component read_component(const SpecNode& n, const std::map<std::string, std::size_t>& faces,
                         const std::vector<Domain>& domains) {
  if (!n.is_map()) n.fail("each component must be a map");
  Component c;
  c.name = n.at("name").name();
  const std::string shape = n.at("shape").choice({"box", "cylinder"});
  if (shape == "box") {
    n.allow_keys({"name", "shape", "size", "mass", "face", "position", "fixed", "rotation", "rotation_deg", "note"});
    c.shape = ComponentShape::box;
    const auto sn = n.at("size");
    c.size = sn.vec3(dim::length);
    if (!(c.size.minCoeff() > 0)) sn.fail("every side must be positive (m)");
  } else {
    n.allow_keys({"name", "shape", "radius", "height", "mass", "face", "position", "fixed", "rotation",
                  "rotation_deg", "note"});
    c.shape = ComponentShape::cylinder;
    c.radius = n.positive("radius", dim::length);
    c.height = n.positive("height", dim::length);
  }
  c.mass = n.positive("mass", dim::mass);
  const auto fn = n.at("face");
  const auto it = faces.find(fn.string());
  if (it == faces.end()) fn.fail("no domain has this face name");
  c.domain = it->second;
  c.position_fixed = n.boolean_or("fixed", false);
  if (const auto pn = n.find("position")) {
    c.has_position = true;
    if (pn->is_sequence() && pn->size() == 3) {
      // The result form: the CoM in 3-D; z must be where the face puts it.
      const Eigen::Vector3d p = pn->vec3(dim::length);
      const Domain& d = domains[c.domain];
      const double z = d.z_B + d.normal_sign * 0.5 * c.part_height();
      if (std::abs(p.z() - z) > 1e-9 * std::max(1.0, std::abs(z)))
        pn->fail(fmt::format("z must be {} m (the face height {} m {} half the part height)", z, d.z_B,
                             d.normal_sign > 0 ? "plus" : "minus"));
      c.xy = p.head<2>();
    } else {
      c.xy = vec2(*pn, dim::length);
    }
  }
  c.rotation = RotationMode::fixed;
  if (const auto rn = n.find("rotation")) {
    const std::string mode = rn->choice({"fixed", "free", "steps90"});
    c.rotation = mode == "free" ? RotationMode::free : mode == "steps90" ? RotationMode::steps90 : RotationMode::fixed;
  }
  if (const auto an = n.find("rotation_deg")) c.angle_rad = an->angle_deg();
  // A cylinder looks the same at every angle: its rotation is no variable.
  if (c.shape == ComponentShape::cylinder) c.rotation = RotationMode::fixed;
  return c;
}

std::size_t component_index(const SpecNode& n, const std::map<std::string, std::size_t>& names) {
  const auto it = names.find(n.string());
  if (it == names.end()) n.fail("no component has this name");
  return it->second;
}

std::vector<PairRule> read_pairs(const SpecNode& list, const std::map<std::string, std::size_t>& names) {
  if (!list.is_sequence()) list.fail("must be a list of {a, b, distance}");
  std::vector<PairRule> out;
  for (const auto& item : list.items()) {
    if (!item.is_map()) item.fail("must be a map {a, b, distance}");
    item.allow_keys({"a", "b", "distance", "note"});
    PairRule r;
    r.a = component_index(item.at("a"), names);
    r.b = component_index(item.at("b"), names);
    r.distance = item.positive("distance", dim::length);
    out.push_back(r);
  }
  return out;
}

std::vector<WallRule> read_walls(const SpecNode& list, const std::map<std::string, std::size_t>& names) {
  if (!list.is_sequence()) list.fail("must be a list of {part, wall, distance}");
  std::vector<WallRule> out;
  for (const auto& item : list.items()) {
    if (!item.is_map()) item.fail("must be a map {part, wall, distance}");
    item.allow_keys({"part", "wall", "distance", "note"});
    WallRule r;
    r.component = component_index(item.at("part"), names);
    const auto wn = item.at("wall");
    const std::string w = wn.choice({"+x", "-x", "+y", "-y", "outline"});
    r.wall = w == "+x" ? Wall::plus_x : w == "-x" ? Wall::minus_x : w == "+y" ? Wall::plus_y
             : w == "-y" ? Wall::minus_y : Wall::outline;
    r.distance = item.non_negative("distance", dim::length);
    out.push_back(r);
  }
  return out;
}

void read_constraints(const SpecNode& n, LayoutSpec& spec, const std::map<std::string, std::size_t>& names) {
  if (!n.is_map()) n.fail("must be a map");
  n.allow_keys({"com", "near", "far", "near_wall", "inertia_angle", "stability", "note"});
  if (const auto c = n.find("com")) {
    c->allow_keys({"expected", "tolerance", "note"});
    spec.com.enabled = true;
    if (const auto e = c->find("expected")) spec.com.expected = vec2(*e, dim::length);
    const auto tn = c->at("tolerance");
    spec.com.tolerance = vec2(tn, dim::length);
    if (!(spec.com.tolerance.minCoeff() >= 0)) tn.fail("tolerances must not be negative (m)");
  }
  if (const auto p = n.find("near")) spec.near = read_pairs(*p, names);
  if (const auto p = n.find("far")) spec.far = read_pairs(*p, names);
  if (const auto p = n.find("near_wall")) spec.near_wall = read_walls(*p, names);
  if (const auto a = n.find("inertia_angle")) {
    a->allow_keys({"max", "note"});
    spec.inertia_angle.enabled = true;
    const auto mn = a->at("max");
    spec.inertia_angle.max_rad = mn.quantity(dim::angle);
  }
  if (const auto s = n.find("stability")) {
    s->allow_keys({"region", "include", "note"});
    const std::string region = s->at("region").choice({"none", "A", "B"});
    spec.stability.region = region == "A" ? StabilityRegion::a : region == "B" ? StabilityRegion::b
                                                                               : StabilityRegion::none;
    spec.stability.include = {true, true, true, true, spec.stability.region == StabilityRegion::b};
    if (const auto inc = s->find("include")) {
      if (!inc->is_sequence()) inc->fail("must be a list of g7, g8, g9, g10, g11");
      spec.stability.include = {false, false, false, false, false};
      for (const auto& g : inc->items()) {
        const std::string name = g.choice({"g7", "g8", "g9", "g10", "g11"});
        const int k = std::stoi(name.substr(1)) - 7;
        spec.stability.include[static_cast<std::size_t>(k)] = true;
      }
    }
  }
}

Objective read_objective(const SpecNode& n) {
  Objective o;
  if (n.is_scalar()) {
    const std::string kind = n.choice({"products", "moments"});
    o.w_products = kind == "products" ? 1 : 0;
    o.w_moments = kind == "moments" ? 1 : 0;
    return o;
  }
  if (!n.is_map()) n.fail("must be products, moments or a map {products: weight, moments: weight}");
  n.allow_keys({"products", "moments"});
  o.w_products = n.has("products") ? n.at("products").number() : 0;
  o.w_moments = n.has("moments") ? n.at("moments").number() : 0;
  if (!(o.w_products >= 0 && o.w_moments >= 0)) n.fail("weights must not be negative");
  if (!(o.w_products + o.w_moments > 0)) n.fail("at least one weight must be positive");
  return o;
}

int read_count(const SpecNode& n, std::string_view key, int fallback, long long lo, long long hi) {
  const auto v = n.find(key);
  if (!v) return fallback;
  const long long k = v->integer();
  if (k < lo || k > hi) v->fail(fmt::format("must lie in [{}, {}]", lo, hi));
  return static_cast<int>(k);
}

double read_positive_number(const SpecNode& n, std::string_view key, double fallback, double lo) {
  const auto v = n.find(key);
  if (!v) return fallback;
  const double x = v->number();
  if (!(x > lo)) v->fail(fmt::format("must be greater than {}", lo));
  return x;
}

// The number at `key` of n, which must pass `ok` (else the error says
// `rule`), or `auto` (empty); fallback when absent.
std::optional<double> read_number_or_auto(const SpecNode& n, std::string_view key, std::optional<double> fallback,
                                          bool (*ok)(double), std::string_view rule) {
  const auto v = n.find(key);
  if (!v) return fallback;
  if (v->is_scalar() && v->text() == "auto") return std::nullopt;
  const double x = v->number();
  if (!ok(x)) v->fail(std::string(rule) + " or auto");
  return x;
}

// The `optimizer:` block: its problem entries into spec, the rest into s.
void read_optimizer(const SpecNode& n, LayoutSpec& spec, OptimizerSettings& s) {
  if (!n.is_map()) n.fail("must be a map");
  n.allow_keys({"seed", "runs", "circle_accuracy", "tolerance", "penalty_start", "penalty_growth", "penalty_max",
                "iterations", "patience", "local_evaluations", "anneal_violation_target", "anneal_penalty_span",
                "polish_rounds", "polish_evaluation_factor", "polish_margin", "polish_overlap", "dense_move_share", "similar_area", "screen_moves", "repair_iterations",
                "repair_patience", "repair_relocations", "refine_circles", "candidates", "chains", "local_solver", "time_limit", "max_evaluations", "stall_window",
                "stall_tolerance", "refine_evaluations", "refine_cooling", "refine_work",
                "swap_tries", "swap_similar_area", "swap_doubles", "reject_early", "note"});
  if (const auto v = n.find("seed")) {
    const long long k = v->integer();
    if (k < 0) v->fail("must not be negative");
    s.seed = static_cast<std::uint64_t>(k);
  }
  s.runs = read_count_or_auto(n, "runs", s.runs, 1, 10000);
  if (const auto v = n.find("circle_accuracy")) {
    spec.circle_accuracy = v->quantity(dim::length);
    if (!(spec.circle_accuracy > 0)) v->fail("must be positive (m)");
  }
  if (const auto v = n.find("tolerance")) {
    spec.tolerance = v->quantity(dim::length);
    if (!(spec.tolerance >= 0)) v->fail("must not be negative (m)");
  }
  s.penalty_start = read_positive_number(n, "penalty_start", s.penalty_start, 0);
  s.penalty_growth = read_positive_number(n, "penalty_growth", s.penalty_growth, 1);
  s.penalty_max = read_positive_number(n, "penalty_max", s.penalty_max, 0);
  s.iterations = read_count(n, "iterations", s.iterations, 0, 100000000);
  s.patience = read_count_or_auto(n, "patience", s.patience, 1, 100000000);
  s.local_evaluations = read_count_or_auto(n, "local_evaluations", s.local_evaluations, 10, 100000000);
  s.anneal_violation_target = read_number_or_auto(n, "anneal_violation_target", s.anneal_violation_target,
                                                  [](double x) { return x > 0; }, "must be positive (normalised)");
  if (const auto v = n.find("anneal_penalty_span")) s.anneal_penalty_span = v->number();
  s.polish_rounds = read_count(n, "polish_rounds", s.polish_rounds, 1, 100000);
  s.polish_evaluation_factor = read_count(n, "polish_evaluation_factor", s.polish_evaluation_factor, 1, 100000);
  if (const auto v = n.find("polish_margin")) s.polish_margin = v->number();
  if (const auto v = n.find("polish_overlap")) s.polish_overlap = v->number();
  if (const auto v = n.find("dense_move_share")) s.dense_move_share = v->number();
  if (const auto v = n.find("similar_area")) s.similar_area = v->number();
  s.screen_moves = read_count_or_auto(n, "screen_moves", s.screen_moves, 1, 1000);
  s.repair_iterations = read_count(n, "repair_iterations", s.repair_iterations, 0, 100000000);
  s.repair_patience = read_count(n, "repair_patience", s.repair_patience, 1, 100000000);
  s.repair_relocations = read_count(n, "repair_relocations", s.repair_relocations, 0, 100000);
  s.candidates = read_count_or_auto(n, "candidates", s.candidates, 1, 64);
  s.chains = read_count_or_auto(n, "chains", s.chains, 1, 64);
  s.refine_circles = read_count(n, "refine_circles", s.refine_circles, 1, 16);
  if (const auto v = n.find("local_solver"))
    s.local_solver = local_solver_named(v->choice({"auto", kLocalSolverNames[0].second, kLocalSolverNames[1].second}));
  if (const auto v = n.find("time_limit")) {
    s.time_limit = v->quantity(dim::time);
    if (!(s.time_limit >= 0)) v->fail("must not be negative (s; 0: no limit)");
  }
  if (const auto v = n.find("max_evaluations")) {
    s.max_evaluations = v->integer();
    if (s.max_evaluations < 0) v->fail("must not be negative (0: no limit)");
  }
  s.stall_window = read_count_or_auto(n, "stall_window", s.stall_window, 0, 100000000);
  s.stall_tolerance = read_number_or_auto(n, "stall_tolerance", s.stall_tolerance,
                                          [](double x) { return x >= 0 && x < 1; }, "must lie in [0, 1)");
  s.refine_evaluations = read_count_or_auto(n, "refine_evaluations", s.refine_evaluations, 0, 100000000);
  if (const auto v = n.find("refine_cooling")) s.refine_cooling = v->number();
  s.refine_work = read_number_or_auto(n, "refine_work", s.refine_work, [](double x) { return x > 0; },
                                      "must be positive (evaluations x parts)");
  s.swap_tries = read_count_or_auto(n, "swap_tries", s.swap_tries, 0, 100000000);
  if (const auto v = n.find("swap_similar_area")) s.swap_similar_area = v->number();
  s.swap_doubles = read_number_or_auto(n, "swap_doubles", s.swap_doubles, [](double x) { return x >= 0; },
                                       "must be at least 0 (CoM-box tolerances; 0: off)");
  s.reject_early = read_number_or_auto(n, "reject_early", s.reject_early, [](double x) { return x >= 0; },
                                       "must be at least 0 (0: off)");
}

}  // namespace

std::optional<int> read_count_or_auto(const SpecNode& n, std::string_view key, std::optional<int> fallback,
                                      long long lo, long long hi) {
  const auto v = n.find(key);
  if (!v) return fallback;
  if (v->is_scalar() && v->text() == "auto") return std::nullopt;
  const std::string rule = fmt::format("must lie in [{}, {}] or be auto", lo, hi);
  long long k = 0;
  try {
    k = v->integer();
  } catch (const InputError&) {
    v->fail(rule);  // a word other than auto: say what is allowed
  }
  if (k < lo || k > hi) v->fail(rule);
  return static_cast<int>(k);
}

LayoutFile read_layout_file(const SpecNode& root, SpecForm form) {
  if (!root.is_map()) root.fail("a layout file must be a map");
  if (form == SpecForm::input)
    root.allow_keys({"description", "domains", "components", "fixed_parts", "constraints", "objective", "optimizer"});
  else
    root.allow_keys({"format", "source", "description", "domains", "components", "fixed_parts", "requirements",
                     "objective_terms", "optimizer", "objective", "feasible", "constraints", "mass_properties",
                     "runs", "statistics", "units", "interrupted", "runs_requested", "design"});
  LayoutFile file;
  LayoutSpec& spec = file.spec;
  spec.source = root.file();
  spec.description = root.string_or("description", "");

  const auto dn = root.at("domains");
  if (!dn.is_sequence() || dn.size() == 0) dn.fail("must list at least one domain");
  std::map<std::string, std::size_t> faces;
  for (const auto& item : dn.items()) {
    spec.domains.push_back(read_domain(item));
    faces.emplace(spec.domains.back().face, spec.domains.size() - 1);
  }

  const auto cn = root.at("components");
  if (!cn.is_sequence() || cn.size() == 0) cn.fail("must list at least one component");
  std::map<std::string, std::size_t> names;
  for (const auto& item : cn.items()) {
    spec.components.push_back(read_component(item, faces, spec.domains));
    names.emplace(spec.components.back().name, spec.components.size() - 1);
  }
  if (const auto fp = root.find("fixed_parts")) spec.fixed_parts = read_parts(*fp);

  const auto constraints = root.find(form == SpecForm::input ? "constraints" : "requirements");
  if (constraints) read_constraints(*constraints, spec, names);
  if (const auto o = root.find(form == SpecForm::input ? "objective" : "objective_terms"))
    spec.objective = read_objective(*o);
  else
    root.fail(form == SpecForm::input ? "missing key 'objective' (products, moments or weights)"
                                      : "missing key 'objective_terms'");
  if (const auto s = root.find("optimizer")) read_optimizer(*s, spec, file.settings);
  // The model's rules, reported at the line of the offending key (the
  // result form names two sections differently).
  check_at_source(root, [&] {
    validate(spec);
    validate(file.settings);
  }, [form](const std::string& key) {
    if (form == SpecForm::input) return key;
    if (key.rfind("constraints", 0) == 0) return "requirements" + key.substr(11);
    if (key.rfind("objective", 0) == 0) return "objective_terms" + key.substr(9);
    return key;
  });
  return file;
}

LayoutFile read_layout_file(const std::string& path, SpecForm form) { return read_layout_file(load_spec_file(path), form); }

LayoutSpec read_layout_spec(const SpecNode& root, SpecForm form) { return read_layout_file(root, form).spec; }

LayoutSpec read_layout_spec_file(const std::string& path, SpecForm form) {
  return read_layout_spec(load_spec_file(path), form);
}

}  // namespace satlayout::layout
