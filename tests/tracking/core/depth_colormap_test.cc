#include "tracking/core/depth_colormap.h"

#include <gtest/gtest.h>

namespace rgbd::tracking {
namespace {

TEST(DepthColormapTest, MissingDepthIsBlackAndNearDiffersFromFar) {
  cv::Mat depth(1, 3, CV_16UC1);
  depth.at<uint16_t>(0, 0) = 0;
  depth.at<uint16_t>(0, 1) = 800;
  depth.at<uint16_t>(0, 2) = 5000;
  const cv::Mat colored = ColorizeDepth(depth, {500, 6000});
  ASSERT_EQ(colored.type(), CV_8UC3);
  EXPECT_EQ(colored.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  const cv::Vec3b near = colored.at<cv::Vec3b>(0, 1);
  const cv::Vec3b far = colored.at<cv::Vec3b>(0, 2);
  // Turbo: near is blue-ish (B > R), far is red-ish (R > B); OpenCV is BGR.
  EXPECT_GT(near[0], near[2]);
  EXPECT_GT(far[2], far[0]);
  EXPECT_EQ(near, DepthColor(800, {500, 6000}));
}

TEST(DepthColormapTest, AutoRangeIgnoresOutliersAndMissing) {
  cv::Mat depth(10, 100, CV_16UC1, cv::Scalar(0));
  // 1000 pixels: 980 between 1000 and 1979 mm, 10 very near, 10 very far.
  for (int i = 0; i < 1000; ++i) {
    depth.at<uint16_t>(i / 100, i % 100) = static_cast<uint16_t>(1000 + i % 980);
  }
  for (int i = 0; i < 10; ++i) depth.at<uint16_t>(0, i) = 10;
  for (int i = 0; i < 10; ++i) depth.at<uint16_t>(9, 90 + i) = 60000;
  const DepthRange range = AutoDepthRange(depth);
  EXPECT_GE(range.min_mm, 1000);
  EXPECT_LE(range.min_mm, 1030);
  EXPECT_LE(range.max_mm, 1979);
  EXPECT_GE(range.max_mm, 1940);
}

TEST(DepthColormapTest, AutoRangeOfEmptyDepthIsKinectRange) {
  const DepthRange range = AutoDepthRange(cv::Mat(4, 4, CV_16UC1, cv::Scalar(0)));
  EXPECT_EQ(range.min_mm, 500);
  EXPECT_EQ(range.max_mm, 6000);
}

}  // namespace
}  // namespace rgbd::tracking
