#include "tracking/trackers/point_cloud.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace rgbd::tracking {
namespace {

// 40x30 pixels, f = 50, principal point (20, 15): a wall at 3000 mm (blue),
// the target at 1500 mm over x 10..29, y 5..24 (red), its left quarter,
// x 10..14, covered by an occluder at 800 mm (green), and four missing
// pixels x 25..26, y 20..21 on the target. The box also holds two columns
// of wall on each side.
constexpr int kWidth = 40;
constexpr int kHeight = 30;
const Box kBox{8, 5, 24, 20};

Intrinsics Camera() {
  Intrinsics camera;
  camera.fx = 50.0;
  camera.fy = 50.0;
  camera.cx = 20.0;
  camera.cy = 15.0;
  camera.width = kWidth;
  camera.height = kHeight;
  return camera;
}

RgbdFrame MakeFrame() {
  RgbdFrame frame;
  frame.camera = Camera();
  frame.depth = cv::Mat(kHeight, kWidth, CV_16UC1, cv::Scalar(3000));
  frame.color = cv::Mat(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 0, 0));  // BGR
  frame.depth(cv::Rect(10, 5, 20, 20)).setTo(1500);
  frame.color(cv::Rect(10, 5, 20, 20)).setTo(cv::Scalar(0, 0, 255));
  frame.depth(cv::Rect(10, 5, 5, 20)).setTo(800);
  frame.color(cv::Rect(10, 5, 5, 20)).setTo(cv::Scalar(0, 255, 0));
  frame.depth(cv::Rect(25, 20, 2, 2)).setTo(0);
  return frame;
}

const DepthGaussian kTarget{1500.0, 50.0, 1.0};

PointCloudOptions Stride(int stride) {
  PointCloudOptions options;
  options.stride = stride;
  return options;
}

// The index of pixel (u, v) of rows 0..19 in a stride-1 cloud of MakeFrame()
// (the missing pixels are on rows 20 and 21).
size_t IndexAtStride1(int u, int v) { return static_cast<size_t>(v * kWidth + u); }

TEST(PointCloudTest, BackProjectsEveryValidPixelWithItsColour) {
  const PointCloud cloud = BuildPointCloud(MakeFrame(), Camera(), kBox, kTarget, Stride(1));
  ASSERT_EQ(cloud.Size(), kWidth * kHeight - 4);
  ASSERT_EQ(cloud.rgb.size(), cloud.xyz.size());
  ASSERT_EQ(cloud.labels.size(), cloud.xyz.size());
  // Wall, top left: x = (0 - 20) 3 / 50, y = (0 - 15) 3 / 50.
  const Eigen::Vector3f wall = cloud.xyz[IndexAtStride1(0, 0)];
  EXPECT_NEAR(wall.x(), -1.2f, 1e-6f);
  EXPECT_NEAR(wall.y(), -0.9f, 1e-6f);
  EXPECT_NEAR(wall.z(), 3.0f, 1e-6f);
  EXPECT_EQ(cloud.rgb[IndexAtStride1(0, 0)], (std::array<uint8_t, 3>{0, 0, 255}));
  EXPECT_EQ(cloud.labels[IndexAtStride1(0, 0)], PointLabel::kScene);
  // The occluder's top-left pixel: (10 - 20) 0.8 / 50.
  const Eigen::Vector3f occluder = cloud.xyz[IndexAtStride1(10, 5)];
  EXPECT_NEAR(occluder.x(), -0.16f, 1e-6f);
  EXPECT_NEAR(occluder.y(), -0.16f, 1e-6f);
  EXPECT_NEAR(occluder.z(), 0.8f, 1e-6f);
  EXPECT_EQ(cloud.rgb[IndexAtStride1(10, 5)], (std::array<uint8_t, 3>{0, 255, 0}));
  EXPECT_EQ(cloud.labels[IndexAtStride1(10, 5)], PointLabel::kOccluder);
  // The principal point, on the target.
  const Eigen::Vector3f centre = cloud.xyz[IndexAtStride1(20, 15)];
  EXPECT_NEAR(centre.x(), 0.0f, 1e-6f);
  EXPECT_NEAR(centre.y(), 0.0f, 1e-6f);
  EXPECT_NEAR(centre.z(), 1.5f, 1e-6f);
  EXPECT_EQ(cloud.rgb[IndexAtStride1(20, 15)], (std::array<uint8_t, 3>{255, 0, 0}));
  EXPECT_EQ(cloud.labels[IndexAtStride1(20, 15)], PointLabel::kTarget);
  // The target's bottom-right pixel: (29 - 20) 1.5 / 50, (24 - 15) 1.5 / 50;
  // the four missing pixels come before it.
  const Eigen::Vector3f corner = cloud.xyz[IndexAtStride1(29, 24) - 4];
  EXPECT_NEAR(corner.x(), 0.27f, 1e-6f);
  EXPECT_NEAR(corner.y(), 0.27f, 1e-6f);
  EXPECT_NEAR(corner.z(), 1.5f, 1e-6f);
  // The wall inside the box (x 8, 9) is scene.
  EXPECT_EQ(cloud.labels[IndexAtStride1(8, 10)], PointLabel::kScene);
  EXPECT_NEAR(cloud.xyz[IndexAtStride1(8, 10)].z(), 3.0f, 1e-6f);
}

