#include "satlayout/layout/layout_problem.hpp"

#include "satlayout/core/rotation.hpp"
#include "satlayout/layout/exact_geometry.hpp"
#include "satlayout/layout/internal/layout_problem_probe.hpp"
#include "satlayout/layout/layout_quantities.hpp"
#include "satlayout/layout/penalty_terms.hpp"
#include "satlayout/mass/mass_properties.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace satlayout::layout {
namespace {

constexpr double kPi = std::numbers::pi;

// Skin of the contact lists, in circle accuracies (the cover's bulge): at
// 0.5-3 the run's time varied by 10 %, the least at 1-2 (docs/benchmarks.md).
constexpr double kContactSkin = 1.0;

bool contains_point(const Footprint& f, const Eigen::Vector2d& p) {
  if (const auto* c = std::get_if<Circle>(&f)) return (p - c->center).norm() < c->radius;
  const auto& r = std::get<Rect>(f);
  const Eigen::Vector2d u = rotation_2d(r.angle).transpose() * (p - r.center);
  return std::abs(u.x()) < r.half_size.x() && std::abs(u.y()) < r.half_size.y();
}

// A contact list is updated, not built whole, while at most this share of
// the parts has left its drift allowance (docs/benchmarks.md).
constexpr double kUpdatedShare = 0.5;

// η of the smooth |.| in the objective and angle terms, a share of I_ref.
constexpr double kSmoothing = 1e-6;

// rotation_about_z(angle) from the angle's cosine and sine, entry for entry
// as Eigen's AngleAxis builds it (so bitwise the same matrix): the
// evaluation computes each part's sine and cosine once, for its circles.
Eigen::Matrix3d rotation_about_z_of(const Eigen::Vector2d& cos_sin) {
  const double c = cos_sin.x(), s = cos_sin.y();
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, (1 - c) + c;
  return R;
}

}  // namespace

// Buffers of one evaluation, kept per thread so that an evaluation allocates
// nothing once they have grown (runs of `--runs` share the problem across
// threads). Only scratch: every field is overwritten before it is read, but
// the scene's cosines and sines, which are kept for the angle they were
// computed from (its bits), whatever the problem.
struct LayoutProblem::Workspace {
  CircleScene scene;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::vector<std::pair<double, std::size_t>> order;  // sweep and prune
  std::vector<std::size_t> active;
  std::vector<std::size_t> near_circles;  // overlap term
  ContactList contacts;                   // overlap and domain terms, kept while it holds
  // Of an update of the contact list (update_contacts).
  std::vector<std::uint32_t> drifted, placed;
  std::vector<unsigned char> is_drifted, is_placed;
  std::vector<double> drift;
  std::vector<PartPairSkin> update_pairs;
  ContactListCounts counts;
  std::vector<Eigen::Matrix3d> own_inertia_B;
  Pose grad;
  Pose q, grad_q;  // of merit
};

LayoutProblem::LayoutProblem(LayoutSpec spec) : spec_(std::move(spec)) {
  static std::atomic<std::uint64_t> next_id{1};
  id_ = next_id++;
  const std::size_t n = spec_.components.size();
  if (n == 0) throw std::invalid_argument("a layout problem needs components");
  length_ref_ = layout::length_scale(spec_);
  contact_skin_ = kContactSkin * spec_.circle_accuracy;
  by_face_.assign(spec_.domains.size(), {});
  domain_frames_ = domain_frames(spec_);
  circles_.resize(n);
  bound_radius_.resize(n);
  half_extent_.resize(n);
  own_inertia_P_.resize(n);
  z_.resize(n);
  double placed_mass = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c = spec_.components[i];
    by_face_[c.domain].push_back(i);
    if (c.shape == ComponentShape::cylinder)
      circles_[i] = {LocalCircle{Eigen::Vector2d::Zero(), c.radius}};
    else
      circles_[i] = cover_box(c.size.x(), c.size.y(), spec_.circle_accuracy);
    bound_radius_[i] = circle_bound_radius(circles_[i]);
    half_extent_[i] = circle_half_extent(circles_[i]);
    own_inertia_P_[i] = own_inertia_P(component_part(spec_, i, 0, 0, 0)).diagonal();
    z_[i] = component_z(spec_, i);
    placed_mass += c.mass;

    const auto [lo, hi] = bounding_box(spec_.domains[c.domain].outline);
    if (!c.position_fixed) {
      var_index_.push_back(3 * i);
      lower_.push_back(lo.x());
      upper_.push_back(hi.x());
      var_index_.push_back(3 * i + 1);
      lower_.push_back(lo.y());
      upper_.push_back(hi.y());
    }
    if (c.rotation == RotationMode::free) {
      var_index_.push_back(3 * i + 2);
      lower_.push_back(-HUGE_VAL);
      upper_.push_back(HUGE_VAL);
    }
    if (!c.position_fixed || c.rotation != RotationMode::fixed) movable_.push_back(i);
  }
  for (const auto& p : spec_.fixed_parts) {
    fixed_mass_ += p.mass;
    fixed_first_moment_ += p.mass * p.position_B;
    fixed_inertia_O_ += own_inertia_B(p) + point_inertia(p.mass, p.position_B);
  }
  total_mass_ = placed_mass + fixed_mass_;
  inertia_ref_ = placed_mass * length_ref_ * length_ref_;
  moment_resolution_base_ = layout::moment_resolution_base(spec_);
}

