// ParallelFor: every item once, progress on the calling thread with the
// fractions of running items, cancel from either side, first error kept.
#include "tracking/core/parallel_for.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace rgbd::tracking {
namespace {

using std::chrono::milliseconds;

// Waits until `done()`, for a few seconds at most over all its calls: a
// broken ParallelFor then fails the test instead of hanging it.
class Waiter {
 public:
  template <typename Done>
  bool operator()(Done done) const {
    while (!done()) {
      if (std::chrono::steady_clock::now() > deadline_) return false;
      std::this_thread::sleep_for(milliseconds(1));
    }
    return true;
  }

 private:
  const std::chrono::steady_clock::time_point deadline_ =
      std::chrono::steady_clock::now() + std::chrono::seconds(5);
};

TEST(ParallelForTest, EveryItemRunsExactlyOnce) {
  for (const int n : {0, 1, 2, 7, 100}) {
    for (const int threads : {0, 1, 2, 8, n + 3}) {
      std::unique_ptr<std::atomic<int>[]> runs(new std::atomic<int>[n > 0 ? n : 1]);
      for (int i = 0; i < n; ++i) runs[i] = 0;
      int calls = 0;
      const bool finished = ParallelFor(
          n,
          threads,
          [&](int i, const ItemProgress&) {
            ++runs[i];
            return true;
          },
          [&](double) { return ++calls > 0; });
      EXPECT_TRUE(finished) << n << " items, " << threads << " threads";
      for (int i = 0; i < n; ++i) {
        EXPECT_EQ(runs[i], 1) << "item " << i << " of " << n << ", " << threads
                              << " threads";
      }
      // At least once per finished item; none for no item.
      EXPECT_EQ(calls, n) << n << " items, " << threads << " threads";
    }
  }
}

TEST(ParallelForTest, ThreadsAreClampedAndOneRunsInline) {
  const std::thread::id caller = std::this_thread::get_id();
  for (const int threads : {1, 2, 8}) {
    for (const int n : {3, 40}) {
      std::mutex mutex;
      std::set<std::thread::id> ids;
      ParallelFor(n, threads, [&](int, const ItemProgress&) {
        std::this_thread::sleep_for(milliseconds(2));  // so that every worker gets items
        std::lock_guard<std::mutex> lock(mutex);
        ids.insert(std::this_thread::get_id());
        return true;
      });
      EXPECT_LE(static_cast<int>(ids.size()), std::min(threads, n))
          << threads << " " << n;
      if (threads == 1) {
        EXPECT_EQ(ids, std::set<std::thread::id>{caller});
      } else {
        EXPECT_EQ(ids.count(caller), 0u) << "the calling thread only reports progress";
      }
    }
  }
}

TEST(ParallelForTest, ProgressIsMonotoneOnTheCallingThreadAndEndsAtOne) {
  const std::thread::id caller = std::this_thread::get_id();
  for (const int threads : {1, 2, 8}) {
    const int n = 20;
    std::vector<double> values;  // written on the calling thread only
    bool elsewhere = false;
    const bool finished = ParallelFor(
        n,
        threads,
        [&](int i, const ItemProgress& progress) {
          for (const double f : {0.25, 0.5, 0.75}) {
            if (!progress(f)) return false;
            if (i % 3 == 0) std::this_thread::sleep_for(milliseconds(1));
          }
          return true;
        },
        [&](double f) {
          if (std::this_thread::get_id() != caller) elsewhere = true;
          values.push_back(f);
          return true;
        });
    EXPECT_TRUE(finished);
    EXPECT_FALSE(elsewhere) << threads << " threads";
    // Three fractions and the finish of each item, each raising the total.
    EXPECT_EQ(values.size(), 4u * n) << threads << " threads";
    for (std::size_t k = 1; k < values.size(); ++k) {
      EXPECT_GE(values[k], values[k - 1]) << threads << " threads, call " << k;
    }
    ASSERT_FALSE(values.empty());
    EXPECT_EQ(values.back(), 1.0);
    EXPECT_DOUBLE_EQ(values.front(), 0.25 / n) << "one item at a quarter";
  }
}

TEST(ParallelForTest, ProgressIncludesTheFractionsOfRunningItems) {
  // Both items report half and wait until that shows: the overall progress
  // must reach 0.25 and 0.5 while neither has finished.
  for (const int threads : {1, 2}) {
    const Waiter wait;
    std::atomic<bool> seen_half{false};
    std::atomic<int> finished{0};
    std::vector<std::pair<double, int>> values;
    ParallelFor(
        2,
        threads,
        [&](int, const ItemProgress& progress) {
          progress(0.5);
          if (threads > 1) wait([&] { return seen_half.load(); });
          ++finished;
          return true;
        },
        [&](double f) {
          values.emplace_back(f, finished.load());
          if (f >= 0.5 && finished == 0) seen_half = true;
          return true;
        });
    if (threads == 1) {
      // In order: half of item 0, item 0 done, half of item 1, all done.
      EXPECT_EQ(values,
                (std::vector<std::pair<double, int>>{
                    {0.25, 0}, {0.5, 1}, {0.75, 1}, {1.0, 2}}));
    } else {
      ASSERT_GE(values.size(), 2u);
      EXPECT_EQ(values[0], std::make_pair(0.25, 0));
      EXPECT_EQ(values[1], std::make_pair(0.5, 0));
      EXPECT_TRUE(seen_half);
      EXPECT_EQ(values.back().first, 1.0);
    }
  }
}

TEST(ParallelForTest, WeightsScaleTheItems) {
  std::vector<double> values;
  ParallelFor(
      2,
      1,
      [&](int i, const ItemProgress& progress) { return i == 1 || progress(0.5); },
      [&](double f) {
        values.push_back(f);
        return true;
      },
      {3.0, 1.0});
  EXPECT_EQ(values, (std::vector<double>{0.375, 0.75, 1.0}));
  const auto work = [](int, const ItemProgress&) { return true; };
  EXPECT_THROW(ParallelFor(2, 1, work, {}, {1.0}), std::invalid_argument);
  EXPECT_THROW(ParallelFor(2, 1, work, {}, {1.0, -1.0}), std::invalid_argument);
}

TEST(ParallelForTest, CancelFromTheProgressCallback) {
  // The third call cancels. On workers every item holds until it is told,
  // so no item can finish before the cancel and let another one start.
  for (const int threads : {1, 2, 8}) {
    const Waiter wait;
    const int n = 200;
    std::atomic<int> started{0};
    int calls = 0;
    const bool finished = ParallelFor(
        n,
        threads,
        [&](int, const ItemProgress& progress) {
          ++started;
          if (!progress(0.25) || !progress(0.5)) return true;
          if (threads > 1) {
            EXPECT_TRUE(wait([&] { return !progress(0.5); }));
          }
          return true;
        },
        [&](double) { return ++calls < 3; });
    EXPECT_FALSE(finished) << threads << " threads";
    EXPECT_EQ(calls, 3) << "no call after the one that returned false";
    if (threads == 1) {
      EXPECT_EQ(started, 1) << "two fractions and the finish of item 0";
    } else {
      EXPECT_LE(started, threads) << "no new item after the cancel";
    }
  }
}

TEST(ParallelForTest, CancelReachesARunningItem) {
  // Item 0 reports until told to stop; item 1 cancels through the callback.
  const Waiter wait;
  std::atomic<bool> told{false};
  const bool finished = ParallelFor(
      2,
      2,
      [&](int i, const ItemProgress& progress) {
        if (i == 1) return true;
        told = wait([&] { return !progress(0.1); });
        return false;
      },
      [&](double f) { return f < 0.5; });
  EXPECT_FALSE(finished);
  EXPECT_TRUE(told);
}

TEST(ParallelForTest, CancelFromAnItem) {
  // Item 0 cancels; the others hold until they are told.
  for (const int threads : {1, 2, 8}) {
    const Waiter wait;
    const int n = 200;
    std::atomic<int> started{0};
    std::atomic<int> told{0};
    const bool finished =
        ParallelFor(n, threads, [&](int i, const ItemProgress& progress) {
          ++started;
          if (i == 0) return false;
          if (wait([&] { return !progress(0.5); })) ++told;
          return true;
        });
    EXPECT_FALSE(finished) << threads << " threads";
    if (threads == 1) {
      EXPECT_EQ(started, 1);
    } else {
      EXPECT_LE(started, threads) << "no new item after the cancel";
    }
    EXPECT_EQ(told, started - 1) << "every running item is told";
  }
}

TEST(ParallelForTest, TheFirstOfSeveralExceptionsIsRethrown) {
  for (const int threads : {1, 2, 4}) {
    const Waiter wait;
    const int running = std::min(threads, 4);
    std::atomic<int> started{0};
    std::atomic<int> thrown{0};
    try {
      ParallelFor(4, threads, [&](int i, const ItemProgress& progress) -> bool {
        ++started;
        if (i == 0) {
          // Once every worker holds an item, so that several throw.
          EXPECT_TRUE(wait([&] { return started == running; }));
        } else {
          // Throw only once the loop has stopped for item 0's exception.
          EXPECT_TRUE(wait([&] { return !progress(0.1); }));
        }
        ++thrown;
        throw std::runtime_error("item " + std::to_string(i));
      });
      ADD_FAILURE() << "nothing thrown";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "item 0") << threads << " threads";
    }
    EXPECT_EQ(thrown, running) << "every running item still ran";
  }
}

