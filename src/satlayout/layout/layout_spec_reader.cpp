#include "satlayout/layout/layout_spec_reader.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/core/validation.hpp"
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

const MapDef& footprint_fields() {
  static const MapDef def{
      "footprint",
      "a circle or a rectangle in the face plane (body X, Y)",
      {req("shape", fields::choice({"circle", "rectangle"}), "circle or rectangle"),
       opt("radius", fields::quantity(dim::length).positive(), "circle radius [m]"),
       opt("size", fields::vec2(dim::length).above(0, "both sides must be positive (m)"),
           "rectangle sides [x, y] before rotation [m]"),
       opt("center", fields::vec2(dim::length), "centre [x, y] [m]; default [0, 0]"),
       opt("rotation_deg", fields::angle_deg(), "rectangle rotation about Z [deg unless a unit is given]; default 0"),
       note_field()},
      "shape",
      {{"circle", {"shape", "radius", "center", "note"}, {"radius"}},
       {"rectangle", {"shape", "size", "center", "rotation_deg", "note"}, {"size"}}}};
  return def;
}

const MapDef& domain_fields() {
  static const MapDef def{
      "domain",
      "one face (floor side) where components stand",
      {req("face", fields::name(), "name of the face (it names the SVG file)"),
       req("z", fields::quantity(dim::length), "height of the face plane along body Z [m]"),
       req("side", fields::choice({"above", "below"}), "which side of the plane the parts stand on"),
       req("outline", fields::map(footprint_fields()), "the usable area"),
       opt("keep_outs", fields::list(fields::map(footprint_fields())), "areas no part may overlap"),
       note_field()}};
  return def;
}

const MapDef& component_fields() {
  static const MapDef def{
      "component",
      "one box or cylinder to place on a face",
      {req("name", fields::name(), "unique name of the component"),
       req("shape", fields::choice_of<ComponentShape>(), "box or cylinder"),
       opt("size", fields::vec3(dim::length).above(0, "every side must be positive (m)"), "box [a, b, h] [m]"),
       opt("radius", fields::quantity(dim::length).positive(), "cylinder radius [m]"),
       opt("height", fields::quantity(dim::length).positive(), "cylinder height [m]"),
       req("mass", fields::quantity(dim::mass).positive(), "mass [kg]"),
       req("face", fields::name(), "the domain's face it stands on"),
       opt("position", fields::one_of({fields::vec2(dim::length), fields::vec3(dim::length)}),
           "start (or fixed) CoM [x, y] in the face plane [m], or [x, y, z] with z where the face puts it"),
       opt("fixed", fields::boolean(), "keeps position and rotation; default false"),
       opt("rotation", fields::choice_of<RotationMode>(),
           "fixed, free (any angle) or steps90 (multiples of 90 deg); default fixed; a cylinder is fixed"),
       opt("rotation_deg", fields::angle_deg(), "rotation about Z [deg unless a unit is given]; default 0"),
       note_field()},
      "shape",
      {{"box", {"name", "shape", "size", "mass", "face", "position", "fixed", "rotation", "rotation_deg", "note"},
        {"size"}},
       {"cylinder",
        {"name", "shape", "radius", "height", "mass", "face", "position", "fixed", "rotation", "rotation_deg", "note"},
        {"radius", "height"}}}};
  return def;
}

const MapDef& wall_rule_fields() {
  static const MapDef def{
      "wall_rule",
      "a component's centre within a distance of a wall of its face",
      {req("part", fields::name(), "the component"),
       req("wall", fields::choice_of<Wall>(), "+x, -x, +y, -y (a rectangle's own axes) or outline (a circle)"),
       req("distance", fields::quantity(dim::length).non_negative(), "largest distance centre-wall [m]"),
       note_field()}};
  return def;
}

const MapDef& com_box_fields() {
  static const MapDef def{
      "com_box",
      "the CoM within a box around an expected point",
      {opt("expected", fields::vec2(dim::length), "expected CoM [x, y] [m]; default [0, 0]"),
       req("tolerance", fields::vec2(dim::length).at_least(0, "tolerances must not be negative (m)"),
           "tolerance [dx, dy] [m]"),
       note_field()}};
  return def;
}

const MapDef& inertia_angle_fields() {
  static const MapDef def{
      "inertia_angle",
      "the principal axes within an angle of the body axes",
      {req("max",
           fields::quantity(dim::angle).with_bounds(
               {0.0, std::numbers::pi / 4, true, true, "must lie between 0 and 45 deg (exclusive)"}),
           "largest angle [rad; \"5 deg\"], between 0 and 45 deg"),
       note_field()}};
  return def;
}

