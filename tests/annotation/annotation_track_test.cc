#include "annotation/annotation_track.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace rgbd::annotation {
namespace {

using tracking::Box;
using tracking::MaybeBox;

TEST(AnnotationTrackTest, FromGroundTruthMapsBoxesAndNanRows) {
  const std::vector<MaybeBox> truth = {
      Box{10, 20, 30, 40}, std::nullopt, Box{12, 20, 30, 40}};
  const AnnotationTrack track = AnnotationTrack::FromGroundTruth(truth, 5);
  ASSERT_EQ(track.Length(), 5);
  EXPECT_EQ(track.CountAnnotated(), 3);
  EXPECT_EQ(track.At(0).visibility, Visibility::kVisible);
  EXPECT_EQ(track.At(1).visibility, Visibility::kFullyOccluded);
  EXPECT_FALSE(track.At(1).box.has_value());
  EXPECT_EQ(track.At(3).provenance, Provenance::kNone);  // past the short ground truth
  EXPECT_TRUE(track.At(2).IsConfirmed());
  const auto boxes = track.Boxes();
  ASSERT_EQ(boxes.size(), 5u);
  EXPECT_EQ(*boxes[2], (Box{12, 20, 30, 40}));
  EXPECT_FALSE(boxes[1] || boxes[3] || boxes[4]);
}

TEST(AnnotationTrackTest, RejectsABoxOnAnOccludedFrameAndAVisibleFrameWithout) {
  AnnotationTrack track(3);
  FrameAnnotation occluded_with_box{
      Box{1, 1, 5, 5}, Visibility::kFullyOccluded, Provenance::kManual, false};
  EXPECT_THROW(track.Set(0, occluded_with_box), std::invalid_argument);
  FrameAnnotation visible_without{
      std::nullopt, Visibility::kPartlyOccluded, Provenance::kManual, false};
  EXPECT_THROW(track.Set(0, visible_without), std::invalid_argument);
  FrameAnnotation degenerate{
      Box{1, 1, 0, 5}, Visibility::kVisible, Provenance::kManual, false};
  EXPECT_THROW(track.Set(0, degenerate), std::invalid_argument);
  FrameAnnotation out_of_view{
      std::nullopt, Visibility::kOutOfView, Provenance::kManual, false};
  EXPECT_NO_THROW(track.Set(2, out_of_view));
  EXPECT_EQ(track.At(2).visibility, Visibility::kOutOfView);
  EXPECT_THROW(track.Set(3, out_of_view), std::out_of_range);
}

TEST(AnnotationTrackTest, UnreviewedProposalsAreNotConfirmed) {
  AnnotationTrack track(2);
  track.Set(
      0, {Box{0, 0, 4, 4}, Visibility::kVisible, Provenance::kUnreviewedProposal, false});
  track.Set(
      1, {Box{0, 0, 4, 4}, Visibility::kVisible, Provenance::kAcceptedProposal, false});
  EXPECT_FALSE(track.At(0).IsConfirmed());
  EXPECT_TRUE(track.At(1).IsConfirmed());
  EXPECT_STREQ(ToString(track.At(0).provenance), "unreviewed proposal");
}

TEST(AnnotationTrackTest, ConfidenceDefaultsToNoneAndNanConfidencesCompareEqual) {
  FrameAnnotation a{Box{0, 0, 4, 4}, Visibility::kVisible, Provenance::kManual, false};
  EXPECT_FALSE(a.HasConfidence());
  FrameAnnotation b = a;
  EXPECT_EQ(a, b);  // NaN == NaN for this comparison
  b.confidence = 0.5;
  EXPECT_TRUE(b.HasConfidence());
  EXPECT_NE(a, b);
  a.confidence = 0.5;
  EXPECT_EQ(a, b);
  a.keyframe = true;
  EXPECT_NE(a, b);
}

TEST(AnnotationTrackTest, AcceptsAFrameThatIsNotAnnotatedButNotOneWithABox) {
  AnnotationTrack track(2);
  track.Set(0, {Box{0, 0, 4, 4}, Visibility::kVisible, Provenance::kManual, false});
  EXPECT_NO_THROW(track.Set(0, FrameAnnotation{}));
  EXPECT_FALSE(track.At(0).IsAnnotated());
  FrameAnnotation stray_box{
      Box{0, 0, 4, 4}, Visibility::kVisible, Provenance::kNone, false};
  EXPECT_FALSE(stray_box.IsValid());
  EXPECT_THROW(track.Set(1, stray_box), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::annotation
