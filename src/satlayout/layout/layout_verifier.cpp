#include "satlayout/layout/layout_verifier.hpp"

#include "satlayout/layout/exact_geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace satlayout::layout {
namespace {

ConstraintCheck make(std::string name, double value, double limit, bool at_most, std::string unit) {
  ConstraintCheck c;
  c.name = std::move(name);
  c.value = value;
  c.limit = limit;
  c.at_most = at_most;
  c.unit = std::move(unit);
  c.satisfied = at_most ? value <= limit : value >= limit;
  return c;
}

double aabb_gap(const std::pair<Eigen::Vector2d, Eigen::Vector2d>& a,
                const std::pair<Eigen::Vector2d, Eigen::Vector2d>& b) {
  const double gx = std::max(a.first.x() - b.second.x(), b.first.x() - a.second.x());
  const double gy = std::max(a.first.y() - b.second.y(), b.first.y() - a.second.y());
  return std::max(gx, gy);  // > 0: the boxes are apart by at least this much
}

}  // namespace

double objective_value(const Objective& o, const MassProperties& mp) {
  const auto& p = mp.products;
  return o.w_products * (std::abs(p.xy) + std::abs(p.yz) + std::abs(p.xz)) + o.w_moments * mp.inertia_C.trace();
}

Eigen::Vector3d inertia_angles(const Eigen::Matrix3d& I, double degenerate) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  const Eigen::Matrix3d V = eig.eigenvectors();
  // Group neighbouring moments that are equal within the resolution.
  int group[3] = {0, 0, 0};
  for (int k = 1; k < 3; ++k) group[k] = (lambda[k] - lambda[k - 1] <= degenerate) ? group[k - 1] : group[k - 1] + 1;
  Eigen::Vector3d angles;
  for (int axis = 0; axis < 3; ++axis) {
    double best = 0;
    for (int g = 0; g <= group[2]; ++g) {
      double proj2 = 0;  // squared length of the body axis projected on the eigenspace
      for (int k = 0; k < 3; ++k)
        if (group[k] == g) proj2 += V(axis, k) * V(axis, k);
      best = std::max(best, std::sqrt(proj2));
    }
    angles[axis] = std::acos(std::clamp(best, 0.0, 1.0));
  }
  return angles;
}

