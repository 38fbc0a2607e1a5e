#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <limits>
#include <list>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>
#include <unordered_map>
#include <unordered_set>

#include "tracking/core/rgbd_frame.h"

namespace rgbd::tracking {

struct FrameCacheOptions {
  // Most memory the cached frames may hold, in bytes.
  std::size_t budget_bytes = std::size_t{512} << 20;
  // Frames to read ahead in the direction of travel, and behind it.
  int prefetch_ahead = 12;
  int prefetch_behind = 4;
  // Whether background threads prefetch at all, and how many: decoding a
  // 640x480 PNG pair takes ~20 ms, so two keep ahead of a held F key (and
  // of 30 fps playback) with time to spare.
  bool prefetch = true;
  int prefetch_threads = 2;
  // Added to the prefetch threads' nice value (Linux; 0 elsewhere) so that
  // reading ahead takes the CPU only when the thread that waits for frames
  // does not need it: the annotator's GUI thread, which stalled on a busy
  // machine while both prefetchers decoded (bench/gui_latency_bench.cc).
  int prefetch_nice = 0;

  bool Check() const {
    return budget_bytes > 0 && prefetch_ahead >= 0 && prefetch_behind >= 0 &&
           prefetch_threads >= 1 && prefetch_nice >= 0 && prefetch_nice <= 19;
  }
};

// A bounded LRU cache of decoded frames with background prefetch in both
// directions: scrubbing forward reads ahead, scrubbing back reads behind (the
// direction is that of the last two Get calls). Thread-safe. Frames are
// immutable once loaded and shared with callers, who may keep them after the
// cache has dropped them.
//
// BytesUsed() never exceeds the budget, except when the one frame returned by
// the latest Get is alone larger than it. Frames in the prefetch window are
// kept before others; outside it, the least recently used go first. Errors of
// the prefetcher are swallowed: the frame is then loaded by Get, which throws.
class FrameCache {
 public:
  using Loader = std::function<RgbdFrame(int index)>;

  // Throws std::invalid_argument for a negative length, an empty loader or
  // options that fail Check(). Prefetching starts with the first Get.
  FrameCache(int length, Loader loader, const FrameCacheOptions& options = {});
  ~FrameCache();
  FrameCache(const FrameCache&) = delete;
  FrameCache& operator=(const FrameCache&) = delete;

  // The frame at `index`, from the cache or loaded now (a frame the
  // prefetcher is reading is waited for, not read twice); it also steers the
  // prefetcher. Throws what the loader throws (DataError for bad files) and
  // std::out_of_range for a bad index.
  std::shared_ptr<const RgbdFrame> Get(int index);

  // True when the frame is cached (for tests and the timeline's cache marks).
  bool Contains(int index) const;

  int length() const { return length_; }
  std::size_t BytesUsed() const;
  int FramesCached() const;

  struct Stats {
    long hits = 0;
    long misses = 0;
    long prefetched = 0;
    long evicted = 0;
  };
  Stats stats() const;

 private:
  struct Entry {
    std::shared_ptr<const RgbdFrame> frame;
    std::size_t bytes = 0;
    std::list<int>::iterator lru_position;
  };

  // All with mutex_ held.
  // How much `index` is wanted: 0 for the cursor, 1..prefetch_ahead for the
  // frames ahead in the direction of travel, then the frames behind;
  // kOutside for every other frame.
  int Rank(int index) const;
  bool NextPrefetchIndex(int* index) const;
  // Evicts frames outside the window (least recently used first), then
  // window frames ranked after `rank` (farthest first), until `bytes` more
  // fit the budget. Evicts nothing and returns false when they cannot fit.
  bool MakeRoom(std::size_t bytes, int rank);
  // Caches a loaded frame if it fits (the cursor frame always does); returns
  // whether it was cached.
  bool Store(int index, std::shared_ptr<const RgbdFrame> frame, bool most_recent);
  void Insert(int index, std::shared_ptr<const RgbdFrame> frame, bool most_recent);
  void Evict(int index);

  void PrefetchLoop();

  static constexpr int kOutside = std::numeric_limits<int>::max();

  const int length_;
  const Loader loader_;
  const FrameCacheOptions options_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;    // the prefetcher waits for a new Get
  std::condition_variable loaded_;  // Get waits for a load in flight
  std::unordered_map<int, Entry> entries_;
  std::list<int> lru_;  // most recently used first
  std::size_t bytes_ = 0;
  int cursor_ = 0;
  int direction_ = 1;
  // Incremented by every Get; the prefetcher sleeps until it changes.
  unsigned long generation_ = 0;
  // Size of the last frame loaded, the prefetcher's guess for the next one.
  std::size_t last_frame_bytes_ = 0;
  std::unordered_set<int> in_flight_;  // being loaded now, by any thread
  std::unordered_set<int> failed_;     // prefetch failed; retried only by Get
  bool stop_ = false;
  Stats stats_;
  std::vector<std::thread> prefetchers_;
};

}  // namespace rgbd::tracking
