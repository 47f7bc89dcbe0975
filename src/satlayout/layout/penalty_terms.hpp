#pragma once
// The constraint families and the objective of the smooth layout model, one
// term each (value into the ExteriorPenalty, gradient into the pose or into
// the inertia sensitivities), summed by LayoutProblem::evaluate. Formulas of
// quantities the verifier also checks come from layout_quantities.hpp;
// the terms add only smoothing and derivatives. Each term is in its own
// <name>_term.cpp.

#include "satlayout/layout/circle_cover.hpp"
#include "satlayout/layout/exterior_penalty.hpp"
#include "satlayout/layout/layout_spec.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace satlayout::layout {

// Smooth |x| for the merit (the reported objective uses the exact |x|):
// √(x² + η²) − η, differentiable at 0 where the products objective has its
// minimum.
inline double smooth_abs(double x, double eta) { return std::sqrt(x * x + eta * eta) - eta; }
inline double smooth_abs_slope(double x, double eta) { return x / std::sqrt(x * x + eta * eta); }

// Extent rectangles (a part's circles all lie in one: centre, frame t =
// (cos, sin), half sides h; circle_half_extent), the pruning tests of the
// overlap and domain terms. A disc at offset d from the rectangle's centre
// reaches it when closer than r (the caller adds its rounding slack).
inline bool disc_reaches_rectangle(const Eigen::Vector2d& d, double r, const Eigen::Vector2d& t,
                                   const Eigen::Vector2d& h) {
  const double ux = std::max(0.0, std::abs(t.x() * d.x() + t.y() * d.y()) - h.x());
  const double uy = std::max(0.0, std::abs(t.x() * d.y() - t.y() * d.x()) - h.y());
  return ux * ux + uy * uy < r * r;
}
// Two rectangles (frames ti, tj; half sides hi, hj; d = centre i − centre j)
// apart by more than `slack` on one of their four axes (separating axes).
inline bool rectangles_apart(const Eigen::Vector2d& d, const Eigen::Vector2d& ti, const Eigen::Vector2d& hi,
                             const Eigen::Vector2d& tj, const Eigen::Vector2d& hj, double slack) {
  // |cos|, |sin| of the angle between the frames
  const double ac = std::abs(ti.x() * tj.x() + ti.y() * tj.y()), as = std::abs(ti.x() * tj.y() - ti.y() * tj.x());
  return std::abs(ti.x() * d.x() + ti.y() * d.y()) > hi.x() + hj.x() * ac + hj.y() * as + slack ||
         std::abs(ti.x() * d.y() - ti.y() * d.x()) > hi.y() + hj.x() * as + hj.y() * ac + slack ||
         std::abs(tj.x() * d.x() + tj.y() * d.y()) > hj.x() + hi.x() * ac + hi.y() * as + slack ||
         std::abs(tj.x() * d.y() - tj.y() * d.x()) > hj.y() + hi.x() * as + hi.y() * ac + slack;
}

// The finite circles of every component at a pose, in the face plane.
struct WorldCircle {
  Eigen::Vector2d w;     // centre
  Eigen::Vector2d perp;  // ∂w/∂angle
  double radius;
};
struct CircleScene {
  std::vector<WorldCircle> circles;  // of component i: [first[i], first[i+1])
  std::vector<std::size_t> first;
  std::vector<std::uint32_t> owner;  // the component of each circle
  std::vector<Eigen::Vector2d> turn;  // (cos, sin) of each component's angle
  std::vector<double> turned_by;      // the angle `turn` was computed for (NaN: none yet)
};
CircleScene make_circle_scene(const std::vector<std::vector<LocalCircle>>& local, const Pose& q);
// The same into `scene`, reusing its storage (no allocation once sized).
void fill_circle_scene(const std::vector<std::vector<LocalCircle>>& local, const Pose& q, CircleScene& scene);
// Only the given circles (and every part's turn) of a scene filled before
// for the same problem: the others keep their earlier places.
void refill_circles(const std::vector<std::vector<LocalCircle>>& local, const Pose& q,
                    const std::vector<std::uint32_t>& circles, CircleScene& scene);
// Every circle of the given parts (and every part's turn), the same way.
void refill_part_circles(const std::vector<std::vector<LocalCircle>>& local, const Pose& q,
                         const std::vector<std::uint32_t>& parts, CircleScene& scene);

// Adds dw (∂φ/∂w of circle c of component i) to the pose gradient.
inline void add_circle_gradient(Pose& grad, std::size_t i, const WorldCircle& c, const Eigen::Vector2d& dw) {
  grad[3 * i] += dw.x();
  grad[3 * i + 1] += dw.y();
  grad[3 * i + 2] += dw.dot(c.perp);
}

