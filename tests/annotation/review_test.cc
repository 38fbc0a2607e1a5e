#include "annotation/review.h"

#include <map>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace rgbd::annotation {
namespace {

using tracking::Box;

constexpr int kFrames = 20;

// A target 40x60 px moving right 2 px a frame at 2 m: nothing to flag.
AnnotationTrack SmoothTrack() {
  AnnotationTrack track(kFrames);
  for (int i = 0; i < kFrames; ++i) {
    track.Set(i, {Box{100.0 + 2 * i, 80, 40, 60}, Visibility::kVisible, Provenance::kManual});
  }
  return track;
}

void SetBox(AnnotationTrack& track, int frame, const Box& box) {
  track.Set(frame, {box, Visibility::kVisible, Provenance::kManual});
}

// 320x240 depth of `mm` everywhere; `holes_to_row` rows from the top have none.
cv::Mat Depth(int mm, int holes_to_row = 0) {
  cv::Mat depth(240, 320, CV_16UC1, cv::Scalar(mm));
  if (holes_to_row > 0) depth.rowRange(0, holes_to_row).setTo(0);
  return depth;
}

DepthSource SmoothDepth() {
  return [](int) { return Depth(2000); };
}

std::vector<ReviewFlag> Review(const AnnotationTrack& track,
                            DepthSource depth = SmoothDepth(),
                            std::vector<std::optional<Visibility>> tagged = {}) {
  ReviewInput input;
  input.track = &track;
  input.depth = std::move(depth);
  input.tagged = std::move(tagged);
  const auto flags = RunReview(input, ReviewOptions());
  EXPECT_TRUE(flags.has_value());
  return flags.value_or(std::vector<ReviewFlag>{});
}

// The frames flagged with `kind`.
std::vector<int> FramesOf(const std::vector<ReviewFlag>& flags, FlagKind kind) {
  std::vector<int> frames;
  for (const ReviewFlag& f : flags) {
    if (f.kind == kind) frames.push_back(f.frame);
  }
  return frames;
}

std::string Describe(const std::vector<ReviewFlag>& flags) {
  std::string text;
  for (const ReviewFlag& f : flags) {
    text += std::to_string(f.frame) + " " + ToToken(f.kind) + ": " + f.message + "\n";
  }
  return text;
}

TEST(ReviewTest, ASmoothTrackWithDepthAndAgreeingTagsHasNoFlag) {
  std::vector<std::optional<Visibility>> tagged(kFrames);
  tagged[5] = Visibility::kPartlyOccluded;  // a box: agrees
  const auto flags = Review(SmoothTrack(), SmoothDepth(), tagged);
  EXPECT_TRUE(flags.empty()) << Describe(flags);
}

TEST(ReviewTest, AnOverlapJumpIsFlaggedWhereTheBoxJumps) {
  AnnotationTrack track = SmoothTrack();
  // From frame 10 on the box is 60 px further right: IoU 0 with frame 9.
  for (int i = 10; i < kFrames; ++i) SetBox(track, i, Box{160.0 + 2 * i, 80, 40, 60});
  const auto flags = Review(track);
  EXPECT_EQ(FramesOf(flags, FlagKind::kOverlapJump), std::vector<int>{10}) << Describe(flags);
  EXPECT_EQ(flags.size(), 1u) << Describe(flags);
  EXPECT_EQ(flags[0].message, "IoU 0.000 with the previous frame");
  EXPECT_EQ(flags[0].status, FlagStatus::kOpen);
}

TEST(ReviewTest, ASizeSpikeIsFlaggedOnItsFrameOnly) {
  AnnotationTrack track = SmoothTrack();
  // 1.8x as wide as its neighbours; still IoU 0.51 with frame 6, so no jump.
  SetBox(track, 7, Box{114, 80, 72, 60});
  const auto flags = Review(track);
  EXPECT_EQ(FramesOf(flags, FlagKind::kSizeSpike), std::vector<int>{7}) << Describe(flags);
  EXPECT_EQ(flags.size(), 1u) << Describe(flags);
  EXPECT_EQ(flags[0].message, "width 1.80x the neighbours' median (72 vs 40)");
  // An aspect spike alone: the same area, another shape.
  AnnotationTrack squat = SmoothTrack();
  SetBox(squat, 12, Box{124 - 5, 80 + 10, 50, 40});  // aspect 1.25 vs 0.67, height 0.67x
  const auto squat_flags = Review(squat);
  EXPECT_EQ(FramesOf(squat_flags, FlagKind::kSizeSpike), std::vector<int>{12})
      << Describe(squat_flags);
  ASSERT_FALSE(squat_flags.empty());
  EXPECT_EQ(squat_flags[0].message.rfind("aspect 1.88x", 0), 0u) << squat_flags[0].message;
  // At 1.4x (below the factor 1.5) nothing is flagged.
  AnnotationTrack mild = SmoothTrack();
  SetBox(mild, 7, Box{114, 80, 56, 60});
  EXPECT_TRUE(FramesOf(Review(mild), FlagKind::kSizeSpike).empty());
}

TEST(ReviewTest, ABoxOverMostlyMissingDepthIsFlagged) {
  // Frame 12: rows 0-127 have no depth, so 12 of the box's 60 rows (20 %) do.
  const DepthSource depth = [](int frame) { return Depth(2000, frame == 12 ? 128 : 0); };
  const auto flags = Review(SmoothTrack(), depth);
  EXPECT_EQ(FramesOf(flags, FlagKind::kMissingDepth), std::vector<int>{12}) << Describe(flags);
  EXPECT_EQ(flags.size(), 1u) << Describe(flags);
  EXPECT_EQ(flags[0].message, "only 20% of the box has depth");
  // 40 % with depth passes.
  const DepthSource some = [](int frame) { return Depth(2000, frame == 12 ? 116 : 0); };
  EXPECT_TRUE(Review(SmoothTrack(), some).empty());
}

TEST(ReviewTest, ADepthModeFarFromTheNeighboursIsFlagged) {
  // Frame 15's box is on something 1 m behind the target.
  const DepthSource depth = [](int frame) { return Depth(frame == 15 ? 3000 : 2000); };
  const auto flags = Review(SmoothTrack(), depth);
  EXPECT_EQ(FramesOf(flags, FlagKind::kDepthDisagreement), std::vector<int>{15})
      << Describe(flags);
  EXPECT_EQ(flags.size(), 1u) << Describe(flags);
  EXPECT_EQ(flags[0].message.rfind("depth 3000 mm, the neighbours' 2000 mm (sigma ", 0), 0u)
      << flags[0].message;
  // A target walking away 20 mm a frame is not flagged.
  const DepthSource walking = [](int frame) { return Depth(2000 + 20 * frame); };
  EXPECT_TRUE(Review(SmoothTrack(), walking).empty());
  // 200 mm off (10 % of 2 m, below depth_relative 15 %) is not either.
  const DepthSource near = [](int frame) { return Depth(frame == 15 ? 2200 : 2000); };
  EXPECT_TRUE(Review(SmoothTrack(), near).empty());
}

TEST(ReviewTest, VisibilityThatDisagreesWithTheTagsIsInconsistent) {
  AnnotationTrack track = SmoothTrack();
  track.Set(18, {std::nullopt, Visibility::kFullyOccluded, Provenance::kManual});
  std::vector<std::optional<Visibility>> tagged(kFrames);
  tagged[3] = Visibility::kFullyOccluded;    // but it has a box
  tagged[18] = Visibility::kPartlyOccluded;  // but it has none
  tagged[17] = Visibility::kVisible;         // agrees
  const auto flags = Review(track, SmoothDepth(), tagged);
  EXPECT_EQ(FramesOf(flags, FlagKind::kInconsistent), (std::vector<int>{3, 18}))
      << Describe(flags);
  EXPECT_EQ(flags.size(), 2u) << Describe(flags);
  EXPECT_EQ(flags[0].message, "tagged fully occluded but annotated with a box");
  EXPECT_EQ(flags[1].message,
            "tagged partly occluded but annotated fully occluded without a box");
}

TEST(ReviewTest, VisibilityFromTagsTakesTheStrongestTag) {
  const std::map<std::string, std::vector<bool>> tags = {
      {"full-occlusion", {false, true, false, false}},
      {"partial-occlusion", {true, true}},
      {"out-of-frame", {false, false, false, true, true}}};
  const auto tagged = VisibilityFromTags(tags, 5);
  ASSERT_EQ(tagged.size(), 5u);
  EXPECT_EQ(tagged[0], Visibility::kPartlyOccluded);
  EXPECT_EQ(tagged[1], Visibility::kFullyOccluded);
  EXPECT_EQ(tagged[2], std::nullopt);
  EXPECT_EQ(tagged[3], Visibility::kOutOfView);
  EXPECT_EQ(tagged[4], Visibility::kOutOfView);
}

TEST(ReviewTest, WithoutDepthTheDepthChecksAreSkipped) {
  AnnotationTrack track = SmoothTrack();
  SetBox(track, 7, Box{114, 80, 72, 60});
  const auto flags = Review(track, DepthSource());
  EXPECT_EQ(FramesOf(flags, FlagKind::kSizeSpike), std::vector<int>{7});
  EXPECT_EQ(flags.size(), 1u) << Describe(flags);
  // A frame whose depth could not be read is skipped too.
  const auto unread = Review(SmoothTrack(), [](int frame) {
    return frame == 4 ? cv::Mat() : Depth(2000);
  });
  EXPECT_TRUE(unread.empty()) << Describe(unread);
}

TEST(ReviewTest, ARerunKeepsTheStatusOfFlagsThatStillApplyAndDropsTheOthers) {
  AnnotationTrack track = SmoothTrack();
  SetBox(track, 7, Box{114, 80, 72, 60});  // size spike
  SetBox(track, 12, Box{124, 80, 72, 60});  // size spike
  std::vector<ReviewFlag> flags = Review(track);
  ASSERT_EQ(FramesOf(flags, FlagKind::kSizeSpike), (std::vector<int>{7, 12})) << Describe(flags);
  flags[0].status = FlagStatus::kDismissed;  // frame 7 is right
  flags[1].status = FlagStatus::kResolved;   // frame 12 was fixed:
  SetBox(track, 12, Box{124, 80, 40, 60});
  SetBox(track, 15, Box{130, 80, 70, 60});  // and a new spike appeared
  const std::vector<ReviewFlag> again = MergeReview(Review(track), flags);
  ASSERT_EQ(FramesOf(again, FlagKind::kSizeSpike), (std::vector<int>{7, 15})) << Describe(again);
  EXPECT_EQ(again[0].status, FlagStatus::kDismissed);
  EXPECT_EQ(again[1].status, FlagStatus::kOpen);
  EXPECT_EQ(CountOpen(again), 1);
  EXPECT_EQ(OpenFlagFrames(again), std::set<int>{15});
}

TEST(ReviewTest, MergeOfKindsKeepsTheOtherChecksFlags) {
  const std::vector<ReviewFlag> previous = {
      {3, FlagKind::kSizeSpike, "spike", FlagStatus::kDismissed},
      {5, FlagKind::kFastCamera, "fast", FlagStatus::kDismissed},
      {9, FlagKind::kProjectionDepth, "off", FlagStatus::kOpen},
      {9, FlagKind::kOverlapJump, "jump", FlagStatus::kOpen}};
  // A new projection: frame 5 still fast (its status kept), frame 9 no
  // longer off the depth (dropped), frame 2 new; the size spike and the
  // overlap jump are RunReview's and stay as they were.
  const std::vector<ReviewFlag> merged = MergeReviewOfKinds(
      {{2, FlagKind::kProjectionDepth, "new", FlagStatus::kOpen},
       {5, FlagKind::kFastCamera, "fast again", FlagStatus::kOpen}},
      previous, ProjectionFlagKinds());
  const std::vector<ReviewFlag> expected = {
      {2, FlagKind::kProjectionDepth, "new", FlagStatus::kOpen},
      {3, FlagKind::kSizeSpike, "spike", FlagStatus::kDismissed},
      {5, FlagKind::kFastCamera, "fast again", FlagStatus::kDismissed},
      {9, FlagKind::kOverlapJump, "jump", FlagStatus::kOpen}};
  EXPECT_EQ(merged, expected);
  // And a new run of the checks keeps the projection's flags.
  const std::vector<ReviewFlag> checks = MergeReviewOfKinds({}, previous, ReviewCheckKinds());
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_EQ(checks[0], previous[1]);
  EXPECT_EQ(checks[1], previous[2]);
  for (FlagKind kind : ProjectionFlagKinds()) EXPECT_FALSE(ReviewCheckKinds().count(kind));
  EXPECT_EQ(static_cast<int>(ProjectionFlagKinds().size() + ReviewCheckKinds().size()),
            kFlagKindCount);
}

TEST(ReviewTest, OptionsAreCheckedAndACancelledRunReturnsNothing) {
  EXPECT_TRUE(ReviewOptions().Check());
  const auto bad = [](auto change) {
    ReviewOptions o;
    change(o);
    return !o.Check();
  };
  EXPECT_TRUE(bad([](ReviewOptions& o) { o.window = 0; }));
  EXPECT_TRUE(bad([](ReviewOptions& o) { o.min_neighbours = 7; }));
  EXPECT_TRUE(bad([](ReviewOptions& o) { o.max_size_factor = 1.0; }));
  EXPECT_TRUE(bad([](ReviewOptions& o) { o.min_neighbour_iou = 1.5; }));
  EXPECT_TRUE(bad([](ReviewOptions& o) { o.min_valid_depth = -0.1; }));
  EXPECT_TRUE(bad([](ReviewOptions& o) { o.depth_sigmas = 0; }));
  const AnnotationTrack track = SmoothTrack();
  ReviewInput input;
  input.track = &track;
  ReviewOptions options;
  options.window = 0;
  EXPECT_THROW(RunReview(input, options), std::invalid_argument);
  EXPECT_THROW(RunReview(ReviewInput(), ReviewOptions()), std::invalid_argument);
  int calls = 0;
  EXPECT_EQ(RunReview(input, ReviewOptions(), [&calls](double) { return ++calls < 3; }),
            std::nullopt);
  EXPECT_EQ(calls, 3);
}

TEST(ReviewTest, TokensRoundTrip) {
  std::set<std::string> tokens;
  for (FlagKind kind : {FlagKind::kOverlapJump, FlagKind::kSizeSpike, FlagKind::kMissingDepth,
                        FlagKind::kDepthDisagreement, FlagKind::kInconsistent,
                        FlagKind::kProjectionDepth, FlagKind::kFastCamera}) {
    EXPECT_EQ(ParseFlagKind(ToToken(kind)), kind);
    EXPECT_STRNE(ToString(kind), "?");
    tokens.insert(ToToken(kind));
  }
  EXPECT_EQ(static_cast<int>(tokens.size()), kFlagKindCount);
  EXPECT_EQ(ParseFlagKind("projection_depth"), FlagKind::kProjectionDepth);
  EXPECT_EQ(ParseFlagKind("fast_camera"), FlagKind::kFastCamera);
  for (FlagStatus status : {FlagStatus::kOpen, FlagStatus::kResolved, FlagStatus::kDismissed}) {
    EXPECT_EQ(ParseFlagStatus(ToToken(status)), status);
  }
  EXPECT_EQ(ParseFlagKind("size spike"), std::nullopt);
  EXPECT_EQ(ParseFlagStatus("closed"), std::nullopt);
}

}  // namespace
}  // namespace rgbd::annotation
