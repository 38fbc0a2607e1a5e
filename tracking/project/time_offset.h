#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "tracking/core/camera.h"
#include "tracking/io/poses.h"

namespace rgbd::tracking {

// The time offset between a recording's frames and its camera trajectory
// (pose time = frame time + offset), found from the data: with the right
// offset, the depth of one frame moved into another with the two poses
// lands on the depth that frame measured. TUM's fr1 Kinect images are
// stamped ~20 ms after the motion capture's clock.

struct TimedDepth {
  cv::Mat depth;         // CV_16UC1 millimetres, 0 = missing
  int64_t time_us = 0;   // the depth image's timestamp on the trajectory's clock
};

struct TimeOffsetOptions {
  // The offsets tried: min to max in steps of step_s, the best refined by
  // a parabola through it and its neighbours.
  double min_offset_s = -0.1;
  double max_offset_s = 0.1;
  double step_s = 0.002;
  // Every pixel_stride-th pixel of every pixel_stride-th row of the first
  // frame of a pair is moved into the second.
  int pixel_stride = 8;
  // A depth residual r costs min(r^2 / tau^2, 1) with tau = tolerance_m +
  // tolerance_per_m * depth: what is off by more than tau (occlusion edges,
  // what left the view) weighs no more than a plain miss.
  double tolerance_m = 0.02;
  double tolerance_per_m = 0.01;
  double max_depth_m = 6.0;
  // Gaps and pose lookups as elsewhere (max_gap_s; time_offset_s is unused).
  PoseInterpolationOptions interpolation;

  bool Check() const;
};

struct TimeOffsetEstimate {
  bool found = false;  // false without pairs that have poses at every offset tried
  double offset_s = 0.0;
  int pairs_used = 0;
  // The mean cost at each offset tried (lower is more consistent).
  std::vector<double> offsets_s;
  std::vector<double> costs;
};

// Estimates the offset from frame pairs (a few frames apart, spread over the
// recording; the first of each pair is moved into the second). Pairs without
// a pose at some offset tried are left out. Throws std::invalid_argument for
// options that fail Check() or depth that does not match `camera`.
TimeOffsetEstimate EstimateTimeOffset(
    const std::vector<std::pair<TimedDepth, TimedDepth>>& pairs,
    const std::vector<TimedPose>& trajectory,
    const Intrinsics& camera,
    const TimeOffsetOptions& options = {});

}  // namespace rgbd::tracking