const MapDef& stability_fields() {
  static const MapDef def{
      "stability",
      "passive-stability inequalities g7-g11 (study L eq. 15-17)",
      {req("region", fields::choice_of<StabilityRegion>(), "none, A or B"),
       opt("include", fields::list(fields::choice({"g7", "g8", "g9", "g10", "g11"})),
           "the inequalities to hold; default g7-g10 (A), g7-g11 (B)"),
       note_field()}};
  return def;
}

const MapDef& constraints_fields() {
  static const MapDef def{
      "constraints",
      "the layout's constraints",
      {opt("com", fields::map(com_box_fields()), "CoM box"),
       opt("near", fields::list(fields::map(pair_rule_fields())), "pairs whose centres are at most distance apart"),
       opt("far", fields::list(fields::map(pair_rule_fields())), "pairs whose centres are at least distance apart"),
       opt("near_wall", fields::list(fields::map(wall_rule_fields())), "components near a wall"),
       opt("inertia_angle", fields::map(inertia_angle_fields()), "largest inertia angle"),
       opt("stability", fields::map(stability_fields()), "passive stability"),
       note_field()}};
  return def;
}

const MapDef& objective_weights_fields() {
  static const MapDef def{
      "objective_weights",
      "weights of the objective f = products (|Ixy| + |Iyz| + |Izx|) + moments (Ix + Iy + Iz)",
      {opt("products", fields::number().at_least(0, "weights must not be negative"), "weight of the products; default 0"),
       opt("moments", fields::number().at_least(0, "weights must not be negative"), "weight of the moments; default 0")}};
  return def;
}

FieldType objective_type() {
  return fields::one_of({fields::choice({"products", "moments"}), fields::map(objective_weights_fields())});
}

FieldType number_or_auto(FieldType number) { return fields::one_of({std::move(number), fields::choice({"auto"})}); }

// The words of optimizer.local_solver: auto or a solver's name.
const std::vector<std::string_view>& local_solver_words() {
  static const std::vector<std::string_view> words = [] {
    std::vector<std::string_view> w{"auto"};
    for (const auto& name : enum_choices<LocalSolver>()) w.push_back(name);
    return w;
  }();
  return words;
}

const MapDef& optimizer_fields() {
  using fields::integer;
  using fields::integer_or_auto;
  using fields::number;
  static const MapDef def{
      "layout_optimizer",
      "the layout optimiser's settings (docs/layout.md); `auto`: chosen by the problem's size",
      {opt("seed", integer().at_least(0, "must not be negative"), "first run's seed; default 1"),
       opt("runs", integer_or_auto(1, 10000, "must lie in [1, 10000] or be auto"), "independent runs; default auto"),
       opt("circle_accuracy", fields::quantity(dim::length).positive(), "largest bulge of the circles beyond a box [m]"),
       opt("tolerance", fields::quantity(dim::length).non_negative(), "overlap and distance tolerance [m]"),
       opt("penalty_start", number().above(0, "must be greater than 0"), "first penalty weight"),
       opt("penalty_growth", number().above(1, "must be greater than 1"), "penalty weight factor per round"),
       opt("penalty_max", number().above(0, "must be greater than 0"), "largest penalty weight"),
       opt("iterations", integer().in(0, 100000000, "must lie in [0, 100000000]"), "annealing iterations"),
       opt("patience", integer_or_auto(1, 100000000, "must lie in [1, 100000000] or be auto"), "iterations without gain"),
       opt("local_evaluations", integer_or_auto(10, 100000000, "must lie in [10, 100000000] or be auto"),
           "evaluations of a local solve"),
       opt("anneal_violation_target", number_or_auto(number().above(0, "must be positive (normalised) or auto")),
           "violation the annealing aims at (normalised)"),
       opt("anneal_penalty_span", number(), "penalty span of the annealing (>= 1)"),
       opt("polish_rounds", integer().in(1, 100000, "must lie in [1, 100000]"), "polish rounds"),
       opt("polish_evaluation_factor", integer().in(1, 100000, "must lie in [1, 100000]"), "polish evaluation factor"),
       opt("polish_margin", number(), "polish margin (>= 0)"),
       opt("polish_overlap", number(), "polish overlap, a share of tolerance in (0, 1]"),
       opt("dense_move_share", number(), "share of dense moves in [0, 1]"),
       opt("similar_area", number(), "areas alike within this share in [0, 1)"),
       opt("screen_moves", integer_or_auto(1, 1000, "must lie in [1, 1000] or be auto"), "moves screened per step"),
       opt("repair_iterations", integer().in(0, 100000000, "must lie in [0, 100000000]"), "repair iterations"),
       opt("repair_patience", integer().in(1, 100000000, "must lie in [1, 100000000]"), "repair patience"),
       opt("repair_relocations", integer().in(0, 100000, "must lie in [0, 100000]"), "repair relocations"),
       opt("refine_circles", integer().in(1, 16, "must lie in [1, 16]"), "circles per box in the refine stage"),
       opt("candidates", integer_or_auto(1, 64, "must lie in [1, 64] or be auto"), "candidates per step"),
       opt("chains", integer_or_auto(1, 64, "must lie in [1, 64] or be auto"), "annealing chains"),
       opt("local_solver", fields::choice(local_solver_words()), "the L-BFGS of the local solves"),
       opt("time_limit", fields::quantity(dim::time).at_least(0, "must not be negative (s; 0: no limit)"),
           "wall-time limit [s]; 0: none"),
       opt("max_evaluations", integer().at_least(0, "must not be negative (0: no limit)"), "evaluation limit; 0: none"),
       opt("stall_window", integer_or_auto(0, 100000000, "must lie in [0, 100000000] or be auto"),
           "steps of the stall stop; 0: off"),
       opt("stall_tolerance", number_or_auto(number().in_open_right(0, 1, "must lie in [0, 1) or auto")),
           "relative gain below which a window stalls"),
       opt("refine_evaluations", integer_or_auto(0, 100000000, "must lie in [0, 100000000] or be auto"),
           "evaluations of the refine stage; 0: none"),
       opt("refine_cooling", number(), "refine cooling in (0, 1]"),
       opt("refine_work", number_or_auto(number().above(0, "must be positive (evaluations x parts) or auto")),
           "refine work (evaluations x parts)"),
       opt("swap_tries", integer_or_auto(0, 100000000, "must lie in [0, 100000000] or be auto"),
           "swap descent tries; 0: none"),
       opt("swap_similar_area", number(), "swap areas alike within this share in [0, 1)"),
       opt("swap_doubles", number_or_auto(number().at_least(0, "must be at least 0 (CoM-box tolerances; 0: off) or auto")),
           "double swaps (CoM-box tolerances); 0: off"),
       opt("reject_early", number_or_auto(number().at_least(0, "must be at least 0 (0: off) or auto")),
           "early rejection; 0: off"),
       note_field()}};
  return def;
}