void LayoutProblem::to_variables(const Pose& q, std::vector<double>& x) const {
  x.resize(var_index_.size());
  for (std::size_t k = 0; k < var_index_.size(); ++k) x[k] = q[var_index_[k]];
}

void LayoutProblem::from_variables(const std::vector<double>& x, Pose& q) const {
  for (std::size_t k = 0; k < var_index_.size(); ++k) q[var_index_[k]] = x[k];
}

bool LayoutProblem::clamp_to_bounds(std::vector<double>& x) const {
  bool moved = false;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double c = std::clamp(x[k], lower_[k], upper_[k]);
    moved = moved || c != x[k];
    x[k] = c;
  }
  return moved;
}

template <class Visit>
void LayoutProblem::for_each_candidate_pair(const Pose& q, Workspace& ws, Visit&& visit, double pad) const {
  // Sweep and prune on x over the bounding circles of the parts of each face:
  // O(n log n + pairs whose x-intervals overlap).
  auto& order = ws.order;
  auto& active = ws.active;
  for (const auto& face : by_face_) {
    order.clear();
    active.clear();
    for (std::size_t i : face) order.emplace_back(q[3 * i] - bound_radius_[i] - pad, i);
    std::sort(order.begin(), order.end());
    for (const auto& entry : order) {
      // Named copies, not a structured binding: clang 14 (fuzzing build) cannot capture those.
      const double start = entry.first;
      const std::size_t i = entry.second;
      // One pass: drop the parts whose interval ended (keeping the order of
      // the others), test the rest against i.
      std::size_t kept = 0;
      for (std::size_t j : active) {
        if (q[3 * j] + bound_radius_[j] + pad < start) continue;
        active[kept++] = j;
        const double dx = q[3 * i] - q[3 * j], dy = q[3 * i + 1] - q[3 * j + 1];
        const double reach = bound_radius_[i] + bound_radius_[j] + 2 * pad;
        if (dx * dx + dy * dy < reach * reach) visit(std::min(i, j), std::max(i, j));
      }
      active.resize(kept);
      active.push_back(i);
    }
  }
}

std::size_t LayoutProblemProbe::candidate_pairs(const LayoutProblem& p, const Pose& q) {
  std::size_t count = 0;
  p.for_each_candidate_pair(q, LayoutProblem::thread_workspace(), [&](std::size_t, std::size_t) { ++count; });
  return count;
}

ContactListCounts LayoutProblemProbe::thread_contact_list_counts() { return LayoutProblem::thread_workspace().counts; }

std::vector<Circle> LayoutProblem::world_circles(std::size_t i, const Pose& q) const {
  const Eigen::Matrix2d R = rotation_2d(q[3 * i + 2]);
  const Eigen::Vector2d p(q[3 * i], q[3 * i + 1]);
  std::vector<Circle> out;
  for (const auto& lc : circles_[i]) out.push_back({p + R * lc.offset, lc.radius});
  return out;
}

