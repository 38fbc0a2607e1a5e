#include "tracking/project/time_offset.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rgbd::tracking {
namespace {

constexpr double kPi = 3.14159265358979323846;

Intrinsics SmallCamera() {
  Intrinsics k;
  k.fx = k.fy = 200.0;
  k.cx = 80.0;
  k.cy = 60.0;
  k.width = 160;
  k.height = 120;
  return k;
}

// The camera slides along x, x(t) = 0.4 sin(2 pi t / 1.5 s) (its speed
// changes, so a wrong offset is a wrong place), looking along +z at a floor-
// to-ceiling surface z = 2 + 0.5 x + 0.2 sin(6 y) in world coordinates.
double CameraX(double t) { return 0.4 * std::sin(2 * kPi * t / 1.5); }

cv::Mat Render(const Intrinsics& k, double camera_x) {
  cv::Mat depth(k.height, k.width, CV_16UC1);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double du = (u - k.cx) / k.fx;
      const double dv = (v - k.cy) / k.fy;
      // Solve s = 2 + 0.5 (camera_x + s du) + 0.2 sin(6 s dv) by iteration.
      double s = 2.0;
      for (int it = 0; it < 50; ++it) {
        s = (2.0 + 0.5 * camera_x + 0.2 * std::sin(6.0 * s * dv)) / (1.0 - 0.5 * du);
      }
      depth.at<uint16_t>(v, u) = static_cast<uint16_t>(std::lround(s * 1000.0));
    }
  }
  return depth;
}

// 100 Hz poses on a clock where pose time = frame time + lag.
std::vector<TimedPose> Trajectory(double lag_s) {
  std::vector<TimedPose> poses;
  for (int i = -50; i < 400; ++i) {
    const double t = i / 100.0;
    TimedPose p;
    p.timestamp_us = std::llround((t + lag_s) * 1e6) + 5'000'000;
    p.translation = Eigen::Vector3d(CameraX(t), 0, 0);
    poses.push_back(p);
  }
  return poses;
}

TEST(TimeOffsetTest, FindsTheLagThatMakesTheDepthAgree) {
  const Intrinsics k = SmallCamera();
  std::vector<std::pair<TimedDepth, TimedDepth>> pairs;
  for (int i = 0; i < 60; i += 6) {
    const double t0 = i / 30.0;
    const double t1 = (i + 3) / 30.0;
    pairs.push_back({{Render(k, CameraX(t0)), std::llround(t0 * 1e6) + 5'000'000},
                     {Render(k, CameraX(t1)), std::llround(t1 * 1e6) + 5'000'000}});
  }
  for (double lag : {-0.020, 0.0, 0.033}) {
    const TimeOffsetEstimate e = EstimateTimeOffset(pairs, Trajectory(lag), k);
    ASSERT_TRUE(e.found);
    EXPECT_EQ(e.pairs_used, 10);
    EXPECT_NEAR(e.offset_s, lag, 0.002) << lag;
    ASSERT_EQ(e.offsets_s.size(), 101u);
    ASSERT_EQ(e.costs.size(), 101u);
    // The cost is lowest there and higher 30 ms away.
    const std::size_t best = static_cast<std::size_t>(std::lround((lag + 0.1) / 0.002));
    EXPECT_LT(e.costs[best], e.costs[best + 15]);
    EXPECT_LT(e.costs[best], e.costs[best - 10]);
  }
}

TEST(TimeOffsetTest, NeedsPosesAtEveryOffsetAndValidInput) {
  const Intrinsics k = SmallCamera();
  const cv::Mat depth = Render(k, 0.0);
  // Pairs near the trajectory's start lack a pose at -0.1 s: left out.
  std::vector<std::pair<TimedDepth, TimedDepth>> pairs = {
      {{depth, 4'500'000}, {depth, 4'600'000}}};
  TimeOffsetEstimate e = EstimateTimeOffset(pairs, Trajectory(0.0), k);
  EXPECT_FALSE(e.found);
  EXPECT_EQ(e.pairs_used, 0);
  EXPECT_FALSE(EstimateTimeOffset({}, Trajectory(0.0), k).found);

  pairs = {{{depth, 5'500'000}, {cv::Mat::zeros(10, 10, CV_16UC1), 5'600'000}}};
  EXPECT_THROW(EstimateTimeOffset(pairs, Trajectory(0.0), k), std::invalid_argument);
  TimeOffsetOptions options;
  options.step_s = 0.0;
  EXPECT_THROW(EstimateTimeOffset({}, Trajectory(0.0), k, options), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