// The fields a layout input and a layout result have alike.
std::vector<Field> common_layout_fields() {
  return {opt("description", fields::text(), "free text"),
          req("domains", fields::list(fields::map(domain_fields())).items(1, std::nullopt, "must list at least one domain"),
              "the faces"),
          req("components",
              fields::list(fields::map(component_fields())).items(1, std::nullopt, "must list at least one component"),
              "the components to place, names unique"),
          opt("fixed_parts", parts_list_type(), "parts that do not move (structure, tanks), as in a parts file"),
          opt("optimizer", fields::map(optimizer_fields()), "optimiser settings")};
}

}  // namespace

const MapDef& pair_rule_fields() {
  static const MapDef def{"pair_rule",
                          "a centre-distance rule between two components",
                          {req("a", fields::name(), "a component"), req("b", fields::name(), "another component"),
                           req("distance", fields::quantity(dim::length).positive(), "centre distance [m]"),
                           note_field()}};
  return def;
}

const MapDef& layout_file_fields() {
  static const MapDef def{"layout_file", "a layout input (satlayout layout optimize)", [] {
                            auto f = common_layout_fields();
                            f.push_back(opt("constraints", fields::map(constraints_fields()), "the constraints"));
                            f.push_back(req("objective", objective_type(),
                                            "products, moments or weights {products, moments}"));
                            return f;
                          }()};
  return def;
}

const MapDef& layout_result_fields() {
  static const MapDef def{
      "layout_result", "a layout result (result.json of satlayout layout optimize, read by layout check)", [] {
        auto f = common_layout_fields();
        f.push_back(req("format", fields::any(), "satlayout-layout-result-1"));
        f.push_back(opt("source", fields::any(), "the input file"));
        f.push_back(opt("requirements", fields::map(constraints_fields()), "the constraints as given"));
        f.push_back(req("objective_terms", objective_type(), "the objective's weights"));
        for (const char* key : {"objective", "feasible", "constraints", "mass_properties", "runs", "statistics", "units",
                                "interrupted", "runs_requested", "design"})
          f.push_back(opt(key, fields::any(), "written by the optimiser; recomputed, not read"));
        return f;
      }()};
  return def;
}

