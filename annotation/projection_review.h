#pragma once

#include <vector>

#include "annotation/review.h"
#include "tracking/project/project_job.h"

namespace rgbd::annotation {

// The review of a projection from camera poses (issue 18, item 4): the
// frames where the projected object is not where the frame's depth puts a
// surface, and the frames where the camera moved fast, flagged for the
// review dock (review.h) beside the checks of RunReview.
struct ProjectionReviewOptions {
  // Depth disagreement, per frame: of the model's visible points whose pixel
  // has a depth (ProjectedObject::measured_points), the share that lies in
  // front of the measured surface by more than the projection's visibility
  // tolerance (behind_points: the sensor sees past where the model puts
  // the object). Above max_behind_share, with at least min_measured_points
  // such points, the frame is flagged. On a right projection the share is
  // the model's rim falling on the background: 0.001 at most on the tests'
  // synthetic scene with exact poses; on the real TUM carton a median of
  // 0.08 and a 90th percentile of 0.17, over 0.25 only on the 7 frames
  // where it slides out of the image (pose timing errors at a fast turn).
  // A camera 15 cm to the side of its pose, 2.2 m from a 0.5 m object,
  // gives 0.27: the share grows with the shift against the object's size.
  double max_behind_share = 0.25;
  int min_measured_points = 30;
  // Fast camera, between two consecutive frames with poses: a rotation
  // above max_rotation_deg or a translation above max_translation_m. Both
  // are the speeds at which a 10 ms error of the pose timing (the accuracy
  // issue 18 asks of the time offset) moves the projected box by about
  // 9 px on a 640 x 480 Kinect image (f = 575 px; 3 degrees a frame at
  // 30 fps is 90 degrees/s, and 5 cm a frame is 1.5 m/s, for an object 1 m
  // away), and at which the Kinect's images blur. TUM fr1/rpy, a fast
  // sequence, turns 50 degrees/s on average.
  double max_rotation_deg = 3.0;
  double max_translation_m = 0.05;

  bool Check() const;
};

// The flags of `result` (RunProjectJob's), in frame order, all open: a
// kProjectionDepth flag on each frame with a box whose disagreement is above
// the bound, a kFastCamera flag on each frame whose pose changed fast since
// the frame before. Throws std::invalid_argument for options that fail
// Check() or a result whose per-frame vectors differ in length.
std::vector<ReviewFlag> ReviewProjection(const tracking::ProjectJobResult& result,
                                         const ProjectionReviewOptions& options = {});

}  // namespace rgbd::annotation
