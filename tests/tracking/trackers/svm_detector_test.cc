#include "tracking/trackers/svm_detector.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tracking/synth/synth_scene.h"
#include "tracking/synth/synth_suite.h"

namespace rgbd::tracking {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kTargetSize = 48;
constexpr uint16_t kWallMm = 3000;
constexpr uint16_t kTargetMm = 1500;

// A room-like background: noise and random coloured rectangles at random
// depths in front of a wall.
RgbdFrame Clutter(uint64_t seed) {
  RgbdFrame f;
  f.color = cv::Mat(kHeight, kWidth, CV_8UC3);
  f.depth = cv::Mat(kHeight, kWidth, CV_16UC1, cv::Scalar(kWallMm));
  cv::RNG rng(seed);
  rng.fill(f.color, cv::RNG::UNIFORM, 90, 130);
  for (int i = 0; i < 40; ++i) {
    const int w = rng.uniform(8, 60);
    const int h = rng.uniform(8, 60);
    const cv::Rect r(rng.uniform(0, kWidth - w), rng.uniform(0, kHeight - h), w, h);
    f.color(r).setTo(
        cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)));
    f.depth(r).setTo(rng.uniform(2400, 2900));
  }
  return f;
}

// The target's texture: a coloured checkerboard with a diagonal band.
cv::Mat TargetTexture(int variant = 0) {
  cv::Mat t(kTargetSize, kTargetSize, CV_8UC3);
  for (int y = 0; y < kTargetSize; ++y) {
    for (int x = 0; x < kTargetSize; ++x) {
      const bool check = ((x / 8) + (y / 8)) % 2 == 0;
      const bool band = std::abs(x - y) < 6;
      cv::Vec3b c = check ? cv::Vec3b(30, 40, 200) : cv::Vec3b(220, 210, 40);
      if (band) c = cv::Vec3b(20, 180, 20);
      // The variant (a look-alike) has its band on the other diagonal.
      if (variant == 1 && (band || std::abs(x + y - kTargetSize) < 6)) {
        c = std::abs(x + y - kTargetSize) < 6
                ? cv::Vec3b(20, 180, 20)
                : (check ? cv::Vec3b(30, 40, 200) : cv::Vec3b(220, 210, 40));
      }
      t.at<cv::Vec3b>(y, x) = c;
    }
  }
  return t;
}

// Pastes the texture at `at`; `depth_mm` 0 leaves the depth alone (a
// picture on whatever is behind).
void Paste(RgbdFrame* f, const cv::Mat& texture, cv::Point at, uint16_t depth_mm) {
  const cv::Rect r(at.x, at.y, texture.cols, texture.rows);
  texture.copyTo(f->color(r));
  if (depth_mm != 0) f->depth(r).setTo(depth_mm);
}

Box BoxAt(cv::Point at) {
  return Box{double(at.x), double(at.y), kTargetSize, kTargetSize};
}

cv::Rect SearchRegion(const Box& box, double factor = 3.0) {
  const double w = box.w * factor;
  const double h = box.h * factor;
  return cv::Rect(static_cast<int>(box.CenterX() - 0.5 * w),
                  static_cast<int>(box.CenterY() - 0.5 * h),
                  static_cast<int>(w),
                  static_cast<int>(h));
}

SvmDetectorOptions Rgb() {
  SvmDetectorOptions o;
  o.hog.use_depth = false;
  return o;
}

TEST(SvmDetectorTest, SeparatesJitteredPositivesFromNegatives) {
  RgbdFrame frame = Clutter(1);
  const cv::Point at(130, 90);
  Paste(&frame, TargetTexture(), at, kTargetMm);
  SvmDetector detector;
  detector.Train(frame, BoxAt(at));
  const SvmTrainingStats& s = detector.TrainingStats();
  // 48 px box: 6 x 6 cells at its own resolution.
  EXPECT_EQ(detector.TemplateCellsX(), 6);
  EXPECT_EQ(detector.TemplateCellsY(), 6);
  EXPECT_GE(s.num_positives, 20);
  EXPECT_EQ(s.num_negatives, 200);
  EXPECT_DOUBLE_EQ(s.accuracy, 1.0);
  EXPECT_GT(s.min_positive_score, s.max_negative_score);
  EXPECT_GT(s.mean_positive_score, 0.8);
  EXPECT_LT(s.mean_negative_score, -0.8);
  // Held out: shifts and scales that were not trained on score positive,
  // windows of low overlap negative.
  const Box box = BoxAt(at);
  for (const Box& b : {Box{box.x + 3, box.y - 2, box.w, box.h},
                       Box{box.x - 2, box.y + 3, box.w * 1.03, box.h * 1.03}}) {
    EXPECT_GT(detector.Score(frame, b), 0.3) << ToString(b);
  }
  int negatives = 0;
  int rejected = 0;
  for (int y = 10; y + kTargetSize < kHeight - 10; y += 13) {
    for (int x = 10; x + kTargetSize < kWidth - 10; x += 13) {
      const Box b{double(x), double(y), kTargetSize, kTargetSize};
      if (Iou(b, box) >= 0.3) continue;
      ++negatives;
      rejected += detector.Score(frame, b) < 0.0;
    }
  }
  ASSERT_GT(negatives, 200);
  EXPECT_GE(static_cast<double>(rejected) / negatives, 0.97);
}

