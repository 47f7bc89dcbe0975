#include "satlayout/thruster_design/design_evaluation.hpp"

#include "satlayout/thruster_design/design_encoding.hpp"
#include "satlayout/thruster_design/plume_geometry.hpp"
#include "satlayout/thrusters/capability.hpp"
#include "satlayout/thrusters/thruster_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace satlayout::thruster_design {
namespace {

constexpr double kGeometryTolerance = 1e-9;  // [m, rad] round-off allowed on face, margin and cone checks

// Collects constraints: always the violation sum, the list only when detailed.
class ConstraintSink {
 public:
  ConstraintSink(bool detailed, DesignEvaluation& out) : detailed_(detailed), out_(out) {}
  void add(std::string_view name, int com, std::string_view relation, double value, double limit, std::string_view unit,
           bool satisfied, double violation, double commanded_value = std::numeric_limits<double>::quiet_NaN()) {
    if (!satisfied) {
      out_.violation += violation;
      out_.feasible = false;
    }
    if (!detailed_) return;
    const double margin = relation == "<=" ? limit - value : value - limit;
    out_.constraints.push_back(ConstraintCheck{std::string(name), com, std::string(relation), value, limit, margin,
                                               commanded_value, std::string(unit), satisfied,
                                               satisfied ? 0.0 : violation});
  }
  bool detailed() const { return detailed_; }

