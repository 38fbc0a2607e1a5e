#include "tracking/core/thread_rand.h"

#include <cstdint>
#include <cstdlib>

namespace rgbd::tracking {
namespace {

// glibc's random_r TYPE_3: an additive lagged Fibonacci generator
// r[i] = r[i-3] + r[i-31] over 34 words of state, initialised by a Lehmer
// generator from the seed and warmed up by 310 draws; rand() returns the
// word shifted right by one.
class GlibcRand {
 public:
  GlibcRand() { Seed(1); }

  void Seed(unsigned seed) {
    if (seed == 0) seed = 1;  // as srandom
    int32_t r[31];
    r[0] = static_cast<int32_t>(seed);
    for (int i = 1; i < 31; ++i) {
      // 16807 * r[i-1] % (2^31 - 1) without overflow (Schrage), as glibc.
      const int32_t hi = r[i - 1] / 127773;
      const int32_t lo = r[i - 1] % 127773;
      int32_t word = 16807 * lo - 2836 * hi;
      if (word < 0) word += 2147483647;
      r[i] = word;
    }
    for (int i = 0; i < 31; ++i) state_[i] = static_cast<uint32_t>(r[i]);
    front_ = 3;  // fptr = &state[SEP_3], rptr = &state[0]
    rear_ = 0;
    for (int i = 0; i < 310; ++i) Next();
  }

  int Next() {
    state_[front_] += state_[rear_];
    const uint32_t result = state_[front_] >> 1;
    if (++front_ >= 31) front_ = 0;
    if (++rear_ >= 31) rear_ = 0;
    return static_cast<int>(result);
  }

 private:
  uint32_t state_[31];
  int front_ = 3;
  int rear_ = 0;
};

GlibcRand& ThreadGenerator() {
  thread_local GlibcRand generator;
  return generator;
}

}  // namespace

unsigned SeedThreadRand(unsigned seed) {
  ThreadGenerator().Seed(seed);
  return seed;
}

}  // namespace rgbd::tracking

// The C library's entry points, interposed (see thread_rand.h).
extern "C" int rand() noexcept { return rgbd::tracking::ThreadGenerator().Next(); }
extern "C" void srand(unsigned seed) noexcept { rgbd::tracking::ThreadGenerator().Seed(seed); }