TEST(SvmDetectorTest, FindsTranslatedTargetInClutter) {
  for (const bool depth : {false, true}) {
    RgbdFrame first = Clutter(2);
    RgbdFrame second = first;
    second.color = first.color.clone();
    second.depth = first.depth.clone();
    const cv::Point at(120, 80);
    const cv::Point moved(133, 71);
    Paste(&first, TargetTexture(), at, kTargetMm);
    Paste(&second, TargetTexture(), moved, kTargetMm);
    SvmDetector detector(depth ? SvmDetectorOptions() : Rgb());
    detector.Train(first, BoxAt(at));
    const std::vector<Detection> found = detector.Detect(second, SearchRegion(BoxAt(at)));
    ASSERT_FALSE(found.empty());
    EXPECT_LE(found.size(), 5u);
    // Measured 0.85 on the cell grid alone, 0.9 with the sub-cell peak.
    EXPECT_GT(Iou(found[0].box, BoxAt(moved)), 0.88) << ToString(found[0].box);
    EXPECT_GT(found[0].confidence, 0.8);
    // The runners-up (measured: windows half on the target, IoU <= 0.34)
    // score well below the winner (0.97 vs 0.18 for RGB, 1.13 vs -0.15 for
    // RGBD).
    for (size_t i = 1; i < found.size(); ++i) {
      EXPECT_LE(found[i].score, found[i - 1].score);
      EXPECT_LT(found[i].score, found[0].score - 0.6);
    }
  }
}

TEST(SvmDetectorTest, FindsTheSyntheticTexturedBox) {
  SynthSpec spec;
  for (const SynthSpec& s : BuiltInSuite()) {
    if (s.name == "synth_rigid_box_textured") spec = s;
  }
  ASSERT_EQ(spec.name, "synth_rigid_box_textured");
  const SynthScene scene(spec.WithImageSize(kWidth, kHeight));
  const SynthFrame f0 = scene.Render(0);
  ASSERT_TRUE(f0.truth.box.has_value());
  SvmDetector detector;
  detector.Train(f0.rgbd, *f0.truth.box);
  Box last = *f0.truth.box;
  for (int i = 3; i <= 15; i += 3) {
    const SynthFrame f = scene.Render(i);
    ASSERT_TRUE(f.truth.box.has_value());
    const auto found = detector.Detect(f.rgbd, SearchRegion(last));
    ASSERT_FALSE(found.empty());
    EXPECT_GT(Iou(found[0].box, *f.truth.box), 0.7) << "frame " << i;
    detector.Update(f.rgbd, found[0].box);
    last = found[0].box;
  }
}

// The rotating, tumbling textured box: trained on one frame, searched over
// the whole image in the next 60 frames without updates. Depth HOG (the
// box's silhouette against the room) holds up much better than colour
// alone as the texture turns away. Measured from frame 0: RGB 4/12 frames
// found (IoU > 0.5), mean IoU 0.26; RGBD 10/12, 0.58; from frame 15: RGB
// 6/12, 0.38; RGBD 12/12, 0.71. (On synth_human_distractor the two are
// level: 9-12/12 found either way, score margins over the look-alike
// 0.19-0.67 with neither ahead at every start.)
TEST(SvmDetectorTest, RgbdFeaturesBeatRgbOnTheTurningTexturedBox) {
  SynthSpec spec;
  for (const SynthSpec& s : BuiltInSuite()) {
    if (s.name == "synth_rigid_box_textured") spec = s;
  }
  ASSERT_EQ(spec.name, "synth_rigid_box_textured");
  const SynthScene scene(spec.WithImageSize(kWidth, kHeight));
  for (const int start : {0, 15}) {
    const SynthFrame f0 = scene.Render(start);
    ASSERT_TRUE(f0.truth.box.has_value());
    SvmDetector rgb(Rgb());
    SvmDetector rgbd;
    rgb.Train(f0.rgbd, *f0.truth.box);
    rgbd.Train(f0.rgbd, *f0.truth.box);
    int found[2] = {0, 0};
    double iou[2] = {0.0, 0.0};
    const int frames = 12;
    for (int k = 1; k <= frames; ++k) {
      const SynthFrame f = scene.Render(start + 5 * k);
      ASSERT_TRUE(f.truth.box.has_value());
      for (const int d : {0, 1}) {
        const auto best =
            (d ? rgbd : rgb).Detect(f.rgbd, cv::Rect(0, 0, kWidth, kHeight), {1.0});
        ASSERT_FALSE(best.empty());
        const double v = Iou(best[0].box, *f.truth.box);
        iou[d] += v / frames;
        found[d] += v > 0.5;
      }
    }
    EXPECT_GE(found[1], 10) << "start " << start;
    EXPECT_GE(found[1], found[0] + 4) << "start " << start;
    EXPECT_GT(iou[1], iou[0] + 0.2) << "start " << start;
  }
}

