#pragma once
// The detail-layout problem as a smooth penalised function (SPEC §3.3,
// eq. 21): φ(q) = f(q)/I_ref + r Σ max(0, g_j(q))², with analytic gradients
// in every component's x, y and rotation. Overlaps are measured with the
// finite circle method (circle_cover.hpp); every constraint is normalised
// (lengths by L_ref, inertias by I_ref, stability terms are dimensionless)
// so that one penalty weight r fits all. Knows nothing of the algorithms
// that minimise it (optimize/). Each constraint family is a term
// (penalty_terms.hpp) summed here; the quantities the verifier checks are
// defined once in layout_quantities.hpp.

#include "satlayout/core/rng.hpp"
#include "satlayout/layout/circle_cover.hpp"
#include "satlayout/layout/layout_spec.hpp"
#include "satlayout/layout/penalty_terms.hpp"

#include <cstdint>
#include <vector>

namespace satlayout::layout {

struct Evaluation {
  double merit = 0;          // φ
  double objective = 0;      //!< [kg*m^2] f with exact absolute values
  double penalty_sum = 0;    // Σ max(0, g)² (normalised constraints)
  double max_violation = 0;  // max g (normalised), 0 when all hold
  double max_overlap = 0;    //!< [m] deepest circle penetration / domain excess (geometric g)
  double max_other = 0;      // max of the other normalised g (with the margin), 0 when all hold
};

// Two exchanges at once: pairs[first] and pairs[second] (first < second).
struct DoubleExchange {
  std::size_t first = 0, second = 0;
  double after = 0;  //!< [kg*m^2] f with both exchanged
};

struct SwapObjectives {
  double now = 0;             //!< [kg*m^2] f at the pose
  std::vector<double> after;  //!< [kg*m^2] f with each pair exchanged
  std::vector<DoubleExchange> doubles;  // see objective_after_swaps
};

class LayoutProblem {
 public:
  explicit LayoutProblem(LayoutSpec spec);

  const LayoutSpec& spec() const { return spec_; }
  double length_scale() const { return length_ref_; }   //!< [m] L_ref
  double inertia_scale() const { return inertia_ref_; } //!< [kg*m^2] I_ref

  // The continuous variables: x, y of every component not fixed in place,
  // the angle of every component with free rotation.
  std::size_t dimension() const { return var_index_.size(); }
  void to_variables(const Pose& q, std::vector<double>& x) const;
  void from_variables(const std::vector<double>& x, Pose& q) const;
  const std::vector<double>& lower_bounds() const { return lower_; }
  const std::vector<double>& upper_bounds() const { return upper_; }
  // Moves x into the bounds; true when it moved anything. (An unbounded
  // local solve may end outside them: only on an infeasible layout, since
  // each outline lies within its bounds.)
  bool clamp_to_bounds(std::vector<double>& x) const;

  // φ and, when grad_q is given, ∂φ/∂q for every pose entry. `margin`
  // (normalised) tightens the non-geometric constraints (g + margin <= 0):
  // the exact check has no tolerance on them, and a penalty minimum sits
  // just outside an active constraint. `objective_weight` scales the
  // objective's share of φ (0: the constraints alone, the feasibility phase
  // of optimize/layout_optimizer); Evaluation::objective stays the exact f.
  // Safe to call from several threads at once: scratch buffers are per
  // thread (layout_problem.cpp), and results do not depend on them.
  double evaluate(const Pose& q, double penalty, Pose* grad_q, Evaluation* detail = nullptr,
                  double margin = 0, double objective_weight = 1) const;
  // φ over the continuous variables, the rest of the pose taken from `base`.
  double merit(const std::vector<double>& x, const Pose& base, double penalty, std::vector<double>* grad,
               double margin = 0, double objective_weight = 1) const;

  // The exact objective f [kg*m^2] of pose q (`now`, as evaluate's) and of q
  // with the positions of each pair's two parts exchanged, one pair at a
  // time (swap_positions): the mass properties updated by the two moved
  // masses, no geometry, so a whole neighbourhood is ranked for the cost of
  // about one evaluation.
  // With `double_com_allowance` >= 0 [m] and a CoM box, also every two
  // disjoint pairs exchanged at once whose CoM ends at most that far outside
  // the box (or no farther than the pose's own CoM, if that is farther):
  // two exchanges whose CoM shifts cancel, where either alone would move
  // the CoM out (docs/layout.md, "Double exchanges").
  SwapObjectives objective_after_swaps(const Pose& q, const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                       double double_com_allowance = -1) const;