// Sensitivities of φ to the mass properties, back-propagated to the pose by
// the problem: ∂φ/∂I_C (symmetric) and ∂φ/∂c.
struct MassSensitivity {
  Eigen::Matrix3d d_inertia = Eigen::Matrix3d::Zero();
  Eigen::Vector3d d_com = Eigen::Vector3d::Zero();
};

// The circle pairs that may touch while no part has moved by more than half
// the skin since the list was built (a Verlet list of molecular dynamics):
// every pair of circles of the candidate part pairs whose gap was below
// `skin`, in (i, j, a, b) order, so that the sums over the listed pairs that
// touch are in one order whichever valid list is used.
struct CirclePair {
  std::uint32_t i, j;  // parts, i < j
  std::uint32_t a, b;  // their circles (scene indices)
};
// A circle near its outline (the sides of a rectangular one, bits of
// side_bit in domain_term.cpp; a round one all bits) or near keep-outs
// (bit k: keep-out k; those from 64 on are always tested).
struct BoundaryContact {
  std::uint32_t part, circle;
  unsigned sides;
  std::uint64_t keep_outs;
};
struct ContactList {
  std::vector<CirclePair> pairs;
  std::vector<BoundaryContact> boundary;  // in (part, circle) order
  std::vector<std::uint32_t> circles;     // every circle either list names, ascending
  std::vector<unsigned char> named;       // scratch of the builds
  std::vector<CirclePair> fresh_pairs, merged_pairs;  // scratch of the updates
  std::vector<BoundaryContact> fresh_boundary, merged_boundary;
  Pose built_at;              // where each part was when its entries were last built
  std::uint64_t problem = 0;  // the id of the LayoutProblem it was built for (0: none yet)
  double skin = 0;
};
// How far part i's circles may have moved since its entries were built: its
// centre's displacement plus bound_radius · |dθ| (a turn by dθ moves a
// circle by at most that).
double part_drift(const ContactList& list, const Pose& q, const std::vector<double>& bound_radius, std::size_t i);
// The drift a part may take before its entries must be built anew: below
// half the skin by a margin for the rounding of the distances.
inline double drift_allowance(const ContactList& list) { return 0.49 * list.skin; }
// Whether `list` still holds every circle pair that can touch at q: built
// for this problem and each part within its drift allowance.
bool contact_list_holds(const ContactList& list, std::uint64_t problem, const Pose& q,
                        const std::vector<double>& bound_radius);
// g1, penetration depth of circle pairs: rebuilds `list` at q from the
// candidate part pairs (i < j, same face, those whose bounding circles come
// within `skin`; LayoutProblem passes them sorted), keeping their order.
// Each part's circles lie within `bound_radius` of its centre and within
// ±`half_extent` in its own frame (circle_half_extent): a circle of i is
// kept only if it comes within the skin of j's bounding circle and of j's
// extent rectangle (the rectangle prunes beside long boxes, whose bounding
// circle is wide), and two extent rectangles apart by more than the skin
// on one of their four axes skip the pair; `scratch` a buffer reused.
void build_contact_list(const CircleScene& scene, const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                        const Pose& q, const std::vector<double>& bound_radius,
                        const std::vector<Eigen::Vector2d>& half_extent, double skin, std::uint64_t problem,
                        ContactList& list, std::vector<std::size_t>& scratch);
// An update's merge: `entries` without those `dropped` names, merged with
// `fresh` (sorted by `before`, naming no kept entry's key) in that order,
// through the scratch `merged`.
template <class Entry, class Dropped, class Before>
void merge_updated_entries(std::vector<Entry>& entries, const std::vector<Entry>& fresh, std::vector<Entry>& merged,
                           Dropped&& dropped, Before&& before) {
  merged.clear();
  auto f = fresh.begin();
  for (const Entry& e : entries) {
    if (dropped(e)) continue;
    for (; f != fresh.end() && before(*f, e); ++f) merged.push_back(*f);
    merged.push_back(e);
  }
  merged.insert(merged.end(), f, fresh.end());
  entries.swap(merged);
}
// A part pair (i < j) whose entries an update builds anew, with the skin to
// build them with.
struct PartPairSkin {
  std::uint32_t i, j;
  double skin;
};
// Brings `list` (valid for this problem but for the parts flagged in
// `drifted`, which left their allowance) up to date at q without building
// it whole: the entries of every part pair with a drifted part are built
// anew from `pairs` (sorted; every part pair of a drifted part whose
// bounding circles come within its skin), the others kept, in the same
// (i, j, a, b) order, and the drifted parts' places are recorded. A pair of
// a drifted part u and a part v that stays must be built with the skin plus
// v's drift: v may move on by up to that drift plus its allowance before
// its own entries are rebuilt, so a circle pair left out then still has a
// gap. The circles of the drifted parts and of their partners must be
// placed at q in `scene`.
void update_contact_list(const CircleScene& scene, const std::vector<PartPairSkin>& pairs,
                         const std::vector<unsigned char>& drifted, const Pose& q,
                         const std::vector<double>& bound_radius, const std::vector<Eigen::Vector2d>& half_extent,
                         ContactList& list, std::vector<std::size_t>& scratch);
