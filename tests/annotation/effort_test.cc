#include "annotation/effort.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tracking/core/data_error.h"
#include "tracking/io/dataset.h"
#include "tracking/synth/synth_scene.h"
#include "tracking/synth/synth_suite.h"

namespace rgbd::annotation {
namespace {

using tracking::Box;
using tracking::MaybeBox;

// A tracker that proposes from a script (what a real tracker would have
// said) and records what it was initialised with, to pin the loop's rules.
class ScriptedTracker : public tracking::Tracker {
 public:
  explicit ScriptedTracker(std::vector<MaybeBox> script) : script_(std::move(script)) {}
  std::string Name() const override { return "scripted"; }
  void Init(const tracking::RgbdFrame& frame, const Box& box) override {
    inits.push_back({frame.index, box});
  }
  tracking::TrackResult Update(const tracking::RgbdFrame& frame) override {
    return {script_.at(static_cast<size_t>(frame.index)), 1.0};
  }
  std::vector<std::pair<int, Box>> inits;

 private:
  std::vector<MaybeBox> script_;
};

class EffortTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("rgbdtrack_effort");
    tracking::SynthSpec spec = tracking::DemoSpec();
    spec.num_frames = 12;
    spec.name = "effort";
    tracking::WriteSynthSequence(spec, dir_->path() / "effort");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::filesystem::path Dir() { return dir_->path() / "effort"; }
  static test::TempDir* dir_;
};

test::TempDir* EffortTest::dir_ = nullptr;

TEST_F(EffortTest, CountsOneCorrectionPerDisagreementAndRestartsFromIt) {
  std::unique_ptr<tracking::Sequence> sequence = tracking::Sequence::Open(Dir());
  std::vector<MaybeBox> truth = tracking::ReadGroundTruth(Dir());
  ASSERT_EQ(truth.size(), 12u);
  // Pretend frames 6 and 7 are fully occluded.
  truth[6].reset();
  truth[7].reset();
  std::vector<MaybeBox> script = truth;
  script[3] = Box{truth[3]->x + 0.6 * truth[3]->w, truth[3]->y, truth[3]->w, truth[3]->h};  // far off
  script[4] = Box{truth[4]->x + 1.0, truth[4]->y, truth[4]->w, truth[4]->h};  // close: accepted
  script[6] = truth[5];   // a box where there is none: a correction ("occluded")
  script[7].reset();      // agrees with "no box"
  script[8].reset();      // no box where the target is back: a correction
  ScriptedTracker tracker(script);
  const EffortResult r = SimulateAnnotation(tracker, *sequence, truth);
  EXPECT_EQ(r.frames, 12);
  EXPECT_EQ(r.corrections, 3);  // frames 3, 6, 8
  EXPECT_EQ(r.accepted, 8);
  EXPECT_DOUBLE_EQ(r.PerHundredFrames(), 25.0);
  // Started from the first box, then from each drawn correction (3 and 8);
  // "occluded" at 6 draws no box.
  ASSERT_EQ(tracker.inits.size(), 3u);
  EXPECT_EQ(tracker.inits[0].first, 0);
  EXPECT_EQ(tracker.inits[1].first, 3);
  EXPECT_EQ(tracker.inits[1].second, *truth[3]);
  EXPECT_EQ(tracker.inits[2].first, 8);

  // A stricter acceptance turns the close proposal into a correction too.
  ScriptedTracker strict_tracker(script);
  EffortOptions strict;
  strict.accept_iou = 0.99;
  EXPECT_EQ(SimulateAnnotation(strict_tracker, *sequence, truth, strict).corrections, 4);
  EXPECT_DOUBLE_EQ(CorrectionsPerHundredFrames({r, r}), 25.0);
}

TEST_F(EffortTest, ARealTrackerAndBadInput) {
  std::unique_ptr<tracking::Sequence> sequence = tracking::Sequence::Open(Dir());
  const std::vector<MaybeBox> truth = tracking::ReadGroundTruth(Dir());
  std::unique_ptr<tracking::Tracker> tracker = tracking::CreateTracker("rgbdocc");
  const EffortResult r = SimulateAnnotation(*tracker, *sequence, truth);
  EXPECT_EQ(r.frames, 12);
  EXPECT_EQ(r.corrections + r.accepted, 11);
  EXPECT_LE(r.corrections, 6) << "rgbdocc on the demo's first 12 frames";

  // A correction the tracker refuses (a 2 x 3 sliver): no proposals until
  // the next drawn box, and no error.
  std::vector<MaybeBox> sliver = truth;
  sliver[5] = Box{1, 1, 2, 3};
  std::unique_ptr<tracking::Tracker> baseline = tracking::CreateTracker("rgbdocc");
  const EffortResult with_sliver = SimulateAnnotation(*baseline, *sequence, sliver);
  EXPECT_EQ(with_sliver.frames, 12);
  EXPECT_GE(with_sliver.corrections, 2);  // the sliver, then the frame after it

  std::vector<MaybeBox> no_start = truth;
  no_start[0].reset();
  EXPECT_THROW(SimulateAnnotation(*tracker, *sequence, no_start), tracking::DataError);
  EffortOptions bad;
  bad.accept_iou = 0.0;
  EXPECT_THROW(SimulateAnnotation(*tracker, *sequence, truth, bad), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::annotation
