#include "annotation/effort.h"

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/tracking/project/project_fixtures.h"
#include "tracking/core/data_error.h"
#include "tracking/io/dataset.h"
#include "tracking/io/poses.h"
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

TEST(ChooseReferenceFramesTest, TakesTheLargestBoxOfEachRunOfTheFramesWithABox) {
  std::vector<MaybeBox> truth(11);
  // Boxes on 2, 3 | 4, 7 | 8, 9, 10 (three runs of the 7 frames).
  for (int i : {2, 3, 4, 7, 8, 9, 10}) truth[static_cast<std::size_t>(i)] = Box{1, 1, 5, 5};
  truth[3] = Box{1, 1, 6, 6};
  truth[7] = Box{1, 1, 7, 7};
  truth[10] = Box{1, 1, 9, 9};
  EXPECT_EQ(ChooseReferenceFrames(truth, 3), (std::vector<int>{3, 7, 10}));
  EXPECT_EQ(ChooseReferenceFrames(truth, 2), (std::vector<int>{3, 10}));
  EXPECT_EQ(ChooseReferenceFrames(truth, 1), (std::vector<int>{10}));
  std::vector<MaybeBox> two(5);
  two[1] = two[3] = Box{1, 1, 5, 5};
  EXPECT_EQ(ChooseReferenceFrames(two, 3), (std::vector<int>{1, 3}));
  EXPECT_TRUE(ChooseReferenceFrames(std::vector<MaybeBox>(4), 3).empty());
}

// Issue 18's effort figure: three drawn boxes in 150 frames of a static
// target seen by a moving camera, the projection proposing every other
// frame, against the default proposing tracker (CSRT) on the same frames;
// and the same with a person walking just in front of the target.
TEST(ProjectionEffortTest, StaticTargetScenesNeedFewCorrectionsAndFewerThanATracker) {
  test::TempDir dir("rgbdtrack_projection_effort");
  // Both replays of one scene.
  const auto replay = [&dir](const tracking::SynthSpec& spec, EffortResult* tracker,
                             EffortResult* projection) {
    const auto seq = dir / spec.name;
    ASSERT_TRUE(tracking::WriteSynthSequence(spec, seq)) << spec.name;
    tracking::testing::WriteTumTrajectory(tracking::SynthScene(spec), 0.02, seq / "poses.txt",
                                          0.0);
    std::unique_ptr<tracking::Sequence> sequence = tracking::Sequence::Open(seq);
    const std::vector<MaybeBox> truth = tracking::ReadGroundTruth(seq);
    int visible = 0;
    for (const MaybeBox& b : truth) visible += b ? 1 : 0;
    std::unique_ptr<tracking::Tracker> csrt = tracking::CreateTracker("csrt");
    *tracker = SimulateAnnotation(*csrt, *sequence, truth);
    ProjectionEffortOptions options;
    options.project.threads = 2;
    const std::optional<EffortResult> p = SimulateProjectionAnnotation(
        sequence->Info(), tracking::ReadTrajectory(seq / "poses.txt", sequence->Length()), truth,
        options);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->drawn, 3);
    EXPECT_EQ(p->frames, 150);
    EXPECT_EQ(p->corrections + p->accepted + p->drawn, 150);
    std::printf("%s: %d visible frames; csrt %d corrections (%.2f per 100), projection %d drawn "
                "+ %d corrections (%.2f per 100)\n",
                spec.name.c_str(), visible, tracker->corrections, tracker->PerHundredFrames(),
                p->drawn, p->corrections, p->PerHundredFrames());
    *projection = *p;
  };
  std::vector<EffortResult> tracker_results(2), projection_results(2);
  replay(tracking::testing::StaticTargetSpec(150), &tracker_results[0], &projection_results[0]);
  replay(tracking::testing::StaticCanSpec(150), &tracker_results[1], &projection_results[1]);
  const double tracker = CorrectionsPerHundredFrames(tracker_results);
  const double projection = CorrectionsPerHundredFrames(projection_results);
  std::printf("corrections per 100 frames: csrt %.2f, projection %.2f\n", tracker, projection);
  // The goal: at most 2 per 100 frames (the two drawn boxes beyond
  // the first are 1.33 of them).
  EXPECT_LE(projection, 2.0);

  // A person walking just in front of the can: within the visibility
  // tolerance of its depth (3 cm + 2 %), the projection still counts the
  // covered points visible, and a few partly covered frames need a box;
  // still fewer than the tracker, which loses the can there.
  EffortResult tracker_occluded, projection_occluded;
  replay(tracking::testing::StaticCanSpec(150, true), &tracker_occluded, &projection_occluded);
  EXPECT_LT(projection_occluded.PerHundredFrames(), tracker_occluded.PerHundredFrames());
  EXPECT_LE(projection_occluded.PerHundredFrames(), 6.0);

  ProjectionEffortOptions bad;
  bad.reference_boxes = 4;
  std::unique_ptr<tracking::Sequence> sequence = tracking::Sequence::Open(dir / "static_box");
  EXPECT_THROW(SimulateProjectionAnnotation(sequence->Info(), tracking::CameraTrajectory(),
                                            tracking::ReadGroundTruth(dir / "static_box"), bad),
               std::invalid_argument);
  EXPECT_THROW(SimulateProjectionAnnotation(sequence->Info(), tracking::CameraTrajectory(),
                                            std::vector<MaybeBox>(150)),
               tracking::DataError);
}

}  // namespace
}  // namespace rgbd::annotation
