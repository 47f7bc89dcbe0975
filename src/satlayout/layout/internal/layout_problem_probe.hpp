#pragma once
// Internal (not part of the library's interface, not installed): what tests
// and benchmarks look at inside a LayoutProblem to check its pruned
// evaluation against the straightforward one. Implemented in
// layout/layout_problem.cpp (a friend of the class).

#include "satlayout/layout/layout_problem.hpp"

#include <cstddef>
#include <cstdint>

namespace satlayout::layout {

// How the evaluations on a thread (not the reference ones) came by their
// contact lists: kept, updated for a few drifted parts, built whole.
struct ContactListCounts {
  std::uint64_t kept = 0, updated = 0, built = 0;
};

struct LayoutProblemProbe {
  // The same φ as LayoutProblem::evaluate computed the straightforward way
  // (every part pair of a face, every circle against every boundary, fresh
  // buffers).
  static double evaluate_reference(const LayoutProblem& problem, const Pose& q, double penalty, Pose* grad_q,
                                   Evaluation* detail = nullptr, double margin = 0, double objective_weight = 1);
  // Part pairs the broad phase passes on to the circle test at q.
  static std::size_t candidate_pairs(const LayoutProblem& problem, const Pose& q);
  // Counted over every problem since the calling thread started.
  static ContactListCounts thread_contact_list_counts();
};

}  // namespace satlayout::layout
