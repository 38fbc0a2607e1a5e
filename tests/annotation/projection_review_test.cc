#include "annotation/projection_review.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/tracking/project/project_fixtures.h"
#include "tracking/io/poses.h"
#include "tracking/io/sequence_info.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd::annotation {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<int> FramesOf(const std::vector<ReviewFlag>& flags, FlagKind kind) {
  std::vector<int> frames;
  for (const ReviewFlag& f : flags) {
    if (f.kind == kind) frames.push_back(f.frame);
  }
  return frames;
}

tracking::ProjectedObject Frame(int measured, int behind, bool box = true) {
  tracking::ProjectedObject f;
  if (box) f.box = tracking::Box{10, 10, 40, 30};
  f.model_points = 500;
  f.measured_points = measured;
  f.behind_points = behind;
  return f;
}

TEST(ProjectionReviewTest, FlagsTheSharePastTheDepthAndTheFastSteps) {
  tracking::ProjectJobResult result;
  result.frames = {Frame(100, 0),
                   Frame(100, 10),
                   Frame(100, 26),
                   Frame(100, 25),
                   Frame(20, 20),
                   Frame(100, 90, false),
                   Frame(100, 0),
                   Frame(100, 0),
                   Frame(100, 0),
                   Frame(100, 0),
                   Frame(100, 0),
                   Frame(100, 0)};
  const int n = static_cast<int>(result.frames.size());
  // Turning 1 degree and moving 1 cm a frame, except: frame 5 turns 4
  // degrees, frame 8 moves 8 cm, frame 10 has no pose (so neither 10 nor 11
  // is compared with its predecessor, though 11 jumps back).
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    const double turn = i == 5 ? 4.0 : 1.0;
    const double move = i == 8 ? 0.08 : 0.01;
    pose = pose * Eigen::AngleAxisd(turn * kDeg, Eigen::Vector3d::UnitY());
    pose.translation() += Eigen::Vector3d(move, 0, 0);
    result.poses.push_back(pose);
  }
  result.poses[10].reset();
  result.poses[11]->translation() += Eigen::Vector3d(0.5, 0, 0);

  const std::vector<ReviewFlag> flags = ReviewProjection(result);
  // 26 % of the measured points past the depth is over the 25 % bound, 25 %
  // is not; 20 measured points are too few to say; a frame without a box is
  // not checked.
  EXPECT_EQ(FramesOf(flags, FlagKind::kProjectionDepth), (std::vector<int>{2}));
  EXPECT_EQ(FramesOf(flags, FlagKind::kFastCamera), (std::vector<int>{5, 8}));
  for (const ReviewFlag& f : flags) EXPECT_EQ(f.status, FlagStatus::kOpen);
  ASSERT_EQ(flags.size(), 3u);
  EXPECT_EQ(
      flags[0].message,
      "26 % of the projected points with depth lie in front of the measured surface (26 "
      "of 100 points); the bound is 25 %");
  EXPECT_EQ(
      flags[1].message,
      "the camera turned 4.0 degrees and moved 1.0 cm since the previous frame (bounds "
      "3.0 degrees, 5.0 cm)");
  EXPECT_NE(flags[2].message.find("turned 1.0 degrees and moved 8.0 cm"),
            std::string::npos)
      << flags[2].message;

  ProjectionReviewOptions tight;
  tight.max_rotation_deg = 0.5;
  EXPECT_EQ(FramesOf(ReviewProjection(result, tight), FlagKind::kFastCamera).size(), 9u);
  tight.max_rotation_deg = 0.0;
  EXPECT_THROW(ReviewProjection(result, tight), std::invalid_argument);
  result.poses.pop_back();
  EXPECT_THROW(ReviewProjection(result), std::invalid_argument);
}

