#include "satlayout/layout/layout_spec.hpp"

#include "satlayout/core/name_rule.hpp"

#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace satlayout::layout {
namespace {

void validate_footprint(const std::string& at, const Footprint& f, Violations& v) {
  if (const auto* c = std::get_if<Circle>(&f)) {
    v.require_positive(at + ".radius", c->radius, "m");
    if (!c->center.allFinite()) v.add(at + ".center", value_text(c->center), "must be finite");
    return;
  }
  const auto& r = std::get<Rect>(f);
  if (!(r.half_size.minCoeff() > 0) || !r.half_size.allFinite())
    v.add(at + ".size", value_text(Eigen::Vector2d(2 * r.half_size)), "both sides must be positive (m)");
  if (!r.center.allFinite()) v.add(at + ".center", value_text(r.center), "must be finite");
  v.require_finite(at + ".rotation_deg", r.angle);
}

void validate_domains(const LayoutSpec& spec, Violations& v) {
  if (spec.domains.empty()) v.add("domains", "[]", "must list at least one domain");
  std::set<std::string> faces;
  for (std::size_t d = 0; d < spec.domains.size(); ++d) {
    const Domain& dom = spec.domains[d];
    const std::string at = fmt::format("domains[{}]", d);
    if (const auto rule = broken_name_rule(dom.face)) v.add(at + ".face", "'" + dom.face + "'", *rule + " (it names the SVG file)");
    if (!faces.insert(dom.face).second) v.add(at + ".face", dom.face, "duplicate face name");
    v.require_finite(at + ".z", dom.z_B);
    validate_footprint(at + ".outline", dom.outline, v);
    for (std::size_t k = 0; k < dom.keep_outs.size(); ++k)
      validate_footprint(fmt::format("{}.keep_outs[{}]", at, k), dom.keep_outs[k], v);
  }
}

void validate_components(const LayoutSpec& spec, Violations& v) {
  if (spec.components.empty()) v.add("components", "[]", "must list at least one component");
  std::set<std::string> names;
  for (std::size_t i = 0; i < spec.components.size(); ++i) {
    const Component& c = spec.components[i];
    const std::string at = fmt::format("components[{}]", i);
    if (c.name.empty()) v.add(at + ".name", "''", "must not be empty");
    if (!names.insert(c.name).second) v.add(at + ".name", c.name, "duplicate component name");
    if (c.shape == ComponentShape::box) {
      if (!(c.size.minCoeff() > 0) || !c.size.allFinite())
        v.add(at + ".size", value_text(c.size), "every side must be positive (m)");
    } else {
      v.require_positive(at + ".radius", c.radius, "m");
      v.require_positive(at + ".height", c.height, "m");
    }
    v.require_positive(at + ".mass", c.mass, "kg");
    if (c.domain >= spec.domains.size()) v.add(at + ".face", std::to_string(c.domain), "no domain has this face name");
    if (c.position_fixed && !c.has_position) v.add(at, c.name, "a fixed component needs a position");
    if (!c.xy.allFinite()) v.add(at + ".position", value_text(c.xy), "must be finite");
    v.require_finite(at + ".rotation_deg", c.angle_rad);
  }
  for (std::size_t k = 0; k < spec.fixed_parts.size(); ++k)
    if (names.count(spec.fixed_parts[k].name))
      v.add(fmt::format("fixed_parts[{}].name", k), spec.fixed_parts[k].name,
            fmt::format("fixed part '{}' has the name of a component", spec.fixed_parts[k].name));
}

void validate_rules(const LayoutSpec& spec, Violations& v) {
  const std::size_t n = spec.components.size();
  auto pairs = [&](const char* kind, const std::vector<PairRule>& rules) {
    for (std::size_t k = 0; k < rules.size(); ++k) {
      const std::string at = fmt::format("constraints.{}[{}]", kind, k);
      const PairRule& r = rules[k];
      if (r.a >= n) v.add(at + ".a", std::to_string(r.a), "no component has this index");
      if (r.b >= n) v.add(at + ".b", std::to_string(r.b), "no component has this index");
      if (r.a == r.b && r.b < n) v.add(at + ".b", spec.components[r.b].name, "a pair needs two different components");
      v.require_positive(at + ".distance", r.distance, "m");
    }
  };
  pairs("near", spec.near);
  pairs("far", spec.far);
  for (std::size_t k = 0; k < spec.near_wall.size(); ++k) {
    const std::string at = fmt::format("constraints.near_wall[{}]", k);
    const WallRule& r = spec.near_wall[k];
    v.require_non_negative(at + ".distance", r.distance, "m");
    if (r.component >= n) {
      v.add(at + ".part", std::to_string(r.component), "no component has this index");
      continue;
    }
    const std::size_t d = spec.components[r.component].domain;
    if (d >= spec.domains.size()) continue;  // reported with the component
    const bool circle = std::holds_alternative<Circle>(spec.domains[d].outline);
    if (circle != (r.wall == Wall::outline))
      v.add(at + ".wall", std::string(enum_name(r.wall)),
            circle ? "the part's face is a circle: its only wall is 'outline'"
                   : "the part's face is a rectangle: its walls are +x, -x, +y, -y (its own axes)");
  }
}

void validate_other_rules(const LayoutSpec& spec, Violations& v) {
  if (spec.com.enabled) {
    if (!(spec.com.tolerance.minCoeff() >= 0) || !spec.com.tolerance.allFinite())
      v.add("constraints.com.tolerance", value_text(spec.com.tolerance), "tolerances must not be negative (m)");
    if (!spec.com.expected.allFinite())
      v.add("constraints.com.expected", value_text(spec.com.expected), "must be finite");
  }
  if (spec.inertia_angle.enabled &&
      !(spec.inertia_angle.max_rad > 0 && spec.inertia_angle.max_rad < std::numbers::pi / 4))
    v.add("constraints.inertia_angle.max", value_text(spec.inertia_angle.max_rad) + " rad",
          "must lie between 0 and 45 deg (exclusive)");
  if (spec.stability.include[4] && spec.stability.region == StabilityRegion::a)
    v.add("constraints.stability.include", "g11", "g11 belongs to region B (eq. 17)");
  const Objective& o = spec.objective;
  if (!(o.w_products >= 0 && o.w_moments >= 0) || !std::isfinite(o.w_products) || !std::isfinite(o.w_moments))
    v.add("objective", fmt::format("products {}, moments {}", o.w_products, o.w_moments), "weights must not be negative");
  else if (!(o.w_products + o.w_moments > 0))
    v.add("objective", fmt::format("products {}, moments {}", o.w_products, o.w_moments),
          "at least one weight must be positive");
}

}  // namespace

