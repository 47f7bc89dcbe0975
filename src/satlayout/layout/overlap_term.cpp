#include "satlayout/layout/penalty_terms.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace satlayout::layout {
namespace {

// One circle pair of parts i and j: the penetration depth into the penalty,
// its gradient into both parts.
inline void add_circle_pair(std::size_t i, const WorldCircle& ca, std::size_t j, const WorldCircle& cb, double L,
                            ExteriorPenalty& penalty, Pose& grad) {
  Eigen::Vector2d d = ca.w - cb.w;
  const double reach = ca.radius + cb.radius;
  const double dist2 = d.squaredNorm();
  if (dist2 >= reach * reach) return;
  double dist = std::sqrt(dist2);
  if (dist < 1e-15 * L) {  // coincident centres: push apart along x
    d = Eigen::Vector2d(1, 0);
    dist = 0;
  } else {
    d /= dist;
  }
  const double mu = penalty.geometric(reach - dist, L);
  if (mu == 0) return;
  const Eigen::Vector2d dw = (-mu / L) * d;  // ∂/∂w_a; the opposite for w_b
  add_circle_gradient(grad, i, ca, dw);
  add_circle_gradient(grad, j, cb, -dw);
}

// A part whose angle is no variable keeps it from one evaluation to the
// next: its cosine and sine are kept (the same bits, so the same values).
void update_turns(const Pose& q, CircleScene& s) {
  for (std::size_t i = 0; i < s.turn.size(); ++i) {
    const double angle = q[3 * i + 2];
    if (std::bit_cast<std::uint64_t>(angle) != std::bit_cast<std::uint64_t>(s.turned_by[i])) {
      s.turn[i] = {std::cos(angle), std::sin(angle)};
      s.turned_by[i] = angle;
    }
  }
}

// Circle lc of part i at pose q, turned by the part's kept cosine and sine.
WorldCircle place_circle(const CircleScene& s, const Pose& q, std::size_t i, const LocalCircle& lc) {
  const double c = s.turn[i].x(), sn = s.turn[i].y();
  Eigen::Matrix2d R;  // rotation_2d, from the cosine and sine kept for the mass properties
  R << c, -sn, sn, c;
  const Eigen::Vector2d o = R * lc.offset;
  return {Eigen::Vector2d(q[3 * i], q[3 * i + 1]) + o, Eigen::Vector2d(-o.y(), o.x()), lc.radius};
}

}  // namespace

void fill_circle_scene(const std::vector<std::vector<LocalCircle>>& local, const Pose& q, CircleScene& s) {
  const std::size_t n = local.size();
  s.first.resize(n + 1);
  s.first[0] = 0;
  for (std::size_t i = 0; i < n; ++i) s.first[i + 1] = s.first[i] + local[i].size();
  s.circles.resize(s.first[n]);
  s.owner.resize(s.first[n]);
  s.turn.resize(n);
  s.turned_by.resize(n, std::numeric_limits<double>::quiet_NaN());
  update_turns(q, s);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < local[i].size(); ++k) {
      s.owner[s.first[i] + k] = static_cast<std::uint32_t>(i);
      s.circles[s.first[i] + k] = place_circle(s, q, i, local[i][k]);
    }
}

void refill_circles(const std::vector<std::vector<LocalCircle>>& local, const Pose& q,
                    const std::vector<std::uint32_t>& circles, CircleScene& s) {
  update_turns(q, s);
  for (std::uint32_t c : circles) {
    const std::size_t i = s.owner[c];
    s.circles[c] = place_circle(s, q, i, local[i][c - s.first[i]]);
  }
}

void refill_part_circles(const std::vector<std::vector<LocalCircle>>& local, const Pose& q,
                         const std::vector<std::uint32_t>& parts, CircleScene& s) {
  update_turns(q, s);
  for (std::uint32_t i : parts)
    for (std::size_t k = 0; k < local[i].size(); ++k) s.circles[s.first[i] + k] = place_circle(s, q, i, local[i][k]);
}

CircleScene make_circle_scene(const std::vector<std::vector<LocalCircle>>& local, const Pose& q) {
  CircleScene s;
  fill_circle_scene(local, q, s);
  return s;
}

Eigen::Vector2d circle_half_extent(const std::vector<LocalCircle>& circles) {
  Eigen::Vector2d h = Eigen::Vector2d::Zero();
  for (const auto& c : circles) h = h.cwiseMax(c.offset.cwiseAbs() + Eigen::Vector2d::Constant(c.radius));
  return h;
}

double circle_bound_radius(const std::vector<LocalCircle>& circles) {
  double b = 0;
  for (const auto& c : circles) b = std::max(b, c.offset.norm() + c.radius);
  return b;
}

double part_drift(const ContactList& list, const Pose& q, const std::vector<double>& bound_radius, std::size_t i) {
  const double dx = q[3 * i] - list.built_at[3 * i], dy = q[3 * i + 1] - list.built_at[3 * i + 1];
  return std::sqrt(dx * dx + dy * dy) + bound_radius[i] * std::abs(q[3 * i + 2] - list.built_at[3 * i + 2]);
}

