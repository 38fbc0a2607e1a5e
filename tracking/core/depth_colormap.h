#pragma once

#include <opencv2/core.hpp>

namespace rgbd::tracking {

// A depth range in millimetres for display.
struct DepthRange {
  int min_mm = 500;
  int max_mm = 6000;
};

// The 2nd and 98th percentiles of the valid depths, so that a few outliers
// do not wash out the display; the Kinect range when no pixel is valid.
DepthRange AutoDepthRange(const cv::Mat& depth_mm);

// Colour-maps a CV_16UC1 depth image (mm, 0 = missing) to BGR with the
// Turbo map: near is blue, far is red; missing pixels are black.
cv::Mat ColorizeDepth(const cv::Mat& depth_mm, const DepthRange& range);

// The colour of one depth value on the same map (for legends).
cv::Vec3b DepthColor(int depth_mm, const DepthRange& range);

}  // namespace rgbd::tracking