void validate(const OptimizerSettings& s) {
  const std::string at = "optimizer.";
  if (s.runs < 0 || s.runs > 10000)
    invalid_field(at + "runs", std::to_string(s.runs), "must lie in [1, 10000] (0: auto)");
  require_positive(at + "circle_accuracy", s.circle_accuracy, "m");
  require_non_negative(at + "tolerance", s.tolerance, "m");
  require_positive(at + "penalty_start", s.penalty_start);
  if (!(s.penalty_growth > 1) || !std::isfinite(s.penalty_growth))
    invalid_field(at + "penalty_growth", value_text(s.penalty_growth), "must be greater than 1");
  require_positive(at + "penalty_max", s.penalty_max);
  if (s.penalty_max < s.penalty_start)
    invalid_field(at + "penalty_max", value_text(s.penalty_max), "must not be below penalty_start");
  require_at_least(at + "iterations", s.iterations, 0);
  if (s.patience < 1 && s.patience != -1)
    invalid_field(at + "patience", std::to_string(s.patience), "must be at least 1 or auto (-1)");
  if (s.local_evaluations != 0 && s.local_evaluations < 10)
    invalid_field(at + "local_evaluations", std::to_string(s.local_evaluations), "must be at least 10 (0: auto)");
  if (!((s.anneal_violation_target > 0 && std::isfinite(s.anneal_violation_target)) || s.anneal_violation_target == -1))
    invalid_field(at + "anneal_violation_target", value_text(s.anneal_violation_target),
                  "must be positive and finite (normalised) or auto (-1)");
  if (!(s.anneal_penalty_span >= 1) || !std::isfinite(s.anneal_penalty_span))
    invalid_field(at + "anneal_penalty_span", value_text(s.anneal_penalty_span), "must be at least 1");
  require_at_least(at + "polish_rounds", s.polish_rounds, 1);
  require_at_least(at + "polish_evaluation_factor", s.polish_evaluation_factor, 1);
  require_non_negative(at + "polish_margin", s.polish_margin);
  if (!(s.polish_overlap > 0 && s.polish_overlap <= 1))
    invalid_field(at + "polish_overlap", value_text(s.polish_overlap), "must lie in (0, 1] (a share of tolerance)");
  if (!(s.dense_move_share >= 0 && s.dense_move_share <= 1))
    invalid_field(at + "dense_move_share", value_text(s.dense_move_share), "must lie in [0, 1] (a share of the moves)");
  if (!(s.similar_area >= 0 && s.similar_area < 1))
    invalid_field(at + "similar_area", value_text(s.similar_area), "must lie in [0, 1) (a share of the larger area)");
  if (s.screen_moves < 0 || s.screen_moves > 1000)
    invalid_field(at + "screen_moves", std::to_string(s.screen_moves), "must lie in [1, 1000] (1: off; 0: auto)");
  require_at_least(at + "repair_iterations", s.repair_iterations, 0);
  require_at_least(at + "repair_patience", s.repair_patience, 1);
  require_at_least(at + "repair_relocations", s.repair_relocations, 0);
  if (s.refine_circles < 1 || s.refine_circles > 16)
    invalid_field(at + "refine_circles", std::to_string(s.refine_circles), "must lie in [1, 16] (1: off)");
  if (s.chains < 0 || s.chains > 64)
    invalid_field(at + "chains", std::to_string(s.chains), "must lie in [1, 64] (0: auto)");
  if (s.candidates < 0 || s.candidates > 64)
    invalid_field(at + "candidates", std::to_string(s.candidates), "must lie in [1, 64] (0: auto)");
  require_non_negative(at + "time_limit", s.time_limit, "s");
  if (s.max_evaluations < 0)
    invalid_field(at + "max_evaluations", std::to_string(s.max_evaluations), "must not be negative (0: no limit)");
  if (s.stall_window < -1)
    invalid_field(at + "stall_window", std::to_string(s.stall_window), "must be at least 0 (0: off) or auto (-1)");
  if (!((s.stall_tolerance >= 0 && s.stall_tolerance < 1) || s.stall_tolerance == -1))
    invalid_field(at + "stall_tolerance", value_text(s.stall_tolerance), "must lie in [0, 1) or be auto (-1)");
  if (s.refine_evaluations < -1)
    invalid_field(at + "refine_evaluations", std::to_string(s.refine_evaluations),
                  "must be at least 0 (0: no refine stage) or auto (-1)");
  if (!(s.refine_cooling > 0 && s.refine_cooling <= 1))
    invalid_field(at + "refine_cooling", value_text(s.refine_cooling), "must lie in (0, 1]");
  if (!((s.refine_work > 0 && std::isfinite(s.refine_work)) || s.refine_work == -1))
    invalid_field(at + "refine_work", value_text(s.refine_work),
                  "must be positive and finite (evaluations x parts) or auto (-1)");
  if (s.swap_tries < -1)
    invalid_field(at + "swap_tries", std::to_string(s.swap_tries), "must be at least 0 (0: no swap descent) or auto (-1)");
  if (!((s.reject_early >= 0 && std::isfinite(s.reject_early)) || s.reject_early == -1))
    invalid_field(at + "reject_early", value_text(s.reject_early), "must be finite and at least 0 (0: off) or auto (-1)");
  if (!((s.swap_doubles >= 0 && std::isfinite(s.swap_doubles)) || s.swap_doubles == -1))
    invalid_field(at + "swap_doubles", value_text(s.swap_doubles),
                  "must be finite and at least 0 (CoM-box tolerances; 0: off) or auto (-1)");
  if (!(s.swap_similar_area >= 0 && s.swap_similar_area < 1))
    invalid_field(at + "swap_similar_area", value_text(s.swap_similar_area),
                  "must lie in [0, 1) (a share of the larger area)");
}

