#include "tracking/project/project_job.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/tracking/project/project_fixtures.h"
#include "tracking/core/data_error.h"
#include "tracking/io/poses.h"
#include "tracking/io/sequence_info.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd::tracking {
namespace {

using rgbd::test::TempDir;
using testing::StaticTargetSpec;
using testing::WritePerFramePoses;
using testing::WriteTumTrajectory;

// Frames where the projection and the ground truth disagree about having a
// box, and how many of them are more than `slack` frames from a frame where
// they agree (a boundary of the "no box" stretch moved by up to `slack`).
struct Agreement {
  double mean_iou = 0.0;
  int both = 0;
  int presence_differs = 0;
  int presence_differs_beyond_slack = 0;
  int iou_at_least_90 = 0;
};

Agreement Compare(const std::vector<MaybeBox>& truth,
                  const std::vector<ProjectedObject>& frames,
                  int slack) {
  Agreement a;
  const int n = static_cast<int>(std::min(truth.size(), frames.size()));
  for (int i = 0; i < n; ++i) {
    const MaybeBox& t = truth[static_cast<std::size_t>(i)];
    const MaybeBox& p = frames[static_cast<std::size_t>(i)].box;
    if (t && p) {
      const double iou = Iou(*t, *p);
      a.mean_iou += iou;
      a.iou_at_least_90 += iou >= 0.9 ? 1 : 0;
      ++a.both;
    }
    if (t.has_value() == p.has_value()) continue;
    ++a.presence_differs;
    bool near = false;
    for (int j = std::max(0, i - slack); j <= std::min(n - 1, i + slack); ++j) {
      near = near || truth[static_cast<std::size_t>(j)].has_value() == p.has_value();
    }
    a.presence_differs_beyond_slack += near ? 0 : 1;
  }
  if (a.both > 0) a.mean_iou /= a.both;
  return a;
}

TEST(ProjectJobTest, SyntheticStaticTargetMatchesTheExactGroundTruth) {
  TempDir dir;
  const SynthSpec spec = StaticTargetSpec();
  ASSERT_TRUE(WriteSynthSequence(spec, dir / "seq"));
  const SynthScene scene(spec);
  constexpr double kLag = 0.040;
  WriteTumTrajectory(scene, kLag, dir / "poses.txt");
  SequenceInfo info = ReadSequenceInfo(dir / "seq");
  info.clock_origin_us = 1'000'000'000;  // the trajectory's clock at frame time 0
  ASSERT_EQ(info.Length(), 40);
  // The exact ground truth: the minimal box of the target's visible pixels.
  const std::vector<MaybeBox>& truth = info.ground_truth;
  int visible = 0;
  for (const MaybeBox& b : truth) visible += b ? 1 : 0;
  ASSERT_GE(visible, 30);  // the scene must show the target most of the time
  // Two drawn boxes from different places of the camera (the dolly's two ends).
  std::vector<ReferenceBox> references;
  for (int frame : {0, 19}) {
    ASSERT_TRUE(truth[static_cast<std::size_t>(frame)]) << frame;
    references.push_back({frame, *truth[static_cast<std::size_t>(frame)]});
  }
  ProjectJobOptions options;
  options.offset_pairs = 12;
  options.offset_gap = 2;
  const auto start = std::chrono::steady_clock::now();
  const std::optional<ProjectJobResult> result =
      RunProjectJob(info, ReadTrajectory(dir / "poses.txt", info.Length()), references, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(result);
  ASSERT_TRUE(result->estimate && result->estimate->found);
  const Agreement a = Compare(truth, result->frames, 2);
  std::printf("synthetic: offset %.4f s (true %.3f), model %d points, IoU >= 0.9 on %d of %d "
              "frames with both boxes (%d visible), mean IoU %.3f, presence differs on %d, "
              "%.2f s\n",
              result->time_offset_s, kLag, result->model_points, a.iou_at_least_90, a.both,
              visible, a.mean_iou, a.presence_differs, seconds);
  if (std::getenv("RGBD_DEBUG_PROJECT")) {
    for (int px : result->reference_pixels) std::printf("reference pixels %d\n", px);
    for (int i = 0; i < info.Length(); ++i) {
      std::printf("%d truth %s projected %s share %.3f\n", i,
                  ToString(truth[static_cast<std::size_t>(i)]).c_str(),
                  ToString(result->frames[static_cast<std::size_t>(i)].box).c_str(),
                  result->frames[static_cast<std::size_t>(i)].visible_share);
    }
  }
  EXPECT_NEAR(result->time_offset_s, kLag, 0.005);
  // Issue 18: IoU >= 0.9 with the exact ground truth on >= 95 % of the
  // frames where the target is visible.
  EXPECT_GE(a.iou_at_least_90, std::ceil(0.95 * visible));
  EXPECT_EQ(a.presence_differs_beyond_slack, 0);

  // The same poses as ScanNet's per-frame matrices (pose/<n>.txt): no
  // offset to estimate, the same boxes as with the exact offset.
  WritePerFramePoses(scene, dir / "pose");
  const std::optional<ProjectJobResult> per_frame =
      RunProjectJob(info, ReadTrajectory(dir / "pose", info.Length()), references, options);
  ASSERT_TRUE(per_frame);
  EXPECT_FALSE(per_frame->estimate);
  EXPECT_EQ(per_frame->time_offset_s, 0.0);
  const Agreement b = Compare(truth, per_frame->frames, 2);
  std::printf("synthetic, per-frame poses: IoU >= 0.9 on %d of %d, mean IoU %.3f\n",
              b.iou_at_least_90, b.both, b.mean_iou);
  EXPECT_GE(b.iou_at_least_90, std::ceil(0.95 * visible));
  EXPECT_EQ(b.presence_differs_beyond_slack, 0);
}

TEST(ProjectJobTest, RealCartonFromThreeDrawnBoxes) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const std::filesystem::path seq = data / "real" / "tum_fr1_rpy_carton";
  const SequenceInfo info = ReadSequenceInfo(seq);
  ASSERT_EQ(info.Length(), 150);
  const std::vector<MaybeBox>& truth = info.ground_truth;
  ASSERT_EQ(truth.size(), 150u);
  // The "drawn" boxes: the sequence's own ground truth on three frames where
  // the whole carton is in view, seen from three stretches of the recording
  // (before, between and after its two exits from the view), as a person
  // would draw them.
  std::vector<ReferenceBox> references;
  for (int frame : {12, 60, 145}) {
    ASSERT_TRUE(truth[static_cast<std::size_t>(frame)]);
    references.push_back({frame, *truth[static_cast<std::size_t>(frame)]});
  }
  ProjectJobOptions options;
  // The ground truth's boxes carry a 2 px margin (README).
  options.projection.margin_px = 2.0;
  const auto start = std::chrono::steady_clock::now();
  const std::optional<ProjectJobResult> result =
      RunProjectJob(info, ReadTrajectory(seq / "poses.txt", info.Length()), references, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(result);
  ASSERT_TRUE(result->estimate && result->estimate->found);
  const Agreement a = Compare(truth, result->frames, 2);
  std::printf("carton: offset %.4f s over %d pairs, model %d points, mean IoU %.3f over %d "
              "frames, presence differs on %d (%d beyond +-2 frames), %.2f s\n",
              result->time_offset_s, result->estimate->pairs_used, result->model_points,
              a.mean_iou, a.both, a.presence_differs, a.presence_differs_beyond_slack, seconds);
  // Issue 18's acceptance: the offset within 10 ms of -20 ms, mean IoU >= 0.8,
  // the same "no box" frames within +-2.
  EXPECT_NEAR(result->time_offset_s, -0.020, 0.010);
  EXPECT_GE(a.mean_iou, 0.8);
  EXPECT_GE(a.both, 90);
  EXPECT_EQ(a.presence_differs_beyond_slack, 0);
}

TEST(ProjectJobTest, RefusesReferencesItCannotUse) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const std::filesystem::path seq = data / "real" / "tum_fr1_rpy_carton";
  const SequenceInfo info = ReadSequenceInfo(seq);
  const CameraTrajectory trajectory = ReadTrajectory(seq / "poses.txt", info.Length());
  ProjectJobOptions options;
  options.time_offset_s = -0.02;
  EXPECT_THROW(RunProjectJob(info, trajectory, {{150, Box{1, 1, 10, 10}}}, options),
               std::invalid_argument);
  EXPECT_THROW(RunProjectJob(info, trajectory, {}, options), std::invalid_argument);
  // A trajectory that ends before the sequence starts: no pose for the box.
  TempDir dir;
  rgbd::test::WriteFile(dir / "poses.txt", "1.0 0 0 0 0 0 0 1\n1.01 0 0 0 0 0 0 1\n");
  try {
    RunProjectJob(info, ReadTrajectory(dir / "poses.txt", 150), {{12, *info.ground_truth[12]}},
                  options);
    ADD_FAILURE() << "projected without a pose";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("reference frame 12 has no camera pose"),
              std::string::npos)
        << e.what();
  }
  // Cancelled.
  EXPECT_FALSE(RunProjectJob(info, trajectory, {{12, *info.ground_truth[12]}}, options,
                             [](double) { return false; }));
}

}  // namespace
}  // namespace rgbd::tracking
