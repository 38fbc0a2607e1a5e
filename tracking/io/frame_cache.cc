#include "tracking/io/frame_cache.h"

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <cerrno>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rgbd::tracking {

FrameCache::FrameCache(int length, Loader loader, const FrameCacheOptions& options)
    : length_(length), loader_(std::move(loader)), options_(options) {
  if (length_ < 0) throw std::invalid_argument("FrameCache: negative length");
  if (!loader_) throw std::invalid_argument("FrameCache: no loader");
  if (!options_.Check()) throw std::invalid_argument("FrameCache: invalid options");
  if (options_.prefetch) {
    for (int i = 0; i < options_.prefetch_threads; ++i)
      prefetchers_.emplace_back(&FrameCache::PrefetchLoop, this);
  }
}

FrameCache::~FrameCache() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  // A load in progress finishes first; its frame is then dropped.
  for (std::thread& prefetcher : prefetchers_) prefetcher.join();
}

std::shared_ptr<const RgbdFrame> FrameCache::Get(int index) {
  if (index < 0 || index >= length_) {
    throw std::out_of_range("FrameCache: frame " + std::to_string(index) + " of " +
                            std::to_string(length_));
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (index != cursor_) direction_ = index > cursor_ ? 1 : -1;
  cursor_ = index;
  ++generation_;
  wake_.notify_all();  // every prefetch thread

  // A frame being prefetched is waited for rather than read twice.
  loaded_.wait(lock, [&] { return in_flight_.count(index) == 0; });
  if (const auto it = entries_.find(index); it != entries_.end()) {
    ++stats_.hits;
    lru_.splice(lru_.begin(), lru_, it->second.lru_position);
    return it->second.frame;
  }

  ++stats_.misses;
  failed_.erase(index);
  in_flight_.insert(index);
  lock.unlock();
  std::shared_ptr<const RgbdFrame> frame;
  try {
    frame = std::make_shared<const RgbdFrame>(loader_(index));
  } catch (...) {
    lock.lock();
    in_flight_.erase(index);
    failed_.insert(index);
    loaded_.notify_all();
    throw;
  }
  lock.lock();
  in_flight_.erase(index);
  last_frame_bytes_ = frame->Bytes();
  Store(index, frame, /*most_recent=*/true);
  loaded_.notify_all();
  return frame;
}

bool FrameCache::Contains(int index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.count(index) > 0;
}

std::size_t FrameCache::BytesUsed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

int FrameCache::FramesCached() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(entries_.size());
}

FrameCache::Stats FrameCache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

int FrameCache::Rank(int index) const {
  if (index == cursor_) return 0;
  if (!options_.prefetch) return kOutside;
  const int offset = (index - cursor_) * direction_;
  if (offset > 0 && offset <= options_.prefetch_ahead) return offset;
  if (offset < 0 && -offset <= options_.prefetch_behind) {
    return options_.prefetch_ahead - offset;
  }
  return kOutside;
}

bool FrameCache::NextPrefetchIndex(int* index) const {
  const auto wanted = [&](int i) {
    return i >= 0 && i < length_ && entries_.count(i) == 0 && in_flight_.count(i) == 0 &&
           failed_.count(i) == 0;
  };
  for (int k = 1; k <= options_.prefetch_ahead; ++k) {
    if (wanted(cursor_ + direction_ * k)) {
      *index = cursor_ + direction_ * k;
      return true;
    }
  }
  for (int k = 1; k <= options_.prefetch_behind; ++k) {
    if (wanted(cursor_ - direction_ * k)) {
      *index = cursor_ - direction_ * k;
      return true;
    }
  }
  return false;
}