 private:
  bool detailed_;
  DesignEvaluation& out_;
};

std::vector<Face> allowed_faces_of(const DesignSpec& spec, std::size_t thruster) {
  if (spec.symmetry == Symmetry::none) return spec.faces.at(thruster);
  std::vector<Face> faces = spec.faces.at(thruster / 2);
  if (thruster % 2 == 1) {
    const int axis = static_cast<int>(spec.symmetry) - 1;
    for (Face& f : faces)
      if (face_axis(f) == axis) f = static_cast<Face>(static_cast<int>(f) ^ 1);
  }
  return faces;
}

void check_geometry(const DesignSpec& spec, const thrusters::ThrusterConfig& config, ConstraintSink& sink) {
  for (std::size_t i = 0; i < config.thrusters.size(); ++i) {
    const auto& t = config.thrusters[i];
    const auto allowed = allowed_faces_of(spec, i);
    const Face f = allowed[mounting_face_index(spec, allowed, t)];
    const int a = face_axis(f);
    const double plane = spec.base.body_center_B[a] + face_sign(f) * 0.5 * spec.base.body_size[a];
    const double off_plane = std::abs(t.position_B[a] - plane);
    sink.add(fmt::format("{} on an allowed face ({})", t.name, enum_name(f)), -1, "<=", off_plane, kGeometryTolerance,
             "m", off_plane <= kGeometryTolerance, 1 + off_plane);
    double outside = -INFINITY;  // beyond the edge margin, largest over the two in-plane axes
    for (int k = 0; k < 3; ++k) {
      if (k == a) continue;
      const double half = 0.5 * spec.base.body_size[k] - spec.edge_margin;
      outside = std::max(outside, std::abs(t.position_B[k] - spec.base.body_center_B[k]) - half);
    }
    sink.add(fmt::format("{} within the edge margin", t.name), -1, "<=", outside, kGeometryTolerance, "m",
             outside <= kGeometryTolerance, 1 + outside);
    const Eigen::Vector3d exhaust = -t.direction_B.normalized();
    const double angle = std::acos(std::clamp(exhaust.dot(face_normal(f)), -1.0, 1.0));
    sink.add(fmt::format("{} exhaust angle to the face normal", t.name), -1, "<=", angle, spec.max_exhaust_angle,
             "rad", angle <= spec.max_exhaust_angle + kGeometryTolerance, 1 + angle - spec.max_exhaust_angle);
  }
}

void check_plumes(const thrusters::ThrusterConfig& config, ConstraintSink& sink) {
  const double psi = config.plume_half_angle;
  for (const auto& t : config.thrusters) {
    const Eigen::Vector3d exhaust = -t.direction_B.normalized();
    for (const auto& app : config.appendages) {
      const double angle = smallest_angle_to_rectangle(t.position_B, exhaust, app);
      const bool clear = angle > psi;
      // Penetration in units of the cone, plus a floor so that touching counts.
      const double violation = 1e-3 + (psi - angle) / std::max(psi, 0.01);
      sink.add(sink.detailed() ? fmt::format("plume {} misses {}", t.name, app.name) : std::string(), -1, ">", angle,
               psi, "rad", clear, violation);
    }
  }
}

double aggregate(const std::vector<ComTerms>& terms, ComAggregate how, double ComTerms::*field) {
  double worst = -INFINITY, sum = 0;
  for (const auto& t : terms) {
    worst = std::max(worst, t.*field);
    sum += t.*field;
  }
  return how == ComAggregate::worst ? worst : sum / static_cast<double>(terms.size());
}

// Every demand allocated by the spec's method and fired under its policy, as
// a separate manoeuvre (thrusters::allocate_and_fire, what `thrusters
// allocate` and the closed-loop simulation run): the fired terms are the
// figures of merit, the commanded ones are kept beside them. The allocator starts cold for every demand (no
// warm start), so that each answer is the one a single `thrusters allocate`
// call gives.
void fire_demands(const DesignSpec& spec, const thrusters::ThrusterConfig& config, const Eigen::Matrix3Xd& A,
                  const Eigen::VectorXd& f_max, bool detailed, ComTerms& terms) {
  thrusters::AllocatorOptions cold;
  cold.warm_start = false;
  const auto allocator = thrusters::make_allocator(spec.allocation, A, f_max, cold);
  thrusters::Firing firing(config, terms.com_B, spec.min_on_time);
  thrusters::FiredDemand d;
  const auto n = static_cast<Eigen::Index>(config.thrusters.size());
  if (detailed) {
    terms.on_time.assign(static_cast<std::size_t>(n), 0.0);
    terms.thruster_commanded_on_time.assign(static_cast<std::size_t>(n), 0.0);
  }
  terms.demand_error.reserve(spec.demands.size());
  terms.demand_commanded_error.reserve(spec.demands.size());
  for (const auto& demand : spec.demands) {
    firing.reset();  // demands are separate manoeuvres: nothing carried in
    thrusters::allocate_and_fire(*allocator, firing, demand, d);
    const double commanded_on_time = d.fired.commanded_on_time.sum();
    terms.error += d.fired_error;
    terms.error_max = std::max(terms.error_max, d.fired_error);
    terms.total_on_time += d.fired.total_on_time;
    terms.fuel += d.fired.fuel;
    terms.demand_error.push_back(d.fired_error);
    terms.commanded_error += d.commanded.error;
    terms.commanded_on_time += commanded_on_time;
    terms.demand_commanded_error.push_back(d.commanded.error);
    if (!detailed) continue;
    terms.demand_on_time.push_back(d.fired.total_on_time);
    terms.demand_commanded_on_time.push_back(commanded_on_time);
    for (Eigen::Index i = 0; i < n; ++i) {
      terms.on_time[static_cast<std::size_t>(i)] += d.fired.on_time[i];
      terms.thruster_commanded_on_time[static_cast<std::size_t>(i)] += d.fired.commanded_on_time[i];
    }
  }
}

// e_min (eq. 16, the function `thrusters analyze` uses), positive spanning
// and the single failures that break it, each only when asked for.
void capability_terms(const thrusters::ThrusterConfig& config, const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max,
                      bool need_spanning, bool need_failures, ComTerms& terms) {
  const auto n = static_cast<Eigen::Index>(config.thrusters.size());
  for (Eigen::Index i = 0; i < n; ++i)
    terms.e_min = std::max(terms.e_min, thrusters::minimum_attitude_error(config.thrusters[static_cast<std::size_t>(i)],
                                                                         A.col(i).norm(), config.control_period,
                                                                         config.gain));
  if (need_spanning) terms.positive_spanning = thrusters::positively_spans(A, f_max);
  if (!need_failures) return;
  Eigen::VectorXd failed = f_max;
  for (Eigen::Index i = 0; i < n; ++i) {
    failed[i] = 0;
    if (!thrusters::positively_spans(A, failed)) ++terms.failures_breaking_spanning;
    failed[i] = f_max[i];
  }
}

// Every objective's constraint at one CoM: each demand attained, judged on its fired error.
void check_demands(const DesignSpec& spec, const ComTerms& terms, int com, ConstraintSink& sink) {
  const double tol = spec.constraints.demand_tolerance;
  for (std::size_t k = 0; k < spec.demands.size(); ++k) {
    const double err = terms.demand_error[k];
    sink.add(sink.detailed() ? fmt::format("demand {} attained (fired error)", k + 1) : std::string(), com, "<=", err,
             tol, "N*m", err <= tol, (err - tol) / spec.demands[k].norm(), terms.demand_commanded_error[k]);
  }
}

// The further `fuel`/`pareto` constraints at one CoM.
void check_com_constraints(const DesignSpec& spec, const ComTerms& terms, int com, ConstraintSink& sink) {
  if (std::isfinite(spec.constraints.pointing_budget)) {
    const double b = spec.constraints.pointing_budget;
    sink.add("e_min within the pointing budget", com, "<=", terms.e_min, b, "rad", terms.e_min <= b,
             (terms.e_min - b) / b);
  }
  if (spec.constraints.positive_spanning)
    sink.add("positive spanning", com, ">=", terms.positive_spanning ? 1 : 0, 1, "", terms.positive_spanning, 1);
  if (spec.constraints.single_failure_tolerant)
    sink.add("single failures breaking positive spanning", com, "<=", terms.failures_breaking_spanning, 0, "",
             terms.failures_breaking_spanning == 0, terms.failures_breaking_spanning);
}

void aggregate_over_coms(const DesignSpec& spec, DesignEvaluation& out) {
  const auto how = spec.com_aggregate;
  out.error = aggregate(out.per_com, how, &ComTerms::error);
  out.e_min = aggregate(out.per_com, how, &ComTerms::e_min);
  out.total_on_time = aggregate(out.per_com, how, &ComTerms::total_on_time);
  out.fuel = aggregate(out.per_com, how, &ComTerms::fuel);
  out.study_fitness = aggregate(out.per_com, how, &ComTerms::study_fitness);
  out.commanded_error = aggregate(out.per_com, how, &ComTerms::commanded_error);
  out.commanded_on_time = aggregate(out.per_com, how, &ComTerms::commanded_on_time);
}

void set_objectives(const DesignSpec& spec, DesignEvaluation& out) {
  const double penalty = out.feasible ? 0.0 : infeasible_offset(spec) + out.violation;
  switch (spec.objective) {
    case Objective::study: out.objectives = {out.study_fitness + penalty}; break;
    case Objective::fuel: out.objectives = {out.total_on_time + penalty}; break;
    case Objective::pareto: out.objectives = {out.total_on_time + penalty, out.e_min + penalty}; break;
  }
}

int most_violated(const std::vector<ConstraintCheck>& constraints) {
  int index = -1;
  double worst = 0;
  for (std::size_t k = 0; k < constraints.size(); ++k)
    if (!constraints[k].satisfied && constraints[k].violation > worst) {
      worst = constraints[k].violation;
      index = static_cast<int>(k);
    }
  return index;
}

}  // namespace

