#pragma once
// Study T's redistribution (SPEC §2.2, in the spirit of Jin 2005), completed
// so that it never misses an attainable demand:
//  1. greedy: minimum-norm solution on the active set; thrusters commanded
//     negative are dropped (F = 0), those above F_max pinned at F_max and
//     their torque taken out of the demand; repeat until no bound is broken.
//     Exact for most demands on good layouts, and then returned as is.
//  2. When 1 leaves an error (on random 12-thruster cube layouts it misses
//     3.5-23 % of the attainable demands, docs/thrusters.md), bounded least
//     squares (BVLS) decides attainability and gives the least-squares answer.
//  3. If the demand is attainable, the minimum-norm solution among all exact
//     ones, min |F|_2 s.t. A F = M, 0 <= F <= F_max: a primal active-set QP
//     started from the BVLS point (feasible, exact), adding the bound that
//     blocks each step and releasing the bound whose multiplier has the wrong
//     sign; every iterate stays exact. Kept if it ends with zero error (it
//     does unless round-off piles up), otherwise the BVLS answer is kept.
// Always 0 <= F <= F_max. Fixed-size storage, no heap.

#include "satlayout/thrusters/allocation.hpp"

namespace satlayout::thrusters {

class RedistributedAllocator final : public Allocator {
 public:
  RedistributedAllocator(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max);

  // Which stage produced the last answer (for tests and diagnostics).
  enum class Stage { greedy, min_norm, least_squares };
  Stage last_stage() const { return last_stage_; }

 private:
  void do_allocate(const Eigen::Vector3d& demand, AllocationResult& out) override;
  // Stage 1; flags the thrusters it pinned at F_max.
  void greedy(const Eigen::Vector3d& demand, ThrustVector& F, bool* pinned) const;
  // Stage 3 from the exact, feasible F; true when it ends exact.
  bool min_norm_exact(const Eigen::Vector3d& demand, ThrustVector& F) const;

  Eigen::Matrix3d gram_all_;  //!< sum of a_i a_i^T over the usable thrusters

  Stage last_stage_ = Stage::greedy;
};

}  // namespace satlayout::thrusters
