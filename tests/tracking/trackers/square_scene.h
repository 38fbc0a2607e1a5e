#pragma once

// A hand-made scene with an exact ground truth for the colour trackers'
// tests: a textured square pasted over a textured background, at a constant
// depth.
#include <cstdint>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tracking/core/box.h"
#include "tracking/core/rgbd_frame.h"

namespace rgbd::test {

// Smooth random colour texture (blurred noise): trackers need gradients, and
// blurring keeps them at a few pixels' scale, like a real surface.
inline cv::Mat SmoothTexture(int width, int height, uint64_t seed, int low, int high) {
  cv::Mat noise(height, width, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar::all(low), cv::Scalar::all(high));
  cv::GaussianBlur(noise, noise, cv::Size(5, 5), 1.5);
  return noise;
}

// A background with a square pasted at `box` (integer corner, kSide wide).
struct SquareScene {
  static constexpr int kWidth = 320;
  static constexpr int kHeight = 240;
  static constexpr int kSide = 48;  // the square's side

  cv::Mat background = SmoothTexture(kWidth, kHeight, 7, 60, 120);
  cv::Mat target = SmoothTexture(kSide, kSide, 11, 0, 255);

  tracking::RgbdFrame Render(const tracking::Box& box, int index) const {
    tracking::RgbdFrame frame;
    frame.index = index;
    frame.color = background.clone();
    const cv::Rect rect(static_cast<int>(box.x), static_cast<int>(box.y), kSide, kSide);
    const cv::Rect inside = rect & cv::Rect(0, 0, kWidth, kHeight);
    if (!inside.empty()) {  // else the square has left the image
      target(cv::Rect(inside.x - rect.x, inside.y - rect.y, inside.width, inside.height))
          .copyTo(frame.color(inside));
    }
    frame.depth = cv::Mat(kHeight, kWidth, CV_16UC1, cv::Scalar(2000));
    return frame;
  }
};

}  // namespace rgbd::test
