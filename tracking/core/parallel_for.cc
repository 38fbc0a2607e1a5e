#include "tracking/core/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace rgbd::tracking {
namespace {

// What the workers and the calling thread share. Workers queue the progress
// values under the mutex; only the calling thread passes them to `progress`.
class Loop {
 public:
  Loop(int n,
       const ParallelWork& work,
       const ProgressCallback& progress,
       const std::vector<double>& weights)
      : n_(n),
        work_(work),
        progress_(progress),
        weights_(weights),
        caller_(std::this_thread::get_id()),
        fraction_(n, 0.0) {
    for (const double w : weights_) total_ += w;
    // All zero: count items instead, rather than divide by zero.
    if (!(total_ > 0.0)) {
      weights_.clear();
      total_ = n;
    }
  }

  // Takes items until none is left or the loop stops.
  void Work() {
    for (;;) {
      if (stop_) return;
      const int i = next_++;
      if (i >= n_) return;
      const ItemProgress item_progress = [this, i](double f) { return Report(i, f); };
      if (!GoOn([&] { return work_(i, item_progress); })) return;
      Report(i, 1.0);
    }
  }

  // Records one item's fraction; false once the loop has stopped.
  bool Report(int i, double f) {
    f = std::isnan(f) ? 0.0 : std::clamp(f, 0.0, 1.0);
    bool queued = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_) return false;
      if (f > fraction_[i]) {
        done_ += Weight(i) * (f - fraction_[i]);
        fraction_[i] = f;
        if (f == 1.0) ++complete_;
        if (progress_) {
          // Exactly 1 at the end, whatever the rounding of done_.
          values_.push_back(complete_ == n_ ? 1.0 : std::min(1.0, done_ / total_));
          queued = true;
        }
      }
    }
    if (queued) {
      if (std::this_thread::get_id() == caller_) {
        Deliver();
      } else {
        changed_.notify_one();
      }
    }
    return !stop_;
  }

  // On the calling thread: passes the queued values to `progress`, in order.
  void Deliver() {
    std::vector<double> values;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      values.swap(values_);
      if (stop_) return;
    }
    for (const double value : values) {
      if (!GoOn([&] { return progress_(value); })) return;
      if (stop_) return;  // an item failed or cancelled meanwhile
    }
  }

  // Counts a worker thread before it is started.
  void AddWorker() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++running_;
  }

  // A worker that could not be started, or that has left Work().
  void RemoveWorker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --running_;
    }
    changed_.notify_one();
  }

  // On the calling thread: delivers progress until every worker has left.
  void WaitForWorkers() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      changed_.wait(lock, [this] { return !values_.empty() || running_ == 0; });
      if (!values_.empty()) {
        lock.unlock();
        Deliver();
        lock.lock();
        continue;
      }
      return;
    }
  }

  // Calls an item or the progress callback: its false or its exception stops
  // the loop.
  template <typename Call>
  bool GoOn(const Call& call) {
    bool go_on = false;
    try {
      go_on = call();
    } catch (...) {
      Fail(std::current_exception());
      return false;
    }
    if (!go_on) Stop();
    return go_on;
  }

  void Fail(std::exception_ptr error) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::move(error);
    stop_ = true;
  }

  void Stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }

  // After the workers have joined: rethrows the first error, else whether
  // the loop ran to its end.
  bool Finish() {
    Deliver();  // what an item reported from another thread of its own
    if (error_) std::rethrow_exception(error_);
    return !stop_;
  }

 private:
  double Weight(int i) const { return weights_.empty() ? 1.0 : weights_[i]; }

  const int n_;
  const ParallelWork& work_;
  const ProgressCallback& progress_;
  std::vector<double> weights_;
  double total_ = 0.0;
  const std::thread::id caller_;

  std::atomic<int> next_{0};
  std::atomic<bool> stop_{false};

  // Under mutex_.
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<double> fraction_;
  double done_ = 0.0;
  int complete_ = 0;
  std::vector<double> values_;
  int running_ = 0;
  std::exception_ptr error_;
};

}  // namespace

bool ParallelFor(int n,
                 int threads,
                 const ParallelWork& work,
                 const ProgressCallback& progress,
                 const std::vector<double>& weights) {
  if (!weights.empty() && static_cast<int>(weights.size()) != n) {
    throw std::invalid_argument("ParallelFor: " + std::to_string(weights.size()) +
                                " weights for " + std::to_string(n) + " items");
  }
  if (std::any_of(weights.begin(), weights.end(), [](double w) { return !(w >= 0.0); })) {
    throw std::invalid_argument("ParallelFor: a weight is negative or NaN");
  }
  if (n <= 0) return true;
  if (threads <= 0)
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, n);

  Loop loop(n, work, progress, weights);
  if (threads == 1) {
    loop.Work();
    return loop.Finish();
  }
  std::vector<std::thread> workers;
  try {
    workers.reserve(threads);
    for (int t = 0; t < threads; ++t) {
      loop.AddWorker();
      try {
        workers.emplace_back([&loop] {
          try {
            loop.Work();
          } catch (...) {
            // Not from an item (those are caught in Work) but, say, bad_alloc:
            // still no exception may leave the thread.
            loop.Fail(std::current_exception());
          }
          loop.RemoveWorker();
        });
      } catch (...) {
        loop.RemoveWorker();
        throw;
      }
    }
  } catch (...) {
    // No more threads (std::system_error): the started ones stop and join.
    loop.Fail(std::current_exception());
  }
  loop.WaitForWorkers();
  for (std::thread& worker : workers) worker.join();
  return loop.Finish();
}

}  // namespace rgbd::tracking