bool FrameCache::MakeRoom(std::size_t bytes, int rank) {
  if (bytes_ + bytes <= options_.budget_bytes) return true;
  const std::size_t need = bytes_ + bytes - options_.budget_bytes;
  std::vector<int> victims;
  std::size_t freed = 0;
  for (auto it = lru_.rbegin(); it != lru_.rend() && freed < need; ++it) {
    if (Rank(*it) != kOutside) continue;
    victims.push_back(*it);
    freed += entries_.at(*it).bytes;
  }
  // Window frames ranked after `rank`, farthest first. Ranks are walked
  // instead of entries: the window is small, the cache may not be.
  const int last_rank = options_.prefetch_ahead + options_.prefetch_behind;
  for (int r = last_rank; r > rank && r > 0 && freed < need; --r) {
    const int i = r <= options_.prefetch_ahead
                      ? cursor_ + direction_ * r
                      : cursor_ - direction_ * (r - options_.prefetch_ahead);
    if (const auto it = entries_.find(i); it != entries_.end()) {
      victims.push_back(i);
      freed += it->second.bytes;
    }
  }
  if (freed < need) return false;
  for (int victim : victims) Evict(victim);
  return true;
}

bool FrameCache::Store(int index,
                       std::shared_ptr<const RgbdFrame> frame,
                       bool most_recent) {
  if (entries_.count(index) > 0) return true;
  const int rank = Rank(index);
  // A frame the cursor has moved away from while it loaded is kept only if
  // it costs no other frame.
  if (rank == kOutside && bytes_ + frame->Bytes() > options_.budget_bytes) return false;
  if (!MakeRoom(frame->Bytes(), rank)) {
    if (rank != 0) return false;
    // The frame being returned stays cached even when it alone exceeds the
    // budget, so that asking for it again does not read it again.
    while (!lru_.empty()) Evict(lru_.back());
  }
  Insert(index, std::move(frame), most_recent);
  return true;
}

void FrameCache::Insert(int index,
                        std::shared_ptr<const RgbdFrame> frame,
                        bool most_recent) {
  const std::size_t bytes = frame->Bytes();
  // Prefetched frames nobody has looked at yet are the first to go once they
  // leave the window.
  const auto position =
      most_recent ? lru_.insert(lru_.begin(), index) : lru_.insert(lru_.end(), index);
  entries_[index] = Entry{std::move(frame), bytes, position};
  bytes_ += bytes;
}

void FrameCache::Evict(int index) {
  const auto it = entries_.find(index);
  bytes_ -= it->second.bytes;
  lru_.erase(it->second.lru_position);
  entries_.erase(it);
  ++stats_.evicted;
}

void FrameCache::PrefetchLoop() {
#ifdef __linux__
  if (options_.prefetch_nice > 0) {
    // Linux's nice value is per thread; raising it needs no privilege. A
    // failure leaves the thread as it was, which is only slower for others.
    const auto tid = static_cast<id_t>(syscall(SYS_gettid));
    errno = 0;
    const int current = getpriority(PRIO_PROCESS, tid);
    if (errno == 0) setpriority(PRIO_PROCESS, tid, std::min(19, current + options_.prefetch_nice));
  }
#endif
  std::unique_lock<std::mutex> lock(mutex_);
  // Prefetching starts with the first Get (generation 1), which may come
  // before this thread runs: until then, nobody looks.
  unsigned long idle_generation = 0;
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || generation_ != idle_generation; });
    if (stop_) return;
    int index = -1;
    if (!NextPrefetchIndex(&index) || !MakeRoom(last_frame_bytes_, Rank(index))) {
      // The window is loaded, or as much of it as the budget holds.
      idle_generation = generation_;
      continue;
    }
    in_flight_.insert(index);
    lock.unlock();
    std::shared_ptr<const RgbdFrame> frame;
    try {
      frame = std::make_shared<const RgbdFrame>(loader_(index));
    } catch (...) {
      // Swallowed: a Get of this frame loads it again and throws to its caller.
    }
    lock.lock();
    in_flight_.erase(index);
    if (!frame) {
      failed_.insert(index);
    } else if (!stop_) {
      last_frame_bytes_ = frame->Bytes();
      if (Store(index, std::move(frame), /*most_recent=*/false)) {
        ++stats_.prefetched;
      }
    }
    loaded_.notify_all();
  }
}

}  // namespace rgbd::tracking
