#include "tracking/synth/synth_scene.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "tests/test_support.h"
#include "tests/tracking/synth/synth_fixtures.h"
#include "tracking/io/dataset.h"
#include "tracking/io/frame_loader.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::tracking {
namespace {

using Eigen::Vector3d;
using testing::SameImage;
using testing::WalkBehind;

TEST(SynthSequenceTest, StatsFollowThePaperDefinitions) {
  auto truth = [](double x, double vis = 1.0) {
    SynthTruth t;
    t.box = Box{x, 10, 10, 20};
    t.visible_pixels = 100;
    t.unoccluded_pixels = 100;
    t.visible_fraction = vis;
    return t;
  };
  SynthTruth hidden;
  hidden.unoccluded_pixels = 100;
  SynthTruth out_of_view;
  // Shifts of 1 and 2 px: 1 - IoU = 1 - 9/11 and 1 - 8/12. The shift of 5
  // px into a partly occluded frame does not count ("when no occlusion
  // occurs"), nor do pairs with a missing box.
  const std::vector<SynthTruth> seq = {truth(0),
                                       truth(1),
                                       truth(3),
                                       truth(8, 0.5),
                                       hidden,
                                       truth(20),
                                       out_of_view,
                                       truth(40)};
  Intrinsics k;
  k.width = 100;
  k.height = 40;
  const SynthSequenceStats s = ComputeSynthStats(seq, k);
  EXPECT_NEAR(s.speed, 1.0 - 8.0 / 12.0, 1e-12);
  EXPECT_NEAR(s.speed_all_boxes, 1.0 - 5.0 / 15.0, 1e-12);
  EXPECT_EQ(s.occluded_frames, 2);  // the half-visible one and the hidden one
  EXPECT_EQ(s.no_box_frames, 2);
  EXPECT_EQ(s.out_of_view_frames, 1);
  EXPECT_EQ(s.min_visible_fraction, 0.0);
  EXPECT_NEAR(s.median_area_fraction, 200.0 / 4000.0, 1e-12);  // unoccluded frames only
  EXPECT_EQ(s.min_aspect, 0.5);
  // The same speed as the evaluator's TargetSpeed on the boxes alone.
  std::vector<MaybeBox> boxes;
  for (const SynthTruth& t : seq) boxes.push_back(t.box);
  EXPECT_NEAR(*TargetSpeed(boxes), s.speed_all_boxes, 1e-12);

  SynthSpec spec;
  spec.target = SynthTargetKind::kAnimal;
  EXPECT_EQ(
      SynthCategories(spec, s),
      (std::vector<std::string>{"animal", "large", "fast", "occlusion", "passive"}));
  SynthSequenceStats fast;
  fast.speed = kSynthFastSpeed + 0.01;
  fast.median_area_fraction = kSynthLargeAreaFraction - 0.001;
  spec.camera_motion.pan_amplitude_deg = 5.0;
  EXPECT_EQ(
      SynthCategories(spec, fast),
      (std::vector<std::string>{"animal", "small", "fast", "no_occlusion", "active"}));
  EXPECT_EQ(kSynthFastSpeed, DatasetOptions{}.fast_speed);
}

TEST(SynthSequenceTest, WritesAPtbSequenceThatReadsBackIdentically) {
  const test::TempDir tmp("synth_scene_test");
  SynthSpec spec = WalkBehind(SynthOcclusion::kFull, 36);
  const std::filesystem::path dir = tmp / "synth_walk";
  std::vector<double> progress;
  const auto summary = WriteSynthSequence(spec, dir, [&](double f) {
    progress.push_back(f);
    return true;
  });
  ASSERT_TRUE(summary.has_value());
  EXPECT_EQ(summary->name, "synth_walk");
  EXPECT_EQ(summary->num_frames, 36);
  ASSERT_EQ(progress.size(), 36u);
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));

  const SequenceInfo info = ReadPtbSequence(dir);
  ASSERT_EQ(info.Length(), 36);
  EXPECT_EQ(info.camera, spec.camera);
  EXPECT_EQ(info.categories, summary->categories);
  EXPECT_EQ(info.categories[3], "occlusion");
  ASSERT_EQ(info.ground_truth.size(), 36u);
  ASSERT_TRUE(info.init_box.has_value());
  EXPECT_EQ(*info.init_box, *info.ground_truth[0]);
  const SynthScene scene(spec);
  int no_box = 0;
  for (int i = 0; i < 36; ++i) {
    const SynthFrame f = scene.Render(i, false);
    EXPECT_EQ(info.ground_truth[static_cast<size_t>(i)], f.truth.box) << i;
    no_box += !f.truth.box;
    EXPECT_EQ(info.frames[static_cast<size_t>(i)].color_timestamp_us,
              f.rgbd.color_timestamp_us);
    if (i % 7 == 0) {
      const RgbdFrame loaded = LoadFrame(info, i);
      EXPECT_TRUE(SameImage(loaded.color, f.rgbd.color)) << i;
      EXPECT_TRUE(SameImage(loaded.depth, f.rgbd.depth)) << i;
    }
  }
  EXPECT_GT(no_box, 0);  // NaN rows made it to the file and back
  // The evaluator's speed from the file is the all-boxes speed measured here.
  EXPECT_NEAR(*TargetSpeed(ReadGroundTruth(dir)), summary->stats.speed_all_boxes, 1e-9);
}

TEST(SynthSequenceTest, WriteCancelsAndRefusesAnInvisibleStart) {
  const test::TempDir tmp("synth_scene_test");
  const std::filesystem::path dir = tmp / "cancelled";
  int calls = 0;
  const auto summary = WriteSynthSequence(
      WalkBehind(SynthOcclusion::kNone, 30), dir, [&](double) { return ++calls < 5; });
  EXPECT_FALSE(summary.has_value());
  EXPECT_EQ(calls, 5);
  EXPECT_FALSE(std::filesystem::exists(dir / "frames.json"));
  EXPECT_FALSE(std::filesystem::exists(dir));  // it did not exist before

  SynthSpec behind = WalkBehind(SynthOcclusion::kNone, 5);
  behind.path = {Vector3d(0.0, -1.0, 0.0)};  // behind the camera
  EXPECT_THROW(WriteSynthSequence(behind, tmp / "behind"), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
