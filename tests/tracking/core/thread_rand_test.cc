#include "tracking/core/thread_rand.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>
#include <vector>

namespace rgbd::tracking {
namespace {

// glibc's own TYPE_3 generator through its reentrant API (not interposed).
std::vector<int> GlibcSequence(unsigned seed, int n) {
  char state[128] = {};
  random_data data{};
  initstate_r(seed, state, sizeof(state), &data);
  srandom_r(seed, &data);
  std::vector<int> out;
  for (int i = 0; i < n; ++i) {
    int32_t value = 0;
    random_r(&data, &value);
    out.push_back(value);
  }
  return out;
}

std::vector<int> Draw(int n) {
  std::vector<int> out;
  for (int i = 0; i < n; ++i) out.push_back(std::rand());
  return out;
}

TEST(ThreadRandTest, SameNumbersAsGlibc) {
  for (unsigned seed : {1u, 42u, 7919u, 0x80000001u}) {
    std::srand(seed);
    EXPECT_EQ(Draw(2000), GlibcSequence(seed, 2000)) << "seed " << seed;
  }
  // Seed 0 is seed 1, as in glibc; SeedThreadRand is srand.
  SeedThreadRand(0);
  EXPECT_EQ(Draw(50), GlibcSequence(1, 50));
}

TEST(ThreadRandTest, ANewThreadStartsAsSeededWithOne) {
  std::vector<int> drawn;
  std::thread([&] { drawn = Draw(100); }).join();
  EXPECT_EQ(drawn, GlibcSequence(1, 100));
}

TEST(ThreadRandTest, ThreadsDoNotMoveEachOthersNumbers) {
  // Two threads seeded alike draw interleaved; each gets the whole
  // sequence, where one process-wide generator would split it between them.
  const std::vector<int> expected = GlibcSequence(1234, 20000);
  std::vector<int> a, b;
  auto run = [](std::vector<int>* out) {
    std::srand(1234);
    for (int i = 0; i < 20000; ++i) {
      out->push_back(std::rand());
      if (i % 64 == 0) std::this_thread::yield();
    }
  };
  std::thread ta(run, &a), tb(run, &b);
  ta.join();
  tb.join();
  EXPECT_EQ(a, expected);
  EXPECT_EQ(b, expected);
}

}  // namespace
}  // namespace rgbd::tracking
