#pragma once

// Fixtures shared by the tests of the projection from camera poses (issue
// 18): a synthetic static target seen by a moving camera, and its exact
// poses written as a TUM trajectory or as ScanNet's per-frame matrices.

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include <Eigen/Geometry>

#include "tests/test_support.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd::tracking::testing {

// A static box on the floor of a furnished room, the camera panning and
// moving sideways past it, `frames` frames at 320 x 240.
inline SynthSpec StaticTargetSpec(int frames = 40) {
  SynthSpec s;
  s.name = "static_box";
  s.seed = 23;
  s.num_frames = frames;
  s.target = SynthTargetKind::kRigid;
  s.rigid_shape = SynthRigidShape::kBox;
  s.target_scale = 1.4;  // ~0.5 m
  s.path = {Eigen::Vector3d(0.0, 2.2, 0.25)};
  s.clutter = 5;
  // Looking down at it, sliding 0.7 m to the left while turning right to
  // keep it in view: its front and left side are seen.
  s.camera_motion.pitch_deg = 25.0;
  s.camera_motion.pan_amplitude_deg = 15.0;
  s.camera_motion.pan_period_s = 2.0;
  s.camera_motion.dolly_amplitude = Eigen::Vector3d(-0.7, 0.2, 0.1);
  s.camera_motion.dolly_period_s = 2.5;
  s.camera_motion.shake_deg = 1.0;
  return s.WithImageSize(320, 240);
}

// A second static scene for the effort measure: a can on the floor, the
// camera further back, sliding sideways and forward while panning; with
// `occluded`, a person walks just in front of the can (covering it bit by
// bit) at 2.5 s.
inline SynthSpec StaticCanSpec(int frames = 150, bool occluded = false) {
  SynthSpec s = StaticTargetSpec(frames);
  s.name = occluded ? "static_can_occluded" : "static_can";
  s.seed = 31;
  s.rigid_shape = SynthRigidShape::kCan;
  s.target_scale = 1.6;
  s.path = {Eigen::Vector3d(0.3, 2.8, 0.25)};
  if (occluded) {
    s.occlusion = SynthOcclusion::kGradual;
    s.occlusion_time_s = 2.5;
    s.occlusion_frames = 30;
  }
  s.camera_motion.pitch_deg = 20.0;
  s.camera_motion.pan_amplitude_deg = 10.0;
  s.camera_motion.pan_period_s = 3.0;
  s.camera_motion.dolly_amplitude = Eigen::Vector3d(0.5, 0.4, 0.0);
  s.camera_motion.dolly_period_s = 4.0;
  s.camera_motion.shake_deg = 0.8;
  return s;
}

// The scene's camera poses as a TUM trajectory (world_from_camera), stamped
// `pose_lag_s` later than the frames (pose time = frame time + pose_lag_s)
// on a clock that starts at `clock_origin_s` (the frames are stamped at the
// spec's fps from 0).
inline void WriteTumTrajectory(const SynthScene& scene,
                               double pose_lag_s,
                               const std::filesystem::path& file,
                               double clock_origin_s = 1000.0) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  for (int i = 0; i < scene.NumFrames(); ++i) {
    const Eigen::Isometry3d world_from_camera = scene.CameraFromWorld(i).inverse();
    const Eigen::Quaterniond q(world_from_camera.linear());
    const Eigen::Vector3d t = world_from_camera.translation();
    char line[256];
    std::snprintf(line,
                  sizeof line,
                  "%.6f %.9f %.9f %.9f %.12f %.12f %.12f %.12f\n",
                  clock_origin_s + i / scene.Spec().fps + pose_lag_s,
                  t.x(),
                  t.y(),
                  t.z(),
                  q.x(),
                  q.y(),
                  q.z(),
                  q.w());
    text += line;
  }
  rgbd::test::WriteFile(file, text);
}

// The scene's poses as ScanNet's dir/<n>.txt matrices; `edit` (when given)
// changes frame n's world_from_camera first (a corrupted pose).
inline void WritePerFramePoses(
    const SynthScene& scene,
    const std::filesystem::path& dir,
    const std::function<void(int, Eigen::Isometry3d&)>& edit = {}) {
  std::filesystem::create_directories(dir);
  for (int i = 0; i < scene.NumFrames(); ++i) {
    Eigen::Isometry3d world_from_camera = scene.CameraFromWorld(i).inverse();
    if (edit) edit(i, world_from_camera);
    const Eigen::Matrix4d m = world_from_camera.matrix();
    std::string text;
    for (int r = 0; r < 4; ++r) {
      char row[160];
      std::snprintf(row,
                    sizeof row,
                    "%.12f %.12f %.12f %.12f\n",
                    m(r, 0),
                    m(r, 1),
                    m(r, 2),
                    m(r, 3));
      text += row;
    }
    rgbd::test::WriteFile(dir / (std::to_string(i) + ".txt"), text);
  }
}

}  // namespace rgbd::tracking::testing
