#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/core/camera.h"
#include "tracking/core/rgbd_frame.h"
#include "tracking/trackers/depth_model.h"

namespace rgbd::tracking {

// A frame as coloured 3D points, for the annotator's 3D view: what the
// depth model sees, in space. Qt- and VTK-free; the view turns it into VTK
// data.

// What a point is to the baseline's depth model (depth_model.h).
enum class PointLabel : uint8_t {
  kScene = 0,     // outside the box, or inside it but neither of the below
  kTarget = 1,    // inside the box, within target_sigmas of the target's Gaussian
  kOccluder = 2,  // inside the box, nearer than mu - sigma of the target: O_i's pixels
};

struct PointCloudOptions {
  // Every stride-th pixel of every stride-th row is back-projected.
  int stride = 2;
  // Depths beyond this are left out (the Kinect's far readings are noise).
  double max_depth_mm = 10000.0;
  // A box pixel is the target's when its depth is within this many target
  // sigmas of the mean (DepthModelOptions::agree_sigmas, the tracker's
  // "agrees with the target" test).
  double target_sigmas = 2.5;

  bool Check() const;
};

struct PointCloud {
  // Camera frame in metres: x right, y down, z along the optical axis.
  std::vector<Eigen::Vector3f> xyz;
  // The colour image's pixel, as R, G, B.
  std::vector<std::array<uint8_t, 3>> rgb;
  std::vector<PointLabel> labels;
  // Points of each label, indexed by PointLabel.
  std::array<int, 3> counts = {0, 0, 0};
  // Sampled pixels inside the box, with or without depth: at stride 1,
  // counts[kOccluder] / box_samples is the box's O_i.
  int box_samples = 0;

  int Size() const { return static_cast<int>(xyz.size()); }
  int Count(PointLabel label) const { return counts[static_cast<size_t>(label)]; }
};

// The frame's valid depths (0 = missing is skipped) back-projected with
// `camera`: pixel (u, v) at depth z becomes ((u - cx) z / fx, (v - cy) z / fy, z).
// The labels need a box and a valid target Gaussian (FitTargetDepth on the
// same box); without them every point is kScene. Occluder points are
// exactly the pixels that OcclusionLikelihood counts, and they take
// precedence over the target's band (which reaches below mu - sigma): what
// is orange is what the tracker reads as occlusion. A box pixel is one of
// [floor(x), ceil(x + w)) x [floor(y), ceil(y + h)), as in depth_model.cc.
// The colour image may be empty (points are grey); otherwise it must have
// the depth's size. Throws std::invalid_argument on a depth that is not
// CV_16UC1 or invalid options.
PointCloud BuildPointCloud(const RgbdFrame& frame,
                           const Intrinsics& camera,
                           const std::optional<Box>& box,
                           const std::optional<DepthGaussian>& target,
                           const PointCloudOptions& options = {});

// The box's viewing frustum between the planes z = near_m and z = far_m:
// corners (x, y), (x + w, y), (x + w, y + h), (x, y + h) on the near plane,
// then the same on the far plane, in metres in the camera frame.
std::array<Eigen::Vector3d, 8> BoxFrustum(const Box& box,
                                          const Intrinsics& camera,
                                          double near_m,
                                          double far_m);

}  // namespace rgbd::tracking
