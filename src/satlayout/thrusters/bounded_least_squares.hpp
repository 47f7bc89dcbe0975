#pragma once
// Bounded-variable least squares for allocation: min |A F - b|_2 subject to
// 0 <= F <= u, A 3 x n (Stark & Parker 1995, BVLS: Lawson-Hanson's active-set
// NNLS extended to two-sided bounds). Variables start at their lower bound;
// the one whose gradient most wants to move is freed, the least-squares
// problem is solved over the free set and the step is cut back to the box,
// until the KKT conditions hold. The free columns stay linearly independent,
// so at most 3 are free and every sub-problem is a 3 x k QR solve. Fixed-size
// storage, no heap. The result is always inside the box; its error is zero
// (to round-off) exactly when b is attainable.

#include "satlayout/thrusters/allocation.hpp"

namespace satlayout::thrusters {

// Returns the number of outer iterations; F receives the solution. With
// `start_at_upper`, thrusters flagged true start at their upper bound instead
// of 0 (a warm start, e.g. from the ones study T's greedy pass pinned).
int bounded_least_squares(const TorqueMatrix& A, const ThrustVector& u, const Eigen::Vector3d& b, ThrustVector& F,
                          const bool* start_at_upper = nullptr);

}  // namespace satlayout::thrusters