  // Circles of component i in the face plane at pose q.
  std::vector<Circle> world_circles(std::size_t i, const Pose& q) const;

  // A start pose: given positions kept, the others drawn inside their domains.
  Pose random_pose(Rng& rng) const;
  // An annealing move: relocate one movable component, swap two on a face,
  // or jitter one (positions and, where allowed, rotations).
  void random_move(Pose& q, Rng& rng) const;
  bool has_moves() const { return !movable_.empty(); }
  // Parts whose position or angle is free (what the auto settings of the
  // algorithm are chosen by: optimize/layout_algorithm_settings.hpp).
  std::size_t movable_parts() const { return movable_.size(); }

 private:
  // The straightforward evaluation and the counters that tests and
  // benchmarks compare the pruned one with (layout/internal/layout_problem_probe.hpp).
  friend struct LayoutProblemProbe;
  void random_place(std::size_t i, Pose& q, Rng& rng) const;
  struct Workspace;                       // per-thread scratch of evaluate (layout_problem.cpp)
  static Workspace& thread_workspace();
  // Part pairs of a face whose bounding circles, each grown by `pad`, meet.
  template <class Visit>
  void for_each_candidate_pair(const Pose& q, Workspace& ws, Visit&& visit, double pad = 0) const;
  // Whether the thread's contact list, built for this problem, can be
  // updated at q rather than built whole: few parts left their drift
  // allowance (those into ws.drifted, every part's drift into ws.drift).
  bool few_parts_drifted(const Pose& q, Workspace& ws) const;
  // That update (update_contact_list, update_boundary_list) at q.
  void update_contacts(const Pose& q, Workspace& ws) const;
  double evaluate_with(const Pose& q, double penalty, Pose* grad_q, Evaluation* detail, double margin,
                       double objective_weight, Workspace& ws, bool reference) const;
  // Of evaluate_with: the overlap, domain, pair-distance and near-wall terms
  // at q (every part pair and circle when `reference`); the gradient of the
  // mass terms (sens at CoM c) back to every pose entry.
  void add_placement_terms(const Pose& q, Workspace& ws, bool reference, ExteriorPenalty& penalty, Pose& gq) const;
  void add_mass_gradient(const Pose& q, const MassSensitivity& sens, const Eigen::Vector3d& c,
                         const std::vector<Eigen::Matrix3d>& own_inertia, Pose& gq) const;
  // First moment F and inertia IO about the origin (fixed parts included) at
  // pose q, each part turned by turn[i] = (cos, sin); own_inertia[i]: part
  // i's own inertia in body axes.
  void mass_moments(const Pose& q, const std::vector<Eigen::Vector2d>& turn, std::vector<Eigen::Matrix3d>& own_inertia,
                    Eigen::Vector3d& F, Eigen::Matrix3d& IO) const;

  LayoutSpec spec_;
  // Names this problem's geometry for the per-thread contact lists (a copy
  // shares it: the same circles).
  std::uint64_t id_ = 0;
  double contact_skin_ = 0;  //!< [m] of the contact lists (ContactList)
  double length_ref_ = 1;
  double inertia_ref_ = 1;
  std::vector<std::vector<LocalCircle>> circles_;
  std::vector<double> bound_radius_;              // of each component's circles about its centre
  std::vector<Eigen::Vector2d> half_extent_;      // of each component's circles in its frame
  std::vector<std::vector<std::size_t>> by_face_;  // component indices of each domain
  DomainFrames domain_frames_;                    // rotations of each domain's outline and keep-outs
  std::vector<std::size_t> var_index_;             // pose index of each variable
  std::vector<double> lower_, upper_;
  std::vector<std::size_t> movable_;
  // Fixed masses: total, first moment and inertia about the origin (body axes).
  double fixed_mass_ = 0;
  Eigen::Vector3d fixed_first_moment_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d fixed_inertia_O_ = Eigen::Matrix3d::Zero();
  std::vector<Eigen::Vector3d> own_inertia_P_;  // diagonal of each component's own inertia
  std::vector<double> z_;                       // each component's CoM height
  double total_mass_ = 0;
  double moment_resolution_base_ = 0;  //!< [kg*m^2] 2 m L tol (layout_quantities.hpp)
};

}  // namespace satlayout::layout
