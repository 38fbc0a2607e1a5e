#pragma once

#include <filesystem>
#include <string>

#include "tracking/io/ptb_format.h"

namespace rgbd::test {

// A small PTB sequence on disk: 32x24 frames whose colour's green channel is
// 40 * index and whose depth is 1000 + 100 * index mm; ground truth boxes
// move right one pixel a frame, and frame 2 has none (fully occluded).
inline std::filesystem::path WriteTinyPtbSequence(const std::filesystem::path& parent,
                                                  const std::string& name, int frames) {
  const auto dir = parent / name;
  tracking::Intrinsics camera;
  camera.width = 32;
  camera.height = 24;
  camera.cx = 16;
  camera.cy = 12;
  tracking::PtbSequenceWriter writer(dir, camera);
  std::vector<tracking::MaybeBox> truth;
  for (int i = 0; i < frames; ++i) {
    tracking::RgbdFrame frame;
    frame.index = i;
    frame.camera = camera;
    frame.color = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 40 * i % 256, 200));
    frame.depth = cv::Mat(24, 32, CV_16UC1, cv::Scalar(1000 + 100 * i));
    frame.color_timestamp_us = i * 33333;
    frame.depth_timestamp_us = i * 33333;
    writer.Append(frame);
    if (i == 2) {
      truth.push_back(std::nullopt);
    } else {
      truth.push_back(tracking::Box{4.0 + i, 5, 10, 8});
    }
  }
  writer.SetGroundTruth(truth);
  writer.SetInitBox(tracking::Box{4, 5, 10, 8});
  writer.Finish();
  return dir;
}

}  // namespace rgbd::test
