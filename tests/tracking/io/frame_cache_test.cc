#include "tracking/io/frame_cache.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "tracking/core/data_error.h"

namespace rgbd::tracking {
namespace {

// A frame of 10x10 colour (300 bytes) + 10x10 depth (200 bytes) whose first
// depth value is its index, so that a frame mixed up with another shows.
constexpr std::size_t kFrameBytes = 500;

RgbdFrame MakeFrame(int index, int rows = 10) {
  RgbdFrame frame;
  frame.index = index;
  frame.color = cv::Mat(rows, 10, CV_8UC3, cv::Scalar(index % 256, 0, 0));
  frame.depth = cv::Mat(rows, 10, CV_16UC1, cv::Scalar(index % 65536));
  return frame;
}

// Counts its calls, per index; optionally fails or waits on some indices.
class CountingLoader {
 public:
  FrameCache::Loader Loader() {
    return [this](int index) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++calls_;
        ++loads_[index];
      }
      if (fail_ && fail_(index))
        throw DataError("frame_" + std::to_string(index) + ".png", "bad");
      if (delay_.count() > 0) std::this_thread::sleep_for(delay_);
      return MakeFrame(index, rows_ ? rows_(index) : 10);
    };
  }
  int calls() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return calls_;
  }
  bool Loaded(int index) const { return Loads(index) > 0; }
  int Loads(int index) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = loads_.find(index);
    return it == loads_.end() ? 0 : it->second;
  }

  std::function<bool(int)> fail_;
  std::function<int(int)> rows_;
  std::chrono::milliseconds delay_{0};

 private:
  mutable std::mutex mutex_;
  int calls_ = 0;
  std::map<int, int> loads_;
};

// Polls `condition` for up to 10 s: the prefetcher is a thread, and only
// whether it gets there is asserted, never how fast.
bool Eventually(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return condition();
}

FrameCacheOptions Options(std::size_t frames_in_budget, int ahead = 4, int behind = 2) {
  FrameCacheOptions options;
  options.budget_bytes = frames_in_budget * kFrameBytes;
  options.prefetch_ahead = ahead;
  options.prefetch_behind = behind;
  return options;
}

TEST(FrameCacheTest, LongSequenceOpensWithoutReadingIt) {
  CountingLoader loader;
  FrameCache cache(10000, loader.Loader(), Options(100, 12, 4));
  EXPECT_EQ(loader.calls(), 0) << "nothing is read before the first Get";
  const auto frame = cache.Get(0);
  EXPECT_EQ(frame->index, 0);
  // Frame 0 and then at most the 12 ahead (there is nothing behind frame 0).
  ASSERT_TRUE(Eventually([&] { return cache.Contains(12); }));
  EXPECT_LE(loader.calls(), 13);
  EXPECT_FALSE(loader.Loaded(13));
  EXPECT_EQ(cache.length(), 10000);
}

TEST(FrameCacheTest, WithoutPrefetchOnlyWhatIsAskedForIsRead) {
  CountingLoader loader;
  FrameCacheOptions options = Options(10);
  options.prefetch = false;
  FrameCache cache(100, loader.Loader(), options);
  cache.Get(5);
  cache.Get(5);
  cache.Get(6);
  EXPECT_EQ(loader.calls(), 2);
  const FrameCache::Stats stats = cache.stats();
  EXPECT_EQ(stats.hits, 1);
  EXPECT_EQ(stats.misses, 2);
  EXPECT_EQ(stats.prefetched, 0);
  EXPECT_EQ(cache.BytesUsed(), 2 * kFrameBytes);
  EXPECT_EQ(cache.FramesCached(), 2);
}

TEST(FrameCacheTest, ReturnsTheFrameAskedFor) {
  CountingLoader loader;
  FrameCache cache(50, loader.Loader(), Options(8));
  for (int i : {3, 4, 17, 16, 49, 0}) {
    const auto frame = cache.Get(i);
    EXPECT_EQ(frame->index, i);
    EXPECT_EQ(frame->depth.at<uint16_t>(0, 0), i);
  }
}

TEST(FrameCacheTest, LeastRecentlyUsedFrameIsEvictedFirst) {
  CountingLoader loader;
  FrameCacheOptions options = Options(3);
  options.prefetch = false;
  FrameCache cache(100, loader.Loader(), options);
  cache.Get(10);
  cache.Get(20);
  cache.Get(30);
  cache.Get(10);  // 20 is now the least recently used
  cache.Get(40);
  EXPECT_TRUE(cache.Contains(10));
  EXPECT_FALSE(cache.Contains(20));
  EXPECT_TRUE(cache.Contains(30));
  EXPECT_TRUE(cache.Contains(40));
  EXPECT_EQ(cache.stats().evicted, 1);
}

