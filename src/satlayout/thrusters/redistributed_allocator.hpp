#pragma once
// Study T's redistribution (SPEC §2.2, in the spirit of Jin 2005), completed
// so that it never misses an attainable demand:
//  1. greedy: minimum-norm solution on the active set; thrusters commanded
//     negative are dropped (F = 0), those above F_max pinned at F_max and
//     their torque taken out of the demand; repeat until no bound is broken.
//     Exact for most demands on good layouts, and then returned as is.
//  2. When 1 leaves an error (it misses 3-58 % of attainable demands on
//     random 12-thruster layouts), bounded least squares (BVLS) decides
//     attainability and gives the least-squares answer.
//  3. If the demand is attainable, the minimum-norm solution among all exact
//     ones, min |F|_2 s.t. A F = M, 0 <= F <= F_max, by a semismooth Newton
//     method on its 3-variable dual (F = clamp(A^T y, 0, F_max)), started from
//     the greedy multiplier; kept when it converges to zero error, otherwise
//     the BVLS answer is kept.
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
  // Stage 1; returns the multiplier y of the last active-set solve.
  Eigen::Vector3d greedy(const Eigen::Vector3d& demand, ThrustVector& F) const;
  // Stage 3; true when it reached |A F - M| <= tolerance.
  bool min_norm_exact(const Eigen::Vector3d& demand, Eigen::Vector3d y, ThrustVector& F) const;

  Stage last_stage_ = Stage::greedy;
};

}  // namespace satlayout::thrusters
