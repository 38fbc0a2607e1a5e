#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

namespace rgbd::tracking {

// Camera trajectories that come with RGBD recordings: the camera-to-world
// pose (world_from_camera: a point in the camera frame, x right, y down, z
// forward, in metres, maps to world coordinates) either at timestamps of
// their own (TUM RGB-D groundtruth.txt, SLAM trajectories in TUM format) or
// one per frame (ScanNet's pose/<n>.txt).

struct TimedPose {
  int64_t timestamp_us = 0;  // on the recording's clock
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // unit
};

struct CameraTrajectory {
  // Timed samples, strictly increasing in time (TUM), or empty.
  std::vector<TimedPose> timed;
  // Or one pose per frame (ScanNet): entry i is frame i's, none where the
  // file holds an invalid pose (ScanNet writes "-inf" rows when its tracking
  // failed).
  std::vector<std::optional<Eigen::Isometry3d>> per_frame;

  bool IsTimed() const { return !timed.empty(); }
  // Timed samples: one per line; per frame: the frames with a pose.
  int Count() const;
};

struct PoseInterpolationOptions {
  // Pose time = frame time + time_offset_s (TUM fr1: the images are stamped
  // 20 ms after the motion capture, an offset of -0.020).
  double time_offset_s = 0.0;
  // No pose between two samples further apart than this (a gap in the
  // motion capture), nor beyond the first and last sample by more than
  // half of it (no extrapolation beyond one sample interval).
  double max_gap_s = 0.1;

  bool Check() const;
};

// Reads a TUM trajectory: "timestamp tx ty tz qx qy qz qw" lines (seconds,
// metres, the unit quaternion of the rotation), '#' comments and blank lines
// left out, at most kMaxTextLines lines. Throws DataError(file, line) for a
// line that is not eight numbers, a quaternion whose norm is not 1 (within
// 1 %), a translation beyond 1e6 m, timestamps that do not increase, or a
// file without poses.
CameraTrajectory ReadTumTrajectory(const std::filesystem::path& file);

// Reads one 4x4 camera-to-world matrix (four rows of four numbers, ScanNet's
// pose/<n>.txt). None when the file holds ScanNet's invalid pose (a
// non-finite entry: "-inf" or "nan"). Throws DataError(file, line) for
// anything else that is not a rigid transform: a file over 4 KB, rows that
// are not four numbers, a last row other than 0 0 0 1, a rotation part that
// is not orthonormal with determinant 1 (within 1e-3).
std::optional<Eigen::Isometry3d> ReadPoseMatrix(const std::filesystem::path& file);

// Reads the per-frame poses of `dir`: frame i's is dir/<i>.txt (ScanNet's
// export, i from 0) or dir/frame-<i, 6 digits>.pose.txt (its .sens reader's).
// A frame without a file gets no pose. Each file is looked up only inside
// `dir` (a symlink out of it is refused). Throws DataError as ReadPoseMatrix
// does, for more than kMaxSequenceFrames frames, and when none of the
// `num_frames` frames has a file.
CameraTrajectory ReadPerFramePoses(const std::filesystem::path& dir, int num_frames);

// ReadPerFramePoses for a folder, ReadTumTrajectory for a file.
CameraTrajectory ReadTrajectory(const std::filesystem::path& path, int num_frames);

// The interpolated pose at `time_us` (the frame's timestamp on the
// trajectory's clock; time_offset_s is added): linear in the translation,
// slerp in the rotation, between the two samples around it. None outside
// the trajectory or across a gap (PoseInterpolationOptions::max_gap_s).
// Throws std::invalid_argument for options that fail Check().
std::optional<Eigen::Isometry3d> InterpolatePose(const std::vector<TimedPose>& poses,
                                                 int64_t time_us,
                                                 const PoseInterpolationOptions& options = {});

// Frame `index`'s pose: InterpolatePose at `time_us` for a timed trajectory,
// the per-frame pose otherwise (the offset does not apply).
std::optional<Eigen::Isometry3d> PoseOfFrame(const CameraTrajectory& trajectory,
                                             int index,
                                             int64_t time_us,
                                             const PoseInterpolationOptions& options = {});

}  // namespace rgbd::tracking