double infeasible_offset(const DesignSpec& spec) {
  const double n = spec.count;
  const double on_time_bound = static_cast<double>(spec.demands.size()) * n * spec.base.control_period;
  if (spec.objective != Objective::study) return 1 + on_time_bound;
  // Study T's fitness is bounded by its terms' bounds: error <= |M| + the largest torque of all thrusters.
  const double largest_torque = n * spec.thruster_template.max_thrust * spec.base.body_size.norm();
  double error_bound = 0;
  for (const auto& m : spec.demands) error_bound += m.norm() + largest_torque;
  return 1 + std::abs(spec.weights.k1) * error_bound + std::abs(spec.weights.k2) + std::abs(spec.weights.k3) * on_time_bound;
}

thrusters::ThrusterConfig in_design_context(const DesignSpec& spec, thrusters::ThrusterConfig c) {
  c.com_B = spec.base.com_B;
  c.control_period = spec.base.control_period;
  c.gain = spec.base.gain;
  c.appendages = spec.base.appendages;
  c.plume_half_angle = spec.base.plume_half_angle;
  return c;
}

DesignEvaluation evaluate_design(const DesignSpec& spec, const thrusters::ThrusterConfig& config, bool detailed) {
  DesignEvaluation out;
  ConstraintSink sink(detailed, out);
  if (detailed) check_geometry(spec, config, sink);
  check_plumes(config, sink);

  const bool constrained = spec.objective != Objective::study;
  const bool need_spanning = detailed || (constrained && spec.constraints.positive_spanning);
  const bool need_failures = detailed || (constrained && spec.constraints.single_failure_tolerant);
  const Eigen::VectorXd f_max = thrusters::max_thrusts(config);
  for (std::size_t c = 0; c < config.com_B.size(); ++c) {
    ComTerms terms;
    terms.com_B = config.com_B[c];
    const Eigen::Matrix3Xd A = thrusters::torque_matrix(config, terms.com_B);
    fire_demands(spec, config, A, f_max, detailed, terms);
    capability_terms(config, A, f_max, need_spanning, need_failures, terms);
    terms.study_fitness =
        spec.weights.k1 * terms.error + spec.weights.k2 * terms.e_min + spec.weights.k3 * terms.total_on_time;
    check_demands(spec, terms, static_cast<int>(c), sink);
    if (constrained) check_com_constraints(spec, terms, static_cast<int>(c), sink);
    out.per_com.push_back(std::move(terms));
  }
  aggregate_over_coms(spec, out);
  set_objectives(spec, out);
  if (detailed) out.most_violated = most_violated(out.constraints);
  return out;
}

}  // namespace satlayout::thruster_design