double LayoutProblem::evaluate(const Pose& q, double r, Pose* grad_q, Evaluation* detail, double margin,
                               double objective_weight) const {
  return evaluate_with(q, r, grad_q, detail, margin, objective_weight, thread_workspace(), false);
}

double LayoutProblemProbe::evaluate_reference(const LayoutProblem& p, const Pose& q, double r, Pose* grad_q,
                                              Evaluation* detail, double margin, double objective_weight) {
  LayoutProblem::Workspace fresh;
  return p.evaluate_with(q, r, grad_q, detail, margin, objective_weight, fresh, true);
}

void LayoutProblem::mass_moments(const Pose& q, const std::vector<Eigen::Vector2d>& turn,
                                 std::vector<Eigen::Matrix3d>& own_inertia, Eigen::Vector3d& F,
                                 Eigen::Matrix3d& IO) const {
  const std::size_t n = spec_.components.size();
  F = fixed_first_moment_;
  IO = fixed_inertia_O_;
  own_inertia.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double m = spec_.components[i].mass;
    const Eigen::Vector3d p(q[3 * i], q[3 * i + 1], z_[i]);
    const Eigen::Matrix3d R = rotation_about_z_of(turn[i]);
    own_inertia[i] = R * own_inertia_P_[i].asDiagonal() * R.transpose();
    F += m * p;
    IO += own_inertia[i] + point_inertia(m, p);
  }
}

SwapObjectives LayoutProblem::objective_after_swaps(const Pose& q,
                                                   const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                                   double double_com_allowance) const {
  const std::size_t n = spec_.components.size();
  std::vector<Eigen::Vector2d> turn(n);
  for (std::size_t i = 0; i < n; ++i) turn[i] = {std::cos(q[3 * i + 2]), std::sin(q[3 * i + 2])};
  std::vector<Eigen::Matrix3d> own;
  Eigen::Vector3d F;
  Eigen::Matrix3d IO;
  mass_moments(q, turn, own, F, IO);
  auto objective = [&](const Eigen::Matrix3d& IC) {
    MassSensitivity unused;
    return add_objective_term(spec_.objective, IC, inertia_ref_, kSmoothing * inertia_ref_, unused).exact;
  };
  SwapObjectives out;
  out.now = objective(IO - point_inertia(total_mass_, F / total_mass_));  // as evaluate_with forms I_C
  // An exchange moves two point masses; their own inertia turns with them unchanged.
  const bool doubles = double_com_allowance >= 0 && spec_.com.enabled;
  std::vector<Eigen::Vector3d> dF;
  std::vector<Eigen::Matrix3d> dIO;
  out.after.reserve(pairs.size());
  for (const auto& [i, j] : pairs) {
    const double mi = spec_.components[i].mass, mj = spec_.components[j].mass;
    const Eigen::Vector3d pi(q[3 * i], q[3 * i + 1], z_[i]), pj(q[3 * j], q[3 * j + 1], z_[j]);
    const Eigen::Vector3d pi2(pj.x(), pj.y(), z_[i]), pj2(pi.x(), pi.y(), z_[j]);
    const Eigen::Vector3d F2 = F + mi * (pi2 - pi) + mj * (pj2 - pj);
    const Eigen::Matrix3d IO2 = IO + point_inertia(mi, pi2) - point_inertia(mi, pi) + point_inertia(mj, pj2) -
                                point_inertia(mj, pj);
    out.after.push_back(objective(IO2 - point_inertia(total_mass_, F2 / total_mass_)));
    if (doubles) {
      dF.push_back(F2 - F);
      dIO.push_back(IO2 - IO);
    }
  }
  if (!doubles) return out;
  // Two disjoint exchanges add their changes. The CoM test comes first: it
  // is a few operations, and it keeps few of the pairs of pairs.
  auto excess = [&](const Eigen::Vector3d& moment) {
    return com_box_excess(spec_.com, Eigen::Vector2d(moment.head<2>() / total_mass_));
  };
  const double limit = std::max(double_com_allowance, excess(F));
  for (std::size_t a = 0; a < pairs.size(); ++a)
    for (std::size_t b = a + 1; b < pairs.size(); ++b) {
      const auto [i, j] = pairs[a];
      const auto [k, l] = pairs[b];
      if (i == k || i == l || j == k || j == l) continue;
      const Eigen::Vector3d F2 = F + dF[a] + dF[b];
      if (excess(F2) > limit) continue;
      out.doubles.push_back({a, b, objective(IO + dIO[a] + dIO[b] - point_inertia(total_mass_, F2 / total_mass_))});
    }
  return out;
}

