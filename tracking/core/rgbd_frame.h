#pragma once

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>

#include "tracking/core/camera.h"

namespace rgbd::tracking {

// One registered colour + depth frame of a sequence.
struct RgbdFrame {
  int index = 0;                    // 0-based position in the sequence
  cv::Mat color;                    // CV_8UC3, BGR
  cv::Mat depth;                    // CV_16UC1, millimetres, 0 = missing
  Intrinsics camera;                // of the colour image, which depth is registered to
  int64_t color_timestamp_us = 0;   // microseconds, from the sequence's clock
  int64_t depth_timestamp_us = 0;

  // Memory held by the images, for cache budgets.
  std::size_t Bytes() const {
    return color.total() * color.elemSize() + depth.total() * depth.elemSize();
  }
};

}  // namespace rgbd::tracking
