#pragma once
// The stall stop of a run: true once the best merit has not fallen by
// `tolerance` (relative) over `window` steps. A new weight of the merit
// (a grown penalty) starts a new window, as merits of different weights do
// not compare; so does restart(). window 0: never stalls.

namespace satlayout::optimize {

class StallWindow {
 public:
  StallWindow(int window, double tolerance) : window_(window), tolerance_(tolerance) {}

  // After a step: the step number, the best merit so far and its weight.
  bool stalled(int step, double best_merit, double weight);
  // The next call opens a new window.
  void restart() { open_ = false; }

 private:
  int window_;
  double tolerance_;
  bool open_ = false;
  double merit_ = 0;
  double weight_ = 0;
  int start_ = 0;
};

}  // namespace satlayout::optimize
