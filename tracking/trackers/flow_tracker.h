#pragma once

#include <opencv2/core.hpp>

#include "tracking/core/box.h"

namespace rgbd::tracking {

// The baseline's optical-flow tracker (paper section 2.1): dense flow (OpenCV
// DIS) between two frames inside a crop around the box, the box moved by the
// median displacement of a grid of points inside it and scaled by the median
// ratio of their pairwise distances; its confidence c_t comes from the
// forward-backward and photometric consistency of those points.
struct FlowTrackerOptions {
  // The crop spans the box plus this many box sizes on each side, so that a
  // displacement of up to that much stays inside it.
  double context = 0.75;
  // The crop is resized so that its longest side has at most this many
  // pixels (the cost of DIS is linear in the crop's area).
  int max_crop_side = 160;
  // Points per side of the grid sampled inside the box.
  int grid_points = 10;
  // A point is reliable when going forward then backward brings it back
  // within this fraction of the box's smaller side (and at least 1 pixel of
  // the crop): the motion of an occluded or untextured point is not.
  double max_fb_error = 0.08;
  // ... and when its grey level (3 x 3 mean, 0-255) changes by at most this
  // much along the flow: forward-backward consistency alone accepts a target
  // replaced by a still occluder.
  double max_grey_change = 24.0;
  // Scale changes per frame beyond [1 / max_scale_step, max_scale_step] are
  // clamped.
  double max_scale_step = 1.15;
  // DIS preset: 0 = ultrafast, 1 = fast, 2 = medium (cv::DISOpticalFlow).
  int dis_preset = 0;

  bool Check() const;
};

struct FlowResult {
  // The moved box; none when too few points were reliable or the box left
  // the image.
  MaybeBox box;
  // c_t in [0, 1]: the fraction of the grid's points that were reliable.
  double confidence = 0.0;
  double scale = 1.0;       // the box's size change (new / old)
  cv::Point2d shift;        // median displacement of the centre, in pixels
  int num_points = 0;
  int num_reliable = 0;
};

// Tracks `box` from `previous` to `next` (CV_8UC1 grey images of the same
// size). Throws std::invalid_argument for bad options, images of different
// sizes or types, or an invalid box.
FlowResult TrackBoxByFlow(const cv::Mat& previous,
                          const cv::Mat& next,
                          const Box& box,
                          const FlowTrackerOptions& options = {});

}  // namespace rgbd::tracking