bool contact_list_holds(const ContactList& list, std::uint64_t problem, const Pose& q,
                        const std::vector<double>& bound_radius) {
  if (list.problem != problem || list.built_at.size() != q.size()) return false;
  const double limit = drift_allowance(list);
  for (std::size_t i = 0; 3 * i < q.size(); ++i)
    if (!(part_drift(list, q, bound_radius, i) <= limit)) return false;
  return true;
}

namespace {

// The circle pairs of parts i < j with a gap below `skin` at q, in (a, b)
// order, onto `out`. A circle of i can touch a circle of j only if it
// reaches j's bounding circle and j's extent rectangle (every circle of j
// lies in both), each widened by the skin, and the same the other way
// round; two extent rectangles apart by more than the skin on one of their
// four axes (separating axes) skip the pair. So a circle pair left out has
// a gap of at least `skin` here.
void append_pair_contacts(const CircleScene& scene, std::size_t i, std::size_t j, const Pose& q,
                          const std::vector<double>& bound_radius, const std::vector<Eigen::Vector2d>& half_extent,
                          double skin, std::vector<CirclePair>& out, std::vector<std::size_t>& near) {
  const auto& wc = scene.circles;
  auto reaches = [&](const WorldCircle& c, std::size_t part, const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = c.w - p;
    const double reach = c.radius + bound_radius[part] + skin;
    if (d.squaredNorm() >= reach * reach) return false;
    return disc_reaches_rectangle(d, c.radius + skin, scene.turn[part], half_extent[part]);
  };
  const Eigen::Vector2d pi(q[3 * i], q[3 * i + 1]), pj(q[3 * j], q[3 * j + 1]);
  if (rectangles_apart(pi - pj, scene.turn[i], half_extent[i], scene.turn[j], half_extent[j], skin)) return;
  near.clear();
  for (std::size_t a = scene.first[i]; a < scene.first[i + 1]; ++a)
    if (reaches(wc[a], j, pj)) near.push_back(a);
  const std::size_t near_i = near.size();
  if (near_i == 0) return;
  for (std::size_t b = scene.first[j]; b < scene.first[j + 1]; ++b)
    if (reaches(wc[b], i, pi)) near.push_back(b);
  for (std::size_t ka = 0; ka < near_i; ++ka)
    for (std::size_t kb = near_i; kb < near.size(); ++kb) {
      const WorldCircle &ca = wc[near[ka]], &cb = wc[near[kb]];
      const double reach = ca.radius + cb.radius + skin;
      if ((ca.w - cb.w).squaredNorm() < reach * reach)
        out.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j),
                       static_cast<std::uint32_t>(near[ka]), static_cast<std::uint32_t>(near[kb])});
    }
}

}  // namespace

void build_contact_list(const CircleScene& scene, const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                        const Pose& q, const std::vector<double>& bound_radius,
                        const std::vector<Eigen::Vector2d>& half_extent, double skin, std::uint64_t problem,
                        ContactList& list, std::vector<std::size_t>& scratch) {
  list.pairs.clear();
  for (const auto& [i, j] : pairs)
    append_pair_contacts(scene, i, j, q, bound_radius, half_extent, skin, list.pairs, scratch);
  list.built_at.assign(q.begin(), q.end());
  list.problem = problem;
  list.skin = skin;
}

void update_contact_list(const CircleScene& scene, const std::vector<PartPairSkin>& pairs,
                         const std::vector<unsigned char>& drifted, const Pose& q,
                         const std::vector<double>& bound_radius, const std::vector<Eigen::Vector2d>& half_extent,
                         ContactList& list, std::vector<std::size_t>& scratch) {
  auto& fresh = list.fresh_pairs;
  fresh.clear();
  for (const PartPairSkin& p : pairs)
    append_pair_contacts(scene, p.i, p.j, q, bound_radius, half_extent, p.skin, fresh, scratch);
  // The kept entries (no drifted part) and the fresh ones name disjoint part
  // pairs, each sorted: merged by part pair, they are in (i, j, a, b) order.
  merge_updated_entries(
      list.pairs, fresh, list.merged_pairs, [&](const CirclePair& c) { return drifted[c.i] || drifted[c.j]; },
      [](const CirclePair& x, const CirclePair& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
  for (std::size_t k = 0; k < q.size(); ++k)
    if (drifted[k / 3]) list.built_at[k] = q[k];
}

void add_overlap_term_listed(const CircleScene& scene, const ContactList& list, double L, ExteriorPenalty& penalty,
                             Pose& grad) {
  const auto& wc = scene.circles;
  for (const CirclePair& c : list.pairs) add_circle_pair(c.i, wc[c.a], c.j, wc[c.b], L, penalty, grad);
}

void add_overlap_term_reference(const CircleScene& scene,
                                const std::vector<std::pair<std::size_t, std::size_t>>& pairs, double L,
                                ExteriorPenalty& penalty, Pose& grad) {
  const auto& wc = scene.circles;
  for (const auto& [i, j] : pairs)
    for (std::size_t a = scene.first[i]; a < scene.first[i + 1]; ++a)
      for (std::size_t b = scene.first[j]; b < scene.first[j + 1]; ++b)
        add_circle_pair(i, wc[a], j, wc[b], L, penalty, grad);
}

}  // namespace satlayout::layout
