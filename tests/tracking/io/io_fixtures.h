#pragma once

// Fixtures shared by the sequence I/O tests: images with a different value at
// every pixel (so that a wrong row, channel or bit shows) and a helper that
// returns the message of the DataError a call must throw.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "tracking/core/data_error.h"
#include "tracking/core/rgbd_frame.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::tracking::testing {

inline cv::Mat TestColor(int width, int height, int seed) {
  cv::Mat color(height, width, CV_8UC3);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      color.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<uchar>(r + 3 * seed),
                                            static_cast<uchar>(c + 7 * seed),
                                            static_cast<uchar>((r ^ c) + seed));
    }
  }
  return color;
}

// Depth in mm over the whole 16-bit range (also above the 13 bits a Kinect
// uses, where a wrong rotation shows), with holes.
inline cv::Mat TestDepth(int width, int height, int seed) {
  cv::Mat depth(height, width, CV_16UC1);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const uint32_t v =
          (static_cast<uint32_t>(r * width + c) * 2654435761u + seed * 977u) >> 16;
      depth.at<uint16_t>(r, c) = (r + c + seed) % 11 == 0 ? 0 : static_cast<uint16_t>(v);
    }
  }
  return depth;
}

inline RgbdFrame TestFrame(const Intrinsics& camera, int index, int64_t timestamp_us) {
  RgbdFrame frame;
  frame.index = index;
  frame.camera = camera;
  frame.color = TestColor(camera.width, camera.height, index);
  frame.depth = TestDepth(camera.width, camera.height, index);
  frame.color_timestamp_us = timestamp_us;
  frame.depth_timestamp_us = timestamp_us + 32;
  return frame;
}

// A small camera with PTB's field of view: PTB's K scaled to 64x48.
inline Intrinsics SmallPtbCamera() {
  Intrinsics camera;
  camera.fx = camera.fy = 57.58157496;
  camera.cx = 32;
  camera.cy = 24;
  camera.width = 64;
  camera.height = 48;
  return camera;
}

// Writes `length` test frames as a PTB sequence in `dir`; frame 2 (when
// there is one) reuses the depth image of frame 1, as PTB does.
inline std::vector<RgbdFrame> WriteTestPtbSequence(
    const std::filesystem::path& dir,
    int length,
    const Intrinsics& camera = SmallPtbCamera()) {
  PtbSequenceWriter writer(dir, camera);
  std::vector<RgbdFrame> frames;
  for (int i = 0; i < length; ++i) {
    RgbdFrame frame = TestFrame(camera, i, int64_t{33367} * i);
    if (i == 2) {
      frame.depth = frames.back().depth;
      frame.depth_timestamp_us = frames.back().depth_timestamp_us;
      writer.AppendReusingDepth(frame.color, frame.color_timestamp_us);
    } else {
      writer.Append(frame);
    }
    frames.push_back(frame);
  }
  writer.Finish();
  return frames;
}

// The message of the DataError that `fn` must throw.
template <typename Fn>
std::string DataErrorOf(Fn fn) {
  try {
    fn();
  } catch (const DataError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no DataError was thrown";
  return "";
}

}  // namespace rgbd::tracking::testing
