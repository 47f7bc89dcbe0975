#include "satlayout/thruster_design/design_spec.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace satlayout::thruster_design {
int face_axis(Face f) { return static_cast<int>(f) / 2; }
double face_sign(Face f) { return static_cast<int>(f) % 2 == 0 ? 1.0 : -1.0; }
Eigen::Vector3d face_normal(Face f) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[face_axis(f)] = face_sign(f);
  return n;
}


std::vector<Eigen::Vector3d> axes_and_diagonals(double m) {
  std::vector<Eigen::Vector3d> out;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      v[axis] = sign * m;
      out.push_back(v);
    }
  for (double sx : {1.0, -1.0})
    for (double sy : {1.0, -1.0})
      for (double sz : {1.0, -1.0}) out.push_back(Eigen::Vector3d(sx, sy, sz) * (m / std::sqrt(3.0)));
  return out;
}

void validate(const DesignSpec& s) {
  Violations v(s.file);
  thrusters::validate_shared_blocks(s.base, v);  // at the user's line, not in a written best.yaml
  if (s.count < 1 || s.count > thrusters::kMaxThrusters)
    v.add("design.thrusters", std::to_string(s.count), fmt::format("must be in 1..{}", thrusters::kMaxThrusters));
  if (s.symmetry != Symmetry::none && s.count % 2 != 0)
    v.add("design.symmetry", std::string(enum_name(s.symmetry)),
         fmt::format("mirror pairs need an even thruster count (design.thrusters = {})", s.count));
  if (static_cast<int>(s.faces.size()) != s.free_thrusters())
    v.add("design.thruster_faces", std::to_string(s.faces.size()),
         fmt::format("give one entry per {} ({})", s.symmetry == Symmetry::none ? "thruster" : "mirror pair",
                     s.free_thrusters()));
  for (std::size_t i = 0; i < s.faces.size(); ++i)
    if (s.faces[i].empty()) v.add(fmt::format("design.thruster_faces[{}]", i), "[]", "at least one face must be allowed");
  if (!(s.edge_margin >= 0) ||
      !(2 * s.edge_margin < s.base.body_size.minCoeff()))
    v.add("design.edge_margin", fmt::format("{} m", s.edge_margin),
         "must be >= 0 and leave room on every face (2 x margin < the shortest body edge)");
  if (!(s.max_exhaust_angle >= 0 && s.max_exhaust_angle <= 0.5 * std::numbers::pi + 1e-12))
    v.add("design.max_exhaust_angle", fmt::format("{} rad", s.max_exhaust_angle), "must be in [0, 90] deg");
  if (s.demands.empty()) v.add("design.demands", "[]", "give at least one torque demand");
  for (std::size_t k = 0; k < s.demands.size(); ++k)
    if (!s.demands[k].allFinite() || !(s.demands[k].norm() > 0))
      v.add(fmt::format("design.demands[{}]", k), "", "a demand must be a finite, non-zero torque (N*m)");
  if (!(s.constraints.demand_tolerance >= 0))
    v.add("design.constraints.demand_tolerance", std::to_string(s.constraints.demand_tolerance), "must be >= 0 (N*m)");
  if (!(s.constraints.pointing_budget > 0))
    v.add("design.constraints.pointing_budget", std::to_string(s.constraints.pointing_budget), "must be > 0 (rad)");
  if (!std::isfinite(s.weights.k1) || !std::isfinite(s.weights.k2) || !std::isfinite(s.weights.k3))
    v.add("design.study_weights", "", "K1, K2, K3 must be finite");
  const auto& o = s.optimizer;
  if (o.population < 5 || o.population > 100000)
    v.add("design.optimizer.population", std::to_string(o.population), "must be in 5..100000");
  if (o.generations < 1 || o.generations > 1000000)
    v.add("design.optimizer.generations", std::to_string(o.generations), "must be in 1..1000000");
  if (o.threads < 1 || o.threads > 256) v.add("design.optimizer.threads", std::to_string(o.threads), "must be in 1..256");
  if (o.polish_evaluations < 1) v.add("design.optimizer.polish_evaluations", std::to_string(o.polish_evaluations), "must be >= 1");
  for (std::size_t i = 0; i < s.initial.size(); ++i)
    if (static_cast<int>(s.initial[i].thrusters.size()) != s.count)
      v.add(fmt::format("design.initial[{}]", i), s.initial_files.size() > i ? s.initial_files[i] : "",
           fmt::format("a seed configuration must have design.thrusters = {} thrusters, it has {}", s.count,
                       s.initial[i].thrusters.size()));
  if (!(s.thruster_template.max_thrust > 0 && s.thruster_template.isp > 0 && s.thruster_template.min_on_time >= 0))
    v.add("thruster_defaults", "", "max_thrust > 0, isp > 0 and min_on_time >= 0 are required");
  v.throw_if_any();
}

}  // namespace satlayout::thruster_design
