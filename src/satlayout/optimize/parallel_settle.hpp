#pragma once
// The first n points settled at once on the caller's TBB arena (one on the
// calling thread): merits[k] = settle(points[k]). What the annealing's
// rounds and the ranked descent's batches share; results depend only on
// the points, so on the thread count not at all.

#include <cstddef>
#include <functional>
#include <vector>

#include <tbb/parallel_for.h>

namespace satlayout::optimize {

// settle(k, points[k]): the point's index too (a bound of its own).
inline void settle_in_parallel(std::vector<std::vector<double>>& points, std::size_t n, std::vector<double>& merits,
                               const std::function<double(std::size_t, std::vector<double>&)>& settle) {
  if (n == 1) {
    merits[0] = settle(0, points[0]);
    return;
  }
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t k) { merits[k] = settle(k, points[k]); });
}

inline void settle_in_parallel(std::vector<std::vector<double>>& points, std::size_t n, std::vector<double>& merits,
                               const std::function<double(std::vector<double>&)>& settle) {
  settle_in_parallel(points, n, merits, [&](std::size_t, std::vector<double>& x) { return settle(x); });
}

}  // namespace satlayout::optimize
