#include "tracking/trackers/flow_tracker.h"

#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace rgbd::tracking {
namespace {

// Blurred noise: texture everywhere, as optical flow needs.
cv::Mat Texture(uint64_t seed, int width = 320, int height = 240) {
  cv::Mat noise(height, width, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  return noise;
}

// `image` scaled by `scale` about `centre` and then moved by `shift`.
cv::Mat Warp(const cv::Mat& image, double scale, cv::Point2d centre, cv::Point2d shift) {
  cv::Mat m = (cv::Mat_<double>(2, 3) << scale, 0, (1 - scale) * centre.x + shift.x,  //
               0, scale, (1 - scale) * centre.y + shift.y);
  cv::Mat out;
  cv::warpAffine(image, out, m, image.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

const Box kBox{120, 80, 64, 56};

TEST(FlowTrackerTest, FollowsAKnownTranslation) {
  const cv::Mat a = Texture(1);
  const cv::Point2d shift(6.0, -3.5);
  const cv::Mat b = Warp(a, 1.0, {0, 0}, shift);
  const FlowResult r = TrackBoxByFlow(a, b, kBox);
  ASSERT_TRUE(r.box.has_value());
  EXPECT_NEAR(r.shift.x, shift.x, 0.5);
  EXPECT_NEAR(r.shift.y, shift.y, 0.5);
  EXPECT_NEAR(r.box->CenterX(), kBox.CenterX() + shift.x, 0.5);
  EXPECT_NEAR(r.box->CenterY(), kBox.CenterY() + shift.y, 0.5);
  EXPECT_NEAR(r.scale, 1.0, 0.02);
  EXPECT_GT(r.confidence, 0.9);
  EXPECT_EQ(r.num_points, 100);
}

TEST(FlowTrackerTest, FollowsAKnownScale) {
  const cv::Mat a = Texture(2);
  const cv::Point2d centre(kBox.CenterX(), kBox.CenterY());
  const cv::Mat b = Warp(a, 1.08, centre, {2.0, 1.0});
  const FlowResult r = TrackBoxByFlow(a, b, kBox);
  ASSERT_TRUE(r.box.has_value());
  EXPECT_NEAR(r.scale, 1.08, 0.02);
  EXPECT_NEAR(r.box->w, kBox.w * 1.08, 1.5);
  EXPECT_NEAR(r.box->h, kBox.h * 1.08, 1.5);
  EXPECT_NEAR(r.box->CenterX(), centre.x + 2.0, 0.75);
  EXPECT_NEAR(r.box->CenterY(), centre.y + 1.0, 0.75);
  EXPECT_GT(r.confidence, 0.8);

  const cv::Mat c = Warp(a, 1.0 / 1.08, centre, {0, 0});
  const FlowResult shrink = TrackBoxByFlow(a, c, kBox);
  EXPECT_NEAR(shrink.scale, 1.0 / 1.08, 0.02);
}

TEST(FlowTrackerTest, LowConfidenceWhenTheContentIsReplaced) {
  // What the box held is gone: a still, darker occluder with its own
  // texture took its place. There is no motion either way (forward-backward
  // consistent), but the points no longer look the same.
  const cv::Mat a = Texture(3);
  cv::Mat b = a.clone();
  cv::Mat occluder = Texture(4)(cv::Rect(100, 60, 104, 96)) * 0.4;
  occluder.copyTo(b(cv::Rect(100, 60, 104, 96)));
  const FlowResult replaced = TrackBoxByFlow(a, b, kBox);
  const FlowResult same = TrackBoxByFlow(a, Warp(a, 1.0, {0, 0}, {3, 3}), kBox);
  EXPECT_LT(replaced.confidence, 0.5);
  EXPECT_GT(same.confidence, 0.9);
}

TEST(FlowTrackerTest, BoxesAtTheBorderAndTinyBoxes) {
  const cv::Mat a = Texture(5);
  const cv::Mat b = Warp(a, 1.0, {0, 0}, {-4, 0});
  // Half outside the image: the visible part's points still move it.
  const FlowResult edge = TrackBoxByFlow(a, b, Box{-30, 100, 60, 40});
  ASSERT_TRUE(edge.box.has_value());
  EXPECT_NEAR(edge.shift.x, -4.0, 0.75);
  // A thin box (the crop is widened for DIS's pyramid) does not crash.
  const FlowResult thin = TrackBoxByFlow(a, b, Box{150, 20, 3, 150});
  EXPECT_EQ(thin.num_points, 100);
  // Entirely outside: nothing to track.
  EXPECT_FALSE(TrackBoxByFlow(a, b, Box{400, 100, 20, 20}).box.has_value());
}

TEST(FlowTrackerTest, Errors) {
  const cv::Mat a = Texture(6);
  EXPECT_THROW(TrackBoxByFlow(a, Texture(6, 160, 120), kBox), std::invalid_argument);
  cv::Mat colour;
  cv::cvtColor(a, colour, cv::COLOR_GRAY2BGR);
  EXPECT_THROW(TrackBoxByFlow(colour, colour, kBox), std::invalid_argument);
  EXPECT_THROW(TrackBoxByFlow(a, a, Box{0, 0, 0, 10}), std::invalid_argument);
  FlowTrackerOptions bad;
  bad.grid_points = 1;
  EXPECT_FALSE(bad.Check());
  EXPECT_THROW(TrackBoxByFlow(a, a, kBox, bad), std::invalid_argument);
  EXPECT_TRUE(FlowTrackerOptions{}.Check());
}

}  // namespace
}  // namespace rgbd::tracking
