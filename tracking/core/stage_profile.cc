#include "tracking/core/stage_profile.h"

namespace rgbd::tracking {
namespace {

thread_local StageProfile* current_profile = nullptr;
thread_local ScopedStage* current_scope = nullptr;

}  // namespace

std::string_view StageName(Stage stage) {
  switch (stage) {
    case Stage::kGrey: return "grey";
    case Stage::kFlow: return "flow";
    case Stage::kHogColor: return "hog colour";
    case Stage::kHogDepth: return "hog depth";
    case Stage::kSvmScore: return "svm scoring";
    case Stage::kSvmTrain: return "svm training";
    case Stage::kHardNegatives: return "hard negatives";
    case Stage::kDepthModel: return "depth model";
    case Stage::kTighten: return "tightening";
    case Stage::kSegmentation: return "segmentation";
    case Stage::kRecovery: return "recovery test";
    case Stage::kCount: break;
  }
  return "?";
}

StageProfile::Installed::Installed(StageProfile* profile) : previous_(current_profile) {
  current_profile = profile;
}

StageProfile::Installed::~Installed() { current_profile = previous_; }

StageProfile* StageProfile::Current() { return current_profile; }

int64_t StageProfile::TotalNanoseconds() const {
  int64_t total = 0;
  for (int64_t ns : ns_) total += ns;
  return total;
}

ScopedStage::ScopedStage(Stage stage) : profile_(current_profile), stage_(stage) {
  if (!profile_) return;
  parent_ = current_scope;
  current_scope = this;
  start_ = std::chrono::steady_clock::now();
}

ScopedStage::~ScopedStage() {
  if (!profile_) return;
  const int64_t elapsed = std::chrono::duration_cast<std::chrono::nanoseconds>(
                              std::chrono::steady_clock::now() - start_)
                              .count();
  profile_->Add(stage_, elapsed - child_ns_);
  if (parent_) parent_->child_ns_ += elapsed;
  current_scope = parent_;
}

}  // namespace rgbd::tracking
