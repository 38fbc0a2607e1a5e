#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "tracking/core/box.h"
#include "tracking/core/rgbd_frame.h"
#include "tracking/trackers/depth_model.h"
#include "tracking/trackers/point_cloud.h"

namespace rgbd::annotation {

// What the annotator's depth docks (ui/depth_histogram_panel.h, the 3D view
// ui/point_cloud_view.h) show of one box, computed with the tracker's own
// depth model (tracking/trackers/depth_model.h); the widgets only draw it.

// What the depth panel shows for one box.
struct DepthPanelData {
  bool has_box = false;
  tracking::DepthHistogram histogram;  // empty counts: no depth in the box
  tracking::DepthGaussian target;      // FitTargetDepth
  tracking::DepthGaussian occluder;    // FitOccluderDepth; invalid when none
  double occlusion = 0.0;              // O_i of the target

  bool HasDepth() const { return histogram.valid > 0 && target.IsValid(); }
  // A Gaussian's density scaled to the histogram: the expected count of a
  // bin centred at `depth_mm` for the pixels the Gaussian holds.
  double ExpectedCount(const tracking::DepthGaussian& g, double depth_mm) const;
  // The chart's depth range (lo, hi) in mm: the histogram and the
  // Gaussians' bulk (mu ± 3 sigma), a bin's margin, not below 0. Needs
  // HasDepth().
  std::pair<double, double> RangeMm() const;
  // The Gaussian's expected counts over its bulk (mu ± 4 sigma) within
  // [lo_mm, hi_mm], as (depth in mm, count) at kDepthPanelCurveSteps + 1
  // evenly spaced depths; empty when it is invalid.
  std::vector<std::pair<double, double>> Curve(const tracking::DepthGaussian& g, double lo_mm,
                                               double hi_mm) const;
};

constexpr double kDepthPanelBinMm = 50.0;
// At most this many pixels of the box are read: keeps dragging smooth.
constexpr int kDepthPanelMaxSamples = 20000;
constexpr int kDepthPanelCurveSteps = 160;

DepthPanelData ComputeDepthPanelData(const cv::Mat& depth,
                                     const std::optional<tracking::Box>& box,
                                     int max_samples = kDepthPanelMaxSamples);

// What the 3D view shows of a frame: its points labelled with the depth
// panel's fits of the box (the same samples, so that both docks agree).
struct DepthCloud {
  tracking::PointCloud cloud;
  tracking::DepthGaussian target;    // invalid: no box, or no depth in it
  tracking::DepthGaussian occluder;  // invalid when none
};

// Empty when the frame's camera fails Check() or its depth is not CV_16UC1;
// a colour image of another type or size is left out (grey points).
DepthCloud ComputeDepthCloud(const tracking::RgbdFrame& frame,
                             const std::optional<tracking::Box>& box,
                             const tracking::PointCloudOptions& options = {});

// The 3D view's colour of each point of `cloud`: its own colour, the target's
// tinted bluish green and the occluder's vermillion (Okabe-Ito: colour-blind
// safe), mixed with the own colour so that texture still shows. highlight
// false: the own colours.
std::vector<std::array<uint8_t, 3>> PointColors(const tracking::PointCloud& cloud,
                                                bool highlight);

// Where the 3D view looks from the sensor and orbits about: the centroid of
// the target's points, else straight ahead at the cloud's median depth, else
// 2 m straight ahead.
Eigen::Vector3d ViewFocus(const tracking::PointCloud& cloud);

}  // namespace rgbd::annotation
