#include "tracking/synth/synth_render.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "tests/tracking/synth/synth_fixtures.h"

namespace rgbd::tracking {
namespace {

using testing::Camera;
using testing::Grey;
using testing::LookAlongY;
using testing::Wall;

struct Moments {
  double mean = 0.0, stddev = 0.0;
  long count = 0;
};

void Accumulate(const cv::Mat& mm, double* sum, double* sum2, long* n) {
  for (int v = 0; v < mm.rows; ++v) {
    for (int u = 0; u < mm.cols; ++u) {
      const uint16_t d = mm.at<uint16_t>(v, u);
      if (d == 0) continue;
      *sum += d;
      *sum2 += static_cast<double>(d) * d;
      ++*n;
    }
  }
}

Moments PlaneDepthMoments(double distance, const Intrinsics& k) {
  const SynthRendering r = RenderSynth({Wall(distance)}, k, LookAlongY(), {});
  double sum = 0, sum2 = 0;
  long n = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    Accumulate(SimulateSynthDepth(r, k, {}, seed), &sum, &sum2, &n);
  }
  Moments m;
  m.count = n;
  m.mean = sum / n;
  m.stddev = std::sqrt(sum2 / n - m.mean * m.mean);
  return m;
}

TEST(SynthSensorTest, PlaneDepthFollowsTheKinectNoiseModel) {
  const Intrinsics k = Camera(320, 240);
  const Moments near = PlaneDepthMoments(1.0, k);
  const Moments far = PlaneDepthMoments(4.0, k);
  ASSERT_GT(near.count, 300000);  // 4 x 76800 minus the dropouts
  ASSERT_GT(far.count, 300000);
  // Unbiased: sigma / sqrt(n) is 0.003 mm at 1 m and 0.04 mm at 4 m.
  EXPECT_NEAR(near.mean, 1000.0, 0.5);
  EXPECT_NEAR(far.mean, 4000.0, 1.0);
  // sigma(z) = 1.425e-3 z^2: 1.43 mm at 1 m (plus 0.29 mm of rounding to
  // mm), 22.8 mm at 4 m; the ratio follows z^2 = 16.
  EXPECT_NEAR(near.stddev, 1.45, 0.2);
  EXPECT_NEAR(far.stddev, 22.8, 1.5);
  EXPECT_GT(far.stddev / near.stddev, 13.0);
  EXPECT_LT(far.stddev / near.stddev, 18.0);
}

TEST(SynthSensorTest, DepthOutsideTheRangeIsMissing) {
  const Intrinsics k = Camera(160, 120);
  for (const double d : {0.4, 0.45, 6.3, 7.0}) {
    const SynthRendering r = RenderSynth({Wall(d)}, k, LookAlongY(), {});
    EXPECT_EQ(cv::countNonZero(SimulateSynthDepth(r, k, {}, 3)), 0) << d;
  }
  // Near the far limit the noise carries some values past 6 m: they are
  // dropped, never clipped, and nothing beyond the range is reported.
  const SynthRendering r = RenderSynth({Wall(5.95)}, k, LookAlongY(), {});
  const cv::Mat mm = SimulateSynthDepth(r, k, {}, 3);
  double lo, hi;
  cv::minMaxLoc(mm, &lo, &hi, nullptr, nullptr, mm > 0);
  EXPECT_GE(lo, 500.0);
  EXPECT_LE(hi, 6000.0);
  const int valid = cv::countNonZero(mm);
  EXPECT_GT(valid, k.width * k.height / 3);
  EXPECT_LT(valid, k.width * k.height * 9 / 10);
}

TEST(SynthSensorTest, HolesAndProjectorShadowAtDepthEdges) {
  const Intrinsics k = Camera(320, 240);
  SynthDepthNoise noise;
  noise.dropout_probability = 0.0;  // only edges, shadow and grazing angles
  const SynthPrimitive sphere = SynthSphere({0, 1.5, 0}, 0.25, Grey(), 3);
  const SynthRendering r = RenderSynth({Wall(3.0), sphere}, k, LookAlongY(), {});
  const cv::Mat mm = SimulateSynthDepth(r, k, noise, 11);

  // On the row through the centre, the projector (7.5 cm to the right)
  // cannot light the wall just left of the sphere: the shadow is
  // f b (1 / 1.48 - 1 / 3) = 7.4 px wide there, and absent on the right.
  const int row = static_cast<int>(k.cy);
  int left = -1, right = -1;
  for (int u = 0; u < k.width; ++u) {
    if (r.ids.at<uint16_t>(row, u) != 3) continue;
    if (left < 0) left = u;
    right = u;
  }
  ASSERT_GT(left, 20);
  for (int u = left - 6; u <= left - 2; ++u) EXPECT_EQ(mm.at<uint16_t>(row, u), 0) << u;
  EXPECT_NE(mm.at<uint16_t>(row, left - 9), 0);
  for (int u = right + 2; u <= right + 6; ++u) EXPECT_NE(mm.at<uint16_t>(row, u), 0) << u;

  // Pixels at the sphere's outline drop out often; its interior does not.
  int outline = 0, outline_holes = 0, inner = 0, inner_holes = 0;
  for (int v = 1; v + 1 < k.height; ++v) {
    for (int u = 1; u + 1 < k.width; ++u) {
      if (r.ids.at<uint16_t>(v, u) != 3) continue;
      const bool at_edge =
          r.ids.at<uint16_t>(v, u - 1) != 3 || r.ids.at<uint16_t>(v, u + 1) != 3 ||
          r.ids.at<uint16_t>(v - 1, u) != 3 || r.ids.at<uint16_t>(v + 1, u) != 3;
      const bool deep = cv::countNonZero(r.ids(cv::Rect(u - 4, v - 4, 9, 9)) != 3) == 0;
      const bool hole = mm.at<uint16_t>(v, u) == 0;
      if (at_edge) {
        ++outline;
        outline_holes += hole;
      } else if (deep) {
        ++inner;
        inner_holes += hole;
      }
    }
  }
  ASSERT_GT(outline, 150);
  ASSERT_GT(inner, 4000);
  EXPECT_GT(static_cast<double>(outline_holes) / outline, 0.45);
  EXPECT_EQ(inner_holes, 0);
  // Depth inside the sphere is its surface's, within the noise.
  EXPECT_NEAR(mm.at<uint16_t>(row, static_cast<int>(k.cx)), 1250, 10);
}

TEST(SynthSensorTest, SensorModelsAreDeterministicPerSeed) {
  const Intrinsics k = Camera(160, 120);
  const SynthRendering r = RenderSynth(
      {Wall(3.0), SynthSphere({0, 1.5, 0}, 0.3, Grey(), 5)}, k, LookAlongY(), {});
  const cv::Mat d1 = SimulateSynthDepth(r, k, {}, 42),
                d2 = SimulateSynthDepth(r, k, {}, 42);
  const cv::Mat d3 = SimulateSynthDepth(r, k, {}, 43);
  EXPECT_EQ(cv::norm(d1, d2, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(d1, d3, cv::NORM_L1), 1000.0);
  const cv::Mat c1 = SimulateSynthColor(r.color, {}, 42),
                c2 = SimulateSynthColor(r.color, {}, 42);
  const cv::Mat c3 = SimulateSynthColor(r.color, {}, 43);
  EXPECT_EQ(cv::norm(c1, c2, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(c1, c3, cv::NORM_L1), 1000.0);
}

TEST(SynthSensorTest, ColourNoiseHasTheRequestedSigma) {
  const cv::Mat flat(120, 160, CV_8UC3, cv::Scalar(128, 90, 200));
  const cv::Mat noisy = SimulateSynthColor(flat, {}, 5);
  cv::Mat diff;
  cv::subtract(noisy, flat, diff, cv::noArray(), CV_32FC3);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  EXPECT_NEAR(mean[0], 0.0, 0.05);
  EXPECT_NEAR(stddev[0], 2.0, 0.15);
  SynthColorNoise none;
  none.sigma = 0.0;
  EXPECT_EQ(cv::norm(SimulateSynthColor(flat, none, 5), flat, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace rgbd::tracking
