// The descent over a ranked neighbourhood (optimize/ranked_descent), on an
// assignment problem whose optimum is known: values on weighted slots, merit
// Σ w_k x_k, moves = exchanges of two slots. By the rearrangement
// inequality the minimum puts the largest value on the smallest weight.
#include <gtest/gtest.h>

#include "satlayout/core/error.hpp"
#include "satlayout/optimize/ranked_descent.hpp"

#include <algorithm>
#include <atomic>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <utility>
#include <vector>

namespace {

using satlayout::optimize::RankedDescentHooks;
using satlayout::optimize::RankedDescentOptions;
using satlayout::optimize::ranked_descent;

struct Assignment {
  std::vector<double> w{3, 1, 4, 1.5, 9, 2.6, 5, 3.5};
  std::vector<std::pair<std::size_t, std::size_t>> swaps;
  Assignment() {
    for (std::size_t a = 0; a < w.size(); ++a)
      for (std::size_t b = a + 1; b < w.size(); ++b) swaps.emplace_back(a, b);
  }
  // x: the slots' values, then the id of the last move applied (so a settle knows it).
  double merit(const std::vector<double>& x) const {
    double m = 0;
    for (std::size_t k = 0; k < w.size(); ++k) m += w[k] * x[k];
    return m;
  }
  double optimum(std::vector<double> x) const {
    x.pop_back();
    std::vector<double> ws = w;
    std::sort(x.begin(), x.end());
    std::sort(ws.begin(), ws.end(), std::greater<>());
    return std::inner_product(x.begin(), x.end(), ws.begin(), 0.0);
  }
  RankedDescentHooks hooks() const {
    RankedDescentHooks h;
    h.apply = [this](std::vector<double>& x, std::size_t id) {
      std::swap(x[swaps[id].first], x[swaps[id].second]);
      x.back() = static_cast<double>(id);
    };
    h.rank = [this](const std::vector<double>& x) {
      std::vector<std::pair<double, std::size_t>> gain;
      for (std::size_t id = 0; id < swaps.size(); ++id) {
        const auto [a, b] = swaps[id];
        const double d = (w[a] - w[b]) * (x[b] - x[a]);  // merit change of the exchange
        if (d < 0) gain.emplace_back(d, id);
      }
      std::stable_sort(gain.begin(), gain.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
      std::vector<std::size_t> ids;
      for (const auto& g : gain) ids.push_back(g.second);
      return ids;
    };
    h.settle = [this](std::vector<double>& x) { return merit(x); };
    return h;
  }
  // The same with a settle that refuses every exchange whose id is a multiple of 3.
  RankedDescentHooks hooks_refusing_every_third() const {
    RankedDescentHooks h = hooks();
    h.settle = [this](std::vector<double>& x) {
      const auto id = static_cast<std::size_t>(x.back());
      return id % 3 == 0 ? 1e9 : merit(x);
    };
    return h;
  }
};

const std::vector<double> kStart{1, 2, 3, 4, 5, 6, 7, 8, -1};

TEST(RankedDescent, ReachesTheRearrangementOptimumWhenEveryMoveSettles) {
  const Assignment p;
  RankedDescentOptions o;
  o.max_tries = 1000;
  const auto r = ranked_descent(kStart, p.merit(kStart), p.hooks(), o);
  EXPECT_NEAR(r.merit, p.optimum(kStart), 1e-12);
  EXPECT_DOUBLE_EQ(r.merit, p.merit(r.best));
  EXPECT_LT(r.merit, p.merit(kStart));
  EXPECT_GT(r.taken.size(), 0u);
  EXPECT_EQ(static_cast<std::size_t>(r.tries), r.taken.size());  // the best-ranked exchange always lowers this merit
  EXPECT_EQ(r.dropped, 0);
}

TEST(RankedDescent, ExaminesTheSameMovesWhateverTheBatch) {
  // A settle that refuses some exchanges, so batches have moves to drop.
  const Assignment p;
  const auto hooks = p.hooks_refusing_every_third();
  RankedDescentOptions o;
  o.max_tries = 1000;
  const auto one = ranked_descent(kStart, p.merit(kStart), hooks, o);
  for (int c : {2, 3, 7}) {
    o.candidates = c;
    const auto many = ranked_descent(kStart, p.merit(kStart), hooks, o);
    EXPECT_EQ(many.best, one.best) << c;
    EXPECT_EQ(many.tries, one.tries) << c;
    EXPECT_EQ(many.taken.size(), one.taken.size()) << c;
    EXPECT_GT(many.dropped, 0) << c;
  }
  EXPECT_EQ(one.dropped, 0);
  EXPECT_GT(static_cast<std::size_t>(one.tries), one.taken.size());
}

TEST(RankedDescent, NeverSettlesAFailedMoveAgainAndEndsWhenAllFailed) {
  const Assignment p;
  auto hooks = p.hooks();
  std::map<std::size_t, int> settles;
  std::mutex m;
  hooks.settle = [&](std::vector<double>& x) {
    const auto id = static_cast<std::size_t>(x.back());
    const std::lock_guard lock(m);
    ++settles[id];
    return id % 2 == 0 ? 1e9 : p.merit(x);  // even ids always fail
  };
  RankedDescentOptions o;
  o.max_tries = 1000;
  const auto r = ranked_descent(kStart, p.merit(kStart), hooks, o);
  int failed = 0;
  for (const auto& [id, n] : settles)
    if (id % 2 == 0) {
      EXPECT_EQ(n, 1) << id;
      ++failed;
    }
  EXPECT_GT(failed, 0);
  EXPECT_EQ(static_cast<std::size_t>(r.tries), r.taken.size() + static_cast<std::size_t>(failed));
  // At the end no ranked exchange of an odd id is left to lower the merit.
  for (std::size_t id : p.hooks().rank(r.best)) EXPECT_EQ(id % 2, 0u) << id;
  EXPECT_GT(r.merit, p.optimum(kStart));  // the refused exchanges were needed
}

TEST(RankedDescent, StopsAtItsTriesOrWhenProgressSaysSo) {
  const Assignment p;
  RankedDescentOptions o;
  o.max_tries = 2;
  o.candidates = 4;  // a batch never outgrows the tries left
  auto hooks = p.hooks();
  std::atomic<int> settles = 0;
  hooks.settle = [&](std::vector<double>& x) {
    ++settles;
    return p.merit(x);
  };
  auto r = ranked_descent(kStart, p.merit(kStart), hooks, o);
  EXPECT_EQ(r.tries, 2);
  EXPECT_EQ(r.taken.size(), 2u);
  // Batch 1: two settled, the first taken, one dropped; batch 2: the one try left.
  EXPECT_EQ(r.dropped, 1);
  EXPECT_EQ(settles.load(), r.tries + r.dropped);
  EXPECT_GT(r.merit, p.optimum(kStart));

  o.max_tries = 1000;
  o.candidates = 1;
  hooks = p.hooks();
  int calls = 0;
  hooks.progress = [&](int tries, double merit) {
    ++calls;
    EXPECT_EQ(tries, calls);
    EXPECT_LT(merit, p.merit(kStart));
    return calls < 3;
  };
  r = ranked_descent(kStart, p.merit(kStart), hooks, o);
  EXPECT_EQ(r.tries, 3);
  EXPECT_EQ(r.taken.size(), 3u);

  o.max_tries = 0;
  r = ranked_descent(kStart, p.merit(kStart), p.hooks(), o);
  EXPECT_EQ(r.tries, 0);
  EXPECT_EQ(r.best, kStart);
}

TEST(RankedDescent, ASettleThatGivesUpOnlyWhatWouldFailLeavesTheDescentAsItWas) {
  // settle_below is told the merit a move must end below: an oracle that
  // gives up (+inf) exactly on the moves the plain settle would see fail
  // leaves every examined move, the result and the counts as they were.
  const Assignment p;
  const auto plain = p.hooks_refusing_every_third();
  RankedDescentOptions o;
  o.max_tries = 1000;
  o.candidates = 2;
  const auto ref = ranked_descent(kStart, p.merit(kStart), plain, o);
  auto early = plain;
  std::atomic<int> bounds_seen = 0;
  early.settle_below = [&](std::vector<double>& x, double bound) {
    const double m = plain.settle(x);
    ++bounds_seen;
    EXPECT_LE(bound, p.merit(kStart));  // never above the current merit
    return m < bound ? m : std::numeric_limits<double>::infinity();
  };
  const auto r = ranked_descent(kStart, p.merit(kStart), early, o);
  EXPECT_EQ(r.best, ref.best);
  EXPECT_EQ(r.tries, ref.tries);
  EXPECT_EQ(r.taken.size(), ref.taken.size());
  EXPECT_EQ(r.dropped, ref.dropped);
  EXPECT_EQ(ref.given_up, 0);
  EXPECT_EQ(static_cast<std::size_t>(r.given_up), static_cast<std::size_t>(r.tries) - r.taken.size());
  EXPECT_GT(r.given_up, 0);
  EXPECT_EQ(bounds_seen.load(), r.tries + r.dropped);  // used in place of settle

  // Giving up on everything takes nothing.
  early.settle_below = [](std::vector<double>&, double) { return std::numeric_limits<double>::infinity(); };
  const auto none = ranked_descent(kStart, p.merit(kStart), early, o);
  EXPECT_TRUE(none.taken.empty());
  EXPECT_EQ(none.best, kStart);
  EXPECT_EQ(none.given_up, none.tries);
  EXPECT_GT(none.tries, 0);
}

TEST(RankedDescent, RejectsBadOptions) {
  const Assignment p;
  auto bad = [&](auto change) {
    RankedDescentOptions o;
    change(o);
    EXPECT_THROW(ranked_descent(kStart, 0, p.hooks(), o), satlayout::InputError);
  };
  bad([](RankedDescentOptions& o) { o.max_tries = -1; });
  bad([](RankedDescentOptions& o) { o.candidates = 0; });
  bad([](RankedDescentOptions& o) { o.candidates = 65; });
  bad([](RankedDescentOptions& o) { o.improvement = -1; });
}

}  // namespace