OptimizerSettings resolve_auto(OptimizerSettings s, std::size_t movable_parts, const Objective& objective) {
  const bool moments_only = objective.w_products == 0;
  // A products objective takes the settings of many parts at every size
  // (docs/layout.md, "The decks below 20 parts").
  const bool many = movable_parts >= kManyParts || !moments_only;
  const int long_solve = 400;  // L-BFGS evaluations of a step below kManyParts and in the refine stage
  if (s.local_evaluations == 0) s.local_evaluations = many ? 100 : long_solve;
  if (s.screen_moves == 0) s.screen_moves = many ? 8 : 1;
  const bool small_products = !moments_only && movable_parts < kManyParts;
  // A products objective from kRefineFullParts to below kLongDescentParts:
  // its runs are short, so two chains, a longer window and more refine work.
  const bool mid_products = !moments_only && movable_parts >= kRefineFullParts && movable_parts < kLongDescentParts;
  if (s.stall_window < 0) {
    // A products objective below kManyParts: its steps are cheap and its
    // chains stall in a draw, so the window is bounded by work instead.
    const std::size_t work_window = small_products ? kSmallProductsStallWork / std::max<std::size_t>(1, movable_parts)
                                    : mid_products ? kMidProductsStallWindow
                                                   : 0;
    s.stall_window = static_cast<int>(std::max({std::size_t{100}, movable_parts, work_window}));
  }
  if (s.patience < 0) {
    // A chain out of patience stops before its stall window could: below
    // kManyParts a products objective keeps the window's length.
    s.patience = small_products ? std::max(kPatience, s.stall_window + kSmallProductsPatienceMargin) : kPatience;
  }
  if (s.local_solver == LocalSolver::automatic) s.local_solver = many ? LocalSolver::lbfgspp : LocalSolver::nlopt;
  if (s.refine_evaluations < 0) s.refine_evaluations = many ? long_solve : 0;
  if (s.refine_work < 0) {
    const double parts = static_cast<double>(std::max<std::size_t>(1, movable_parts));
    // Below kManyParts the stage does not run; its value stays kRefineWork / parts.
    const double more = !many         ? 1.0
                        : mid_products ? kMidProductsRefineFactor
                                       : std::max(1.0, static_cast<double>(kRefineFullParts) / parts);
    s.refine_work = kRefineWork / parts * more;
  }
  if (s.anneal_violation_target < 0)
    s.anneal_violation_target = many && moments_only ? kLooseViolationTarget : kViolationTarget;
  const bool long_descent = movable_parts >= kLongDescentParts;
  const bool loose = s.anneal_violation_target >= kLooseViolationTarget;
  const double per_part = loose ? kLooseStallTolerancePerPart : kStallTolerancePerPart;
  if (s.stall_tolerance < 0)
    s.stall_tolerance = long_descent ? per_part * static_cast<double>(movable_parts) : kStallTolerance;
  if (s.swap_tries < 0)
    s.swap_tries = long_descent ? static_cast<int>(loose ? kLooseDescentWork / movable_parts
                                                         : kLongDescentTries * movable_parts)
                   : many       ? static_cast<int>(kSwapWork / movable_parts)
                                : 0;
  if (s.reject_early < 0) s.reject_early = movable_parts >= kRejectEarlyParts ? kRejectEarly : 0;
  const bool short_runs = many && movable_parts < kRefineFullParts;
  if (s.swap_doubles < 0) s.swap_doubles = short_runs && !moments_only ? kSwapDoubles : 0;
  if (s.runs == 0) s.runs = short_runs && moments_only ? kSmallProblemRuns : 1;
  if (s.candidates == 0) s.candidates = short_runs && s.runs > 1 ? 1 : 2;
  if (s.chains == 0)  // (!many: the moments alone below kManyParts)
    s.chains = s.runs != 1                                    ? 1
               : (short_runs && !moments_only) || mid_products ? kProductsChains
               : !many                                        ? kSmallMomentsChains
                                                              : 1;
  return s;
}

