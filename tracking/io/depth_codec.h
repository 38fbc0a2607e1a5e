#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "tracking/io/sequence_info.h"

namespace rgbd::tracking {

// PTB stores millimetres rotated left by 3 bits in its depth PNGs.
inline uint16_t DecodePtbDepth(uint16_t raw) {
  return static_cast<uint16_t>((raw >> 3) | (raw << 13));
}
inline uint16_t EncodePtbDepth(uint16_t mm) {
  return static_cast<uint16_t>((mm << 3) | (mm >> 13));
}

// Converts a raw 16-bit depth image of the given encoding to millimetres
// (CV_16UC1, 0 = missing) in a new image. TUM values are rounded to the
// nearest mm. Throws std::invalid_argument unless `raw` is CV_16UC1 (readers
// check the type first and report the file).
cv::Mat DecodeDepth(const cv::Mat& raw, DepthEncoding encoding);

// The inverse, for writers: millimetres to the raw values of `encoding`.
// kPtbRotated is a bijection of all 65,536 values; kTum saturates above
// 13,107 mm (65,535 units), where 16 bits run out.
cv::Mat EncodeDepth(const cv::Mat& millimetres, DepthEncoding encoding);

}  // namespace rgbd::tracking
