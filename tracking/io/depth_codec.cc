#include "tracking/io/depth_codec.h"

#include <algorithm>
#include <stdexcept>

namespace rgbd::tracking {
namespace {

// TUM RGB-D stores 5000 units per metre, i.e. 5 units per millimetre.
constexpr int kTumUnitsPerMm = 5;

uint16_t DecodeTumDepth(uint16_t raw) {
  return static_cast<uint16_t>((raw + kTumUnitsPerMm / 2) / kTumUnitsPerMm);
}

uint16_t EncodeTumDepth(uint16_t mm) {
  return static_cast<uint16_t>(std::min(int{mm} * kTumUnitsPerMm, 65535));
}

template <typename Op>
cv::Mat MapDepth(const cv::Mat& in, Op op, const char* what) {
  if (in.type() != CV_16UC1) {
    throw std::invalid_argument(std::string(what) + ": expected a CV_16UC1 image");
  }
  cv::Mat out(in.size(), CV_16UC1);
  for (int r = 0; r < in.rows; ++r) {
    const uint16_t* src = in.ptr<uint16_t>(r);
    uint16_t* dst = out.ptr<uint16_t>(r);
    for (int c = 0; c < in.cols; ++c) dst[c] = op(src[c]);
  }
  return out;
}

}  // namespace

cv::Mat DecodeDepth(const cv::Mat& raw, DepthEncoding encoding) {
  switch (encoding) {
    case DepthEncoding::kMillimetres:
      return MapDepth(
          raw, [](uint16_t v) { return v; }, "DecodeDepth");
    case DepthEncoding::kPtbRotated:
      return MapDepth(raw, DecodePtbDepth, "DecodeDepth");
    case DepthEncoding::kTum:
      return MapDepth(raw, DecodeTumDepth, "DecodeDepth");
  }
  throw std::invalid_argument("DecodeDepth: unknown encoding");
}

cv::Mat EncodeDepth(const cv::Mat& millimetres, DepthEncoding encoding) {
  switch (encoding) {
    case DepthEncoding::kMillimetres:
      return MapDepth(
          millimetres, [](uint16_t v) { return v; }, "EncodeDepth");
    case DepthEncoding::kPtbRotated:
      return MapDepth(millimetres, EncodePtbDepth, "EncodeDepth");
    case DepthEncoding::kTum:
      return MapDepth(millimetres, EncodeTumDepth, "EncodeDepth");
  }
  throw std::invalid_argument("EncodeDepth: unknown encoding");
}

}  // namespace rgbd::tracking