TEST(PointCloudTest, LabelCountsFollowTheBoxAndTheDepthLayout) {
  const PointCloud cloud = BuildPointCloud(MakeFrame(), Camera(), kBox, kTarget, Stride(1));
  EXPECT_EQ(cloud.box_samples, 24 * 20);
  EXPECT_EQ(cloud.Count(PointLabel::kOccluder), 5 * 20);
  EXPECT_EQ(cloud.Count(PointLabel::kTarget), 15 * 20 - 4);
  EXPECT_EQ(cloud.Count(PointLabel::kScene), kWidth * kHeight - 4 - (5 * 20 + 15 * 20 - 4));
  int target = 0, occluder = 0;
  for (PointLabel label : cloud.labels) {
    target += label == PointLabel::kTarget ? 1 : 0;
    occluder += label == PointLabel::kOccluder ? 1 : 0;
  }
  EXPECT_EQ(target, cloud.Count(PointLabel::kTarget));
  EXPECT_EQ(occluder, cloud.Count(PointLabel::kOccluder));
}

TEST(PointCloudTest, TheOccluderPointsAreThePixelsOfTheOcclusionLikelihood) {
  const RgbdFrame frame = MakeFrame();
  // The tracker's own fit: the 800 mm mode holds a third of the 1500 mm one's
  // mass, so the target is at 1500 mm.
  const DepthGaussian target = FitTargetDepth(frame.depth, kBox);
  ASSERT_TRUE(target.IsValid());
  EXPECT_NEAR(target.mean_mm, 1500.0, 1e-9);
  const PointCloud cloud = BuildPointCloud(frame, Camera(), kBox, target, Stride(1));
  EXPECT_EQ(cloud.Count(PointLabel::kOccluder), 100);
  EXPECT_EQ(cloud.Count(PointLabel::kTarget), 296);
  EXPECT_DOUBLE_EQ(static_cast<double>(cloud.Count(PointLabel::kOccluder)) / cloud.box_samples,
                   OcclusionLikelihood(frame.depth, kBox, target, 1 << 30));
  EXPECT_DOUBLE_EQ(100.0 / 480.0, OcclusionLikelihood(frame.depth, kBox, target, 1 << 30));
}

