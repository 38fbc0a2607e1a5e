#include "tracking/project/object_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace rgbd::tracking {
namespace {

// A hand-made scene, ray-cast exactly: a floor 0.3 m below a horizontal
// camera, a wall 3 m ahead, and a block (x in [-0.1, 0.1], y from 0.1 m
// below the camera down to the floor, z in [1.0, 1.2]) standing on the
// floor. Camera coordinates: x right, y down, z forward, metres.
constexpr double kFloorY = 0.3;
constexpr double kWallZ = 3.0;
constexpr double kBlockX = 0.1;
constexpr double kBlockTopY = 0.1;
constexpr double kBlockNearZ = 1.0;
constexpr double kBlockFarZ = 1.2;

Intrinsics SmallCamera() {
  Intrinsics k;
  k.fx = k.fy = 300.0;
  k.cx = 160.0;
  k.cy = 120.0;
  k.width = 320;
  k.height = 240;
  return k;
}

// Depth (mm) of the scene seen from a camera at `eye` (camera coordinates
// of the first view) looking along +z, and which pixels see the block.
struct Rendered {
  cv::Mat depth;
  cv::Mat block;  // 255 where the block is seen
};

Rendered Render(const Intrinsics& k, const Eigen::Vector3d& eye) {
  Rendered r{cv::Mat::zeros(k.height, k.width, CV_16UC1), cv::Mat::zeros(k.height, k.width, CV_8UC1)};
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);  // z = 1
      double best = (kWallZ - eye.z()) / d.z();
      bool block = false;
      if (d.y() > 0) best = std::min(best, (kFloorY - eye.y()) / d.y());
      // The block's front face (z = kBlockNearZ) and its side faces x = +-kBlockX.
      const auto hits = [&](double t) {
        const Eigen::Vector3d p = eye + t * d;
        return t > 0 && p.x() >= -kBlockX - 1e-9 && p.x() <= kBlockX + 1e-9 &&
               p.y() >= kBlockTopY && p.y() <= kFloorY && p.z() >= kBlockNearZ - 1e-9 &&
               p.z() <= kBlockFarZ + 1e-9;
      };
      for (double t : {(kBlockNearZ - eye.z()) / d.z(), (-kBlockX - eye.x()) / d.x(),
                       (kBlockX - eye.x()) / d.x(), (kBlockTopY - eye.y()) / d.y()}) {
        if (std::isfinite(t) && hits(t) && t < best) best = t, block = true;
      }
      r.depth.at<uint16_t>(v, u) = static_cast<uint16_t>(std::lround(best * d.z() * 1000.0));
      if (block) r.block.at<uint8_t>(v, u) = 255;
    }
  }
  return r;
}

Box BoxOfMask(const cv::Mat& mask) {
  const cv::Rect r = cv::boundingRect(mask);
  return Box{static_cast<double>(r.x), static_cast<double>(r.y), static_cast<double>(r.width),
             static_cast<double>(r.height)};
}

double MaskIou(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat both, either;
  cv::bitwise_and(a, b, both);
  cv::bitwise_or(a, b, either);
  return static_cast<double>(cv::countNonZero(both)) / std::max(1, cv::countNonZero(either));
}

Eigen::Isometry3d At(const Eigen::Vector3d& eye) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = eye;
  return pose;
}

TEST(ObjectModelTest, SegmentsTheBlockWithoutTheFloorItStandsOn) {
  const Intrinsics k = SmallCamera();
  const Rendered r = Render(k, {0.0, 0.0, 0.0});
  const Box box = BoxOfMask(r.block);
  const cv::Mat mask = SegmentObjectInBox(r.depth, box, k);
  // Left out: the top face, seen edge-on (4 rows whose depths step 4 cm),
  // and the block's foot, within the floor's tolerance (3 rows).
  EXPECT_GT(MaskIou(mask, r.block), 0.87);
  const Box segmented = BoxOfMask(mask);
  EXPECT_EQ(segmented.x, box.x);
  EXPECT_EQ(segmented.w, box.w);
  EXPECT_LE(segmented.y - box.y, 5);
  EXPECT_LE(box.Bottom() - segmented.Bottom(), 4);
  // The floor's pixels in the box (below the block, none here: the block
  // hides it) and beside it are left out.
  cv::Mat floor_in_mask;
  cv::bitwise_and(mask, ~r.block, floor_in_mask);
  EXPECT_LT(cv::countNonZero(floor_in_mask), 20);

  // A box drawn 10 px too big on each side holds floor and wall too.
  const Box loose{box.x - 10, box.y - 10, box.w + 20, box.h + 20};
  const cv::Mat loose_mask = SegmentObjectInBox(r.depth, loose, k);
  EXPECT_GT(MaskIou(loose_mask, r.block), 0.87);

  // Without the plane removal the floor in front of the block joins it.
  SegmentOptions no_planes;
  no_planes.max_planes = 0;
  EXPECT_LT(MaskIou(SegmentObjectInBox(r.depth, loose, k, no_planes), r.block),
            MaskIou(loose_mask, r.block));

  // No depth, no object.
  EXPECT_EQ(cv::countNonZero(SegmentObjectInBox(cv::Mat::zeros(240, 320, CV_16UC1), box, k)), 0);
  EXPECT_THROW(SegmentObjectInBox(cv::Mat::zeros(240, 320, CV_32FC1), box, k),
               std::invalid_argument);
}