TEST(FrameCacheTest, NeverOverBudgetWhileScrubbingEveryFrame) {
  CountingLoader loader;
  const std::size_t budget_frames = 10;
  FrameCache cache(10000, loader.Loader(), Options(budget_frames, 12, 4));
  const std::size_t budget = budget_frames * kFrameBytes;
  std::size_t most = 0;
  for (int i = 0; i < 10000; ++i) {
    ASSERT_EQ(cache.Get(i)->index, i);
    const std::size_t used = cache.BytesUsed();
    most = std::max(most, used);
    ASSERT_LE(used, budget) << "after Get(" << i << ")";
  }
  for (int i = 9999; i >= 0; i -= 7) {
    ASSERT_EQ(cache.Get(i)->index, i);
    ASSERT_LE(cache.BytesUsed(), budget) << "after Get(" << i << ")";
  }
  EXPECT_GT(most, budget / 2) << "the budget is used";
  EXPECT_GT(cache.stats().evicted, 9000);
}

TEST(FrameCacheTest, NeverOverBudgetWithFramesOfVaryingSize) {
  CountingLoader loader;
  // 1 to 4 units of 10 rows: the prefetcher's size guess is often wrong.
  loader.rows_ = [](int index) { return 10 * (1 + (index * 7) % 4); };
  FrameCache cache(2000, loader.Loader(), Options(12, 8, 3));
  const std::size_t budget = 12 * kFrameBytes;
  std::mt19937 rng(7);
  int index = 0;
  for (int step = 0; step < 3000; ++step) {
    index = std::clamp(index + static_cast<int>(rng() % 7) - 2, 0, 1999);
    ASSERT_EQ(cache.Get(index)->index, index);
    ASSERT_LE(cache.BytesUsed(), budget) << "step " << step;
  }
}

TEST(FrameCacheTest, FrameLargerThanTheBudgetIsStillReturnedAndKeptAlone) {
  CountingLoader loader;
  loader.rows_ = [](int index) { return index == 5 ? 100 : 10; };  // frame 5: 5000 bytes
  FrameCacheOptions options = Options(4);
  options.prefetch = false;
  FrameCache cache(10, loader.Loader(), options);
  cache.Get(1);
  cache.Get(2);
  const auto big = cache.Get(5);
  EXPECT_EQ(big->color.rows, 100);
  EXPECT_EQ(cache.FramesCached(), 1);
  EXPECT_EQ(cache.BytesUsed(), 10 * kFrameBytes);
  cache.Get(5);
  EXPECT_EQ(loader.calls(), 3) << "asking again is a hit";
  cache.Get(6);
  EXPECT_FALSE(cache.Contains(5));
  EXPECT_LE(cache.BytesUsed(), 4 * kFrameBytes);
}

TEST(FrameCacheTest, PrefetchMakesTheNextFramesHits) {
  CountingLoader loader;
  FrameCache cache(1000, loader.Loader(), Options(20, 6, 2));
  cache.Get(100);
  cache.Get(101);  // direction: forward
  ASSERT_TRUE(Eventually([&] {
    for (int i = 102; i <= 107; ++i) {
      if (!cache.Contains(i)) return false;
    }
    return true;
  }));
  const long hits = cache.stats().hits;
  for (int i = 102; i <= 105; ++i) EXPECT_EQ(cache.Get(i)->index, i);
  EXPECT_EQ(cache.stats().hits, hits + 4);
  EXPECT_GE(cache.stats().prefetched, 6);
  for (int i = 100; i <= 105; ++i) EXPECT_EQ(loader.Loads(i), 1) << i;
}

TEST(FrameCacheTest, GetOfAFrameBeingPrefetchedWaitsInsteadOfReadingItTwice) {
  CountingLoader loader;
  loader.delay_ = std::chrono::milliseconds(20);
  FrameCache cache(100, loader.Loader(), Options(20, 3, 0));
  cache.Get(0);
  ASSERT_TRUE(Eventually([&] { return loader.Loaded(1); }));  // now in flight
  EXPECT_EQ(cache.Get(1)->index, 1);
  EXPECT_EQ(cache.Get(2)->index, 2);
  EXPECT_EQ(loader.Loads(1), 1);
  EXPECT_EQ(loader.Loads(2), 1);
  EXPECT_EQ(cache.stats().misses, 1) << "only frame 0 was read by Get";
}

