#include "satlayout/layout/exterior_penalty.hpp"

#include <algorithm>

namespace satlayout::layout {

double ExteriorPenalty::record(double g) {
  if (!(g > 0)) return 0.0;
  sum_ += g * g;
  max_g_ = std::max(max_g_, g);
  return 2 * weight_ * g;
}

double ExteriorPenalty::geometric(double depth, double length_ref) {
  max_overlap_ = std::max(max_overlap_, depth);
  return record(depth / length_ref);
}

double ExteriorPenalty::other(double g) {
  g += margin_;
  if (g > 0) max_other_ = std::max(max_other_, g);
  return record(g);
}

}  // namespace satlayout::layout