TEST(PointCloudTest, InFrontOfMuMinusSigmaIsOccluderEvenInsideTheTargetBand) {
  // A target Gaussian at 1700 mm, sigma 40: its band 1600..1800 holds no
  // pixel, and the 1500 and 800 mm ones are in front of mu - sigma: occluders.
  const DepthGaussian far{1700.0, 40.0, 1.0};
  const PointCloud cloud = BuildPointCloud(MakeFrame(), Camera(), kBox, far, Stride(1));
  EXPECT_EQ(cloud.Count(PointLabel::kTarget), 0);
  EXPECT_EQ(cloud.Count(PointLabel::kOccluder), 20 * 20 - 4);
  // A narrow band around 3000 mm: the box's wall is the target, nothing else.
  const DepthGaussian wall{3000.0, 30.0, 1.0};
  const PointCloud walls = BuildPointCloud(MakeFrame(), Camera(), kBox, wall, Stride(1));
  EXPECT_EQ(walls.Count(PointLabel::kTarget), 4 * 20);
  EXPECT_EQ(walls.Count(PointLabel::kOccluder), 20 * 20 - 4);
  // Wide sigmas: the band reaches down to 1200 mm, over the 1500 mm pixels,
  // but these are in front of mu - sigma and stay occluders.
  PointCloudOptions wide = Stride(1);
  wide.target_sigmas = 60.0;
  const PointCloud wider = BuildPointCloud(MakeFrame(), Camera(), kBox, wall, wide);
  EXPECT_EQ(wider.Count(PointLabel::kTarget), 4 * 20);
  EXPECT_EQ(wider.Count(PointLabel::kOccluder), 20 * 20 - 4);
}

TEST(PointCloudTest, StrideSamplesEveryNthPixelOfEveryNthRow) {
  const PointCloud cloud = BuildPointCloud(MakeFrame(), Camera(), kBox, kTarget, Stride(2));
  // 20 x 15 samples; (26, 20) is the one missing.
  EXPECT_EQ(cloud.Size(), 20 * 15 - 1);
  // Box columns 8, 10, ..., 30 and rows 6, 8, ..., 24.
  EXPECT_EQ(cloud.box_samples, 12 * 10);
  EXPECT_EQ(cloud.Count(PointLabel::kOccluder), 3 * 10);  // columns 10, 12, 14
  EXPECT_EQ(cloud.Count(PointLabel::kTarget), 7 * 10 - 1);
  EXPECT_EQ(cloud.Count(PointLabel::kScene), 299 - 99);
  // The second point is pixel (2, 0).
  EXPECT_NEAR(cloud.xyz[1].x(), (2.0f - 20.0f) * 3.0f / 50.0f, 1e-6f);
  // The first of row 2 is pixel (0, 2).
  EXPECT_NEAR(cloud.xyz[20].y(), (2.0f - 15.0f) * 3.0f / 50.0f, 1e-6f);
  const PointCloud sparse = BuildPointCloud(MakeFrame(), Camera(), kBox, kTarget, Stride(7));
  EXPECT_EQ(sparse.Size(), 6 * 5);  // columns 0, 7, ..., 35; rows 0, 7, ..., 28
}

TEST(PointCloudTest, MissingAndFarDepthsAreSkipped) {
  RgbdFrame frame = MakeFrame();
  PointCloudOptions near = Stride(1);
  near.max_depth_mm = 2000.0;  // drops the wall
  const PointCloud cloud = BuildPointCloud(frame, Camera(), kBox, kTarget, near);
  EXPECT_EQ(cloud.Size(), 20 * 20 - 4);
  for (const Eigen::Vector3f& p : cloud.xyz) EXPECT_LT(p.z(), 2.0f);
  frame.depth.setTo(0);
  const PointCloud none = BuildPointCloud(frame, Camera(), kBox, kTarget, Stride(1));
  EXPECT_EQ(none.Size(), 0);
  EXPECT_EQ(none.box_samples, 24 * 20);
  EXPECT_EQ(none.Count(PointLabel::kScene), 0);
}

