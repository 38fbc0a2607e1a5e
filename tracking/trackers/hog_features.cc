#include "tracking/trackers/hog_features.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

extern "C" {
#include <vl/hog.h>
}

#include "tracking/core/stage_profile.h"

namespace rgbd::tracking {
namespace {

constexpr int kHogOrientations = 9;

struct VlHogDeleter {
  void operator()(VlHog* hog) const { vl_hog_delete(hog); }
};

// Copies the features of `hog` into `out` (HWC, out_dims values a cell)
// from value `dim_offset` on.
void ExtractInto(VlHog* hog, int out_dims, int dim_offset, HogFeatures* out) {
  const int hw = static_cast<int>(vl_hog_get_width(hog));
  const int hh = static_cast<int>(vl_hog_get_height(hog));
  const int dims = static_cast<int>(vl_hog_get_dimension(hog));
  if (hw != out->cells_x || hh != out->cells_y || dims != kHogCellDims) {
    throw std::logic_error("vl_hog returned an unexpected feature size");
  }
  std::vector<float> features(static_cast<size_t>(hw) * hh * dims);
  vl_hog_extract(hog, features.data());
  // VLFeat stores one plane per dimension; transpose to cell-major.
  const size_t plane = static_cast<size_t>(hw) * hh;
  for (int d = 0; d < dims; ++d) {
    const float* src = features.data() + d * plane;
    float* dst = out->data.data() + dim_offset + d;
    for (size_t i = 0; i < plane; ++i) dst[i * out_dims] = src[i];
  }
}

// HOG of a gradient field (CV_32FC1 components, size a multiple of
// cell_size) into `out` (HWC, out_dims values a cell) from value
// `dim_offset` on. We compute the gradients ourselves and hand VLFeat the
// polar field instead of calling vl_hog_put_image: its per-pixel loop over
// channels and 9 orientation dot products took 38 % of a Detect (measured
// with perf); OpenCV's vectorised cartToPolar plus VLFeat's binning of the
// angle gives the same bins (nearest orientation, hard assignment) several
// times faster, and lets the depth HOG apply its noise dead zone.
void RunVlHogPolar(cv::Mat gx,
                   cv::Mat gy,
                   int cell_size,
                   int out_dims,
                   int dim_offset,
                   HogFeatures* out) {
  cv::Mat modulus;
  cv::Mat angle;
  cv::cartToPolar(gx, gy, modulus, angle, false);  // angle in [0, 2 pi)
  CV_Assert(modulus.isContinuous() && angle.isContinuous());
  std::unique_ptr<VlHog, VlHogDeleter> hog(
      vl_hog_new(VlHogVariantUoctti, kHogOrientations, VL_FALSE));
  vl_hog_put_polar_field(hog.get(),
                         modulus.ptr<float>(),
                         angle.ptr<float>(),
                         VL_TRUE,
                         static_cast<vl_size>(gx.cols),
                         static_cast<vl_size>(gx.rows),
                         static_cast<vl_size>(cell_size));
  ExtractInto(hog.get(), out_dims, dim_offset, out);
}

// Colour gradients as VLFeat computes them: central differences, at each
// pixel those of the channel with the largest gradient (Felzenszwalb's DPM
// rule for colour), intensities in [0, 1]; zero on the outermost pixels.
void ColorGradients(const cv::Mat& bgr, cv::Mat* gx, cv::Mat* gy) {
  *gx = cv::Mat::zeros(bgr.size(), CV_32FC1);
  *gy = cv::Mat::zeros(bgr.size(), CV_32FC1);
  constexpr float kScale = 1.0f / 255.0f;
  for (int y = 1; y + 1 < bgr.rows; ++y) {
    const uchar* up = bgr.ptr<uchar>(y - 1);
    const uchar* row = bgr.ptr<uchar>(y);
    const uchar* down = bgr.ptr<uchar>(y + 1);
    float* ox = gx->ptr<float>(y);
    float* oy = gy->ptr<float>(y);
    for (int x = 1; x + 1 < bgr.cols; ++x) {
      int best = -1;
      int bx = 0;
      int by = 0;
      for (int c = 0; c < 3; ++c) {
        const int dx = row[3 * (x + 1) + c] - row[3 * (x - 1) + c];
        const int dy = down[3 * x + c] - up[3 * x + c];
        const int g2 = dx * dx + dy * dy;
        if (g2 > best) {
          best = g2;
          bx = dx;
          by = dy;
        }
      }
      ox[x] = static_cast<float>(bx) * kScale;
      oy[x] = static_cast<float>(by) * kScale;
    }
  }
}

// Depth gradients (central differences of millimetres) with the noise dead
// zone: the magnitude loses depth_noise_sigmas sensor sigmas, then is
// scaled by 1 / depth_scale_mm.
void DepthGradients(const cv::Mat& mm,
                    const HogOptions& options,
                    cv::Mat* gx,
                    cv::Mat* gy) {
  *gx = cv::Mat::zeros(mm.size(), CV_32FC1);
  *gy = cv::Mat::zeros(mm.size(), CV_32FC1);
  const float scale = static_cast<float>(1.0 / options.depth_scale_mm);
  for (int y = 1; y + 1 < mm.rows; ++y) {
    const float* up = mm.ptr<float>(y - 1);
    const float* row = mm.ptr<float>(y);
    const float* down = mm.ptr<float>(y + 1);
    float* ox = gx->ptr<float>(y);
    float* oy = gy->ptr<float>(y);
    for (int x = 1; x + 1 < mm.cols; ++x) {
      const float dx = row[x + 1] - row[x - 1];
      const float dy = down[x] - up[x];
      const float m = std::sqrt(dx * dx + dy * dy);
      const float dead =
          static_cast<float>(options.depth_noise_sigmas * KinectDepthSigmaMm(row[x]));
      if (m <= dead) continue;
      const float k = (m - dead) / m * scale;
      ox[x] = dx * k;
      oy[x] = dy * k;
    }
  }
}

void CheckImages(const cv::Mat& color, const cv::Mat& depth, const HogOptions& options) {
  if (color.empty() || color.type() != CV_8UC3) {
    throw std::invalid_argument(
        "ComputeHog: the colour image must be a non-empty CV_8UC3");
  }
  if (options.use_depth) {
    if (depth.type() != CV_16UC1 || depth.size() != color.size()) {
      throw std::invalid_argument(
          "ComputeHog: RGBD features need a CV_16UC1 depth image of the colour image's "
          "size");
    }
  }
}

}  // namespace

bool HogOptions::Check() const {
  return cell_size >= 2 && cell_size <= 64 && depth_scale_mm > 0.0 &&
         std::isfinite(depth_scale_mm) && depth_noise_sigmas >= 0.0 &&
         std::isfinite(depth_noise_sigmas) && depth_median_size >= 0 &&
         (depth_median_size <= 1 || depth_median_size % 2 == 1) &&
         depth_median_size <= 5 && padding_cells >= 2 && padding_cells <= 8;
}

HogFeatures HogFeatures::Crop(int cx, int cy, int w, int h) const {
  if (cx < 0 || cy < 0 || w <= 0 || h <= 0 || cx + w > cells_x || cy + h > cells_y) {
    throw std::invalid_argument("HogFeatures::Crop: the cells lie outside the map");
  }
  HogFeatures out;
  out.cells_x = w;
  out.cells_y = h;
  out.dims = dims;
  out.pixels_per_cell = pixels_per_cell;
  out.origin = origin + cv::Point2d(cx * pixels_per_cell, cy * pixels_per_cell);
  out.data.resize(static_cast<size_t>(w) * h * dims);
  for (int y = 0; y < h; ++y) {
    const float* src = Cell(cy + y, cx);
    std::copy(src,
              src + static_cast<size_t>(w) * dims,
              out.data.begin() + static_cast<std::ptrdiff_t>(y) * w * dims);
  }
  return out;
}

double KinectDepthSigmaMm(double depth_mm) {
  return 2.3 + 0.00055 * depth_mm + 2.35e-6 * depth_mm * depth_mm;
}

cv::Mat FillDepthForHog(const cv::Mat& depth, const HogOptions& options) {
  if (depth.type() != CV_16UC1) {
    throw std::invalid_argument("FillDepthForHog: depth must be CV_16UC1");
  }
  cv::Mat filled = depth.clone();
  const cv::Mat holes = depth == 0;
  const int num_holes = cv::countNonZero(holes);
  if (num_holes == static_cast<int>(depth.total())) {
    return cv::Mat::zeros(depth.size(), CV_32FC1);
  }
  if (num_holes > 0) {
    // distanceTransform labels every hole with its nearest valid pixel
    // (DIST_LABEL_PIXEL gives each zero pixel of the mask, i.e. each valid
    // depth, its own label); a lookup table turns labels into depths.
    cv::Mat distance;
    cv::Mat labels;
    cv::distanceTransform(
        holes, distance, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
    std::vector<uint16_t> depth_of_label(depth.total() + 1, 0);
    for (int y = 0; y < depth.rows; ++y) {
      const uint16_t* d = depth.ptr<uint16_t>(y);
      const int* l = labels.ptr<int>(y);
      for (int x = 0; x < depth.cols; ++x) {
        if (d[x] != 0) depth_of_label[static_cast<size_t>(l[x])] = d[x];
      }
    }
    for (int y = 0; y < depth.rows; ++y) {
      uint16_t* f = filled.ptr<uint16_t>(y);
      const int* l = labels.ptr<int>(y);
      for (int x = 0; x < depth.cols; ++x) {
        if (f[x] == 0) f[x] = depth_of_label[static_cast<size_t>(l[x])];
      }
    }
  }
  if (options.depth_median_size > 1) {
    cv::medianBlur(filled, filled, options.depth_median_size);
  }
  cv::Mat mm;
  filled.convertTo(mm, CV_32FC1);
  return mm;
}

HogFeatures ComputeHogScaled(const cv::Mat& color,
                             const cv::Mat& depth,
                             const cv::Rect2d& region,
                             double downscale,
                             const HogOptions& options) {
  if (!options.Check()) throw std::invalid_argument("ComputeHog: invalid HogOptions");
  CheckImages(color, depth, options);
  if (!(downscale > 0.0) || !std::isfinite(downscale) || !(region.width > 0.0) ||
      !(region.height > 0.0) || !std::isfinite(region.x) || !std::isfinite(region.y)) {
    throw std::invalid_argument("ComputeHog: empty region or bad downscale");
  }
  const int cs = options.cell_size;
  const double ppc = cs * downscale;
  HogFeatures out;
  out.cells_x = static_cast<int>(std::floor(region.width / ppc + 1e-9));
  out.cells_y = static_cast<int>(std::floor(region.height / ppc + 1e-9));
  out.dims = options.Dims();
  out.origin = cv::Point2d(region.x, region.y);
  out.pixels_per_cell = ppc;
  if (out.cells_x < 1 || out.cells_y < 1) {
    out.cells_x = out.cells_y = 0;
    return out;  // smaller than a cell: no features
  }

  // One warp crops the padded region, resizes it and replicates the image
  // border; the destination pixel x samples the source at the centre of the
  // source span it covers.
  const int pad = options.padding_cells;
  const cv::Size patch_size((out.cells_x + 2 * pad) * cs, (out.cells_y + 2 * pad) * cs);
  const double x0 = region.x - pad * ppc;
  const double y0 = region.y - pad * ppc;
  const cv::Matx23d to_source(downscale,
                              0.0,
                              x0 + 0.5 * downscale - 0.5,
                              0.0,
                              downscale,
                              y0 + 0.5 * downscale - 0.5);
  const int flags_linear = cv::INTER_LINEAR | cv::WARP_INVERSE_MAP;
  const int flags_nearest = cv::INTER_NEAREST | cv::WARP_INVERSE_MAP;

  const int padded_x = out.cells_x + 2 * pad;
  const int padded_y = out.cells_y + 2 * pad;
  HogFeatures padded;
  padded.cells_x = padded_x;
  padded.cells_y = padded_y;
  padded.dims = out.dims;
  padded.data.assign(static_cast<size_t>(padded_x) * padded_y * out.dims, 0.0f);
  padded.pixels_per_cell = ppc;
  padded.origin = cv::Point2d(x0, y0);

  cv::Mat gx;
  cv::Mat gy;
  {
    const ScopedStage stage(Stage::kHogColor);
    cv::Mat color_patch;
    cv::warpAffine(
        color, color_patch, to_source, patch_size, flags_linear, cv::BORDER_REPLICATE);
    ColorGradients(color_patch, &gx, &gy);
    RunVlHogPolar(gx, gy, cs, out.dims, 0, &padded);
  }

  if (options.use_depth) {
    const ScopedStage stage(Stage::kHogDepth);
    // Nearest neighbour: interpolating across a hole would invent depths.
    cv::Mat depth_patch;
    cv::warpAffine(
        depth, depth_patch, to_source, patch_size, flags_nearest, cv::BORDER_REPLICATE);
    const cv::Mat mm = FillDepthForHog(depth_patch, options);
    DepthGradients(mm, options, &gx, &gy);
    RunVlHogPolar(gx, gy, cs, out.dims, kHogCellDims, &padded);
  }
  return padded.Crop(pad, pad, out.cells_x, out.cells_y);
}

HogFeatures ComputeHog(const cv::Mat& color,
                       const cv::Mat& depth,
                       const cv::Rect& region,
                       const HogOptions& options) {
  if (region.width <= 0 || region.height <= 0) {
    throw std::invalid_argument("ComputeHog: empty region");
  }
  return ComputeHogScaled(color, depth, cv::Rect2d(region), 1.0, options);
}

std::vector<HogFeatures> ComputeHogPyramid(const cv::Mat& color,
                                           const cv::Mat& depth,
                                           const cv::Rect2d& region,
                                           const std::vector<double>& downscales,
                                           const HogOptions& options) {
  std::vector<HogFeatures> levels;
  levels.reserve(downscales.size());
  for (double s : downscales)
    levels.push_back(ComputeHogScaled(color, depth, region, s, options));
  return levels;
}

}  // namespace rgbd::tracking
