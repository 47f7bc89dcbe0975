// The stall stop of a layout run (optimize/stall_window).
#include <gtest/gtest.h>

#include "satlayout/optimize/stall_window.hpp"

using satlayout::optimize::StallWindow;

TEST(StallWindow, StallsAfterTheWindowWithoutARelativeFall) {
  StallWindow w(10, 1e-2);
  // The first call opens the window wherever the run is (a stage may start late).
  EXPECT_FALSE(w.stalled(150, 100.0, 1));
  EXPECT_FALSE(w.stalled(155, 99.5, 1));  // -0.5 %: not enough, the window stays
  EXPECT_FALSE(w.stalled(159, 99.5, 1));
  EXPECT_TRUE(w.stalled(160, 99.5, 1));
  // A fall of more than 1 % opens a new window from there.
  EXPECT_FALSE(w.stalled(161, 98.0, 1));
  EXPECT_FALSE(w.stalled(170, 98.0, 1));
  EXPECT_TRUE(w.stalled(171, 98.0, 1));
}

TEST(StallWindow, ANewWeightOrARestartOpensANewWindow) {
  StallWindow w(10, 1e-3);
  EXPECT_FALSE(w.stalled(0, 5.0, 1));
  EXPECT_TRUE(w.stalled(10, 5.0, 1));
  // Merits of another penalty weight do not compare: a new window.
  EXPECT_FALSE(w.stalled(11, 50.0, 10));
  EXPECT_FALSE(w.stalled(20, 50.0, 10));
  EXPECT_TRUE(w.stalled(21, 50.0, 10));
  w.restart();
  EXPECT_FALSE(w.stalled(22, 50.0, 10));
  EXPECT_TRUE(w.stalled(32, 50.0, 10));
  // A merit near zero: the relative fall is of the merit's own size.
  StallWindow z(5, 1e-3);
  EXPECT_FALSE(z.stalled(0, 0.0, 1));
  EXPECT_TRUE(z.stalled(5, 0.0, 1));
}

TEST(StallWindow, WindowZeroNeverStalls) {
  StallWindow w(0, 1e-3);
  for (int step = 0; step < 1000; step += 100) EXPECT_FALSE(w.stalled(step, 1.0, 1));
}
