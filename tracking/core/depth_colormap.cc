#include "tracking/core/depth_colormap.h"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>

namespace rgbd::tracking {
namespace {

// 256 entries of the Turbo map, built once from OpenCV's own table.
const cv::Mat& TurboLut() {
  static const cv::Mat lut = [] {
    cv::Mat ramp(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) ramp.at<uchar>(0, i) = static_cast<uchar>(i);
    cv::Mat colored;
    cv::applyColorMap(ramp, colored, cv::COLORMAP_TURBO);
    return colored;
  }();
  return lut;
}

int ToLevel(int depth_mm, const DepthRange& range) {
  const int span = std::max(1, range.max_mm - range.min_mm);
  return std::clamp((depth_mm - range.min_mm) * 255 / span, 0, 255);
}

}  // namespace

DepthRange AutoDepthRange(const cv::Mat& depth_mm) {
  CV_Assert(depth_mm.type() == CV_16UC1);
  std::array<long, 65536> histogram{};
  long valid = 0;
  for (int r = 0; r < depth_mm.rows; ++r) {
    const auto* row = depth_mm.ptr<uint16_t>(r);
    for (int c = 0; c < depth_mm.cols; ++c) {
      if (row[c] != 0) {
        ++histogram[row[c]];
        ++valid;
      }
    }
  }
  if (valid == 0) return DepthRange{};
  const long low_rank = valid * 2 / 100;
  const long high_rank = valid * 98 / 100;
  DepthRange range{0, 0};
  long seen = 0;
  bool have_low = false;
  for (int d = 1; d < 65536; ++d) {
    seen += histogram[d];
    if (!have_low && seen > low_rank) {
      range.min_mm = d;
      have_low = true;
    }
    if (seen > high_rank) {
      range.max_mm = d;
      break;
    }
  }
  if (range.max_mm <= range.min_mm) range.max_mm = range.min_mm + 1;
  return range;
}

cv::Mat ColorizeDepth(const cv::Mat& depth_mm, const DepthRange& range) {
  CV_Assert(depth_mm.type() == CV_16UC1);
  const cv::Mat& lut = TurboLut();
  cv::Mat out(depth_mm.size(), CV_8UC3);
  for (int r = 0; r < depth_mm.rows; ++r) {
    const auto* in = depth_mm.ptr<uint16_t>(r);
    auto* dst = out.ptr<cv::Vec3b>(r);
    for (int c = 0; c < depth_mm.cols; ++c) {
      dst[c] = in[c] == 0 ? cv::Vec3b(0, 0, 0) : lut.at<cv::Vec3b>(0, ToLevel(in[c], range));
    }
  }
  return out;
}

cv::Vec3b DepthColor(int depth_mm, const DepthRange& range) {
  return TurboLut().at<cv::Vec3b>(0, ToLevel(depth_mm, range));
}

}  // namespace rgbd::tracking