void validate(const LayoutSpec& spec) {
  Violations v;
  validate_domains(spec, v);
  validate_components(spec, v);
  validate_rules(spec, v);
  validate_other_rules(spec, v);
  v.absorb([&] { validate(spec.settings); });
  v.throw_if_any();
}

Pose spec_pose(const LayoutSpec& spec) {
  Pose q(3 * spec.components.size(), 0.0);
  for (std::size_t i = 0; i < spec.components.size(); ++i) {
    const auto& c = spec.components[i];
    q[3 * i] = c.xy.x();
    q[3 * i + 1] = c.xy.y();
    q[3 * i + 2] = c.angle_rad;
  }
  return q;
}

double component_z(const LayoutSpec& spec, std::size_t i) {
  const auto& c = spec.components[i];
  const auto& d = spec.domains[c.domain];
  return d.z_B + d.normal_sign * 0.5 * c.part_height();
}

Part component_part(const LayoutSpec& spec, std::size_t i, double x, double y, double angle) {
  const auto& c = spec.components[i];
  Part p;
  p.name = c.name;
  p.mass = c.mass;
  if (c.shape == ComponentShape::box)
    p.shape = SolidBox{c.size};
  else
    p.shape = SolidCylinder{c.radius, c.height};
  p.position_B = Eigen::Vector3d(x, y, component_z(spec, i));
  p.dcm_BP = rotation_about_z(angle);
  return p;
}

Footprint component_footprint(const Component& c, double x, double y, double angle) {
  if (c.shape == ComponentShape::cylinder) return Circle{Eigen::Vector2d(x, y), c.radius};
  return Rect{Eigen::Vector2d(x, y), 0.5 * c.size.head<2>(), angle};
}

std::vector<Part> all_parts(const LayoutSpec& spec, const Pose& pose) {
  std::vector<Part> parts;
  parts.reserve(spec.components.size() + spec.fixed_parts.size());
  for (std::size_t i = 0; i < spec.components.size(); ++i)
    parts.push_back(component_part(spec, i, pose[3 * i], pose[3 * i + 1], pose[3 * i + 2]));
  parts.insert(parts.end(), spec.fixed_parts.begin(), spec.fixed_parts.end());
  return parts;
}

}  // namespace satlayout::layout