// A look-alike of the target's colours printed flat on the wall: only the
// depth HOG tells them apart (the real target stands out of the wall).
TEST(SvmDetectorTest, DepthFeaturesSeparateAFlatLookAlike) {
  RgbdFrame frame = Clutter(3);
  const cv::Point target(100, 90);
  const cv::Point poster(170, 100);
  frame.depth(cv::Rect(poster.x - 8, poster.y - 8, kTargetSize + 16, kTargetSize + 16))
      .setTo(kWallMm);
  Paste(&frame, TargetTexture(), target, kTargetMm);
  Paste(&frame, TargetTexture(), poster, 0);
  double margin[2] = {0.0, 0.0};
  for (const bool depth : {false, true}) {
    SvmDetector detector(depth ? SvmDetectorOptions() : Rgb());
    detector.Train(frame, BoxAt(target));
    margin[depth] =
        detector.Score(frame, BoxAt(target)) - detector.Score(frame, BoxAt(poster));
  }
  // Measured: RGB 0.21 (the same colours; only the surroundings that enter
  // the block normalisation differ), RGBD 0.86.
  EXPECT_LT(std::abs(margin[0]), 0.35) << margin[0];
  EXPECT_GT(margin[1], 0.6) << margin[1];
  EXPECT_GT(margin[1], margin[0] + 0.4);
}

TEST(SvmDetectorTest, HardNegativeMiningWidensTheGapToADistractor) {
  RgbdFrame frame = Clutter(4);
  const cv::Point target(100, 90);
  const cv::Point lookalike(160, 90);
  Paste(&frame, TargetTexture(), target, kTargetMm);
  Paste(&frame, TargetTexture(1), lookalike, kTargetMm);
  SvmDetectorOptions options = Rgb();
  options.initial_negatives = 40;  // few, so that the look-alike is likely missed
  options.update_region_factor = 4.0;
  SvmDetector detector(options);
  detector.Train(frame, BoxAt(target));
  const double gap_before =
      detector.Score(frame, BoxAt(target)) - detector.Score(frame, BoxAt(lookalike));
  detector.Update(frame, BoxAt(target));
  EXPECT_TRUE(detector.LastUpdateRetrained());  // the look-alike was inside the margin
  for (int i = 0; i < 2; ++i) detector.Update(frame, BoxAt(target));
  const double gap_after =
      detector.Score(frame, BoxAt(target)) - detector.Score(frame, BoxAt(lookalike));
  // Measured: 1.96 -> 2.36, the look-alike from -0.96 to -1.34.
  EXPECT_GT(gap_after, gap_before + 0.3) << gap_before << " -> " << gap_after;
  EXPECT_LT(detector.Score(frame, BoxAt(lookalike)), -0.5);
  EXPECT_GT(detector.TrainingStats().num_negatives, 40);
}

TEST(SvmDetectorTest, PoolsStayBounded) {
  RgbdFrame frame = Clutter(5);
  const cv::Point at(120, 90);
  Paste(&frame, TargetTexture(), at, kTargetMm);
  SvmDetectorOptions options;
  options.max_positives = 2;
  options.max_negatives = 210;
  SvmDetector detector(options);
  detector.Train(frame, BoxAt(at));
  const int initial_positives = detector.NumPositives();
  EXPECT_EQ(detector.TrainingStats().num_positives, initial_positives);
  EXPECT_EQ(detector.NumNegatives(), 200);
  for (int i = 0; i < 4; ++i) detector.Update(frame, BoxAt(at));
  EXPECT_EQ(detector.NumPositives(), initial_positives + 2);
  EXPECT_LE(detector.NumNegatives(), 210);
}

TEST(SvmDetectorTest, ErrorsAndOptions) {
  EXPECT_TRUE(SvmDetectorOptions().Check());
  SvmDetectorOptions bad;
  bad.negative_max_iou = 0.8;
  EXPECT_FALSE(bad.Check());
  EXPECT_THROW(SvmDetector{bad}, std::invalid_argument);
  SvmDetector detector;
  const RgbdFrame frame = Clutter(6);
  EXPECT_THROW(detector.Detect(frame, cv::Rect(0, 0, 100, 100)), std::logic_error);
  EXPECT_THROW(detector.Train(frame, Box{10, 10, 0, 20}), std::invalid_argument);
  EXPECT_NEAR(detector.Confidence(0.0), 0.5, 1e-12);
  EXPECT_NEAR(detector.Confidence(1.0), 0.8808, 1e-4);
}

}  // namespace
}  // namespace rgbd::tracking
