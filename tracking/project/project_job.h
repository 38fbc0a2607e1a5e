#pragma once

#include <optional>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/core/progress.h"
#include "tracking/io/poses.h"
#include "tracking/io/sequence_info.h"
#include "tracking/project/object_model.h"
#include "tracking/project/time_offset.h"

namespace rgbd::tracking {

// Ground truth from a camera trajectory and a few drawn boxes (issue 18): the
// time offset (given or estimated), the object model from the reference
// boxes, and its projection into every frame.

// A box a person drew, on frame `frame` (0-based).
struct ReferenceBox {
  int frame = 0;
  Box box;
};

struct ProjectJobOptions {
  // Pose time = frame time + offset; none: estimated from the depth
  // (timed trajectories; a per-frame trajectory has no offset).
  std::optional<double> time_offset_s;
  TimeOffsetOptions offset;
  // The estimate uses up to offset_pairs pairs of frames offset_gap frames
  // apart, spread evenly over the sequence.
  int offset_pairs = 30;
  int offset_gap = 3;
  // Gaps in the trajectory (max_gap_s; the offset is set by the job).
  PoseInterpolationOptions interpolation;
  SegmentOptions segment;
  ObjectModelOptions model;
  ProjectionOptions projection;
  // Frames projected on parallel threads (<= 0: one per core).
  int threads = 0;

  bool Check() const;
};

struct ProjectJobResult {
  double time_offset_s = 0.0;
  // Set when the offset was estimated (not given, timed trajectory).
  std::optional<TimeOffsetEstimate> estimate;
  int model_points = 0;
  // Object pixels segmented in each reference box, in the order given.
  std::vector<int> reference_pixels;
  // One per frame; a frame without a pose has no box.
  std::vector<ProjectedObject> frames;
  // Each frame's camera pose (world_from_camera, at its colour time); none
  // for a frame the trajectory does not cover.
  std::vector<std::optional<Eigen::Isometry3d>> poses;
};

// Runs the whole job on `info`'s frames (their depth only; timestamps:
// depth times for the offset and the model, colour times for the boxes,
// shifted by info.clock_origin_us onto the trajectory's clock). Reports
// progress; returns std::nullopt when it cancels. Throws
// std::invalid_argument for options that fail Check() or a reference frame
// outside the sequence, DataError naming the sequence folder when a
// reference frame has no pose or its box holds no object depth, and
// DataError from the frames' files.
std::optional<ProjectJobResult> RunProjectJob(const SequenceInfo& info,
                                              const CameraTrajectory& trajectory,
                                              const std::vector<ReferenceBox>& references,
                                              const ProjectJobOptions& options = {},
                                              const ProgressCallback& progress = {});

}  // namespace rgbd::tracking
