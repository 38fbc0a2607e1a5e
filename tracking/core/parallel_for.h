#pragma once

#include <functional>
#include <vector>

#include "tracking/core/progress.h"

namespace rgbd::tracking {

// An item's own progress, the fraction of it done in [0, 1]; valid while its
// item runs. Returns false once the loop is cancelled or has failed: the
// item should then stop.
using ItemProgress = std::function<bool(double fraction)>;

// One item of ParallelFor. Returns false to cancel the whole loop.
using ParallelWork = std::function<bool(int index, const ItemProgress& progress)>;

// Runs work(i) for i in [0, n) on up to `threads` worker threads (<= 0: one
// per core; never more than n; 1 runs the items in order on the calling
// thread, with no thread created). Each item must write only its own results,
// so that they do not depend on the number of threads.
//
// `progress` gets (sum over items of weight * fraction) / (sum of weights),
// where a finished item counts 1: with no `weights` (else one per item) that
// is (items done + fractions of running items) / n. It is called only on the
// calling thread (a GUI's callback never runs on a worker), once for every
// report that raises an item's fraction and for every item that finishes
// below 1, in order, so the values never decrease; the last is exactly 1.
// n = 0 calls it not at all.
//
// Cancel: when `progress` or an item returns false, no new item starts, the
// running ones get false from their ItemProgress, and ParallelFor returns
// false once they have returned; `progress` is not called again.
// Errors: the first exception of an item or of `progress` stops the loop in
// the same way and is rethrown here after every worker has joined; later
// ones are dropped.
bool ParallelFor(int n,
                 int threads,
                 const ParallelWork& work,
                 const ProgressCallback& progress = {},
                 const std::vector<double>& weights = {});

}  // namespace rgbd::tracking