TEST(ParallelForTest, AThrowingProgressCallbackIsRethrownAfterTheWorkersJoin) {
  for (const int threads : {1, 2, 8}) {
    const Waiter wait;
    std::atomic<int> running{0};
    std::atomic<int> started{0};
    std::atomic<int> refused{0};
    int calls = 0;
    try {
      ParallelFor(
          50,
          threads,
          [&](int, const ItemProgress& progress) {
            ++running;
            ++started;
            if (!progress(0.5)) ++refused;
            // Holds until the loop has stopped, then lingers: a ParallelFor
            // that does not wait for its workers returns before this ends.
            if (threads > 1) {
              EXPECT_TRUE(wait([&] { return !progress(0.5); }));
            }
            std::this_thread::sleep_for(milliseconds(20));
            --running;
            return true;
          },
          [&](double) -> bool {
            ++calls;
            throw std::logic_error("from the callback");
          });
      ADD_FAILURE() << "nothing thrown";
    } catch (const std::logic_error& e) {
      EXPECT_EQ(std::string(e.what()), "from the callback");
    }
    EXPECT_EQ(calls, 1) << threads << " threads";
    EXPECT_EQ(running, 0) << "every started item has returned";
    EXPECT_LE(started, threads) << "no new item after the exception";
    if (threads == 1) {
      EXPECT_EQ(refused, 1) << "the item is told at once";
    }
  }
}

}  // namespace
}  // namespace rgbd::tracking
