#include "tracking/trackers/baseline_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/tracking/trackers/square_scene.h"
#include "tracking/core/stage_profile.h"
#include "tracking/eval/evaluation.h"
#include "tracking/synth/synth_scene.h"
#include "tracking/synth/synth_suite.h"

namespace rgbd::tracking {
namespace {

struct Clip {
  std::vector<RgbdFrame> frames;
  std::vector<MaybeBox> truth;
};

Clip Render(const SynthSpec& spec, int frames) {
  SynthSpec s = spec;
  if (frames > 0) s.num_frames = frames;
  const SynthScene scene(s);
  Clip clip;
  for (int i = 0; i < scene.NumFrames(); ++i) {
    SynthFrame f = scene.Render(i, /*with_buffers=*/false);
    clip.frames.push_back(std::move(f.rgbd));
    clip.truth.push_back(f.truth.box);
  }
  return clip;
}

SynthSpec SuiteSpec(const std::string& name) {
  for (const SynthSpec& s : BuiltInSuite()) {
    if (s.name == name) return s;
  }
  throw std::logic_error("no suite sequence " + name);
}

// The demo: a person walks behind a partition and is fully hidden for a
// stretch of frames in the middle.
const Clip& Demo() {
  static const Clip clip = Render(DemoSpec(), 0);
  return clip;
}

std::vector<TrackResult> RunOver(Tracker& tracker, const Clip& clip, const Box& start) {
  tracker.Init(clip.frames[0], start);
  std::vector<TrackResult> out{{start, 1.0}};
  for (size_t i = 1; i < clip.frames.size(); ++i) out.push_back(tracker.Update(clip.frames[i]));
  return out;
}

TEST(BaselineTrackerTest, VariantsAreOptionSets) {
  EXPECT_FALSE(BaselineVariant("rgb").use_depth_features);
  EXPECT_FALSE(BaselineVariant("rgb").handle_occlusion);
  EXPECT_TRUE(BaselineVariant("RGBD").use_depth_features);
  EXPECT_FALSE(BaselineVariant("rgbd").handle_occlusion);
  EXPECT_FALSE(BaselineVariant("RGBOcc").use_depth_features);
  EXPECT_TRUE(BaselineVariant("rgbocc").handle_occlusion);
  EXPECT_TRUE(BaselineVariant("rgbdocc").use_depth_features);
  EXPECT_TRUE(BaselineVariant("rgbdocc").handle_occlusion);
  EXPECT_THROW(BaselineVariant("rgbx"), std::invalid_argument);
  for (const char* name : {"rgb", "rgbd", "rgbocc", "rgbdocc"}) {
    EXPECT_EQ(CreateTracker(name)->Name(), name);
  }
  EXPECT_EQ(CreateTracker("RGBDOcc")->Name(), "rgbdocc");
  BaselineOptions bad;
  bad.alpha = -1.0;
  EXPECT_FALSE(bad.Check());
  EXPECT_THROW(BaselineTracker{bad}, std::invalid_argument);
}

TEST(BaselineTrackerTest, Errors) {
  const Clip& clip = Demo();
  BaselineTracker tracker(BaselineVariant("rgbdocc"));
  EXPECT_THROW(tracker.Update(clip.frames[1]), std::logic_error);
  EXPECT_THROW(tracker.Init(clip.frames[0], Box{0, 0, 0, 5}), std::invalid_argument);
  EXPECT_THROW(tracker.Init(clip.frames[0], Box{900, 900, 40, 40}), std::invalid_argument);
  tracker.Init(clip.frames[0], *clip.truth[0]);
  RgbdFrame small;
  small.color = cv::Mat(120, 160, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_THROW(tracker.Update(small), std::invalid_argument);
}

// Occlusion handling end to end on the demo: O_i rises as the partition
// covers the person, the tracker enters the occlusion state and outputs no
// box while the person is hidden (where RGBD without occlusion handling
// keeps a box: Type II errors), then recovers the person on the other side.
TEST(BaselineTrackerTest, NoBoxWhileFullyOccludedThenRecovers) {
  const Clip& clip = Demo();
  ASSERT_TRUE(clip.truth[0].has_value());
  BaselineTracker occ(BaselineVariant("rgbdocc"), "rgbdocc");
  occ.Init(clip.frames[0], *clip.truth[0]);
  EXPECT_EQ(occ.State().outcome, BaselineState::Outcome::kStarted);
  std::vector<TrackResult> results{{*clip.truth[0], 1.0}};
  std::vector<double> likelihood{0.0};
  std::vector<BaselineState::Outcome> outcomes{BaselineState::Outcome::kStarted};
  int first_occluded = -1;
  for (size_t i = 1; i < clip.frames.size(); ++i) {
    results.push_back(occ.Update(clip.frames[i]));
    likelihood.push_back(occ.State().occlusion_likelihood);
    outcomes.push_back(occ.State().outcome);
    if (first_occluded < 0 && occ.State().occluded) first_occluded = static_cast<int>(i);
  }
  ASSERT_GT(first_occluded, 5) << "never entered the occlusion state";
  // The outcomes tell the same story as the state and the boxes: tracked
  // until the frame that enters the occlusion state (covered, or no
  // candidate at the target's depth), occluded after it until a recovery,
  // and a frame without a box outside the occlusion state is a lost one.
  for (int i = 1; i < first_occluded; ++i) {
    EXPECT_TRUE(outcomes[i] == BaselineState::Outcome::kTracked ||
                outcomes[i] == BaselineState::Outcome::kLost)
        << "frame " << i << ": " << OutcomeName(outcomes[i]);
  }
  EXPECT_TRUE(outcomes[first_occluded] == BaselineState::Outcome::kCovered ||
              outcomes[first_occluded] == BaselineState::Outcome::kNoCandidate)
      << OutcomeName(outcomes[first_occluded]);
  EXPECT_EQ(outcomes[first_occluded + 1], BaselineState::Outcome::kOccluded);
  // (The person coming out from behind the cabinet may be recovered, lost
  // to it again and recovered more than once: 3 times on the demo.)
  EXPECT_GE(std::count(outcomes.begin(), outcomes.end(), BaselineState::Outcome::kRecovered), 1);
  for (size_t i = 1; i < outcomes.size(); ++i) {
    if (outcomes[i] == BaselineState::Outcome::kTracked) {
      EXPECT_TRUE(results[i].box) << i;
    }
    if (outcomes[i] == BaselineState::Outcome::kLost) {
      EXPECT_FALSE(results[i].box) << i;
    }
    if (outcomes[i] == BaselineState::Outcome::kRecovered) {
      EXPECT_TRUE(results[i].box) << i;
    }
  }
  // Its trace names the outcome first, then the same fields every frame.
  const std::vector<Tracker::TraceField> trace = occ.Trace();
  ASSERT_GE(trace.size(), 10u);
  EXPECT_EQ(trace[0].name, "outcome");
  EXPECT_EQ(trace[0].value, OutcomeName(outcomes.back()));

  int hidden = 0, hidden_without_box = 0, first_hidden = -1, last_hidden = -1;
  for (size_t i = 0; i < clip.truth.size(); ++i) {
    if (clip.truth[i]) continue;
    ++hidden;
    hidden_without_box += !results[i].box;
    if (first_hidden < 0) first_hidden = static_cast<int>(i);
    last_hidden = static_cast<int>(i);
  }
  ASSERT_GT(hidden, 10);
  // O_i: low at the start, high just before the occlusion state.
  EXPECT_LT(likelihood[3], 0.2);
  EXPECT_GT(*std::max_element(likelihood.begin() + first_occluded - 3,
                              likelihood.begin() + first_occluded + 1),
            0.3);
  // It enters the occlusion state about when the person disappears: not
  // while most of the person is still visible, nor long after.
  EXPECT_LE(first_occluded, first_hidden + 5)
      << "occlusion state at " << first_occluded << ", hidden from " << first_hidden;
  const MaybeBox& visible = clip.truth[static_cast<size_t>(first_occluded)];
  EXPECT_TRUE(!visible || visible->Area() < 0.3 * clip.truth[0]->Area())
      << "occlusion state at " << first_occluded << " with " << ToString(visible) << " visible";
  EXPECT_GE(hidden_without_box, hidden * 9 / 10) << hidden_without_box << " of " << hidden;

  // Recovery: found again soon after the person reappears.
  int recovered = -1;
  for (size_t i = static_cast<size_t>(last_hidden) + 1; i < clip.truth.size(); ++i) {
    if (results[i].box && clip.truth[i] && Iou(*results[i].box, *clip.truth[i]) >= 0.5) {
      recovered = static_cast<int>(i);
      break;
    }
  }
  ASSERT_GE(recovered, 0) << "never recovered";
  EXPECT_LE(recovered - last_hidden, 20);
  // And followed for a while.
  int good = 0;
  for (int i = recovered; i < recovered + 10; ++i) {
    good += clip.truth[i] && results[i].box && Iou(*results[i].box, *clip.truth[i]) >= 0.5;
  }
  EXPECT_GE(good, 7) << "of the 10 frames after the recovery";

  // Without occlusion handling there is no occlusion state; a box while the
  // person is hidden goes only when the detector's confidence falls under
  // lost_confidence (with alpha 0 the flow no longer props it up).
  BaselineTracker plain(BaselineVariant("rgbd"), "rgbd");
  const std::vector<TrackResult> kept = RunOver(plain, clip, *clip.truth[0]);
  EXPECT_FALSE(plain.State().occluded);
  int kept_boxes = 0;
  for (size_t i = 0; i < clip.truth.size(); ++i) kept_boxes += !clip.truth[i] && kept[i].box;
  std::printf("hidden %d: rgbdocc no box on %d, rgbd box on %d; recovered %d frames after\n",
              hidden, hidden_without_box, kept_boxes, recovered - last_hidden);
}

// The annotator's corrections: the depth of a corrected box is the depth
// that touches its four sides (the person, where the wall fills more of
// the box), the tracker goes on from the box, and "not visible" makes it
// search.
TEST(BaselineTrackerTest, CorrectionsKeepTheTargetsDepthAndGoOn) {
  const Clip& clip = Demo();
  BaselineTracker tracker(BaselineVariant("rgbdocc"), "rgbdocc");
  tracker.Init(clip.frames[0], *clip.truth[0]);
  const double person_mm = tracker.State().target.mean_mm;
  for (int i = 1; i <= 10; ++i) tracker.Update(clip.frames[static_cast<size_t>(i)]);
  const RgbdFrame& frame = clip.frames[10];
  const Box truth = *clip.truth[10];
  // From scratch, the box's nearest big mode is the wall behind the person.
  ASSERT_GT(FitTargetDepth(frame.depth, truth).mean_mm, person_mm + 1000.0);
  ASSERT_TRUE(tracker.Correct(frame, truth));
  EXPECT_NEAR(tracker.State().target.mean_mm, person_mm, 300.0);
  EXPECT_FALSE(tracker.State().occluded);
  ASSERT_TRUE(tracker.State().model_box.has_value());
  EXPECT_NEAR(tracker.State().model_box->CenterX(), truth.CenterX(), 1.0);
  EXPECT_NEAR(tracker.State().model_box->CenterY(), truth.CenterY(), 1.0);
  int good = 0;
  for (int i = 11; i <= 20; ++i) {
    const TrackResult r = tracker.Update(clip.frames[static_cast<size_t>(i)]);
    good += r.box && clip.truth[static_cast<size_t>(i)] &&
            Iou(*r.box, *clip.truth[static_cast<size_t>(i)]) >= 0.5;
  }
  EXPECT_GE(good, 8) << "of the 10 frames after the correction";

  // "Not visible": the occlusion state, which searches; true (it goes on).
  EXPECT_TRUE(tracker.Correct(clip.frames[20], std::nullopt));
  EXPECT_TRUE(tracker.State().occluded);
  // A box it cannot take is refused as by Init.
  EXPECT_THROW(tracker.Correct(clip.frames[20], Box{-50, -50, 20, 20}), std::invalid_argument);

  // While occluded, a sliver (under recover_min_area of the target) does
  // not replace the models: the search goes on.
  const Box sliver{truth.x, truth.y, 0.3 * truth.w, 0.3 * truth.h};
  EXPECT_TRUE(tracker.Correct(clip.frames[20], sliver));
  EXPECT_TRUE(tracker.State().occluded);
  // Without occlusion handling there is no search: it gives up.
  BaselineTracker plain(BaselineVariant("rgbd"), "rgbd");
  plain.Init(clip.frames[0], *clip.truth[0]);
  plain.Update(clip.frames[1]);
  EXPECT_FALSE(plain.Correct(clip.frames[1], std::nullopt));

  // Before Init a box starts it; nothing to go on without one.
  BaselineTracker fresh(BaselineVariant("rgbdocc"), "rgbdocc");
  EXPECT_FALSE(fresh.Correct(clip.frames[0], std::nullopt));
  EXPECT_TRUE(fresh.Correct(clip.frames[0], *clip.truth[0]));
  EXPECT_TRUE(fresh.Update(clip.frames[1]).box.has_value());
}

// A person walking behind a cabinet that hides most of their box: the
// corrected box is still followed (its depth agrees in little of it), and
// the reported box keeps the person's whole depth extent.
TEST(BaselineTrackerTest, FollowsAPersonMostlyBehindACabinetAfterACorrection) {
  const Clip clip = Render(SuiteSpec("synth_human_partial_textured"), 68);
  BaselineTracker tracker(BaselineVariant("rgbdocc"), "rgbdocc");
  tracker.Init(clip.frames[40], *clip.truth[40]);
  for (size_t i = 41; i < 61; ++i) tracker.Update(clip.frames[i]);
  ASSERT_TRUE(clip.truth[61].has_value());
  const Box truth = *clip.truth[61];
  const double agreement =
      DepthAgreement(clip.frames[61].depth, truth,
                     FitVisibleTargetDepth(clip.frames[61].depth, truth, {}, true), 2.5);
  ASSERT_LT(agreement, DepthModelOptions{}.min_agreement);
  ASSERT_TRUE(tracker.Correct(clip.frames[61], truth));
  int followed = 0;
  for (size_t i = 62; i < 68; ++i) {
    const TrackResult r = tracker.Update(clip.frames[i]);
    const bool ok = r.box && clip.truth[i] && Iou(*r.box, *clip.truth[i]) >= 0.5;
    followed += ok;
  }
  EXPECT_GE(followed, 5) << "of the 6 frames after the correction";
}

// A black target the Kinect barely reads (most of its pixels without
// depth, as on the real carton's dark neighbours): missing depth is no
// occluder. It is never declared occluded and keeps a box (with
// min_valid_depth 0 RGBDOcc had none on 22 of the 59 frames).
TEST(BaselineTrackerTest, TargetWithoutDepthFallsBackOnColour) {
  SynthSpec spec = SuiteSpec("synth_rigid_illumination").WithImageSize(320, 240);
  spec.dark_target = true;
  spec.target_depth_dropout = 0.9;
  spec.illumination_change = 0.0;
  const Clip clip = Render(spec, 60);
  ASSERT_TRUE(clip.truth[0].has_value());
  const Box start = *clip.truth[0];
  const BaselineOptions defaults;
  ASSERT_LT(ValidDepthFraction(clip.frames[0].depth, ScaledAboutCenter(start, 0.5)),
            defaults.min_valid_depth);
  for (const char* variant : {"rgbdocc", "rgbocc"}) {
    BaselineTracker tracker(BaselineVariant(variant), variant);
    tracker.Init(clip.frames[0], start);
    int boxes = 0, success = 0, visible = 0, occluded = 0;
    for (size_t i = 1; i < clip.frames.size(); ++i) {
      const TrackResult r = tracker.Update(clip.frames[i]);
      occluded += tracker.State().occluded;
      if (!clip.truth[i]) continue;
      ++visible;
      boxes += r.box.has_value();
      success += r.box && Iou(*r.box, *clip.truth[i]) >= 0.5;
    }
    EXPECT_EQ(occluded, 0) << variant;
    EXPECT_GE(boxes, visible * 95 / 100) << variant;
    // 40 of 59 with the values chosen on the tune split (48 with the
    // former alpha 0.5 and recentre_rate 0.5).
    EXPECT_GE(success, visible * 6 / 10) << variant;
    std::printf("%s on a target without depth: box on %d, success on %d of %d visible frames\n",
                variant, boxes, success, visible);
  }
}

// Frame i of a bar sliding in front of the left 60 % of `square` (a
// SquareScene target at 2 m, 4 m behind it): the bar's right edge moves from
// left of the square to 60 % across it over frames 5 to 15, then keeps that
// place on the square. `truth` is the square's visible strip.
RgbdFrame RenderBarOverSquare(const test::SquareScene& scene, const Box& square, int i,
                              MaybeBox* truth) {
  RgbdFrame frame = scene.Render(square, i);
  frame.depth.setTo(cv::Scalar(4000));
  frame.depth(cv::Rect(static_cast<int>(square.x), static_cast<int>(square.y),
                       test::SquareScene::kSide, test::SquareScene::kSide))
      .setTo(cv::Scalar(2000));
  const double progress = std::clamp((i - 5) / 10.0, 0.0, 1.0);
  const int right =
      static_cast<int>(std::lround(square.x - 10 + progress * (0.6 * square.w + 10)));
  const cv::Rect bar = cv::Rect(right - 40, 60, 40, 120) & cv::Rect(0, 0, 320, 240);
  if (!bar.empty()) {
    frame.color(bar).setTo(cv::Scalar(90, 90, 90));
    frame.depth(bar).setTo(cv::Scalar(1000));
  }
  const double left = std::max<double>(square.x, right);
  *truth = Box{left, square.y, square.Right() - left, square.h};
  return frame;
}

// A bar slides in front of the left 60 % of a square and stays: the
// occlusion state is entered, and the box reported is the square's visible
// strip (the ground truth's convention), not none, on the frame that
// enters the state as on the others. Without report_visible_part only the
// frames that recover the strip have a box.
TEST(BaselineTrackerTest, ReportsTheVisiblePartOfAHalfHiddenTarget) {
  const test::SquareScene scene;
  const Box square{136, 96, test::SquareScene::kSide, test::SquareScene::kSide};
  const auto render = [&](int i, MaybeBox* truth) {
    return RenderBarOverSquare(scene, square, i, truth);
  };
  for (const bool report : {true, false}) {
    BaselineOptions options = BaselineVariant("rgbdocc");
    options.report_visible_part = report;
    BaselineTracker tracker(options);
    MaybeBox truth;
    tracker.Init(render(0, &truth), square);
    int occluded = 0, good = 0, boxes = 0, frames = 0;
    for (int i = 1; i < 40; ++i) {
      const TrackResult r = tracker.Update(render(i, &truth));
      if (i < 16) continue;  // the bar still moving in
      ++frames;
      occluded += tracker.State().occluded;
      boxes += r.box.has_value();
      good += r.box && Iou(*r.box, *truth) >= 0.5;
    }
    std::printf("report_visible_part %d: occluded %d, box %d, overlap >= 0.5 %d of %d frames\n",
                report, occluded, boxes, good, frames);
    // The occlusion state is entered (the detector, unsure of the strip,
    // and O_i high); the strip, at the target's depth past the bar, passes
    // the recovery test, and so on: about every other frame.
    EXPECT_GE(occluded, frames / 3) << report;
    if (report) {
      EXPECT_GE(good, frames * 8 / 10);
    } else {
      // Only the recovered frames have a box, and it is the strip.
      EXPECT_LT(boxes, frames * 8 / 10);
      EXPECT_EQ(good, boxes);
    }
  }
}

// The same bar in front of the left 60 % of the square, which then walks
// right with the bar still in front of it: the strip in view moves away
// from the box the occlusion state froze at its entry. The visible part is
// sought around the most confident candidate at the target's own depth,
// not that box: it stays on the strip.
TEST(BaselineTrackerTest, TheVisiblePartFollowsTheTargetsCandidateBehindAMovingOccluder) {
  const test::SquareScene scene;
  const double side = test::SquareScene::kSide;
  const auto render = [&](int i, MaybeBox* truth) {
    const double shift = 2.0 * std::max(0, i - 15);
    return RenderBarOverSquare(scene, Box{100 + shift, 96, side, side}, i, truth);
  };
  for (const bool follow : {true, false}) {
    BaselineOptions options = BaselineVariant("rgbdocc");
    options.visible_part_follows_candidates = follow;
    // No recovery: the state keeps the box it froze at entry.
    options.recover_min_confidence = 1.0;
    options.recover_sure_confidence = 1.0;
    BaselineTracker tracker(options);
    MaybeBox truth;
    tracker.Init(render(0, &truth), Box{100, 96, side, side});
    int occluded = 0, good = 0, boxes = 0, frames = 0;
    for (int i = 1; i < 50; ++i) {
      const TrackResult r = tracker.Update(render(i, &truth));
      if (i < 16) continue;
      ++frames;
      occluded += tracker.State().occluded;
      boxes += r.box.has_value();
      good += r.box && Iou(*r.box, *truth) >= 0.5;
    }
    std::printf("visible part around a candidate %d: occluded %d, box %d, overlap >= 0.5 %d "
                "of %d frames\n",
                follow, occluded, boxes, good, frames);
    EXPECT_EQ(occluded, frames) << follow;
    if (follow) {
      EXPECT_GE(good, frames * 9 / 10);
    } else {
      // The frozen box holds the strip only until it has walked out of it.
      EXPECT_LT(good, frames / 2);
    }
  }
}

// The recovery test's occluder-overlap bound keeps the occluder's edge from
// being taken for the target; a candidate whose own depth is the target's
// (within 10 %) and not the occluder's passes whatever its overlap with the
// occluder's box (a loose box, or one left behind by a moving occluder).
// A candidate's recovery evidence with its own depth fitted and valid.
RecoveryEvidence DepthCheckedEvidence(double detector,
                                      double depth_change,
                                      double visible_share,
                                      double occluder_overlap) {
  RecoveryEvidence e;
  e.detector = detector;
  e.checked_depth = true;
  e.depth_valid = true;
  e.depth_change = depth_change;
  e.visible_share = visible_share;
  e.occluder_overlap = occluder_overlap;
  return e;
}

TEST(BaselineTrackerTest, RecoveryWaivesTheOccluderOverlapOnTheTargetsOwnDepth) {
  // c_d above recover_min_confidence, below recover_sure_confidence.
  RecoveryEvidence e = DepthCheckedEvidence(0.55, 0.05, 0.8, 0.7);
  BaselineOptions options = BaselineVariant("rgbdocc");
  EXPECT_TRUE(PassesHandSetRecoveryTest(options, e));
  options.recover_overlap_waiver_depth_change = 0.0;  // the test before the waiver
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
  options = BaselineVariant("rgbdocc");
  e.depth_change = 0.2;  // its own depth 20 % off: the overlap bound holds
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
  e.occluder_overlap = 0.3;
  EXPECT_TRUE(PassesHandSetRecoveryTest(options, e));
  e.depth_change = 0.05;  // the occluder's depth, or too little of it in view: never
  e.occluder_overlap = 0.7;
  e.at_occluder = true;
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
  e.at_occluder = false;
  e.visible_share = 0.2;
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
  e.visible_share = 0.8;
  e.detector = 0.4;
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
}

// A person walking out from behind an occluder (tune seed 67, frame 43):
// the detector is sure (c_d 0.63) and the candidate's own depth is the
// target's (4 % off), but only 15 % of the target's area shows at that
// depth and the occluder's box still covers 72 % of it.
TEST(BaselineTrackerTest, RecoveryTakesASureDetectionAtTheTargetsDepthWithLittleInView) {
  RecoveryEvidence e = DepthCheckedEvidence(0.63, 0.04, 0.15, 0.72);
  BaselineOptions options = BaselineVariant("rgbdocc");
  EXPECT_TRUE(PassesHandSetRecoveryTest(options, e));
  options.recover_sure_confidence = 1.0;  // the test before: too little in view
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
  options = BaselineVariant("rgbdocc");
  e.detector = 0.5;  // not sure: the visible-share bound holds
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
  e.detector = 0.63;
  e.depth_change = 0.2;  // not at the target's own depth
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
  e.depth_change = 0.04;
  e.at_occluder = true;  // at the occluder's depth: never
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
  e.at_occluder = false;
  e.visible_share = 0.05;  // a sliver: the occluder's edge
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
  e.visible_share = 0.15;
  e.depth_valid = false;  // no depth to say it is the target's
  EXPECT_FALSE(PassesHandSetRecoveryTest(options, e));
}

// A target deep in depth (an animal facing the camera: its body at 2 m,
// its legs, the lower 30 % of the box, receding to 2.4 m) in front of a
// wall at 4 m. The target's Gaussian fits the body, so tightening to it
// cuts the legs off the reported box; calibrate_extent measures on the
// start box how much depth spread keeps it whole.
TEST(BaselineTrackerTest, CalibratedExtentKeepsADeepTargetWhole) {
  const cv::Mat background = test::SmoothTexture(320, 240, 7, 60, 120);
  const cv::Mat texture = test::SmoothTexture(40, 120, 11, 0, 255);
  const Box target{140, 60, 40, 120};
  RgbdFrame frame;
  frame.color = background.clone();
  texture.copyTo(frame.color(cv::Rect(140, 60, 40, 120)));
  frame.depth = cv::Mat(240, 320, CV_16UC1, cv::Scalar(4000));
  for (int y = 60; y < 180; ++y) {
    const double legs = std::max(0.0, (y - 60 - 0.7 * 120) / (0.3 * 120));
    frame.depth(cv::Rect(140, y, 40, 1)).setTo(cv::Scalar(2000 + 400 * legs));
  }
  for (const bool calibrate : {false, true}) {
    for (const char* variant : {"rgb", "rgbdocc"}) {
      BaselineOptions options = BaselineVariant(variant);
      options.calibrate_extent = calibrate;
      BaselineTracker tracker(options, variant);
      tracker.Init(frame, target);
      double height = 0.0, iou = 0.0;
      for (int i = 1; i <= 5; ++i) {
        frame.index = i;
        const TrackResult r = tracker.Update(frame);
        ASSERT_TRUE(r.box.has_value()) << variant << " frame " << i;
        height = r.box->h;
        iou = Iou(*r.box, target);
      }
      std::printf("%s calibrate_extent %d: reported height %.0f of 120, IoU %.2f\n", variant,
                  calibrate, height, iou);
      if (calibrate) {
        EXPECT_GE(height, 0.88 * target.h) << variant;
        EXPECT_GE(iou, 0.85) << variant;
      } else {
        EXPECT_LE(height, 0.82 * target.h) << variant;
      }
    }
  }
}

// Replay: each variant started from shifted boxes on an unoccluded clip
// stays on the target.
TEST(BaselineTrackerTest, ReplayWithShiftedStartBoxes) {
  const Clip clip = Render(SuiteSpec("synth_rigid_illumination"), 60);
  ASSERT_TRUE(clip.truth[0].has_value());
  const Box truth = *clip.truth[0];
  const std::vector<cv::Point2d> shifts = {{0, 0}, {4, -3}, {-5, 4}};
  for (const char* variant : {"rgb", "rgbd", "rgbocc", "rgbdocc"}) {
    for (const cv::Point2d& shift : shifts) {
      BaselineTracker tracker(BaselineVariant(variant), variant);
      const Box start{truth.x + shift.x, truth.y + shift.y, truth.w, truth.h};
      const FrameScores scores = ScoreFrames(RunOver(tracker, clip, start), clip.truth);
      int success = 0;
      for (double r : scores.overlaps) success += r >= 0.5;
      const double rate = static_cast<double>(success) / scores.Size();
      const double error = MeanCenterError(scores);
      EXPECT_GE(rate, 0.9) << variant << " shifted by " << shift;
      // Within 10 % of the box's diagonal.
      EXPECT_LE(error, 0.1 * std::hypot(truth.w, truth.h)) << variant << " shifted by " << shift;
      std::printf("%-8s shift (%+.0f,%+.0f): success %.2f, centre error %.1f px\n",
                  variant, shift.x, shift.y, rate, error);
    }
  }
}

// The stage profile sees the stages each variant runs, and changes nothing
// of what the tracker does.
TEST(BaselineTrackerTest, StageProfileSeesTheStagesAndChangesNothing) {
  const Clip& clip = Demo();
  ASSERT_TRUE(clip.truth[0].has_value());
  for (const char* variant : {"rgb", "rgbdocc"}) {
    BaselineTracker plain(BaselineVariant(variant), variant);
    const std::vector<TrackResult> expected = RunOver(plain, clip, *clip.truth[0]);
    BaselineTracker profiled(BaselineVariant(variant), variant);
    StageProfile profile;
    profiled.Init(clip.frames[0], *clip.truth[0]);
    std::vector<TrackResult> got{{*clip.truth[0], 1.0}};
    for (size_t i = 1; i < clip.frames.size(); ++i) {
      const StageProfile::Installed installed(&profile);
      got.push_back(profiled.Update(clip.frames[i]));
    }
    ASSERT_EQ(got.size(), expected.size());
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].box.has_value(), expected[i].box.has_value()) << variant << " frame " << i;
      if (got[i].box && expected[i].box) {
        EXPECT_EQ(ToString(*got[i].box), ToString(*expected[i].box)) << variant << " frame " << i;
      }
      EXPECT_EQ(got[i].confidence, expected[i].confidence) << variant << " frame " << i;
    }
    const int64_t updates = static_cast<int64_t>(clip.frames.size()) - 1;
    EXPECT_EQ(profile.Calls(Stage::kGrey), updates) << variant;
    // Three scales a frame at least, the flow's box scored besides.
    EXPECT_GE(profile.Calls(Stage::kHogColor), 3 * updates) << variant;
    EXPECT_GT(profile.Calls(Stage::kSvmTrain), 0) << variant;
    EXPECT_GT(profile.Calls(Stage::kFlow), 0) << variant;
    if (std::string(variant) == "rgb") {
      EXPECT_EQ(profile.Calls(Stage::kHogDepth), 0);
      EXPECT_EQ(profile.Calls(Stage::kSegmentation), 0);  // no occlusion state
    } else {
      EXPECT_EQ(profile.Calls(Stage::kHogDepth), profile.Calls(Stage::kHogColor));
      EXPECT_GT(profile.Calls(Stage::kSegmentation), 0);  // the demo's hidden stretch
      EXPECT_GT(profile.Calls(Stage::kDepthModel), 0);
    }
    std::printf("%-8s %lld updates: hog colour %lld calls %.1f ms, hog depth %lld calls %.1f ms\n",
                variant, static_cast<long long>(updates),
                static_cast<long long>(profile.Calls(Stage::kHogColor)),
                profile.Nanoseconds(Stage::kHogColor) * 1e-6,
                static_cast<long long>(profile.Calls(Stage::kHogDepth)),
                profile.Nanoseconds(Stage::kHogDepth) * 1e-6);
  }
}

}  // namespace
}  // namespace rgbd::tracking
