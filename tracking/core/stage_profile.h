#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <string_view>

namespace rgbd::tracking {

// Where a tracker's time goes, stage by stage: a per-thread accumulator
// that instrumented code feeds through ScopedStage, switched on by
// installing a StageProfile on the thread (StageProfile::Install). With
// none installed a ScopedStage costs one thread-local load and a branch,
// so the instrumentation stays in release builds; with one installed, two
// steady_clock reads per scope (tens of scopes per frame).
//
// Times are exclusive: a stage nested in another (the HOG inside the hard
// negative mining) is counted in its own row and taken out of its parent's,
// so the rows add up to the time spent inside any scope.
enum class Stage : uint8_t {
  kGrey,           // colour to grey for the flow
  kFlow,           // DIS optical flow of the box (target and occluder)
  kHogColor,       // colour warp, gradients and HOG cells
  kHogDepth,       // depth warp, hole filling, median, gradients and cells
  kSvmScore,       // sliding-window scores, peaks and suppression
  kSvmTrain,       // liblinear retraining
  kHardNegatives,  // mining the update's windows (HOG and training apart)
  kDepthModel,     // gating, re-centring and fitting the depth Gaussians
  kTighten,        // the reported box tightened to the target's depth
  kSegmentation,   // depth segmentation candidates while occluded
  kRecovery,       // the recovery test's evidence while occluded
  kCount
};

std::string_view StageName(Stage stage);

class StageProfile {
 public:
  static constexpr int kNumStages = static_cast<int>(Stage::kCount);

  // Makes this profile the calling thread's for the lifetime of the guard
  // (the previous one comes back after it).
  class Installed {
   public:
    explicit Installed(StageProfile* profile);
    ~Installed();
    Installed(const Installed&) = delete;
    Installed& operator=(const Installed&) = delete;

   private:
    StageProfile* previous_;
  };

  // The calling thread's profile, null when none is installed.
  static StageProfile* Current();

  void Add(Stage stage, int64_t nanoseconds) {
    ns_[static_cast<int>(stage)] += nanoseconds;
    ++calls_[static_cast<int>(stage)];
  }
  int64_t Nanoseconds(Stage stage) const { return ns_[static_cast<int>(stage)]; }
  int64_t Calls(Stage stage) const { return calls_[static_cast<int>(stage)]; }
  int64_t TotalNanoseconds() const;
  void Reset() { *this = StageProfile(); }

 private:
  std::array<int64_t, kNumStages> ns_{};
  std::array<int64_t, kNumStages> calls_{};
};

// Times its scope as `stage` in the thread's profile, if there is one.
class ScopedStage {
 public:
  explicit ScopedStage(Stage stage);
  ~ScopedStage();
  ScopedStage(const ScopedStage&) = delete;
  ScopedStage& operator=(const ScopedStage&) = delete;

 private:
  StageProfile* profile_;
  Stage stage_;
  ScopedStage* parent_ = nullptr;
  int64_t child_ns_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rgbd::tracking