namespace {

// A helper given the bounds of a declared field checks they are the declared ones.
void check_declared_range(const SpecNode& v, double lo, double hi) {
  const FieldType* t = v.type();
  if (!t) return;
  const FieldType* n = t->kind == FieldKind::one_of ? &t->parts.front() : t;
  if (!(n->bounds.min == lo && n->bounds.max == hi))
    throw std::logic_error(fmt::format("field definitions: {} is read in [{}, {}] but declared otherwise", v.key_path(),
                                       lo, hi));
}

Footprint read_footprint(const SpecNode& n) {
  if (!n.is_map()) n.fail("must be a map {shape: circle|rectangle, ...}");
  const std::string shape = n.allow_variant_keys(footprint_fields());
  if (shape == "circle") {
    Circle c;
    c.radius = n.positive("radius", dim::length);
    if (const auto cn = n.find("center")) c.center = cn->vec2(dim::length);
    return c;
  }
  Rect r;
  r.half_size = 0.5 * n.at("size").vec2(dim::length);  // both sides positive: the declared bound
  if (const auto cn = n.find("center")) r.center = cn->vec2(dim::length);
  if (const auto an = n.find("rotation_deg")) r.angle = an->angle_deg();
  return r;
}

Domain read_domain(const SpecNode& n) {
  if (!n.is_map()) n.fail("each domain must be a map");
  n.allow_keys(domain_fields());
  Domain d;
  d.face = n.at("face").name();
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
  c.shape = parse_enum<ComponentShape>(n.allow_variant_keys(component_fields()));
  if (c.shape == ComponentShape::box) {
    c.size = n.at("size").vec3(dim::length);  // every side positive: the declared bound
  } else {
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
      c.xy = pn->vec2(dim::length);
    }
  }
  c.rotation = RotationMode::fixed;
  if (const auto rn = n.find("rotation")) c.rotation = rn->choice_of<RotationMode>();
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
    item.allow_keys(pair_rule_fields());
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
    item.allow_keys(wall_rule_fields());
    WallRule r;
    r.component = component_index(item.at("part"), names);
    r.wall = item.at("wall").choice_of<Wall>();
    r.distance = item.non_negative("distance", dim::length);
    out.push_back(r);
  }
  return out;
}

void read_constraints(const SpecNode& n, LayoutSpec& spec, const std::map<std::string, std::size_t>& names) {
  if (!n.is_map()) n.fail("must be a map");
  n.allow_keys(constraints_fields());
  if (const auto c = n.find("com")) {
    c->allow_keys(com_box_fields());
    spec.com.enabled = true;
    if (const auto e = c->find("expected")) spec.com.expected = e->vec2(dim::length);
    spec.com.tolerance = c->at("tolerance").vec2(dim::length);  // not negative: the declared bound
  }
  if (const auto p = n.find("near")) spec.near = read_pairs(*p, names);
  if (const auto p = n.find("far")) spec.far = read_pairs(*p, names);
  if (const auto p = n.find("near_wall")) spec.near_wall = read_walls(*p, names);
  if (const auto a = n.find("inertia_angle")) {
    a->allow_keys(inertia_angle_fields());
    spec.inertia_angle.enabled = true;
    const auto mn = a->at("max");
    spec.inertia_angle.max_rad = mn.quantity(dim::angle);
  }
  if (const auto s = n.find("stability")) {
    s->allow_keys(stability_fields());
    spec.stability.region = s->at("region").choice_of<StabilityRegion>();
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
  n.allow_keys(objective_weights_fields());
  o.w_products = n.has("products") ? n.at("products").number() : 0;
  o.w_moments = n.has("moments") ? n.at("moments").number() : 0;
  if (!(o.w_products >= 0 && o.w_moments >= 0)) n.fail("weights must not be negative");
  if (!(o.w_products + o.w_moments > 0)) n.fail("at least one weight must be positive");
  return o;
}

int read_count(const SpecNode& n, std::string_view key, int fallback, long long lo, long long hi) {
  const auto v = n.find(key);
  if (!v) return fallback;
  check_declared_range(*v, static_cast<double>(lo), static_cast<double>(hi));
  const long long k = v->integer();
  if (k < lo || k > hi) v->fail(fmt::format("must lie in [{}, {}]", lo, hi));
  return static_cast<int>(k);
}

double read_positive_number(const SpecNode& n, std::string_view key, double fallback, double lo) {
  const auto v = n.find(key);
  if (!v) return fallback;
  if (v->type() && !(v->type()->bounds.min == lo && v->type()->bounds.min_exclusive))
    throw std::logic_error(fmt::format("field definitions: {} is read above {} but declared otherwise", v->key_path(), lo));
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
  n.allow_keys(optimizer_fields());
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
  if (const auto v = n.find("local_solver")) s.local_solver = find_enum<LocalSolver>(v->choice(local_solver_words()));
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
  check_declared_range(*v, static_cast<double>(lo), static_cast<double>(hi));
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

LayoutFile read_layout_file(const SpecNode& file_root, SpecForm form) {
  const MapDef& def = form == SpecForm::input ? layout_file_fields() : layout_result_fields();
  const SpecNode root = file_root.typed(def);
  if (!root.is_map()) root.fail("a layout file must be a map");
  root.allow_keys(def);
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
    Violations v;
    v.absorb([&] { validate(spec); });
    v.absorb([&] { validate(file.settings); });
    v.throw_if_any();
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
