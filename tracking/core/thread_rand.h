#pragma once

namespace rgbd::tracking {

// The C library's rand() is one generator for the whole process, and
// liblinear (the SVM's training order) and OpenCV's legacy trackers (TLD,
// MIL, Boosting, ...) all draw from it. With sequences tracked on several
// threads, one thread's draws would move another's: a tracker's boxes would
// depend on what ran beside it. thread_rand.cc therefore replaces rand() and
// srand() in every program linking it by the same generator as glibc's
// (TYPE_3, the same numbers for the same seed) with one state per thread.
//
// Seeds the calling thread's generator (what std::srand does there) and
// returns the seed. Each thread starts as if seeded with 1, as glibc does.
unsigned SeedThreadRand(unsigned seed);

}  // namespace rgbd::tracking