// Several prefetch threads decode frames side by side (a PNG pair takes
// ~20 ms: one thread alone would fall behind a held F key).
TEST(FrameCacheTest, PrefetchThreadsLoadFramesSideBySide) {
  for (int threads : {1, 2}) {
    std::mutex mutex;
    int active = 0, most = 0, loaded = 0;
    const FrameCache::Loader load = [&](int index) {
      if (index > 0) {  // frame 0 is the Get's own read
        std::lock_guard<std::mutex> lock(mutex);
        most = std::max(most, ++active);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      std::lock_guard<std::mutex> lock(mutex);
      if (index > 0) --active, ++loaded;
      return MakeFrame(index);
    };
    FrameCacheOptions options = Options(20, 4, 0);
    options.prefetch_threads = threads;
    {
      FrameCache cache(100, load, options);
      cache.Get(0);
      ASSERT_TRUE(Eventually([&] {
        std::lock_guard<std::mutex> lock(mutex);
        return loaded >= 4;
      }));
      for (int i = 1; i <= 4; ++i) EXPECT_EQ(cache.Get(i)->index, i);
    }
    EXPECT_EQ(most, threads) << threads << " prefetch thread(s)";
  }
  FrameCacheOptions none = Options(20);
  none.prefetch_threads = 0;
  EXPECT_FALSE(none.Check());
}

#ifdef __linux__
// The prefetch threads run niced by prefetch_nice (the nice value is per
// thread on Linux), and still prefetch.
TEST(FrameCacheTest, PrefetchThreadsRunAtTheLowerPriorityAskedFor) {
  const int own = getpriority(PRIO_PROCESS, 0);
  for (int nice : {0, 7}) {
    std::mutex mutex;
    std::vector<int> seen;
    const FrameCache::Loader load = [&](int index) {
      if (index > 0) {
        const auto tid = static_cast<id_t>(syscall(SYS_gettid));
        std::lock_guard<std::mutex> lock(mutex);
        seen.push_back(getpriority(PRIO_PROCESS, tid));
      }
      return MakeFrame(index);
    };
    FrameCacheOptions options = Options(20, 3, 0);
    options.prefetch_nice = nice;
    FrameCache cache(100, load, options);
    cache.Get(0);
    ASSERT_TRUE(Eventually([&] { return cache.Contains(1) && cache.Contains(2) && cache.Contains(3); }));
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_FALSE(seen.empty());
    for (int value : seen) EXPECT_EQ(value, std::min(19, own + nice)) << "prefetch_nice " << nice;
    EXPECT_EQ(getpriority(PRIO_PROCESS, 0), own) << "the caller's thread is left alone";
  }
  for (int bad : {-1, 20}) {
    FrameCacheOptions options;
    options.prefetch_nice = bad;
    EXPECT_FALSE(options.Check()) << bad;
  }
}
#endif

TEST(FrameCacheTest, ScrubbingBackPrefetchesBehind) {
  CountingLoader loader;
  FrameCache cache(1000, loader.Loader(), Options(20, 6, 2));
  cache.Get(500);
  cache.Get(499);  // direction: backward
  ASSERT_TRUE(Eventually([&] {
    for (int i = 493; i <= 498; ++i) {
      if (!cache.Contains(i)) return false;
    }
    return true;
  }));
  // 493..497 were in no window before Get(499) turned back (the prefetcher
  // may have read 501..506 ahead of 500 meanwhile). The frames just passed
  // are kept behind, in this direction; 492 is in no window at all.
  EXPECT_TRUE(Eventually([&] { return cache.Contains(500) && cache.Contains(501); }));
  EXPECT_FALSE(loader.Loaded(492));
  const long misses = cache.stats().misses;
  for (int i = 498; i >= 493; --i) EXPECT_EQ(cache.Get(i)->index, i);
  EXPECT_EQ(cache.stats().misses, misses);
}

TEST(FrameCacheTest, PrefetchWindowStopsAtTheSequenceEnds) {
  CountingLoader loader;
  FrameCache cache(5, loader.Loader(), Options(20, 12, 4));
  cache.Get(2);
  cache.Get(3);
  ASSERT_TRUE(Eventually(
      [&] { return cache.Contains(0) && cache.Contains(1) && cache.Contains(4); }));
  EXPECT_EQ(cache.FramesCached(), 5);
}

TEST(FrameCacheTest, PrefetchStaysWithinBudgetNearestFramesFirst) {
  CountingLoader loader;
  // Room for the cursor and 3 more; 12 ahead are wanted.
  FrameCache cache(1000, loader.Loader(), Options(4, 12, 0));
  cache.Get(10);
  ASSERT_TRUE(Eventually(
      [&] { return cache.Contains(11) && cache.Contains(12) && cache.Contains(13); }));
  // The prefetcher then stops: it does not churn the nearest frames for
  // farther ones.
  const int calls = loader.calls();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(loader.calls(), calls);
  EXPECT_FALSE(cache.Contains(14));
  EXPECT_TRUE(cache.Contains(10));
  EXPECT_EQ(cache.BytesUsed(), 4 * kFrameBytes);
}

TEST(FrameCacheTest, LoaderErrorPropagatesFromGet) {
  CountingLoader loader;
  loader.fail_ = [](int index) { return index == 7; };
  FrameCache cache(20, loader.Loader(), Options(10));
  try {
    cache.Get(7);
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_EQ(e.file(), "frame_7.png");
  }
  EXPECT_FALSE(cache.Contains(7));
  EXPECT_THROW(cache.Get(7), DataError) << "a failed frame is not remembered as good";
}

TEST(FrameCacheTest, PrefetchErrorsAreSwallowedAndGetRethrows) {
  CountingLoader loader;
  loader.fail_ = [](int index) { return index == 7; };
  FrameCache cache(20, loader.Loader(), Options(10, 6, 0));
  cache.Get(5);
  ASSERT_TRUE(Eventually([&] { return cache.Contains(11); }));
  EXPECT_TRUE(loader.Loaded(7));
  EXPECT_FALSE(cache.Contains(7));
  EXPECT_EQ(cache.Get(6)->index, 6);
  EXPECT_THROW(cache.Get(7), DataError);
  EXPECT_EQ(cache.Get(8)->index, 8);
}

TEST(FrameCacheTest, BadIndexIsOutOfRange) {
  CountingLoader loader;
  FrameCache cache(3, loader.Loader(), Options(10));
  EXPECT_THROW(cache.Get(-1), std::out_of_range);
  EXPECT_THROW(cache.Get(3), std::out_of_range);
  EXPECT_EQ(loader.calls(), 0);
  FrameCache empty(0, loader.Loader(), Options(10));
  EXPECT_THROW(empty.Get(0), std::out_of_range);
}

TEST(FrameCacheTest, InvalidArgumentsAreRefused) {
  CountingLoader loader;
  EXPECT_THROW(FrameCache(-1, loader.Loader()), std::invalid_argument);
  EXPECT_THROW(FrameCache(5, FrameCache::Loader()), std::invalid_argument);
  FrameCacheOptions options;
  options.budget_bytes = 0;
  EXPECT_THROW(FrameCache(5, loader.Loader(), options), std::invalid_argument);
}

TEST(FrameCacheTest, ConcurrentGetsReturnTheRightFramesAndLoadEachOnce) {
  CountingLoader loader;
  loader.delay_ = std::chrono::milliseconds(1);
  FrameCacheOptions options = Options(1000, 4, 2);  // everything fits
  FrameCache cache(200, loader.Loader(), options);
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  threads.reserve(4);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      std::mt19937 rng(static_cast<unsigned>(t));
      for (int n = 0; n < 300; ++n) {
        const int i = static_cast<int>(rng() % 200);
        if (cache.Get(i)->index != i) ++wrong;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(wrong.load(), 0);
  // In-flight loads are shared: no frame is read twice while all fit.
  EXPECT_LE(loader.calls(), 200);
  EXPECT_LE(cache.BytesUsed(), 1000 * kFrameBytes);
}

TEST(FrameCacheTest, DestructorWaitsForTheLoadInProgress) {
  CountingLoader loader;
  loader.delay_ = std::chrono::milliseconds(20);
  std::shared_ptr<const RgbdFrame> kept;
  {
    FrameCache cache(100, loader.Loader(), Options(50, 12, 4));
    kept = cache.Get(0);
    ASSERT_TRUE(Eventually([&] { return loader.calls() >= 2; }));
  }
  // Destroyed mid-prefetch; no more loads, and a returned frame outlives it.
  const int calls = loader.calls();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(loader.calls(), calls);
  EXPECT_EQ(kept->index, 0);
}

}  // namespace
}  // namespace rgbd::tracking