namespace {

// The geometric checks of every face: pairs, containment, keep-outs.
void add_geometric_checks(const LayoutSpec& spec, const Pose& q, VerificationReport& rep) {
  const double tol = spec.tolerance;
  const std::size_t n = spec.components.size();
  std::vector<Footprint> fp(n);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> box(n);
  for (std::size_t i = 0; i < n; ++i) {
    fp[i] = component_footprint(spec.components[i], q[3 * i], q[3 * i + 1], q[3 * i + 2]);
    box[i] = bounding_box(fp[i]);
  }
  double deepest = 0;
  auto geometric = [&](std::string name, double separation, std::vector<std::size_t> which) {
    deepest = std::max(deepest, -separation);
    rep.constraints.push_back(make(std::move(name), separation, -tol, false, "m"));
    rep.constraints.back().components = std::move(which);
  };
  for (std::size_t d = 0; d < spec.domains.size(); ++d) {
    const Domain& dom = spec.domains[d];
    std::vector<std::size_t> on;
    for (std::size_t i = 0; i < n; ++i)
      if (spec.components[i].domain == d) on.push_back(i);
    // Pairs: exact separation where the bounding boxes meet; pairs whose
    // boxes are apart are summarised (the box gap bounds their separation).
    std::size_t apart = 0;
    double apart_gap = HUGE_VAL;
    for (std::size_t a = 0; a < on.size(); ++a)
      for (std::size_t b = a + 1; b < on.size(); ++b) {
        const std::size_t i = on[a], j = on[b];
        const double gap = aabb_gap(box[i], box[j]);
        if (gap > 0) {
          ++apart;
          apart_gap = std::min(apart_gap, gap);
          continue;
        }
        geometric(fmt::format("separation {}: {} | {}", dom.face, spec.components[i].name, spec.components[j].name),
                  signed_separation(fp[i], fp[j]), {i, j});
      }
    if (apart > 0)
      rep.constraints.push_back(make(fmt::format("separation {}: {} other pairs (bounding boxes apart, the value "
                                                 "is the smallest box gap)", dom.face, apart),
                                     apart_gap, -tol, false, "m"));
    for (std::size_t i : on) {
      geometric(fmt::format("inside {}: {}", dom.face, spec.components[i].name),
                containment_margin(fp[i], dom.outline), {i});
      for (std::size_t k = 0; k < dom.keep_outs.size(); ++k)
        geometric(fmt::format("keep-out {}[{}]: {}", dom.face, k, spec.components[i].name),
                  signed_separation(fp[i], dom.keep_outs[k]), {i});
    }
  }
  rep.deepest_overlap = deepest;
}

// The CoM box, the pair distances and the near-wall rules.
void add_placement_checks(const LayoutSpec& spec, const Pose& q, VerificationReport& rep) {
  const auto& mp = rep.mass_properties;
  if (spec.com.enabled) {
    rep.constraints.push_back(make("com x error |x_m - x_e|", std::abs(mp.com_B.x() - spec.com.expected.x()),
                                   spec.com.tolerance.x(), true, "m"));
    rep.constraints.push_back(make("com y error |y_m - y_e|", std::abs(mp.com_B.y() - spec.com.expected.y()),
                                   spec.com.tolerance.y(), true, "m"));
  }
  auto centre = [&](std::size_t i) { return Eigen::Vector2d(q[3 * i], q[3 * i + 1]); };
  for (const auto& r : spec.near)
    rep.constraints.push_back(make(fmt::format("near {} - {}", spec.components[r.a].name, spec.components[r.b].name),
                                   (centre(r.a) - centre(r.b)).norm(), r.distance, true, "m"));
  for (const auto& r : spec.far)
    rep.constraints.push_back(make(fmt::format("far {} - {}", spec.components[r.a].name, spec.components[r.b].name),
                                   (centre(r.a) - centre(r.b)).norm(), r.distance, false, "m"));
  for (const auto& r : spec.near_wall) {
    const Eigen::Vector2d p = centre(r.component);
    const Domain& dom = spec.domains[spec.components[r.component].domain];
    const double dist = near_wall_distance(dom, r.wall, p);
    rep.constraints.push_back(make(fmt::format("near wall {} {}", spec.components[r.component].name, enum_name(r.wall)),
                                   dist, r.distance, true, "m"));
  }
}

// The inertia angles and the stability inequalities.
void add_inertia_checks(const LayoutSpec& spec, VerificationReport& rep) {
  const auto& mp = rep.mass_properties;
  if (spec.inertia_angle.enabled) {
    const Eigen::Vector3d& ang = mp.inertia_angles_rad;
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k)
      rep.constraints.push_back(make(fmt::format("inertia angle {}", axes[k]), ang[k], spec.inertia_angle.max_rad,
                                     true, "rad"));
  }
  if (spec.stability.region != StabilityRegion::none) {
    const auto g = stability_terms(spec.stability.region, mp.inertia_C(0, 0), mp.inertia_C(1, 1), mp.inertia_C(2, 2));
    for (std::size_t k = 0; k < g.size(); ++k)
      if (spec.stability.include[k])
        rep.constraints.push_back(make(fmt::format("stability g{}", 7 + k), g[k], 0, true, ""));
  }
}

}  // namespace

VerificationReport verify_layout(const LayoutSpec& spec, const Pose& q) {
  VerificationReport rep;
  add_geometric_checks(spec, q, rep);
  rep.mass_properties = compute_mass_properties(all_parts(spec, q));
  // One inertia-angle definition in the results: the verifier's, with the
  // layout's moment resolution (degenerate moments form one eigenspace).
  rep.mass_properties.inertia_angles_rad =
      inertia_angles(rep.mass_properties.inertia_C, moment_resolution(spec, rep.mass_properties.inertia_C));
  rep.objective = objective_value(spec.objective, rep.mass_properties);
  add_placement_checks(spec, q, rep);
  add_inertia_checks(spec, rep);
  rep.feasible = std::all_of(rep.constraints.begin(), rep.constraints.end(),
                             [](const ConstraintCheck& c) { return c.satisfied; });
  return rep;
}

}  // namespace satlayout::layout
