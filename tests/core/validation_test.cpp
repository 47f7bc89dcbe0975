#include "satlayout/core/validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace satlayout;

TEST(Violations, CollectsEveryBrokenRuleAndThrowsThemTogether) {
  Violations v;
  EXPECT_TRUE(v.require_positive("a", 1, "m"));
  EXPECT_FALSE(v.require_positive("b", -2, "m"));
  EXPECT_FALSE(v.require_non_negative("c", -1));
  EXPECT_FALSE(v.require_finite("d", std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(v.require_at_least("e", 3, 5));
  v.add("f", "x", "a rule of its own");
  ASSERT_EQ(v.issues().size(), 5u);
  try {
    v.throw_if_any();
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 5u);
    EXPECT_EQ(std::string(e.what()),
              "b = -2: must be positive (m)\n"
              "c = -1: must not be negative\n"
              "d = inf: must be a finite number\n"
              "e = 3: must be at least 5\n"
              "f = x: a rule of its own");
    // The first issue is what a single-rule error said.
    EXPECT_EQ(e.where().key, "b");
    EXPECT_EQ(e.rule(), "must be positive (m)");
  }
}

TEST(Violations, NothingBrokenThrowsNothing) {
  Violations v;
  v.require_finite("a", Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(v.empty());
  EXPECT_NO_THROW(v.throw_if_any());
}

TEST(Violations, AbsorbsTheIssuesOfAnotherValidateAndNamesItsFile) {
  Violations v("mission.yaml");
  v.add("seed", "-1", "must not be negative");
  v.absorb([] {
    Violations inner;
    inner.add("lbfgs.memory", "0", "must be at least 1");
    inner.add("lbfgs.max_evaluations", "0", "must be at least 1");
    inner.throw_if_any();
  });
  v.absorb([] {});  // nothing thrown, nothing kept
  ASSERT_EQ(v.issues().size(), 3u);
  EXPECT_EQ(v.issues()[0].where.file, "mission.yaml");
  EXPECT_EQ(v.issues()[2].where.key, "lbfgs.max_evaluations");
}

TEST(Validation, TheThrowingFormsUseTheSameRules) {
  try {
    require_positive("control.period", 0, "s");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "control.period = 0: must be positive (s)");
  }
  EXPECT_NO_THROW(require_at_least("n", 5, 5));
  EXPECT_THROW(require_finite("v", Eigen::Vector3d(0, std::nan(""), 0)), InputError);
}
