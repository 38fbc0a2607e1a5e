#include "annotation/timeline.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace rgbd::annotation {
namespace {

using tracking::Box;

FrameAnnotation Frame(Visibility visibility, Provenance provenance, bool keyframe = false,
                      double confidence = kNoConfidence) {
  FrameAnnotation f;
  if (HasBox(visibility) && provenance != Provenance::kNone) f.box = Box{1, 2, 10, 10};
  f.visibility = visibility;
  f.provenance = provenance;
  f.keyframe = keyframe;
  f.confidence = confidence;
  return f;
}

TEST(TimelineTest, EachFrameGetsTheStateOfItsProvenanceAndVisibility) {
  EXPECT_EQ(TimelineStateOf(FrameAnnotation{}), TimelineState::kUnreviewed);
  EXPECT_EQ(TimelineStateOf(Frame(Visibility::kVisible, Provenance::kUnreviewedProposal)),
            TimelineState::kProposed);
  // A tracker that lost the target still needs a person's look.
  EXPECT_EQ(TimelineStateOf(Frame(Visibility::kFullyOccluded, Provenance::kUnreviewedProposal)),
            TimelineState::kProposed);
  EXPECT_EQ(TimelineStateOf(Frame(Visibility::kPartlyOccluded, Provenance::kInterpolated)),
            TimelineState::kInterpolated);
  EXPECT_EQ(TimelineStateOf(Frame(Visibility::kVisible, Provenance::kManual)),
            TimelineState::kConfirmed);
  EXPECT_EQ(TimelineStateOf(Frame(Visibility::kVisible, Provenance::kAcceptedProposal)),
            TimelineState::kConfirmed);
  EXPECT_EQ(TimelineStateOf(Frame(Visibility::kPartlyOccluded, Provenance::kManual)),
            TimelineState::kPartlyOccluded);
  EXPECT_EQ(TimelineStateOf(Frame(Visibility::kFullyOccluded, Provenance::kManual)),
            TimelineState::kOccluded);
  EXPECT_EQ(TimelineStateOf(Frame(Visibility::kOutOfView, Provenance::kAcceptedProposal)),
            TimelineState::kAbsent);
  EXPECT_EQ(AllTimelineStates().size(), static_cast<size_t>(kTimelineStateCount));
}

TEST(TimelineTest, OneColumnPerFrameWhenThereIsRoom) {
  AnnotationTrack track(4);
  track.Set(1, Frame(Visibility::kVisible, Provenance::kManual, true));
  track.Set(2, Frame(Visibility::kVisible, Provenance::kUnreviewedProposal, false, 0.42));
  const auto columns = SummarizeTimeline(TimelineFrames(track), {3}, 100);
  ASSERT_EQ(columns.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(columns[i].first, i);
    EXPECT_EQ(columns[i].last, i);
  }
  EXPECT_EQ(columns[0].state, TimelineState::kUnreviewed);
  EXPECT_EQ(columns[1].state, TimelineState::kConfirmed);
  EXPECT_TRUE(columns[1].keyframe);
  EXPECT_FALSE(columns[2].keyframe);
  EXPECT_EQ(columns[2].state, TimelineState::kProposed);
  EXPECT_DOUBLE_EQ(columns[2].confidence, 0.42);
  EXPECT_TRUE(std::isnan(columns[1].confidence));
  EXPECT_TRUE(columns[3].flagged);
  EXPECT_FALSE(columns[2].flagged);
}

TEST(TimelineTest, AColumnOfManyFramesShowsItsMostImportantStateAndLowestConfidence) {
  // 10,000 frames out of view with one confirmed frame, one keyframe and a
  // confidence dip, in 1000 columns of 10 frames.
  AnnotationTrack track(10000);
  for (int i = 0; i < 10000; ++i) track.Set(i, Frame(Visibility::kOutOfView, Provenance::kManual));
  track.Set(5003, Frame(Visibility::kVisible, Provenance::kManual));
  track.Set(7001, Frame(Visibility::kOutOfView, Provenance::kManual, true));
  track.Set(8000, Frame(Visibility::kVisible, Provenance::kUnreviewedProposal, false, 0.9));
  track.Set(8005, Frame(Visibility::kVisible, Provenance::kUnreviewedProposal, false, 0.2));
  const auto columns = SummarizeTimeline(TimelineFrames(track), {9999, 20000}, 1000);
  ASSERT_EQ(columns.size(), 1000u);
  EXPECT_EQ(columns[500].first, 5000);
  EXPECT_EQ(columns[500].last, 5009);
  EXPECT_EQ(columns[500].state, TimelineState::kConfirmed);
  EXPECT_EQ(columns[499].state, TimelineState::kAbsent);
  EXPECT_EQ(columns[501].state, TimelineState::kAbsent);
  EXPECT_TRUE(columns[700].keyframe);
  EXPECT_FALSE(columns[701].keyframe);
  EXPECT_EQ(columns[800].state, TimelineState::kProposed);
  EXPECT_DOUBLE_EQ(columns[800].confidence, 0.2);
  EXPECT_TRUE(columns[999].flagged);
  EXPECT_FALSE(columns[998].flagged);
  // Uneven division: every frame in exactly one column.
  const auto uneven = SummarizeTimeline(TimelineFrames(track), {}, 333);
  ASSERT_EQ(uneven.size(), 333u);
  EXPECT_EQ(uneven.front().first, 0);
  EXPECT_EQ(uneven.back().last, 9999);
  for (size_t c = 1; c < uneven.size(); ++c) EXPECT_EQ(uneven[c].first, uneven[c - 1].last + 1);
  EXPECT_THROW(SummarizeTimeline(TimelineFrames(track), {}, 0), std::invalid_argument);
}

TEST(TimelineTest, ReviewStatesOutrankConfirmedOnesAndBoxesOutrankAbsence) {
  EXPECT_GT(Importance(TimelineState::kProposed), Importance(TimelineState::kUnreviewed));
  EXPECT_GT(Importance(TimelineState::kUnreviewed), Importance(TimelineState::kInterpolated));
  EXPECT_GT(Importance(TimelineState::kInterpolated), Importance(TimelineState::kPartlyOccluded));
  EXPECT_GT(Importance(TimelineState::kPartlyOccluded), Importance(TimelineState::kConfirmed));
  EXPECT_GT(Importance(TimelineState::kConfirmed), Importance(TimelineState::kOccluded));
  EXPECT_GT(Importance(TimelineState::kOccluded), Importance(TimelineState::kAbsent));
}

TEST(TimelineTest, FlaggedFramesAreFoundBothWaysExcludingTheStart) {
  const std::set<int> flagged = {3, 10, 42};
  EXPECT_EQ(NextFlagged(flagged, 3), 10);
  EXPECT_EQ(NextFlagged(flagged, -1), 3);
  EXPECT_EQ(NextFlagged(flagged, 42), std::nullopt);
  EXPECT_EQ(PrevFlagged(flagged, 10), 3);
  EXPECT_EQ(PrevFlagged(flagged, 11), 10);
  EXPECT_EQ(PrevFlagged(flagged, 3), std::nullopt);
  EXPECT_EQ(NextFlagged({}, 0), std::nullopt);
}

TEST(TimelineTest, KeyframesAroundAFrameAreTheSpanItLiesIn) {
  AnnotationTrack track(20);
  for (int k : {2, 8, 15}) track.Set(k, Frame(Visibility::kVisible, Provenance::kManual, true));
  EXPECT_EQ(KeyframesAround(track, 5), std::make_pair(2, 8));
  EXPECT_EQ(KeyframesAround(track, 2), std::make_pair(2, 8));
  EXPECT_EQ(KeyframesAround(track, 8), std::make_pair(8, 15));
  EXPECT_EQ(KeyframesAround(track, 15), std::make_pair(8, 15));
  EXPECT_EQ(KeyframesAround(track, 1), std::nullopt);
  EXPECT_EQ(KeyframesAround(track, 17), std::nullopt);
  EXPECT_EQ(KeyframesAround(track, 20), std::nullopt);
}

}  // namespace
}  // namespace rgbd::annotation