bool LayoutProblem::few_parts_drifted(const Pose& q, Workspace& ws) const {
  const ContactList& list = ws.contacts;
  if (list.problem != id_ || list.built_at.size() != q.size()) return false;
  const std::size_t n = spec_.components.size();
  const double limit = drift_allowance(list), most = kUpdatedShare * static_cast<double>(n);
  ws.drifted.clear();
  ws.is_drifted.assign(n, 0);
  ws.drift.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    ws.drift[i] = part_drift(list, q, bound_radius_, i);
    if (ws.drift[i] <= limit) continue;
    ws.drifted.push_back(static_cast<std::uint32_t>(i));
    ws.is_drifted[i] = 1;
    if (static_cast<double>(ws.drifted.size()) > most) return false;
  }
  return !ws.drifted.empty();
}

void LayoutProblem::update_contacts(const Pose& q, Workspace& ws) const {
  // The part pairs of each drifted part whose bounding circles come within
  // the pair's skin (a pair of two drifted parts once), as the full build's
  // broad phase would pass them; the circles of both placed.
  auto& pairs = ws.update_pairs;
  pairs.clear();
  ws.placed.assign(ws.drifted.begin(), ws.drifted.end());
  ws.is_placed.assign(ws.is_drifted.begin(), ws.is_drifted.end());
  for (std::uint32_t m : ws.drifted)
    for (std::size_t u : by_face_[spec_.components[m].domain]) {
      if (u == m || (ws.is_drifted[u] && u < m)) continue;
      const double skin = contact_skin_ + (ws.is_drifted[u] ? 0.0 : ws.drift[u]);
      const double dx = q[3 * m] - q[3 * u], dy = q[3 * m + 1] - q[3 * u + 1];
      const double reach = bound_radius_[m] + bound_radius_[u] + skin;
      if (dx * dx + dy * dy >= reach * reach) continue;
      pairs.push_back({std::min<std::uint32_t>(m, u), std::max<std::uint32_t>(m, u), skin});
      if (!ws.is_placed[u]) {
        ws.is_placed[u] = 1;
        ws.placed.push_back(static_cast<std::uint32_t>(u));
      }
    }
  std::sort(pairs.begin(), pairs.end(),
            [](const PartPairSkin& a, const PartPairSkin& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  refill_part_circles(circles_, q, ws.placed, ws.scene);
  update_contact_list(ws.scene, pairs, ws.is_drifted, q, bound_radius_, half_extent_, ws.contacts, ws.near_circles);
  update_boundary_list(spec_, domain_frames_, ws.scene, q, bound_radius_, half_extent_, ws.is_drifted, ws.contacts);
}

void LayoutProblem::add_placement_terms(const Pose& q, Workspace& ws, bool reference, ExteriorPenalty& penalty,
                                        Pose& gq) const {
  const double L = length_ref_;
  // The overlap and domain terms over the contact list while it holds (only
  // its circles placed), over the list updated for the drifted parts when
  // few drifted (its circles and those of the drifted parts and their
  // partners placed), else over a new one (every circle placed).
  const bool listed = !reference && contact_list_holds(ws.contacts, id_, q, bound_radius_);
  const bool update = !reference && !listed && few_parts_drifted(q, ws);
  if (!reference) ++(listed ? ws.counts.kept : update ? ws.counts.updated : ws.counts.built);
  if (listed || update)
    refill_circles(circles_, q, ws.contacts.circles, ws.scene);
  else
    fill_circle_scene(circles_, q, ws.scene);
  const CircleScene& scene = ws.scene;
  ws.pairs.clear();
  if (reference) {
    for (const auto& face : by_face_)
      for (std::size_t a = 0; a < face.size(); ++a)
        for (std::size_t b = a + 1; b < face.size(); ++b) ws.pairs.emplace_back(face[a], face[b]);
    add_overlap_term_reference(scene, ws.pairs, L, penalty, gq);
    add_domain_term_reference(spec_, scene, L, penalty, gq);
  } else {
    if (update) {
      update_contacts(q, ws);
    } else if (!listed) {
      const double pad = 0.5 * contact_skin_;
      for_each_candidate_pair(q, ws, [&](std::size_t i, std::size_t j) { ws.pairs.emplace_back(i, j); }, pad);
      std::sort(ws.pairs.begin(), ws.pairs.end());
      build_contact_list(scene, ws.pairs, q, bound_radius_, half_extent_, contact_skin_, id_, ws.contacts,
                         ws.near_circles);
      build_boundary_list(spec_, domain_frames_, scene, q, bound_radius_, half_extent_, contact_skin_, ws.contacts);
    }
    add_overlap_term_listed(scene, ws.contacts, L, penalty, gq);
    add_domain_term_listed(spec_, domain_frames_, scene, ws.contacts, L, penalty, gq);
  }
  add_pair_distance_term(spec_, q, L, penalty, gq);
  add_near_wall_term(spec_, q, L, penalty, gq);
}

void LayoutProblem::add_mass_gradient(const Pose& q, const MassSensitivity& sens, const Eigen::Vector3d& c,
                                      const std::vector<Eigen::Matrix3d>& own_inertia, Pose& gq) const {
  // Back through I_C = I_O − M(|c|²E − ccᵀ), c = F/M to every pose.
  const double M = total_mass_;
  const Eigen::Matrix3d& G = sens.d_inertia;
  const Eigen::Vector3d dc = sens.d_com - M * (2 * G.trace() * c - 2 * G * c);
  const Eigen::Vector3d dF = dc / M;
  Eigen::Matrix3d Omega = Eigen::Matrix3d::Zero();
  Omega(0, 1) = -1;
  Omega(1, 0) = 1;
  for (std::size_t i = 0; i < spec_.components.size(); ++i) {
    const double m = spec_.components[i].mass;
    const Eigen::Vector3d p(q[3 * i], q[3 * i + 1], z_[i]);
    const Eigen::Vector3d dp = m * dF + m * (2 * G.trace() * p - 2 * G * p);
    gq[3 * i] += dp.x();
    gq[3 * i + 1] += dp.y();
    gq[3 * i + 2] += (G.cwiseProduct(Omega * own_inertia[i] - own_inertia[i] * Omega)).sum();
  }
}

double LayoutProblem::evaluate_with(const Pose& q, double r, Pose* grad_q, Evaluation* detail, double margin,
                                    double objective_weight, Workspace& ws, bool reference) const {
  const std::size_t n = spec_.components.size();
  const double L = length_ref_, Iref = inertia_ref_;
  Pose& gq = ws.grad;
  gq.assign(3 * n, 0.0);
  ExteriorPenalty penalty(r, margin);
  // Geometric and placement terms, straight on the pose.
  add_placement_terms(q, ws, reference, penalty, gq);

  // Mass properties: first moment and inertia about the origin, then about the CoM.
  Eigen::Vector3d F;
  Eigen::Matrix3d IO;
  std::vector<Eigen::Matrix3d>& JB = ws.own_inertia_B;
  mass_moments(q, ws.scene.turn, JB, F, IO);
  const double M = total_mass_;
  const Eigen::Vector3d c = F / M;
  const Eigen::Matrix3d IC = IO - point_inertia(M, c);

  // Terms of the mass properties, collecting ∂φ/∂I_C and ∂φ/∂c.
  MassSensitivity sens;
  const double eta = kSmoothing * Iref;
  const ObjectiveTermValue f = add_objective_term(spec_.objective, IC, Iref, eta, sens);
  sens.d_inertia *= objective_weight;  // the objective is the only term so far
  sens.d_com *= objective_weight;
  add_com_box_term(spec_.com, c, L, penalty, sens);
  add_inertia_angle_term(spec_.inertia_angle, IC, Iref, eta, moment_resolution_base_, penalty, sens);
  add_stability_term(spec_.stability, IC, penalty, sens);

  const double phi = objective_weight * f.merit + r * penalty.sum();
  if (detail)
    *detail = {phi, f.exact, penalty.sum(), penalty.max_violation(), std::max(0.0, penalty.max_overlap()),
               penalty.max_other()};
  if (!grad_q) return phi;
  add_mass_gradient(q, sens, c, JB, gq);
  grad_q->assign(gq.begin(), gq.end());
  return phi;
}

double LayoutProblem::merit(const std::vector<double>& x, const Pose& base, double penalty,
                            std::vector<double>* grad, double margin, double objective_weight) const {
  // The pose and its gradient in per-thread buffers: evaluate's own scratch
  // is a different field, so the two do not alias.
  Workspace& ws = thread_workspace();
  Pose& q = ws.q;
  q.assign(base.begin(), base.end());
  from_variables(x, q);
  if (!grad) return evaluate(q, penalty, nullptr, nullptr, margin, objective_weight);
  const double phi = evaluate(q, penalty, &ws.grad_q, nullptr, margin, objective_weight);
  grad->resize(var_index_.size());
  for (std::size_t k = 0; k < var_index_.size(); ++k) (*grad)[k] = ws.grad_q[var_index_[k]];
  return phi;
}

void LayoutProblem::random_place(std::size_t i, Pose& q, Rng& rng) const {
  const auto& c = spec_.components[i];
  const Domain& dom = spec_.domains[c.domain];
  if (!c.position_fixed) {
    const auto [lo, hi] = bounding_box(dom.outline);
    Eigen::Vector2d p;
    for (int attempt = 0; attempt < 64; ++attempt) {
      p = Eigen::Vector2d(uniform(rng, lo.x(), hi.x()), uniform(rng, lo.y(), hi.y()));
      bool ok = contains_point(dom.outline, p);
      for (const auto& ko : dom.keep_outs) ok = ok && !contains_point(ko, p);
      if (ok) break;
    }
    q[3 * i] = p.x();
    q[3 * i + 1] = p.y();
  }
  if (c.rotation == RotationMode::free)
    q[3 * i + 2] = uniform(rng, 0, 2 * kPi);
  else if (c.rotation == RotationMode::steps90)
    q[3 * i + 2] = c.angle_rad + 0.5 * kPi * static_cast<double>(uniform_index(rng, 4));
}

Pose LayoutProblem::random_pose(Rng& rng) const {
  Pose q = spec_pose(spec_);
  for (std::size_t i = 0; i < spec_.components.size(); ++i) {
    const auto& c = spec_.components[i];
    if (c.position_fixed) continue;
    if (c.has_position) {
      if (c.rotation != RotationMode::fixed) {
        // keep the start position, draw only the rotation
        const double x = q[3 * i], y = q[3 * i + 1];
        random_place(i, q, rng);
        q[3 * i] = x;
        q[3 * i + 1] = y;
      }
      continue;
    }
    random_place(i, q, rng);
  }
  return q;
}

void LayoutProblem::random_move(Pose& q, Rng& rng) const {
  if (movable_.empty()) return;
  const std::size_t i = movable_[uniform_index(rng, movable_.size())];
  const auto& c = spec_.components[i];
  const double u = uniform01(rng);
  if (u < 0.5) {
    random_place(i, q, rng);
    return;
  }
  if (u < 0.75 && !c.position_fixed) {
    // Swap with another free part of the face (a different one if possible).
    std::vector<std::size_t> others;
    for (std::size_t j : by_face_[c.domain])
      if (j != i && !spec_.components[j].position_fixed) others.push_back(j);
    if (!others.empty()) {
      const std::size_t j = others[uniform_index(rng, others.size())];
      swap_positions(q, i, j);
      return;
    }
  }
  // Jitter by up to a tenth of the domain size.
  const double step = 0.1 * circumradius(spec_.domains[c.domain].outline);
  if (!c.position_fixed) {
    q[3 * i] += uniform(rng, -step, step);
    q[3 * i + 1] += uniform(rng, -step, step);
  }
  if (c.rotation == RotationMode::free)
    q[3 * i + 2] += uniform(rng, -0.25 * kPi, 0.25 * kPi);
  else if (c.rotation == RotationMode::steps90)
    q[3 * i + 2] += (uniform01(rng) < 0.5 ? -0.5 : 0.5) * kPi;
}

LayoutProblem::Workspace& LayoutProblem::thread_workspace() {
  thread_local Workspace ws;
  return ws;
}

}  // namespace satlayout::layout
