#include "tracking/synth/synth_scene.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/tracking/synth/synth_fixtures.h"

namespace rgbd::tracking {
namespace {

using Eigen::Vector3d;
using testing::SameImage;
using testing::WalkBehind;

TEST(SynthSceneTest, SameSeedSameFramesDifferentSeedDifferentFrames) {
  const SynthSpec spec = WalkBehind(SynthOcclusion::kFull, 20);
  const SynthScene a(spec), b(spec);
  SynthSpec other = spec;
  other.seed = 18;
  const SynthScene c(other);
  for (const int i : {0, 7, 19}) {
    const SynthFrame fa = a.Render(i), fb = b.Render(i), fc = c.Render(i);
    EXPECT_TRUE(SameImage(fa.rgbd.color, fb.rgbd.color)) << i;
    EXPECT_TRUE(SameImage(fa.rgbd.depth, fb.rgbd.depth)) << i;
    EXPECT_TRUE(SameImage(fa.ids, fb.ids)) << i;
    EXPECT_EQ(fa.truth.box, fb.truth.box);
    EXPECT_FALSE(SameImage(fa.rgbd.color, fc.rgbd.color)) << i;
    EXPECT_FALSE(SameImage(fa.rgbd.depth, fc.rgbd.depth)) << i;
  }
  // Rendering on other threads, in another order, changes nothing.
  auto far = std::async(std::launch::async, [&] { return a.Render(19); });
  auto near = std::async(std::launch::async, [&] { return b.Render(7); });
  EXPECT_TRUE(SameImage(far.get().rgbd.color, b.Render(19).rgbd.color));
  EXPECT_TRUE(SameImage(near.get().rgbd.depth, a.Render(7).rgbd.depth));
}

TEST(SynthSceneTest, ShorteningASequenceKeepsItsFrames) {
  // The layout (furniture, occluder) does not depend on the length, so
  // `--frames 20` gives the first 20 frames of the full sequence.
  SynthSpec spec = WalkBehind(SynthOcclusion::kFull, 60);
  SynthSpec short_spec = spec;
  short_spec.num_frames = 20;
  const SynthScene full(spec), part(short_spec);
  for (const int i : {0, 10, 19}) {
    const SynthFrame a = full.Render(i), b = part.Render(i);
    EXPECT_TRUE(SameImage(a.rgbd.color, b.rgbd.color)) << i;
    EXPECT_TRUE(SameImage(a.rgbd.depth, b.rgbd.depth)) << i;
  }
}

TEST(SynthSceneTest, GroundTruthIsTheMinimalBoxOfVisibleTargetPixels) {
  const SynthScene scene(WalkBehind(SynthOcclusion::kFull));
  int hidden = 0, partial = 0;
  for (int i = 0; i < scene.NumFrames(); ++i) {
    const SynthFrame f = scene.Render(i);
    int x0 = f.ids.cols, y0 = f.ids.rows, x1 = -1, y1 = -1, n = 0;
    for (int v = 0; v < f.ids.rows; ++v) {
      for (int u = 0; u < f.ids.cols; ++u) {
        if (f.ids.at<uint16_t>(v, u) != kSynthTargetId) continue;
        ++n;
        x0 = std::min(x0, u);
        x1 = std::max(x1, u);
        y0 = std::min(y0, v);
        y1 = std::max(y1, v);
      }
    }
    EXPECT_EQ(f.truth.visible_pixels, n) << i;
    if (n == 0) {
      EXPECT_FALSE(f.truth.box.has_value()) << i;
      ++hidden;
    } else {
      ASSERT_TRUE(f.truth.box.has_value()) << i;
      EXPECT_EQ(*f.truth.box,
                (Box{double(x0), double(y0), double(x1 - x0 + 1), double(y1 - y0 + 1)}))
          << i;
    }
    if (f.truth.InView() && f.truth.visible_fraction < 1.0 && n > 0) ++partial;
    // The fast path gives exactly the same truth.
    const SynthTruth t = scene.RenderTruth(i);
    EXPECT_EQ(t.box, f.truth.box) << i;
    EXPECT_EQ(t.visible_pixels, f.truth.visible_pixels) << i;
    EXPECT_EQ(t.unoccluded_pixels, f.truth.unoccluded_pixels) << i;
  }
  // The cabinet hides the whole target for a while, and parts of it around that.
  EXPECT_GE(hidden, 8);
  EXPECT_GE(partial, 4);
}

TEST(SynthSceneTest, FullOcclusionHasNoBoxWhileTheTargetIsInView) {
  const SynthScene scene(WalkBehind(SynthOcclusion::kFull));
  const int middle = scene.NumFrames() / 2;
  const SynthTruth t = scene.RenderTruth(middle);
  EXPECT_TRUE(t.InView());
  EXPECT_GT(t.unoccluded_pixels, 200);
  EXPECT_EQ(t.visible_pixels, 0);
  EXPECT_EQ(t.visible_fraction, 0.0);
  EXPECT_FALSE(t.box.has_value());
  // Without the occluder the same frame shows the whole target.
  const SynthScene open(WalkBehind(SynthOcclusion::kNone));
  const SynthTruth u = open.RenderTruth(middle);
  ASSERT_TRUE(u.box.has_value());
  EXPECT_EQ(u.visible_fraction, 1.0);
  EXPECT_EQ(u.unoccluded_pixels, t.unoccluded_pixels);
}

TEST(SynthSceneTest, PartialOcclusionShrinksTheBoxToTheVisiblePart) {
  const SynthScene occluded(WalkBehind(SynthOcclusion::kPartial));
  const SynthScene open(WalkBehind(SynthOcclusion::kNone));
  int compared = 0, shorter = 0;
  for (int i = 0; i < occluded.NumFrames(); ++i) {
    // The occluder's random stream does not move the target.
    const auto a = occluded.TargetPrimitives(i), b = open.TargetPrimitives(i);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_TRUE(a[0].pose.isApprox(b[0].pose, 0.0));
    const SynthTruth p = occluded.RenderTruth(i), q = open.RenderTruth(i);
    ASSERT_TRUE(q.box.has_value());
    ASSERT_TRUE(p.box.has_value()) << "a partial occluder never hides everything: " << i;
    if (p.visible_fraction >= 0.9) continue;
    ++compared;
    EXPECT_LT(p.box->Area(), 0.9 * q.box->Area()) << i;
    EXPECT_EQ(IntersectionArea(*p.box, *q.box), p.box->Area()) << i;  // inside
    // Shorter once both feet are hidden, narrower while one still shows.
    EXPECT_TRUE(p.box->h < q.box->h || p.box->w < q.box->w) << i;
    shorter += p.box->h < q.box->h;
    EXPECT_EQ(p.box->y, q.box->y) << i;  // the top stays visible
  }
  EXPECT_GE(compared, 5);
  EXPECT_GE(shorter, 3);
}

TEST(SynthSceneTest, ArticulatedTargetsDeform) {
  for (const SynthTargetKind kind : {SynthTargetKind::kHuman, SynthTargetKind::kAnimal}) {
    SynthSpec spec = WalkBehind(SynthOcclusion::kNone, 45);
    spec.target = kind;
    spec.target_speed = 0.9;
    spec = spec.WithImageSize(320, 240);
    const SynthScene scene(spec);
    std::vector<SynthTruth> truth;
    for (int i = 0; i < scene.NumFrames(); ++i) truth.push_back(scene.RenderTruth(i));
    const SynthSequenceStats stats = ComputeSynthStats(truth, spec.camera);
    EXPECT_EQ(stats.no_box_frames, 0);
    // Swinging legs and arms change the box's shape by a third or more.
    EXPECT_GT(stats.max_aspect / stats.min_aspect, 1.3) << static_cast<int>(kind);
  }
}

TEST(SynthSceneTest, EveryTargetKindAndShapeIsVisible) {
  for (int kind = 0; kind < 3; ++kind) {
    for (int shape = 0; shape < (kind == 0 ? 4 : 1); ++shape) {
      SynthSpec spec;
      spec.target = static_cast<SynthTargetKind>(kind);
      spec.rigid_shape = static_cast<SynthRigidShape>(shape);
      spec.num_frames = 5;
      spec.path = {Vector3d(0.0, 2.0, 1.0)};
      spec = spec.WithImageSize(160, 120);
      const SynthFrame f = SynthScene(spec).Render(2);
      ASSERT_TRUE(f.truth.box.has_value()) << kind << "/" << shape;
      EXPECT_EQ(f.truth.visible_fraction, 1.0);
      EXPECT_GT(f.truth.visible_pixels, 30);
      // Depth on the target is its true depth, within the noise model.
      const cv::Rect r(int(f.truth.box->x),
                       int(f.truth.box->y),
                       int(f.truth.box->w),
                       int(f.truth.box->h));
      double err = 0.0;
      int n = 0;
      for (int v = r.y; v < r.y + r.height; ++v) {
        for (int u = r.x; u < r.x + r.width; ++u) {
          const uint16_t mm = f.rgbd.depth.at<uint16_t>(v, u);
          if (f.ids.at<uint16_t>(v, u) != kSynthTargetId || mm == 0) continue;
          err += std::abs(mm - 1000.0 * f.true_depth.at<float>(v, u));
          ++n;
        }
      }
      ASSERT_GT(n, 10);
      EXPECT_LT(err / n, 10.0);  // sigma at ~2 m is 6 mm
    }
  }
}

TEST(SynthSceneTest, FramesHaveKinectRangeDepthAnd30FpsTimestamps) {
  const SynthScene scene(WalkBehind(SynthOcclusion::kNone, 10));
  for (int i = 0; i < 10; ++i) {
    const SynthFrame f = scene.Render(i, false);
    EXPECT_EQ(f.rgbd.index, i);
    EXPECT_EQ(f.rgbd.color_timestamp_us, std::llround(i * 1e6 / 30.0));
    EXPECT_EQ(f.rgbd.depth_timestamp_us, f.rgbd.color_timestamp_us);
    EXPECT_EQ(f.rgbd.color.type(), CV_8UC3);
    ASSERT_EQ(f.rgbd.depth.type(), CV_16UC1);
    EXPECT_TRUE(f.ids.empty());
    double lo, hi;
    cv::minMaxLoc(f.rgbd.depth, &lo, &hi, nullptr, nullptr, f.rgbd.depth > 0);
    EXPECT_GE(lo, 500.0);
    EXPECT_LE(hi, 6000.0);
    // Mostly valid, with holes: edges, shadows, dropouts, far corners.
    const double valid = cv::countNonZero(f.rgbd.depth) / double(f.rgbd.depth.total());
    EXPECT_GT(valid, 0.6);
    EXPECT_LT(valid, 0.995);
  }
  EXPECT_THROW(scene.Render(10), std::out_of_range);
  EXPECT_THROW(scene.RenderTruth(-1), std::out_of_range);
}

TEST(SynthSceneTest, ImageSizeScalesTheGroundTruth) {
  SynthSpec spec = WalkBehind(SynthOcclusion::kNone, 5);
  const SynthTruth big = SynthScene(spec.WithImageSize(640, 480)).RenderTruth(2);
  const SynthTruth small = SynthScene(spec.WithImageSize(320, 240)).RenderTruth(2);
  ASSERT_TRUE(big.box && small.box);
  EXPECT_NEAR(small.box->x, big.box->x / 2, 1.5);
  EXPECT_NEAR(small.box->y, big.box->y / 2, 1.5);
  EXPECT_NEAR(small.box->w, big.box->w / 2, 1.5);
  EXPECT_NEAR(small.box->h, big.box->h / 2, 1.5);
}

// A person crossing fast in front of a still camera, 320x240.
SynthSpec FastCrossing() {
  SynthSpec spec = SynthSpec().WithImageSize(320, 240);
  spec.num_frames = 12;
  spec.path = {Vector3d(-1.2, 3.0, 0.0), Vector3d(1.2, 3.0, 0.0)};
  spec.target_speed = 3.0;
  spec.textured_target = true;
  return spec;
}

// Mean and spread of the colour over the target's pixels, and the target's
// pixels that have a depth reading.
struct TargetPixels {
  double mean_luma = 0.0;
  double detail = 0.0;  // mean |horizontal gradient| of the grey image
  int with_depth = 0;
  int count = 0;
};

TargetPixels Measure(const SynthFrame& frame) {
  cv::Mat grey;
  cv::cvtColor(frame.rgbd.color, grey, cv::COLOR_BGR2GRAY);
  TargetPixels t;
  for (int v = 0; v < grey.rows; ++v) {
    for (int u = 1; u + 1 < grey.cols; ++u) {
      if (frame.ids.at<uint16_t>(v, u) != kSynthTargetId) continue;
      ++t.count;
      t.mean_luma += grey.at<uint8_t>(v, u);
      t.detail += std::abs(grey.at<uint8_t>(v, u + 1) - grey.at<uint8_t>(v, u - 1));
      t.with_depth += frame.rgbd.depth.at<uint16_t>(v, u) > 0;
    }
  }
  if (t.count > 0) {
    t.mean_luma /= t.count;
    t.detail /= t.count;
  }
  return t;
}

TEST(SynthSceneTest, MotionBlurSoftensAMovingTargetOnly) {
  const SynthSpec sharp = FastCrossing();
  SynthSpec blurred = sharp;
  blurred.motion_blur = 0.9;
  const SynthFrame a = SynthScene(sharp).Render(6);
  const SynthFrame b = SynthScene(blurred).Render(6);
  // Depth and ground truth are the frame's own.
  EXPECT_TRUE(SameImage(a.rgbd.depth, b.rgbd.depth));
  EXPECT_EQ(a.truth.box, b.truth.box);
  const TargetPixels ta = Measure(a), tb = Measure(b);
  ASSERT_GT(ta.count, 500);
  // The striped shirt moving ~40 px a frame loses most of its detail.
  EXPECT_LT(tb.detail, 0.7 * ta.detail);
  // The first frame has no earlier view to blur with.
  EXPECT_TRUE(SameImage(SynthScene(sharp).Render(0).rgbd.color,
                        SynthScene(blurred).Render(0).rgbd.color));
}

TEST(SynthSceneTest, ADarkTargetIsDarkAndMostlyWithoutDepth) {
  const SynthSpec plain = FastCrossing();
  SynthSpec dark = plain;
  dark.dark_target = true;
  dark.dark_target_gain = 0.2;
  dark.target_depth_dropout = 0.8;
  const TargetPixels a = Measure(SynthScene(plain).Render(3));
  const TargetPixels b = Measure(SynthScene(dark).Render(3));
  ASSERT_GT(a.count, 500);
  EXPECT_EQ(a.count, b.count);
  EXPECT_LT(b.mean_luma, 0.6 * a.mean_luma);
  // ~80 % of the readings gone (blobs and single pixels), the rest kept.
  EXPECT_LT(b.with_depth, 0.35 * a.with_depth);
  EXPECT_GT(b.with_depth, 0.05 * a.with_depth);
}

TEST(SynthSceneTest, ADistractorInFrontIsNearerThanTheTarget) {
  SynthSpec spec = FastCrossing();
  spec.target_speed = 0.8;
  spec.num_frames = 60;
  spec.distractor = true;
  double behind = 0.0, in_front = 0.0;
  for (const SynthDistractorDepth where :
       {SynthDistractorDepth::kBehind, SynthDistractorDepth::kInFront}) {
    spec.distractor_depth = where;
    const SynthScene scene(spec);
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < spec.num_frames; i += 5) {
      const SynthFrame frame = scene.Render(i);
      for (int v = 0; v < frame.ids.rows; ++v) {
        for (int u = 0; u < frame.ids.cols; ++u) {
          if (frame.ids.at<uint16_t>(v, u) != kSynthDistractorId) continue;
          sum += frame.true_depth.at<float>(v, u);
          ++n;
        }
      }
    }
    ASSERT_GT(n, 50);
    (where == SynthDistractorDepth::kBehind ? behind : in_front) = sum / n;
  }
  // The target walks 3 m away.
  EXPECT_GT(behind, 3.5);
  EXPECT_LT(in_front, 2.5);
}

}  // namespace
}  // namespace rgbd::tracking
