#include "annotation/projection_track.h"

#include <gtest/gtest.h>

namespace rgbd::annotation {
namespace {

tracking::ProjectedObject Frame(tracking::MaybeBox box, int in_image, bool partly = false) {
  tracking::ProjectedObject f;
  f.box = box;
  f.model_points = 1000;
  f.in_image_points = in_image;
  f.partly_occluded = partly;
  return f;
}

TEST(ProjectionTrackTest, StatesFollowTheProjection) {
  tracking::ProjectJobResult result;
  const tracking::Box a{10, 20, 30, 40};
  const tracking::Box drawn{11, 21, 29, 39};
  result.frames = {Frame(a, 900), Frame(a, 500, true), Frame(std::nullopt, 600),
                   Frame(std::nullopt, 5), Frame(std::nullopt, 0), Frame(a, 900)};
  const Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  result.poses = {pose, pose, pose, pose, std::nullopt, pose};
  const AnnotationTrack track = TrackFromProjection(result, {{5, drawn}});
  ASSERT_EQ(track.Length(), 6);
  EXPECT_EQ(track.At(0).visibility, Visibility::kVisible);
  EXPECT_EQ(track.At(0).provenance, Provenance::kUnreviewedProposal);
  EXPECT_EQ(*track.At(0).box, a);
  EXPECT_EQ(track.At(1).visibility, Visibility::kPartlyOccluded);
  // Points on the image but hidden: occluded; under 2 % on it: out of view.
  EXPECT_EQ(track.At(2).visibility, Visibility::kFullyOccluded);
  EXPECT_FALSE(track.At(2).box);
  EXPECT_EQ(track.At(3).visibility, Visibility::kOutOfView);
  EXPECT_FALSE(track.At(4).IsAnnotated());  // no pose
  // The reference frame keeps the drawn box, as a manual keyframe.
  EXPECT_EQ(*track.At(5).box, drawn);
  EXPECT_EQ(track.At(5).provenance, Provenance::kManual);
  EXPECT_TRUE(track.At(5).keyframe);

  EXPECT_THROW(TrackFromProjection(result, {{6, drawn}}), std::invalid_argument);
  result.poses.pop_back();
  EXPECT_THROW(TrackFromProjection(result, {}), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::annotation