// g1 over the listed pairs: the value and gradient of every circle pair of
// the part pairs it was built from, in their order (the pairs that touch are
// all listed).
void add_overlap_term_listed(const CircleScene& scene, const ContactList& list, double length_ref,
                             ExteriorPenalty& penalty, Pose& grad);
// Half sizes of the smallest rectangle about the part's centre, in its own
// frame, that holds all its circles; the radius of the smallest circle about
// its centre that does.
Eigen::Vector2d circle_half_extent(const std::vector<LocalCircle>& circles);
double circle_bound_radius(const std::vector<LocalCircle>& circles);
// The rotation (rotation_2d of its angle; identity for a circle) of each
// domain's outline and of each of its keep-outs, computed once a problem.
struct DomainFrames {
  std::vector<Eigen::Matrix2d> outline;
  std::vector<std::vector<Eigen::Matrix2d>> keep_outs;
};
DomainFrames domain_frames(const LayoutSpec& spec);
// Containment of every circle in its face's outline, exclusion from
// keep-outs: the boundary part of a contact list at q (its circle pairs
// built before), every circle within `skin` of a boundary with those
// boundaries (a part whose bounding circle or extent rectangle clears a
// boundary by the skin skips it for all its circles); then the list's
// circles.
void build_boundary_list(const LayoutSpec& spec, const DomainFrames& frames, const CircleScene& scene,
                         const Pose& q, const std::vector<double>& bound_radius,
                         const std::vector<Eigen::Vector2d>& half_extent, double skin, ContactList& list);
// The boundary part of an update (update_contact_list, whose pair entries
// come first): the entries of the parts flagged in `drifted` built anew at
// q with the list's skin (a boundary does not move), the others kept; then
// the list's circles.
void update_boundary_list(const LayoutSpec& spec, const DomainFrames& frames, const CircleScene& scene,
                          const Pose& q, const std::vector<double>& bound_radius,
                          const std::vector<Eigen::Vector2d>& half_extent, const std::vector<unsigned char>& drifted,
                          ContactList& list);
// The domain term over the listed circles, in the reference's order.
void add_domain_term_listed(const LayoutSpec& spec, const DomainFrames& frames, const CircleScene& scene,
                            const ContactList& list, double length_ref, ExteriorPenalty& penalty, Pose& grad);
// The straightforward forms the listed ones are tested against (same value
// and gradient, same order of summation): every circle pair of each given
// part pair, every circle against every boundary.
void add_overlap_term_reference(const CircleScene& scene,
                                const std::vector<std::pair<std::size_t, std::size_t>>& pairs, double length_ref,
                                ExteriorPenalty& penalty, Pose& grad);
void add_domain_term_reference(const LayoutSpec& spec, const CircleScene& scene, double length_ref,
                               ExteriorPenalty& penalty, Pose& grad);
// Near and far pairs: centre distance in the X-Y plane (eq. 13, 14, 18).
void add_pair_distance_term(const LayoutSpec& spec, const Pose& q, double length_ref, ExteriorPenalty& penalty,
                            Pose& grad);
// Near a wall: near_wall_distance <= limit.
void add_near_wall_term(const LayoutSpec& spec, const Pose& q, double length_ref, ExteriorPenalty& penalty,
                        Pose& grad);
// g2, g3: the CoM box, c the CoM in body axes.
void add_com_box_term(const ComBox& rule, const Eigen::Vector3d& com, double length_ref, ExteriorPenalty& penalty,
                      MassSensitivity& sens);

struct ObjectiveTermValue {
  double merit = 0;  // smoothed, normalised by I_ref
  double exact = 0;  //!< [kg*m^2] f with exact absolute values
};
// f = w_p Σ|P| + w_m tr I_C (SPEC §3.3), smoothed by `eta` [kg*m^2].
ObjectiveTermValue add_objective_term(const Objective& objective, const Eigen::Matrix3d& inertia_C, double inertia_ref,
                                      double eta, MassSensitivity& sens);
// Inertia angle in each body plane (angle form, or the moment gap below the
// resolution of layout_quantities.hpp).
void add_inertia_angle_term(const InertiaAngleRule& rule, const Eigen::Matrix3d& inertia_C, double inertia_ref,
                            double eta, double resolution_base, ExteriorPenalty& penalty, MassSensitivity& sens);
// g7 - g11 (stability_terms_with_derivatives).
void add_stability_term(const StabilityRule& rule, const Eigen::Matrix3d& inertia_C, ExteriorPenalty& penalty,
                        MassSensitivity& sens);

// The body planes (a, b) of the products and inertia angles: xy, yz, xz.
inline constexpr int kBodyPlanes[3][2] = {{0, 1}, {1, 2}, {0, 2}};

}  // namespace satlayout::layout