TEST(PointCloudTest, WithoutABoxOrATargetEveryPointIsScene) {
  const RgbdFrame frame = MakeFrame();
  for (const PointCloud& cloud :
       {BuildPointCloud(frame, Camera(), std::nullopt, kTarget, Stride(1)),
        BuildPointCloud(frame, Camera(), kBox, std::nullopt, Stride(1)),
        BuildPointCloud(frame, Camera(), kBox, DepthGaussian{}, Stride(1))}) {
    EXPECT_EQ(cloud.Size(), kWidth * kHeight - 4);
    EXPECT_EQ(cloud.Count(PointLabel::kScene), cloud.Size());
    EXPECT_EQ(cloud.box_samples, 0);
  }
}

TEST(PointCloudTest, GreyWithoutColourAndClearErrorsOnBadInput) {
  RgbdFrame frame = MakeFrame();
  frame.color = cv::Mat();
  const PointCloud grey = BuildPointCloud(frame, Camera(), kBox, kTarget, Stride(1));
  ASSERT_EQ(grey.Size(), kWidth * kHeight - 4);
  EXPECT_EQ(grey.rgb[0], (std::array<uint8_t, 3>{128, 128, 128}));

  RgbdFrame small = MakeFrame();
  small.color = cv::Mat(10, 10, CV_8UC3);
  EXPECT_THROW(BuildPointCloud(small, Camera(), kBox, kTarget), std::invalid_argument);
  RgbdFrame metres = MakeFrame();
  metres.depth.convertTo(metres.depth, CV_32F, 0.001);
  EXPECT_THROW(BuildPointCloud(metres, Camera(), kBox, kTarget), std::invalid_argument);
  EXPECT_THROW(BuildPointCloud(MakeFrame(), Camera(), kBox, kTarget, Stride(0)),
               std::invalid_argument);
  EXPECT_FALSE(Stride(0).Check());
  EXPECT_TRUE(PointCloudOptions{}.Check());
  EXPECT_EQ(PointCloudOptions{}.stride, 2);
  EXPECT_EQ(BuildPointCloud(RgbdFrame{}, Camera(), kBox, kTarget).Size(), 0);
}

TEST(BoxFrustumTest, CornersProjectBackToTheBoxCorners) {
  const Intrinsics camera = Camera();
  const Box box{10.0, 5.0, 20.0, 20.0};
  const auto corners = BoxFrustum(box, camera, 0.5, 4.0);
  // Near top-left: ((10 - 20) 0.5 / 50, (5 - 15) 0.5 / 50, 0.5).
  EXPECT_NEAR(corners[0].x(), -0.1, 1e-12);
  EXPECT_NEAR(corners[0].y(), -0.1, 1e-12);
  EXPECT_NEAR(corners[0].z(), 0.5, 1e-12);
  // Far bottom-right: ((30 - 20) 4 / 50, (25 - 15) 4 / 50, 4).
  EXPECT_NEAR(corners[6].x(), 0.8, 1e-12);
  EXPECT_NEAR(corners[6].y(), 0.8, 1e-12);
  EXPECT_NEAR(corners[6].z(), 4.0, 1e-12);
  const double us[4] = {box.x, box.Right(), box.Right(), box.x};
  const double vs[4] = {box.y, box.y, box.Bottom(), box.Bottom()};
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d& p = corners[static_cast<size_t>(i)];
    EXPECT_NEAR(p.z(), i < 4 ? 0.5 : 4.0, 1e-12) << i;
    EXPECT_NEAR(camera.fx * p.x() / p.z() + camera.cx, us[i % 4], 1e-9) << i;
    EXPECT_NEAR(camera.fy * p.y() / p.z() + camera.cy, vs[i % 4], 1e-9) << i;
  }
  EXPECT_THROW(BoxFrustum(box, camera, 0.0, 4.0), std::invalid_argument);
  EXPECT_THROW(BoxFrustum(box, camera, 2.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
