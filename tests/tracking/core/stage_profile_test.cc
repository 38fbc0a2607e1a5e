#include "tracking/core/stage_profile.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace rgbd::tracking {
namespace {

using Clock = std::chrono::steady_clock;

// Busy for at least `ms` milliseconds of the steady clock.
void Spin(int ms) {
  const auto end = Clock::now() + std::chrono::milliseconds(ms);
  while (Clock::now() < end) {
  }
}

int64_t Ms(int64_t ns) { return ns / 1000000; }

TEST(StageProfileTest, NothingIsRecordedWithoutAProfile) {
  EXPECT_EQ(StageProfile::Current(), nullptr);
  { const ScopedStage stage(Stage::kFlow); }
  StageProfile profile;
  {
    const StageProfile::Installed installed(&profile);
    EXPECT_EQ(StageProfile::Current(), &profile);
  }
  EXPECT_EQ(StageProfile::Current(), nullptr);
  EXPECT_EQ(profile.TotalNanoseconds(), 0);
  EXPECT_EQ(profile.Calls(Stage::kFlow), 0);
}

// A nested stage is counted in its own row and taken out of its parent's:
// the rows add up to the outer scope's time.
TEST(StageProfileTest, NestedStagesAreExclusive) {
  StageProfile profile;
  const StageProfile::Installed installed(&profile);
  const auto start = Clock::now();
  {
    const ScopedStage outer(Stage::kHardNegatives);
    Spin(15);
    for (int i = 0; i < 2; ++i) {
      const ScopedStage inner(Stage::kHogColor);
      Spin(10);
    }
  }
  const int64_t outside =
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
  EXPECT_EQ(profile.Calls(Stage::kHardNegatives), 1);
  EXPECT_EQ(profile.Calls(Stage::kHogColor), 2);
  EXPECT_GE(Ms(profile.Nanoseconds(Stage::kHogColor)), 20);
  EXPECT_GE(Ms(profile.Nanoseconds(Stage::kHardNegatives)), 15);
  // The inner 20 ms are not in the outer row (inclusive, it would be about
  // the whole scope).
  EXPECT_LE(profile.Nanoseconds(Stage::kHardNegatives), outside - 20 * 1000000);
  EXPECT_LE(profile.TotalNanoseconds(), outside);
  EXPECT_EQ(profile.TotalNanoseconds(),
            profile.Nanoseconds(Stage::kHardNegatives) + profile.Nanoseconds(Stage::kHogColor));
  profile.Reset();
  EXPECT_EQ(profile.TotalNanoseconds(), 0);
}

TEST(StageProfileTest, InstalledPerThreadAndRestored) {
  StageProfile outer;
  StageProfile inner;
  const StageProfile::Installed a(&outer);
  {
    const StageProfile::Installed b(&inner);
    { const ScopedStage stage(Stage::kGrey); }
    std::thread other([] {
      EXPECT_EQ(StageProfile::Current(), nullptr);
      const ScopedStage stage(Stage::kGrey);
    });
    other.join();
  }
  EXPECT_EQ(StageProfile::Current(), &outer);
  { const ScopedStage stage(Stage::kFlow); }
  EXPECT_EQ(inner.Calls(Stage::kGrey), 1);
  EXPECT_EQ(inner.Calls(Stage::kFlow), 0);
  EXPECT_EQ(outer.Calls(Stage::kGrey), 0);
  EXPECT_EQ(outer.Calls(Stage::kFlow), 1);
}

TEST(StageProfileTest, EveryStageHasAName) {
  for (int s = 0; s < StageProfile::kNumStages; ++s) {
    EXPECT_NE(StageName(static_cast<Stage>(s)), "?") << s;
  }
}

}  // namespace
}  // namespace rgbd::tracking
