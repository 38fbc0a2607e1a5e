// OpenCV's trackers behind our interface, on hand-made frames with an exact
// ground truth: a textured square translating over a textured background.
#include "tracking/trackers/opencv_trackers.h"

#include <cmath>
#include <ostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/tracking.hpp>
#include <opencv2/tracking/tracking_legacy.hpp>
#include <opencv2/video/tracking.hpp>

#include "tests/tracking/trackers/square_scene.h"
#include "tracking/core/box.h"
#include "tracking/core/thread_rand.h"
#include "tracking/synth/synth_scene.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::tracking {
namespace {

using Scene = test::SquareScene;
constexpr int kWidth = Scene::kWidth;
constexpr int kHeight = Scene::kHeight;
constexpr int kSide = Scene::kSide;

// The square at frame i: from (60, 70), 3 px right and 1 px down a frame.
Box TruthAt(int i) { return Box{60.0 + 3.0 * i, 70.0 + 1.0 * i, kSide, kSide}; }

struct Followed {
  double mean_iou = 0.0;
  int lost = 0;
};

Followed Follow(Tracker& tracker, int frames) {
  const Scene scene;
  tracker.Init(scene.Render(TruthAt(0), 0), TruthAt(0));
  Followed out;
  for (int i = 1; i < frames; ++i) {
    const TrackResult result = tracker.Update(scene.Render(TruthAt(i), i));
    if (!result.box) {
      ++out.lost;
      continue;
    }
    EXPECT_EQ(result.confidence, 1.0) << tracker.Name() << " frame " << i;
    out.mean_iou += Iou(*result.box, TruthAt(i));
  }
  out.mean_iou /= frames - 1;  // a lost frame counts as overlap 0
  return out;
}

struct Case {
  const char* name;
  // Mean IoU over the 23 tracked frames must exceed this (see kCases).
  double min_mean_iou;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

class OpenCvTrackerTest : public ::testing::TestWithParam<Case> {};

TEST_P(OpenCvTrackerTest, FollowsAKnownTranslation) {
  const Case c = GetParam();
  std::unique_ptr<Tracker> tracker = CreateTracker(c.name);
  ASSERT_EQ(tracker->Name(), c.name);
  const Followed followed = Follow(*tracker, 24);
  RecordProperty("mean_iou", std::to_string(followed.mean_iou));
  EXPECT_GT(followed.mean_iou, c.min_mean_iou) << c.name << " lost " << followed.lost;
}

TEST_P(OpenCvTrackerTest, RejectsInvalidInitBoxesAndImages) {
  std::unique_ptr<Tracker> tracker = CreateTracker(GetParam().name);
  const RgbdFrame frame = Scene().Render(TruthAt(0), 0);
  const double nan = std::nan("");
  EXPECT_THROW(tracker->Init(frame, Box{nan, 10, 20, 20}), std::invalid_argument);
  EXPECT_THROW(tracker->Init(frame, Box{10, 10, 0, 20}), std::invalid_argument);
  EXPECT_THROW(tracker->Init(frame, Box{10, 10, 20, -5}), std::invalid_argument);
  // Entirely outside, right of and above the image.
  EXPECT_THROW(tracker->Init(frame, Box{kWidth, 10, 20, 20}), std::invalid_argument);
  EXPECT_THROW(tracker->Init(frame, Box{10, -30, 20, 20}), std::invalid_argument);
  RgbdFrame grey = frame;
  cv::cvtColor(frame.color, grey.color, cv::COLOR_BGR2GRAY);
  EXPECT_THROW(tracker->Init(grey, TruthAt(0)), std::invalid_argument);
  // Not started yet: a bug of the caller.
  EXPECT_THROW(tracker->Update(frame), std::logic_error);
}

TEST_P(OpenCvTrackerTest, ReInitStartsAgain) {
  // The legacy trackers refuse a second init(); ours must not.
  std::unique_ptr<Tracker> tracker = CreateTracker(GetParam().name);
  const Scene scene;
  tracker->Init(scene.Render(TruthAt(0), 0), TruthAt(0));
  tracker->Update(scene.Render(TruthAt(1), 1));
  EXPECT_NO_THROW(tracker->Init(scene.Render(TruthAt(5), 5), TruthAt(5)));
  const TrackResult result = tracker->Update(scene.Render(TruthAt(6), 6));
  ASSERT_TRUE(result.box) << GetParam().name;
  EXPECT_GT(Iou(*result.box, TruthAt(6)), 0.5) << GetParam().name;
}

TEST_P(OpenCvTrackerTest, CorrectionsRestartFromTheBoxAndGiveUpWithoutOne) {
  // The default Tracker::Correct: a box re-initialises (the tracker jumps
  // to the corrected place), none means "stop proposing". Seeded: MIL's
  // samples come from rand(), and at some states it slips off the square.
  SeedThreadRand(1);
  std::unique_ptr<Tracker> tracker = CreateTracker(GetParam().name);
  const Scene scene;
  tracker->Init(scene.Render(TruthAt(0), 0), TruthAt(0));
  tracker->Update(scene.Render(TruthAt(1), 1));
  EXPECT_TRUE(tracker->Correct(scene.Render(TruthAt(5), 5), TruthAt(5)));
  const TrackResult result = tracker->Update(scene.Render(TruthAt(6), 6));
  ASSERT_TRUE(result.box) << GetParam().name;
  EXPECT_GT(Iou(*result.box, TruthAt(6)), 0.5) << GetParam().name;
  EXPECT_FALSE(tracker->Correct(scene.Render(TruthAt(6), 6), std::nullopt));
}

TEST_P(OpenCvTrackerTest, BoxesStayInsideTheImage) {
  std::unique_ptr<Tracker> tracker = CreateTracker(GetParam().name);
  const Scene scene;
  const auto expect_inside = [&](const TrackResult& result, int i) {
    if (!result.box) {
      EXPECT_EQ(result.confidence, 0.0);
      return;
    }
    EXPECT_TRUE(result.box->IsValid());
    EXPECT_GE(result.box->x, 0.0) << GetParam().name << " frame " << i;
    EXPECT_GE(result.box->y, 0.0) << GetParam().name << " frame " << i;
    EXPECT_LE(result.box->Right(), kWidth) << GetParam().name << " frame " << i;
    EXPECT_LE(result.box->Bottom(), kHeight) << GetParam().name << " frame " << i;
  };
  // A square partly outside the left border: the init box is clipped.
  const Box left{-16.0, 90.0, kSide, kSide};
  EXPECT_NO_THROW(tracker->Init(scene.Render(left, 0), left));
  expect_inside(tracker->Update(scene.Render(left, 1)), 1);
  // Then one that leaves through the right border at 8 px a frame.
  const auto at = [](int i) { return Box{220.0 + 8.0 * i, 90.0, kSide, kSide}; };
  tracker->Init(scene.Render(at(0), 0), at(0));
  for (int i = 1; at(i).x < kWidth + 8; ++i) {
    expect_inside(tracker->Update(scene.Render(at(i), i)), i);
  }
}

// Measured mean IoU over the 23 tracked frames, OpenCV 4.6 on Debian 12:
// kcf 0.848, csrt 0.901, mil 0.944, tld 0.707, boosting 0.959,
// medianflow 0.998, mosse 1.000. The thresholds sit 0.1 below (KCF's and
// TLD's boxes are off by a few pixels; the others lock on). A tracker that
// stayed at the start box would score 0.212 (the square is 48 px and moves
// (3, 1) px a frame: no overlap after 16 frames).
const Case kCases[] = {
    {"kcf", 0.75},
    {"csrt", 0.8},
    {"mil", 0.85},
    {"tld", 0.6},
    {"boosting", 0.85},
    {"medianflow", 0.9},
    {"mosse", 0.9},
};

INSTANTIATE_TEST_SUITE_P(All,
                         OpenCvTrackerTest,
                         ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           return std::string(param.param.name);
                         });

// The first frames of the default synthetic scene (a person with a striped
// shirt walking across a furnished room, Kinect-like noise) at 320x240,
// rendered once.
struct SynthClip {
  std::vector<RgbdFrame> frames;
  std::vector<MaybeBox> truth;
};

const SynthClip& Clip() {
  static const SynthClip clip = [] {
    SynthSpec spec = SynthSpec().WithImageSize(320, 240);
    spec.textured_target = true;
    spec.num_frames = 30;
    const SynthScene scene(spec);
    SynthClip out;
    for (int i = 0; i < scene.NumFrames(); ++i) {
      SynthFrame frame = scene.Render(i, /*with_buffers=*/false);
      out.frames.push_back(std::move(frame.rgbd));
      out.truth.push_back(frame.truth.box);
    }
    return out;
  }();
  return clip;
}

// Mean IoU over the frames with a ground-truth box (a lost frame scores 0).
double MeanIou(const SynthClip& clip, Tracker* tracker) {
  if (tracker) tracker->Init(clip.frames[0], *clip.truth[0]);
  double sum = 0.0;
  int scored = 0;
  for (size_t i = 1; i < clip.frames.size(); ++i) {
    // Without a tracker: a "tracker" that never moves from the init box.
    const MaybeBox box = tracker ? tracker->Update(clip.frames[i]).box : clip.truth[0];
    if (!clip.truth[i]) continue;
    ++scored;
    if (box) sum += Iou(*box, *clip.truth[i]);
  }
  return sum / scored;
}

// The fast trackers only, to keep the test quick (CSRT, MIL, TLD and
// Boosting take 1-2 s here). Measured over the 29 tracked frames: kcf 0.612,
// medianflow 0.576, mosse 0.557, and 0.305 for the init box left in place;
// the threshold 0.45 sits 0.1 below the lowest tracker and 0.15 above the
// stuck box. (Measured once for the slow ones: csrt 0.560, mil 0.600,
// boosting 0.575, tld 0.278: TLD's detector re-locks on the background.)
TEST(OpenCvTrackerSynthTest, FastTrackersFollowTheWalker) {
  const SynthClip& clip = Clip();
  ASSERT_TRUE(clip.truth[0]);
  const double stuck = MeanIou(clip, nullptr);
  EXPECT_LT(stuck, 0.35) << "the walker must move away from its first box";
  for (const char* name : {"kcf", "medianflow", "mosse"}) {
    std::unique_ptr<Tracker> tracker = CreateTracker(name);
    const double mean_iou = MeanIou(clip, tracker.get());
    RecordProperty(std::string(name) + "_synth_mean_iou", std::to_string(mean_iou));
    EXPECT_GT(mean_iou, 0.45) << name;
  }
}

TEST(OpenCvTrackerBorderTest, KcfBoxIsClippedAtTheRightBorder) {
  // KCF keeps the target's size: when the square is half outside, its box
  // reaches past the border and must come back clipped to it.
  std::unique_ptr<Tracker> tracker = CreateKcfTracker();
  const Scene scene;
  const auto at = [](int i) { return Box{kWidth - kSide - 40.0 + 4.0 * i, 90.0, kSide, kSide}; };
  tracker->Init(scene.Render(at(0), 0), at(0));
  int touching = 0;
  for (int i = 1; i <= 16; ++i) {  // ends with 24 of 48 px outside
    const TrackResult result = tracker->Update(scene.Render(at(i), i));
    ASSERT_TRUE(result.box) << "frame " << i;
    EXPECT_LE(result.box->Right(), kWidth);
    if (result.box->Right() == kWidth) ++touching;
  }
  EXPECT_GE(touching, 4);
}

// Our defaults are OpenCV's own.
TEST(OpenCvTrackerOptionsTest, DefaultsAreOpenCvs) {
  const KcfOptions kcf;
  const cv::TrackerKCF::Params cv_kcf;
  EXPECT_FLOAT_EQ(kcf.detect_thresh, cv_kcf.detect_thresh);
  EXPECT_FLOAT_EQ(kcf.sigma, cv_kcf.sigma);
  EXPECT_FLOAT_EQ(kcf.lambda, cv_kcf.lambda);
  EXPECT_FLOAT_EQ(kcf.interp_factor, cv_kcf.interp_factor);
  EXPECT_FLOAT_EQ(kcf.output_sigma_factor, cv_kcf.output_sigma_factor);
  EXPECT_FLOAT_EQ(kcf.pca_learning_rate, cv_kcf.pca_learning_rate);
  EXPECT_EQ(kcf.resize, cv_kcf.resize);
  EXPECT_EQ(kcf.split_coeff, cv_kcf.split_coeff);
  EXPECT_EQ(kcf.wrap_kernel, cv_kcf.wrap_kernel);
  EXPECT_EQ(kcf.compress_feature, cv_kcf.compress_feature);
  EXPECT_EQ(kcf.max_patch_size, cv_kcf.max_patch_size);
  EXPECT_EQ(kcf.compressed_size, cv_kcf.compressed_size);

  const CsrtOptions csrt;
  const cv::TrackerCSRT::Params cv_csrt;
  EXPECT_EQ(csrt.use_hog, cv_csrt.use_hog);
  EXPECT_EQ(csrt.use_color_names, cv_csrt.use_color_names);
  EXPECT_EQ(csrt.use_gray, cv_csrt.use_gray);
  EXPECT_EQ(csrt.use_rgb, cv_csrt.use_rgb);
  EXPECT_EQ(csrt.use_channel_weights, cv_csrt.use_channel_weights);
  EXPECT_EQ(csrt.use_segmentation, cv_csrt.use_segmentation);
  EXPECT_EQ(csrt.window_function, cv_csrt.window_function);
  EXPECT_FLOAT_EQ(csrt.padding, cv_csrt.padding);
  EXPECT_FLOAT_EQ(csrt.template_size, cv_csrt.template_size);
  EXPECT_FLOAT_EQ(csrt.filter_lr, cv_csrt.filter_lr);
  EXPECT_FLOAT_EQ(csrt.weights_lr, cv_csrt.weights_lr);
  EXPECT_EQ(csrt.admm_iterations, cv_csrt.admm_iterations);
  EXPECT_EQ(csrt.histogram_bins, cv_csrt.histogram_bins);
  EXPECT_EQ(csrt.number_of_scales, cv_csrt.number_of_scales);
  EXPECT_FLOAT_EQ(csrt.scale_step, cv_csrt.scale_step);
  EXPECT_FLOAT_EQ(csrt.psr_threshold, cv_csrt.psr_threshold);

  const MilOptions mil;
  const cv::TrackerMIL::Params cv_mil;
  EXPECT_FLOAT_EQ(mil.sampler_init_in_radius, cv_mil.samplerInitInRadius);
  EXPECT_EQ(mil.sampler_init_max_neg_num, cv_mil.samplerInitMaxNegNum);
  EXPECT_FLOAT_EQ(mil.sampler_search_win_size, cv_mil.samplerSearchWinSize);
  EXPECT_FLOAT_EQ(mil.sampler_track_in_radius, cv_mil.samplerTrackInRadius);
  EXPECT_EQ(mil.sampler_track_max_pos_num, cv_mil.samplerTrackMaxPosNum);
  EXPECT_EQ(mil.sampler_track_max_neg_num, cv_mil.samplerTrackMaxNegNum);
  EXPECT_EQ(mil.feature_set_num_features, cv_mil.featureSetNumFeatures);

  const BoostingOptions boosting;
  const cv::legacy::TrackerBoosting::Params cv_boosting;
  EXPECT_EQ(boosting.num_classifiers, cv_boosting.numClassifiers);
  EXPECT_FLOAT_EQ(boosting.sampler_overlap, cv_boosting.samplerOverlap);
  EXPECT_FLOAT_EQ(boosting.sampler_search_factor, cv_boosting.samplerSearchFactor);
  EXPECT_EQ(boosting.iteration_init, cv_boosting.iterationInit);
  EXPECT_EQ(boosting.feature_set_num_features, cv_boosting.featureSetNumFeatures);

  const MedianFlowOptions flow;
  const cv::legacy::TrackerMedianFlow::Params cv_flow;
  EXPECT_EQ(flow.points_in_grid, cv_flow.pointsInGrid);
  EXPECT_EQ(cv::Size(flow.win_size, flow.win_size), cv_flow.winSize);
  EXPECT_EQ(flow.max_level, cv_flow.maxLevel);
  EXPECT_EQ(flow.term_max_count, cv_flow.termCriteria.maxCount);
  EXPECT_DOUBLE_EQ(flow.term_epsilon, cv_flow.termCriteria.epsilon);
  EXPECT_EQ(cv::Size(flow.win_size_ncc, flow.win_size_ncc), cv_flow.winSizeNCC);
  EXPECT_DOUBLE_EQ(flow.max_median_length_of_displacement_difference,
                   cv_flow.maxMedianLengthOfDisplacementDifference);
}

TEST(OpenCvTrackerOptionsTest, InvalidOptionsAreRejected) {
  KcfOptions kcf;
  EXPECT_TRUE(kcf.Check());
  kcf.sigma = 0.0;
  EXPECT_FALSE(kcf.Check());
  EXPECT_THROW(CreateKcfTracker(kcf), std::invalid_argument);

  CsrtOptions csrt;
  EXPECT_TRUE(csrt.Check());
  csrt.window_function = "box";
  EXPECT_FALSE(csrt.Check());
  EXPECT_THROW(CreateCsrtTracker(csrt), std::invalid_argument);

  MilOptions mil;
  mil.feature_set_num_features = 0;
  EXPECT_FALSE(mil.Check());
  BoostingOptions boosting;
  boosting.sampler_search_factor = 1.0;
  EXPECT_FALSE(boosting.Check());
  MedianFlowOptions flow;
  flow.win_size = 0;
  EXPECT_FALSE(flow.Check());
  EXPECT_THROW(CreateMedianFlowTracker(flow), std::invalid_argument);
}

TEST(OpenCvTrackerOptionsTest, OptionsReachOpenCv) {
  // CSRT reports a loss when the peak-to-sidelobe ratio of its response is
  // below psr_threshold; no response reaches 1e9, so every frame is lost,
  // while the default finds the square in every frame.
  CsrtOptions strict;
  strict.psr_threshold = 1e9;
  std::unique_ptr<Tracker> never = CreateCsrtTracker(strict, "csrt-strict");
  EXPECT_EQ(never->Name(), "csrt-strict");
  std::unique_ptr<Tracker> usual = CreateCsrtTracker();
  const Scene scene;
  never->Init(scene.Render(TruthAt(0), 0), TruthAt(0));
  usual->Init(scene.Render(TruthAt(0), 0), TruthAt(0));
  for (int i = 1; i < 4; ++i) {
    const RgbdFrame frame = scene.Render(TruthAt(i), i);
    const TrackResult lost = never->Update(frame);
    EXPECT_FALSE(lost.box) << "frame " << i;
    EXPECT_EQ(lost.confidence, 0.0);
    EXPECT_TRUE(usual->Update(frame).box) << "frame " << i;
  }
}

}  // namespace
}  // namespace rgbd::tracking
