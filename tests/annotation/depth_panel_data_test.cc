#include "annotation/depth_panel_data.h"

#include <algorithm>
#include <numeric>

#include <gtest/gtest.h>

#include "tests/annotation/depth_fixtures.h"

namespace rgbd::annotation {
namespace {

using test::kOccludedBox;
using test::OccludedBoxFrame;

TEST(DepthPanelData, FitsTargetAndOccluderOfASyntheticBox) {
  const auto frame = OccludedBoxFrame();
  const DepthPanelData data = ComputeDepthPanelData(frame->depth, kOccludedBox);
  ASSERT_TRUE(data.has_box);
  ASSERT_TRUE(data.HasDepth());
  const auto& h = data.histogram;
  EXPECT_EQ(h.bin_mm, 50.0);
  EXPECT_LE(h.pixels, kDepthPanelMaxSamples);
  EXPECT_LT(h.valid, h.pixels);  // the missing pixels
  EXPECT_GT(h.valid, h.pixels * 9 / 10);
  EXPECT_EQ(std::accumulate(h.counts.begin(), h.counts.end(), 0), h.valid);
  EXPECT_NEAR(data.target.mean_mm, 2000.0, 20.0);
  ASSERT_TRUE(data.occluder.IsValid());
  EXPECT_NEAR(data.occluder.mean_mm, 1200.0, 20.0);
  EXPECT_NEAR(data.occlusion, 0.3, 0.03);
  EXPECT_GT(data.target.weight, 0.6);
  // The scaled Gaussian peaks near the fullest bin of its mode.
  const int fullest = *std::max_element(h.counts.begin(), h.counts.end());
  EXPECT_GT(data.ExpectedCount(data.target, data.target.mean_mm), 0.5 * fullest);
}

TEST(DepthPanelData, AnOccluderOfFortyPercentIsTakenForTheTarget) {
  auto frame = OccludedBoxFrame();
  frame->depth(cv::Rect(260, 100, 20, 200)).setTo(1200);  // now 40% of the box
  const DepthPanelData data = ComputeDepthPanelData(frame->depth, kOccludedBox);
  EXPECT_NEAR(data.target.mean_mm, 1200.0, 20.0);
  EXPECT_FALSE(data.occluder.IsValid());
  EXPECT_NEAR(data.occlusion, 0.0, 0.01);
}

TEST(DepthPanelData, NoBoxOrNoDepth) {
  const auto frame = OccludedBoxFrame();
  EXPECT_FALSE(ComputeDepthPanelData(frame->depth, std::nullopt).has_box);
  const DepthPanelData empty = ComputeDepthPanelData(cv::Mat(), kOccludedBox);
  EXPECT_TRUE(empty.has_box);
  EXPECT_FALSE(empty.HasDepth());
  cv::Mat missing(480, 640, CV_16UC1, cv::Scalar(0));
  const DepthPanelData none = ComputeDepthPanelData(missing, kOccludedBox);
  EXPECT_EQ(none.histogram.valid, 0);
  EXPECT_FALSE(none.HasDepth());
}

TEST(DepthPanelData, TheRangeHoldsTheHistogramAndBothGaussiansBulk) {
  const DepthPanelData data = ComputeDepthPanelData(OccludedBoxFrame()->depth, kOccludedBox);
  ASSERT_TRUE(data.occluder.IsValid());
  const auto [lo, hi] = data.RangeMm();
  const auto& h = data.histogram;
  EXPECT_LE(lo, h.first_mm - h.bin_mm);
  EXPECT_GE(hi, h.first_mm + h.bin_mm * static_cast<double>(h.counts.size() + 1));
  EXPECT_LE(lo, data.occluder.mean_mm - 3.0 * data.occluder.sigma_mm - h.bin_mm);
  EXPECT_GE(hi, data.target.mean_mm + 3.0 * data.target.sigma_mm + h.bin_mm);
  EXPECT_GE(lo, 0.0);
  EXPECT_GT(lo, 1000.0);  // not from 0: the histogram starts near the occluder
  EXPECT_LT(hi, 2300.0);
}

TEST(DepthPanelData, TheCurveFollowsTheExpectedCountsWithinTheRange) {
  const DepthPanelData data = ComputeDepthPanelData(OccludedBoxFrame()->depth, kOccludedBox);
  const auto [lo, hi] = data.RangeMm();
  const tracking::DepthGaussian& g = data.target;
  const auto curve = data.Curve(g, lo, hi);
  ASSERT_EQ(curve.size(), static_cast<size_t>(kDepthPanelCurveSteps + 1));
  EXPECT_DOUBLE_EQ(curve.front().first, std::max(lo, g.mean_mm - 4.0 * g.sigma_mm));
  EXPECT_DOUBLE_EQ(curve.back().first, std::min(hi, g.mean_mm + 4.0 * g.sigma_mm));
  for (size_t i = 1; i < curve.size(); ++i) EXPECT_GT(curve[i].first, curve[i - 1].first);
  for (const auto& [mm, count] : curve) EXPECT_DOUBLE_EQ(count, data.ExpectedCount(g, mm));
  // Cut at the range: only the part within [lo, hi].
  const auto cut = data.Curve(g, g.mean_mm, hi);
  EXPECT_DOUBLE_EQ(cut.front().first, g.mean_mm);
  EXPECT_TRUE(data.Curve(tracking::DepthGaussian{}, lo, hi).empty());
}

TEST(DepthCloud, LabelsThePointsWithThePanelsFits) {
  const auto frame = OccludedBoxFrame();
  const DepthPanelData panel = ComputeDepthPanelData(frame->depth, kOccludedBox);
  const DepthCloud depth = ComputeDepthCloud(*frame, kOccludedBox);
  EXPECT_EQ(depth.target.mean_mm, panel.target.mean_mm);
  EXPECT_EQ(depth.occluder.mean_mm, panel.occluder.mean_mm);
  // Stride 2, less the 5 x 5 missing ones.
  EXPECT_EQ(depth.cloud.Size(), 320 * 240 - 25);
  EXPECT_GT(depth.cloud.Count(tracking::PointLabel::kTarget), 0);
  EXPECT_GT(depth.cloud.Count(tracking::PointLabel::kOccluder), 0);

  const DepthCloud no_box = ComputeDepthCloud(*frame, std::nullopt);
  EXPECT_EQ(no_box.cloud.Size(), depth.cloud.Size());
  EXPECT_FALSE(no_box.target.IsValid());
  EXPECT_EQ(no_box.cloud.Count(tracking::PointLabel::kTarget), 0);

  // A colour image of another size is left out, not an error.
  tracking::RgbdFrame small = *frame;
  small.color = cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_EQ(ComputeDepthCloud(small, kOccludedBox).cloud.Size(), depth.cloud.Size());
  // No usable camera or depth: nothing.
  tracking::RgbdFrame no_camera = *frame;
  no_camera.camera.fx = 0.0;
  EXPECT_EQ(ComputeDepthCloud(no_camera, kOccludedBox).cloud.Size(), 0);
  tracking::RgbdFrame float_depth = *frame;
  frame->depth.convertTo(float_depth.depth, CV_32F);
  EXPECT_EQ(ComputeDepthCloud(float_depth, kOccludedBox).cloud.Size(), 0);
}

TEST(PointColors, TintsTheTargetAndTheOccluderOnlyWhenHighlighted) {
  tracking::PointCloud cloud;
  cloud.xyz.assign(3, Eigen::Vector3f(0.0f, 0.0f, 1.0f));
  cloud.rgb.assign(3, {100, 100, 100});
  cloud.labels = {tracking::PointLabel::kScene, tracking::PointLabel::kTarget,
                  tracking::PointLabel::kOccluder};
  const auto plain = PointColors(cloud, false);
  ASSERT_EQ(plain.size(), 3u);
  for (const auto& c : plain) EXPECT_EQ(c, (std::array<uint8_t, 3>{100, 100, 100}));
  const auto tinted = PointColors(cloud, true);
  EXPECT_EQ(tinted[0], (std::array<uint8_t, 3>{100, 100, 100}));
  // 30% own colour, 70% tint.
  EXPECT_EQ(tinted[1], (std::array<uint8_t, 3>{30, 170, 93}));
  EXPECT_EQ(tinted[2], (std::array<uint8_t, 3>{198, 93, 30}));
}

TEST(ViewFocus, TheTargetsCentroidElseTheMedianDepthAhead) {
  EXPECT_EQ(ViewFocus(tracking::PointCloud{}), Eigen::Vector3d(0.0, 0.0, 2.0));
  tracking::PointCloud cloud;
  cloud.xyz = {{1.0f, 1.0f, 1.0f}, {-1.0f, 0.0f, 3.0f}, {0.5f, 2.0f, 5.0f}};
  cloud.rgb.assign(3, {0, 0, 0});
  cloud.labels.assign(3, tracking::PointLabel::kScene);
  EXPECT_EQ(ViewFocus(cloud), Eigen::Vector3d(0.0, 0.0, 3.0));
  cloud.labels[0] = cloud.labels[2] = tracking::PointLabel::kTarget;
  cloud.counts = {1, 2, 0};
  EXPECT_TRUE(ViewFocus(cloud).isApprox(Eigen::Vector3d(0.75, 1.5, 3.0)));
}

}  // namespace
}  // namespace rgbd::annotation