TEST(ObjectModelTest, MergesViewsIntoVoxelsAndDropsSpecks) {
  const Intrinsics k = SmallCamera();
  const Rendered r = Render(k, {0.0, 0.0, 0.0});
  ReferenceView view{r.depth, r.block.clone(), At({0, 0, 0})};
  // A stray pixel far from the block.
  view.mask.at<uint8_t>(5, 5) = 255;
  const ObjectModel model = BuildObjectModel({view}, k);
  // The front face is 0.2 m x 0.2 m: 40 x 40 voxels of 5 mm, and the top
  // face seen at a grazing angle (6 rows of pixels) adds at most 6 x 61.
  EXPECT_GE(model.Size(), 1600);
  EXPECT_LE(model.Size(), 2050);
  for (const Eigen::Vector3f& p : model.points) EXPECT_LT(p.z(), 1.3f);  // the speck is gone
  // The same view twice adds nothing; a view from the side adds the side.
  EXPECT_EQ(BuildObjectModel({view, view}, k).Size(), model.Size());
  // From 0.3 m to the right the side face x = 0.1 is 15 px wide.
  const Rendered side = Render(k, {0.3, 0.0, 0.2});
  ReferenceView from_side{side.depth, side.block, At({0.3, 0.0, 0.2})};
  const ObjectModel both = BuildObjectModel({view, from_side}, k);
  EXPECT_GT(both.Size(), model.Size() + 500);
}

TEST(ObjectModelTest, ProjectsTheVisiblePointsOnly) {
  const Intrinsics k = SmallCamera();
  const Rendered r = Render(k, {0.0, 0.0, 0.0});
  const Rendered side = Render(k, {0.3, 0.0, 0.2});
  const ObjectModel model = BuildObjectModel(
      {{r.depth, r.block, At({0, 0, 0})}, {side.depth, side.block, At({0.3, 0.0, 0.2})}}, k);

  // From a third place, unoccluded: the box of the block as rendered there.
  const Eigen::Vector3d eye(0.3, -0.1, 0.1);
  const Rendered third = Render(k, eye);
  ProjectedObject seen = ProjectObject(model, third.depth, At(eye), k);
  ASSERT_TRUE(seen.box);
  EXPECT_GT(Iou(*seen.box, BoxOfMask(third.block)), 0.93)
      << ToString(seen.box) << " vs " << ToString(BoxOfMask(third.block));
  EXPECT_FALSE(seen.partly_occluded);
  EXPECT_GT(seen.unoccluded_visible_share, 0.8);

  // Something 0.5 m from the camera covers the left half of the block.
  const int cut = static_cast<int>(seen.box->CenterX());
  cv::Mat covered = third.depth.clone();
  covered(cv::Rect(0, 0, cut, 240)).setTo(500);
  const ProjectedObject half = ProjectObject(model, covered, At(eye), k);
  ASSERT_TRUE(half.box);
  EXPECT_GE(half.box->x, cut - 1.0);
  EXPECT_NEAR(half.box->Right(), seen.box->Right(), 1.0);
  EXPECT_TRUE(half.partly_occluded);
  EXPECT_LT(half.visible_points, seen.visible_points);

  // Covered whole: no box, though the points fall on the image.
  covered.setTo(500);
  const ProjectedObject hidden = ProjectObject(model, covered, At(eye), k);
  EXPECT_FALSE(hidden.box);
  EXPECT_EQ(hidden.visible_points, 0);
  EXPECT_GT(hidden.in_image_points, 0);
  // Missing depth hides nothing.
  const ProjectedObject unknown = ProjectObject(model, cv::Mat::zeros(240, 320, CV_16UC1), At(eye), k);
  ASSERT_TRUE(unknown.box);
  EXPECT_GT(Iou(*unknown.box, *seen.box), 0.95);

  // Turned away: nothing on the image, no box.
  Eigen::Isometry3d away = At(eye);
  away.linear() = Eigen::AngleAxisd(3.14159265358979 / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const ProjectedObject gone = ProjectObject(model, third.depth, away, k);
  EXPECT_FALSE(gone.box);
  EXPECT_EQ(gone.in_image_points, 0);

  // The margin widens the box on each side.
  ProjectionOptions margin;
  margin.margin_px = 2.0;
  const ProjectedObject wider = ProjectObject(model, third.depth, At(eye), k, margin);
  ASSERT_TRUE(wider.box);
  EXPECT_NEAR(wider.box->w, seen.box->w + 4.0, 1e-9);
  margin.min_visible_share = 2.0;
  EXPECT_THROW(ProjectObject(model, third.depth, At(eye), k, margin), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