// The synthetic moving-camera scene with exact poses: no depth flag on a
// correct projection; poses corrupted by 15 cm on three frames are flagged
// there (and, as jumps of the camera, where they start and end); the fast
// frames are those where the generator's own camera moves fast.
TEST(ProjectionReviewTest, SyntheticSceneFlagsCorruptedPosesAndFastMotion) {
  rgbd::test::TempDir dir;
  const tracking::SynthSpec spec = tracking::testing::StaticTargetSpec();
  ASSERT_TRUE(tracking::WriteSynthSequence(spec, dir / "seq"));
  const tracking::SynthScene scene(spec);
  const tracking::SequenceInfo info = tracking::ReadSequenceInfo(dir / "seq");
  std::vector<tracking::ReferenceBox> references;
  for (int frame : {0, 19}) references.push_back({frame, *info.ground_truth[frame]});
  tracking::ProjectJobOptions options;
  options.threads = 2;

  tracking::testing::WritePerFramePoses(scene, dir / "exact");
  const auto exact = tracking::RunProjectJob(
      info, tracking::ReadTrajectory(dir / "exact", info.Length()), references, options);
  ASSERT_TRUE(exact);
  double worst = 0.0;
  for (const tracking::ProjectedObject& f : exact->frames) {
    if (f.box && f.measured_points > 0) {
      worst = std::max(worst, static_cast<double>(f.behind_points) / f.measured_points);
    }
  }
  std::printf("exact poses: at most %.3f of the measured points past the depth\n", worst);
  const std::vector<ReviewFlag> clean = ReviewProjection(*exact);
  EXPECT_TRUE(FramesOf(clean, FlagKind::kProjectionDepth).empty());

  // The fast frames by the generator's poses: over 3 degrees or 5 cm since
  // the frame before.
  std::vector<int> fast;
  for (int i = 1; i < scene.NumFrames(); ++i) {
    const Eigen::Isometry3d step =
        scene.CameraFromWorld(i - 1) * scene.CameraFromWorld(i).inverse();
    if (Eigen::AngleAxisd(step.rotation()).angle() > 3.0 * kDeg ||
        step.translation().norm() > 0.05) {
      fast.push_back(i);
    }
  }
  std::printf(
      "fast frames by the generator: %zu of %d\n", fast.size(), scene.NumFrames());
  EXPECT_EQ(FramesOf(clean, FlagKind::kFastCamera), fast);

  // Frames 25-27 with the camera 15 cm to the side of where it was.
  tracking::testing::WritePerFramePoses(
      scene, dir / "corrupt", [](int i, Eigen::Isometry3d& p) {
        if (i >= 25 && i <= 27)
          p.translation() += p.linear() * Eigen::Vector3d(0.15, 0.0, 0.0);
      });
  const auto corrupt =
      tracking::RunProjectJob(info,
                              tracking::ReadTrajectory(dir / "corrupt", info.Length()),
                              references,
                              options);
  ASSERT_TRUE(corrupt);
  for (int i = 24; i <= 28; ++i) {
    const tracking::ProjectedObject& f = corrupt->frames[static_cast<std::size_t>(i)];
    std::printf("corrupted run, frame %d: %d of %d measured points past the depth\n",
                i,
                f.behind_points,
                f.measured_points);
  }
  const std::vector<ReviewFlag> flags = ReviewProjection(*corrupt);
  EXPECT_EQ(FramesOf(flags, FlagKind::kProjectionDepth), (std::vector<int>{25, 26, 27}));
  std::vector<int> fast_corrupt = fast;
  for (int i : {25, 28}) {
    if (!std::count(fast_corrupt.begin(), fast_corrupt.end(), i))
      fast_corrupt.push_back(i);
  }
  std::sort(fast_corrupt.begin(), fast_corrupt.end());
  EXPECT_EQ(FramesOf(flags, FlagKind::kFastCamera), fast_corrupt);
}

// The real carton (TUM fr1/rpy: hand-held, fast turns) from its three
// drawn boxes: how the measure is spread on a real projection that is right
// (mean IoU 0.83 with the sequence's ground truth), and where the camera is
// fast.
TEST(ProjectionReviewTest, RealCartonFlagsFewFramesOffTheDepth) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const std::filesystem::path seq = data / "real" / "tum_fr1_rpy_carton";
  const tracking::SequenceInfo info = tracking::ReadSequenceInfo(seq);
  std::vector<tracking::ReferenceBox> references;
  for (int frame : {12, 60, 145})
    references.push_back({frame, *info.ground_truth[frame]});
  tracking::ProjectJobOptions options;
  options.projection.margin_px = 2.0;
  options.threads = 2;
  const auto result =
      tracking::RunProjectJob(info,
                              tracking::ReadTrajectory(seq / "poses.txt", info.Length()),
                              references,
                              options);
  ASSERT_TRUE(result);
  std::vector<double> shares;
  for (const tracking::ProjectedObject& f : result->frames) {
    if (f.box && f.measured_points > 0) {
      shares.push_back(static_cast<double>(f.behind_points) / f.measured_points);
    }
  }
  std::sort(shares.begin(), shares.end());
  ASSERT_GT(shares.size(), 80u);
  std::printf(
      "carton: share past the depth median %.3f, 90th percentile %.3f, max %.3f over %zu "
      "frames\n",
      shares[shares.size() / 2],
      shares[shares.size() * 9 / 10],
      shares.back(),
      shares.size());
  const std::vector<ReviewFlag> flags = ReviewProjection(*result);
  const std::vector<int> off = FramesOf(flags, FlagKind::kProjectionDepth);
  const std::vector<int> fast = FramesOf(flags, FlagKind::kFastCamera);
  std::printf("carton: %zu frame(s) off the depth, %zu fast\n", off.size(), fast.size());
  for (const ReviewFlag& f : flags)
    std::printf("  %d %s: %s\n", f.frame, ToString(f.kind), f.message.c_str());
  // A right projection is flagged on few frames: a reviewer's list, not
  // the whole sequence.
  EXPECT_LE(off.size(), 10u);
  EXPECT_LE(fast.size(), 30u);
}

}  // namespace
}  // namespace rgbd::annotation
