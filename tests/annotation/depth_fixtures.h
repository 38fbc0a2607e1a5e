#pragma once

#include <memory>

#include <opencv2/core.hpp>

#include "tracking/core/box.h"
#include "tracking/core/rgbd_frame.h"

namespace rgbd::test {

// The box of OccludedBoxFrame()'s target.
inline const tracking::Box kOccludedBox{200, 100, 200, 200};

// 640x480: a background at 3500 mm, the target (kOccludedBox) at 2000 mm
// and an occluder at 1200 mm over the box's left 30%, all with 10 mm of
// noise, and a few missing pixels. (Not 40%: FitTargetDepth takes the
// nearest mode holding at least half the biggest one's mass, and 40 / 60
// would make the occluder the target.) The camera is the default (Kinect).
inline std::shared_ptr<tracking::RgbdFrame> OccludedBoxFrame() {
  auto frame = std::make_shared<tracking::RgbdFrame>();
  frame->color = cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(3500));
  depth(cv::Rect(200, 100, 200, 200)).setTo(2000);
  depth(cv::Rect(200, 100, 60, 200)).setTo(1200);
  cv::Mat noise(480, 640, CV_32F);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 10.0);
  depth += noise;
  depth.convertTo(frame->depth, CV_16UC1);
  frame->depth(cv::Rect(300, 150, 10, 10)).setTo(0);
  frame->camera.width = 640;
  frame->camera.height = 480;
  return frame;
}

}  // namespace rgbd::test
