#pragma once

// Fixtures shared by the tests of tracking/synth: a small Kinect-like
// camera looking along +y, a grey wall, a person walking behind a cabinet,
// and exact image comparison; and a tiny dataset folder for the batch
// commands' tests.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "tracking/core/camera.h"
#include "tracking/io/dataset.h"
#include "tracking/synth/synth_render.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd::tracking::testing {

// The Kinect camera scaled to a smaller image (pixel centres at integers).
inline Intrinsics Camera(int width, int height) {
  Intrinsics k;
  const double s = width / 640.0;
  k.fx = k.fy = 575.8157496 * s;
  k.cx = 320.5 * s - 0.5;
  k.cy = 240.5 * s - 0.5;
  k.width = width;
  k.height = height;
  return k;
}

// A camera at the room origin looking along +y (x right, z up).
inline Eigen::Isometry3d LookAlongY() {
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  world_from_camera.linear() << 1, 0, 0,  //
      0, 0, 1,                            //
      0, -1, 0;
  return world_from_camera.inverse();
}

inline SynthMaterial Grey() {
  SynthMaterial m;
  m.color = m.color2 = Eigen::Vector3f(0.5f, 0.5f, 0.5f);
  return m;
}

inline SynthPrimitive Wall(double distance, uint16_t id = 2) {
  return SynthQuad({0, distance, 0},
                   Eigen::Vector3d::UnitX(),
                   Eigen::Vector3d::UnitZ(),
                   50,
                   50,
                   Grey(),
                   id);
}

// A person walking across the room behind a cabinet, at 160 x 120.
inline SynthSpec WalkBehind(SynthOcclusion occlusion, int frames = 60) {
  SynthSpec s;
  s.name = "walk";
  s.seed = 17;
  s.num_frames = frames;
  s.path = {Eigen::Vector3d(-1.5, 3.0, 0), Eigen::Vector3d(1.5, 3.0, 0)};
  s.target_speed = 1.5;
  s.occlusion = occlusion;
  s.occlusion_time_s = (frames / 2) / 30.0;
  s.occlusion_frames = 10;
  s.clutter = 6;
  return s.WithImageSize(160, 120);
}

// One sequence of WriteTinyDataset: its folder name and the scene's seed.
struct TinySequence {
  const char* name;
  uint64_t seed;
};

// dir/<name>/ for each sequence — the default scene (a person walking
// across the room) at width x height for `frames` frames — and
// dir/manifest.json naming them "human"; false when a sequence cannot be
// written.
inline bool WriteTinyDataset(const std::filesystem::path& dir,
                             const std::vector<TinySequence>& sequences,
                             int width,
                             int height,
                             int frames,
                             bool textured_target) {
  std::vector<ManifestEntry> manifest;
  for (const TinySequence& sequence : sequences) {
    SynthSpec spec = SynthSpec().WithImageSize(width, height);
    spec.name = sequence.name;
    spec.seed = sequence.seed;
    spec.num_frames = frames;
    spec.textured_target = textured_target;
    if (!WriteSynthSequence(spec, dir / sequence.name)) return false;
    manifest.push_back({sequence.name, {"human"}});
  }
  WriteManifest(dir / "manifest.json", manifest);
  return true;
}

inline bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         cv::norm(a, b, cv::NORM_INF) == 0.0;
}

}  // namespace rgbd::tracking::testing
