#include "tracking/synth/synth_render.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "tests/tracking/synth/synth_fixtures.h"

namespace rgbd::tracking {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using testing::Camera;
using testing::Grey;
using testing::LookAlongY;
using testing::Wall;

// The pixel box of the pixels of `id`, or an empty rect.
cv::Rect PixelsOf(const cv::Mat& ids, uint16_t id, int* count = nullptr) {
  int x0 = ids.cols, y0 = ids.rows, x1 = -1, y1 = -1, n = 0;
  for (int v = 0; v < ids.rows; ++v) {
    for (int u = 0; u < ids.cols; ++u) {
      if (ids.at<uint16_t>(v, u) != id) continue;
      ++n;
      x0 = std::min(x0, u);
      x1 = std::max(x1, u);
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
  }
  if (count) *count = n;
  if (n == 0) return {};
  return cv::Rect(cv::Point(x0, y0), cv::Point(x1 + 1, y1 + 1));
}

TEST(SynthRenderTest, ZBufferKeepsTheNearestSurfaceWhateverTheOrder) {
  const Intrinsics k = Camera(320, 240);
  const SynthPrimitive sphere = SynthSphere({0, 1.5, 0}, 0.3, Grey(), 5);
  Isometry3d pose = Isometry3d::Identity();
  pose.translation() = Vector3d(0, 3.0, 0);
  const SynthPrimitive box = SynthBox(pose, {0.8, 0.2, 0.8}, Grey(), 6);
  const SynthRendering a = RenderSynth({sphere, box}, k, LookAlongY(), {});
  const SynthRendering b = RenderSynth({box, sphere}, k, LookAlongY(), {});
  const int cu = static_cast<int>(k.cx), cv_ = static_cast<int>(k.cy);
  EXPECT_EQ(a.ids.at<uint16_t>(cv_, cu), 5);
  EXPECT_NEAR(a.depth.at<float>(cv_, cu), 1.2, 1e-4);  // sphere front
  const int on_box = cu + static_cast<int>(std::lround(k.fx * 0.6 / 2.8));
  EXPECT_EQ(a.ids.at<uint16_t>(cv_, on_box), 6);
  EXPECT_NEAR(a.depth.at<float>(cv_, on_box), 2.8, 1e-4);  // box front face
  EXPECT_EQ(cv::norm(a.depth, b.depth, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.ids, b.ids, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.color, b.color, cv::NORM_INF), 0.0);
  // The box behind shows around the sphere, and is hidden by it.
  int sphere_px = 0, box_px = 0;
  PixelsOf(a.ids, 5, &sphere_px);
  PixelsOf(a.ids, 6, &box_px);
  const double sphere_area =
      std::acos(-1.0) * std::pow(k.fx * 0.3 / std::sqrt(1.5 * 1.5 - 0.09), 2);
  EXPECT_NEAR(sphere_px, sphere_area, 0.02 * sphere_area);
  const double box_area = std::pow(2 * k.fx * 0.8 / 2.8, 2);
  EXPECT_NEAR(box_px, box_area - sphere_px, 0.02 * box_area);
}

TEST(SynthRenderTest, ShapesProjectWhereGeometrySaysTheyShould) {
  const Intrinsics k = Camera(320, 240);
  const double f = k.fx;
  auto expect_extent =
      [&](const SynthPrimitive& p, double half_u, double half_v, const char* what) {
        const SynthRendering r = RenderSynth({p}, k, LookAlongY(), {});
        const cv::Rect box = PixelsOf(r.ids, p.id);
        ASSERT_FALSE(box.empty()) << what;
        EXPECT_NEAR(box.x, k.cx - half_u, 1.0) << what;
        EXPECT_NEAR(box.x + box.width - 1, k.cx + half_u, 1.0) << what;
        EXPECT_NEAR(box.y, k.cy - half_v, 1.0) << what;
        EXPECT_NEAR(box.y + box.height - 1, k.cy + half_v, 1.0) << what;
      };
  Isometry3d pose = Isometry3d::Identity();
  pose.translation() = Vector3d(0, 2.0, 0);
  // Box: its front face at y = 1.9.
  expect_extent(
      SynthBox(pose, {0.3, 0.1, 0.2}, Grey(), 7), f * 0.3 / 1.9, f * 0.2 / 1.9, "box");
  // Upright cylinder: the side's tangent rays, the top cap's near edge.
  expect_extent(SynthCylinder({0, 2, -0.3}, {0, 2, 0.3}, 0.2, Grey(), 7),
                f * 0.2 / std::sqrt(4.0 - 0.04),
                f * 0.3 / 1.8,
                "cylinder");
  // Horizontal capsule: the end spheres' tangents and the side's.
  const double end = std::tan(std::atan(0.4 / 2.0) + std::asin(0.1 / std::sqrt(4.16)));
  expect_extent(SynthCapsule({-0.4, 2, 0}, {0.4, 2, 0}, 0.1, Grey(), 7),
                f * end,
                f * 0.1 / std::sqrt(4.0 - 0.01),
                "capsule");
  // Ellipsoid with semi-axes (a, b, c) along (x, y, z) at distance d: the
  // tangent rays give half-extents f a / sqrt(d^2 - b^2), f c / sqrt(d^2 - b^2).
  Isometry3d e = Isometry3d::Identity();
  e.translation() = Vector3d(0, 2.0, 0);
  expect_extent(SynthEllipsoid(e, {0.3, 0.15, 0.2}, Grey(), 7),
                f * 0.3 / std::sqrt(4.0 - 0.0225),
                f * 0.2 / std::sqrt(4.0 - 0.0225),
                "ellipsoid");
  expect_extent(
      SynthQuad({0, 2, 0}, Vector3d::UnitX(), Vector3d::UnitZ(), 0.5, 0.25, Grey(), 7),
      f * 0.5 / 2.0,
      f * 0.25 / 2.0,
      "quad");
  expect_extent(SynthSphere({0, 2, 0}, 0.25, Grey(), 7),
                f * 0.25 / std::sqrt(4.0 - 0.0625),
                f * 0.25 / std::sqrt(4.0 - 0.0625),
                "sphere");
}

TEST(SynthRenderTest, ScreenRectContainsEveryPixelEvenAcrossTheNearPlane) {
  const Intrinsics k = Camera(160, 120);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int drawn = 0;
  for (int i = 0; i < 200; ++i) {
    const Vector3d c(1.5 * u(rng), 1.2 + 1.2 * u(rng), 1.0 * u(rng));
    Isometry3d pose = Isometry3d::Identity();
    pose.linear() =
        Eigen::AngleAxisd(3.0 * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized())
            .toRotationMatrix();
    pose.translation() = c;
    const Vector3d size(0.1 + 0.5 * std::abs(u(rng)),
                        0.1 + 0.5 * std::abs(u(rng)),
                        0.1 + 0.5 * std::abs(u(rng)));
    SynthPrimitive p;
    p.shape = static_cast<SynthShape>(i % 5);
    p.pose = pose;
    p.size = size;
    p.id = 9;
    const SynthRendering r = RenderSynth({p}, k, LookAlongY(), {});
    const cv::Rect pixels = PixelsOf(r.ids, 9);
    if (pixels.empty()) continue;
    ++drawn;
    const cv::Rect rect = SynthScreenRect(p, k, LookAlongY());
    EXPECT_EQ((pixels & rect), pixels) << "shape " << i % 5 << " at " << c.transpose();
    // Coverage alone is the drawn area.
    int n = 0;
    PixelsOf(r.ids, 9, &n);
    EXPECT_EQ(CountSynthCoverage({p}, k, LookAlongY()), n);
  }
  EXPECT_GT(drawn, 100);
}

TEST(SynthRenderTest, RegionRenderingMatchesTheFullImage) {
  const Intrinsics k = Camera(160, 120);
  const std::vector<SynthPrimitive> prims = {
      Wall(3.0),
      SynthSphere({0.2, 1.5, 0.1}, 0.3, Grey(), 5),
      SynthCapsule({-0.5, 2, -0.3}, {0.1, 2.2, 0.4}, 0.1, Grey(), 6)};
  const SynthRendering full = RenderSynth(prims, k, LookAlongY(), {});
  SynthRenderOptions options;
  options.region = cv::Rect(40, 30, 50, 40);
  const SynthRendering part = RenderSynth(prims, k, LookAlongY(), {}, options);
  EXPECT_EQ(
      cv::norm(full.depth(options.region), part.depth(options.region), cv::NORM_INF),
      0.0);
  EXPECT_EQ(cv::norm(full.ids(options.region), part.ids(options.region), cv::NORM_INF),
            0.0);
  EXPECT_EQ(
      cv::norm(full.color(options.region), part.color(options.region), cv::NORM_INF),
      0.0);
  cv::Mat outside = part.ids.clone();
  outside(options.region).setTo(0);
  EXPECT_EQ(cv::countNonZero(outside), 0);
  // Without shading only depth and ids are produced, and they are the same.
  options.shade = false;
  const SynthRendering bare = RenderSynth(prims, k, LookAlongY(), {}, options);
  EXPECT_TRUE(bare.color.empty());
  EXPECT_EQ(cv::norm(full.ids(options.region), bare.ids(options.region), cv::NORM_INF),
            0.0);
}

TEST(SynthRenderTest, ShadingFollowsLightAndGain) {
  const Intrinsics k = Camera(160, 120);
  SynthLighting light;
  light.to_light = Vector3d(0, -1, 0);  // from the camera's side: the wall faces it
  const cv::Vec3b lit =
      RenderSynth({Wall(2.0)}, k, LookAlongY(), light).color.at<cv::Vec3b>(60, 80);
  light.gain = 0.5f;
  const cv::Vec3b dim =
      RenderSynth({Wall(2.0)}, k, LookAlongY(), light).color.at<cv::Vec3b>(60, 80);
  light.to_light = Vector3d(0, 1, 0);  // from behind the wall: ambient only
  light.gain = 1.0f;
  const cv::Vec3b back =
      RenderSynth({Wall(2.0)}, k, LookAlongY(), light).color.at<cv::Vec3b>(60, 80);
  EXPECT_GT(lit[0], dim[0] + 30);
  EXPECT_GT(lit[0], back[0] + 30);
  // Linear 0.5 * (0.38 * 0.8 + 0.72) = 0.512 is 188 after the 2.2 gamma.
  EXPECT_NEAR(lit[0], 188, 2);
}

TEST(SynthRenderTest, InvalidInputThrows) {
  Intrinsics bad;
  bad.width = 0;
  EXPECT_THROW(RenderSynth({Wall(2.0)}, bad, LookAlongY(), {}), std::invalid_argument);
  SynthDepthNoise noise;
  noise.max_range_m = 0.1;
  EXPECT_FALSE(noise.Check());
  const Intrinsics k = Camera(160, 120);
  const SynthRendering r = RenderSynth({Wall(2.0)}, k, LookAlongY(), {});
  EXPECT_THROW(SimulateSynthDepth(r, k, noise, 1), std::invalid_argument);
  EXPECT_THROW(SimulateSynthDepth(r, Camera(320, 240), {}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
