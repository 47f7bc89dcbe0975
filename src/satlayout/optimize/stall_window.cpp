#include "satlayout/optimize/stall_window.hpp"

#include <cmath>

namespace satlayout::optimize {

bool StallWindow::stalled(int step, double best_merit, double weight) {
  if (window_ <= 0) return false;
  if (!open_ || weight != weight_ || best_merit < merit_ - tolerance_ * std::abs(merit_)) {
    open_ = true;
    merit_ = best_merit;
    weight_ = weight;
    start_ = step;
    return false;
  }
  return step - start_ >= window_;
}

}  // namespace satlayout::optimize
