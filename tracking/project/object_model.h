#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "tracking/core/box.h"
#include "tracking/core/camera.h"

namespace rgbd::tracking {

// Ground truth of a static object seen by a moving camera with known poses
// (issue 18): the object's 3D points from the boxes a person drew on a few
// frames, then projected into every frame with a depth test for visibility.
// Depth images are CV_16UC1 millimetres, 0 = missing; poses are
// world_from_camera (camera: x right, y down, z forward, metres), as
// tracking/io/poses.h reads them.

struct SegmentOptions {
  // The ring around the box in which the background planes are found (the
  // table the object stands on, the wall behind it): this fraction of the
  // box's size on each side, at least ring_min_px.
  double ring = 0.25;
  int ring_min_px = 8;
  // At most this many pixels of the box, and of the ring, are read (a
  // regular subsample).
  int max_samples = 20000;
  // Planes found in the ring (RANSAC), each holding at least
  // plane_min_share of the ring's points; a pixel of the box within
  // plane_tolerance_m (+ plane_tolerance_per_m2 * z^2, the Kinect's noise
  // grows with the square of the depth) of one, or behind it, is not the
  // object's.
  int max_planes = 2;
  double plane_min_share = 0.15;
  double plane_tolerance_m = 0.012;
  double plane_tolerance_per_m2 = 0.004;
  int ransac_iterations = 300;
  // Of what is left, the object is the surface the box bounds: depth_model's
  // FitVisibleTargetDepth (whole surface); its pixels within band_sigmas of
  // the mean are seeds. The object is the regions around the seeds whose
  // neighbouring pixels' depths differ by at most max_step_m +
  // max_step_per_m * z (a face seen at a grazing angle steps ~2 cm a pixel
  // at 2.4 m), reaching at most extend_m beyond the band (a box's top face
  // recedes far behind its front): the region with the most seeds, and
  // those with at least min_region_share as many.
  double band_sigmas = 2.5;
  double max_step_m = 0.02;
  double max_step_per_m = 0.015;
  double extend_m = 0.4;
  double min_region_share = 0.2;
  // Depths beyond this are not read (the Kinect's far readings are noise).
  double max_depth_m = 8.0;

  bool Check() const;
};

// The pixels of the object inside `box`: a CV_8UC1 mask of the depth's
// size, 255 on the object. Empty (all 0) when the box holds no depth.
// Throws std::invalid_argument for a depth that is not CV_16UC1, intrinsics
// that do not match its size or options that fail Check(). Deterministic
// (the RANSAC draws from a fixed seed).
cv::Mat SegmentObjectInBox(const cv::Mat& depth,
                           const Box& box,
                           const Intrinsics& camera,
                           const SegmentOptions& options = {});

struct ObjectModelOptions {
  // Points of all reference frames are merged into voxels of this size.
  double voxel_m = 0.005;
  // A voxel with fewer than this many occupied voxels among its 26
  // neighbours is dropped (flying pixels at depth edges, stray specks).
  int min_neighbours = 2;
  // Every pixel_stride-th pixel of every pixel_stride-th row of a mask is
  // lifted.
  int pixel_stride = 1;

  bool Check() const;
};

// The object in world coordinates: one point (the mean of what fell in it)
// per occupied voxel.
struct ObjectModel {
  std::vector<Eigen::Vector3f> points;
  double voxel_m = 0.0;

  int Size() const { return static_cast<int>(points.size()); }
};

// One frame a person drew the box on, with what was segmented in it.
struct ReferenceView {
  cv::Mat depth;
  cv::Mat mask;  // SegmentObjectInBox's
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
};

// The masked pixels of each view lifted to world points with `camera` and
// the view's pose, merged into voxels. Throws std::invalid_argument for
// options that fail Check() or images that do not match `camera`.
ObjectModel BuildObjectModel(const std::vector<ReferenceView>& views,
                             const Intrinsics& camera,
                             const ObjectModelOptions& options = {});

struct ProjectionOptions {
  // A point is visible when the frame's depth at its pixel is missing or
  // not nearer than the point by more than visibility_tolerance_m +
  // visibility_tolerance_per_m * z (sensor noise and pose error grow with
  // the depth).
  double visibility_tolerance_m = 0.03;
  double visibility_tolerance_per_m = 0.02;
  // The model hides its own far side: points are z-buffered in cells of
  // this many pixels and a point further than self_tolerance_m behind the
  // nearest of its cell is not counted as visible (the share visible is
  // measured against what the object would show unoccluded).
  int self_cell_px = 4;
  double self_tolerance_m = 0.02;
  // No box when fewer than min_visible_share of the model's points are
  // visible, or when the box is narrower or lower than min_box_px.
  double min_visible_share = 0.02;
  double min_box_px = 4.0;
  // Pixels added on each side of the minimal box of the visible points
  // (each point also covers half a voxel around it, at least half a pixel);
  // the box is then rounded out to whole pixels.
  double margin_px = 0.0;
  // Partly occluded when under this share of what the object would show
  // unoccluded (self-hidden points aside) is visible in the image.
  double partly_occluded_below = 0.8;
  // Points nearer to the camera than this are ignored.
  double min_depth_m = 0.1;

  bool Check() const;
};

// The object in one frame.
struct ProjectedObject {
  MaybeBox box;
  bool partly_occluded = false;
  int model_points = 0;
  // Points in front of the camera and not hidden by the model itself, on
  // the image or up to half its size beyond its edges.
  int unoccluded_points = 0;
  // Of those, the points on the image (visible or hidden by something else).
  int in_image_points = 0;
  // Of those, points on the image that pass the depth test.
  int visible_points = 0;
  // Of the visible points, those whose pixel has a depth (the others pass
  // the test because the depth is missing), and of these the points that
  // lie in front of the measured surface by more than the visibility
  // tolerance: the sensor sees past where the model puts the object (a pose
  // or time-offset error, or an object that moved). behind / measured is
  // the projection's disagreement with the depth (projection_review.h).
  int measured_points = 0;
  int behind_points = 0;
  // visible / model points, and visible / unoccluded (0 when none).
  double visible_share = 0.0;
  double unoccluded_visible_share = 0.0;
};

// Projects `model` into a frame with pose `world_from_camera` whose depth is
// `depth` (the visibility test; an empty depth makes every point on the
// image visible). Throws std::invalid_argument for options that fail
// Check() or a depth that does not match `camera`.
ProjectedObject ProjectObject(const ObjectModel& model,
                              const cv::Mat& depth,
                              const Eigen::Isometry3d& world_from_camera,
                              const Intrinsics& camera,
                              const ProjectionOptions& options = {});

}  // namespace rgbd::tracking
