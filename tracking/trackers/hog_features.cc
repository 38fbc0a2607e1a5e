#include "tracking/trackers/hog_features.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "tracking/core/stage_profile.h"

namespace rgbd::tracking {
namespace {

constexpr int kHogOrientations = 9;

// VLFeat's floor of a float (vl_floor_f).
inline long FloorToLong(float x) {
  const long xi = static_cast<long>(x);
  return (x >= 0 || static_cast<float>(xi) == x) ? xi : xi - 1;
}

// The bilinear spatial weights of one pixel coordinate: the cell centre at
// its left (or above) and the weights of that cell and the next, as VLFeat
// computes them per pixel (hx = (x + 0.5) / cell_size - 0.5 in double,
// rounded to float).
struct AxisWeight {
  long bin;
  float w1;
  float w2;
};

std::vector<AxisWeight> AxisWeights(int pixels, int cell_size) {
  std::vector<AxisWeight> out(static_cast<size_t>(pixels));
  for (int x = 0; x < pixels; ++x) {
    const float h = static_cast<float>((x + 0.5) / static_cast<double>(cell_size) - 0.5);
    const long bin = FloorToLong(h);
    const float w2 = h - static_cast<float>(bin);
    const float w1 = static_cast<float>(1.0 - w2);
    out[static_cast<size_t>(x)] = {bin, w1, w2};
  }
  return out;
}

}  // namespace

void HogFromPolarField(const cv::Mat& modulus,
                       const cv::Mat& angle,
                       int cell_size,
                       int dim_offset,
                       HogFeatures* out) {
  CV_Assert(modulus.type() == CV_32FC1 && angle.type() == CV_32FC1 &&
            modulus.size() == angle.size() && modulus.isContinuous() && angle.isContinuous());
  const int width = modulus.cols;
  const int height = modulus.rows;
  const int hw = (width + cell_size / 2) / cell_size;
  const int hh = (height + cell_size / 2) / cell_size;
  if (hw != out->cells_x || hh != out->cells_y || dim_offset + kHogCellDims > out->dims) {
    throw std::logic_error("HogFromPolarField: the field does not fit the map");
  }
  constexpr int kBins = 2 * kHogOrientations;  // directed
  const size_t stride = static_cast<size_t>(hw) * hh;
  // Orientation planes as VLFeat keeps them: plane k holds bin k of every
  // cell, and every bin of every cell receives the same floats in the same
  // order as there.
  std::vector<float> hist(stride * kBins, 0.0f);
  const std::vector<AxisWeight> wx = AxisWeights(width, cell_size);
  const std::vector<AxisWeight> wy = AxisWeights(height, cell_size);
  const double angle_step = CV_PI / kHogOrientations;
  // The orientation bin of each pixel of a row first (a loop the compiler
  // vectorises, the double division included), then the scatter.
  std::vector<int> row_bins(static_cast<size_t>(width));
  for (int y = 0; y < height; ++y) {
    const float* m = modulus.ptr<float>(y);
    const float* a = angle.ptr<float>(y);
    for (int x = 0; x < width; ++x) {
      const float ho = static_cast<float>(static_cast<double>(a[x]) / angle_step);
      const float fb = std::floor(ho);
      const float wo2 = ho - fb;
      const float wo1 = 1.0f - wo2;
      row_bins[static_cast<size_t>(x)] = static_cast<int>(fb) + (wo1 > wo2 ? 0 : 1);
    }
    const AxisWeight& vy = wy[static_cast<size_t>(y)];
    const bool top = vy.bin >= 0;
    const bool bottom = vy.bin < hh - 1;
    const long row = vy.bin * hw;
    for (int x = 0; x < width; ++x) {
      const float mod = m[x];
      if (mod <= 0.0f) continue;
      int bin = row_bins[static_cast<size_t>(x)];
      while (bin < 0) bin += kBins;
      bin %= kBins;
      const AxisWeight& vx = wx[static_cast<size_t>(x)];
      float* plane = hist.data() + static_cast<size_t>(bin) * stride + row;
      const float m1 = mod * vx.w1;
      const float m2 = mod * vx.w2;
      if (vx.bin >= 0 && top) plane[vx.bin] += m1 * vy.w1;
      if (vx.bin < hw - 1 && top) plane[vx.bin + 1] += m2 * vy.w1;
      if (vx.bin < hw - 1 && bottom) plane[vx.bin + 1 + hw] += m2 * vy.w2;
      if (vx.bin >= 0 && bottom) plane[vx.bin + hw] += m1 * vy.w2;
    }
  }

  // The squared norm of each cell's undirected histogram (bins k and k + 9
  // folded), summed over k in order.
  std::vector<float> norm(stride, 0.0f);
  for (int k = 0; k < kHogOrientations; ++k) {
    for (size_t i = 0; i < stride; ++i) {
      const float h = hist[static_cast<size_t>(k) * stride + i] +
                      hist[static_cast<size_t>(k + kHogOrientations) * stride + i];
      norm[i] += h * h;
    }
  }
  // Block normalisation (the UoCTTI rule: each cell normalised by its four
  // 2x2 blocks, truncated at 0.2, the four averaged), in double as VLFeat.
  const auto at_norm = [&](long x, long y) -> double {
    return norm[static_cast<size_t>(x + y * hw)];
  };
  const float texture_scale = 1.0f / std::sqrt(18.0f);
  for (int y = 0; y < hh; ++y) {
    for (int x = 0; x < hw; ++x) {
      const long xm = std::max(x - 1, 0);
      const long xp = std::min(x + 1, hw - 1);
      const long ym = std::max(y - 1, 0);
      const long yp = std::min(y + 1, hh - 1);
      const double n1 = at_norm(xm, ym), n2 = at_norm(x, ym), n3 = at_norm(xp, ym);
      const double n4 = at_norm(xm, y), n5 = at_norm(x, y), n6 = at_norm(xp, y);
      const double n7 = at_norm(xm, yp), n8 = at_norm(x, yp), n9 = at_norm(xp, yp);
      const double f1 = 1.0 / std::sqrt(n1 + n2 + n4 + n5 + 1e-4);
      const double f2 = 1.0 / std::sqrt(n2 + n3 + n5 + n6 + 1e-4);
      const double f3 = 1.0 / std::sqrt(n4 + n5 + n7 + n8 + 1e-4);
      const double f4 = 1.0 / std::sqrt(n5 + n6 + n8 + n9 + 1e-4);
      const size_t cell = static_cast<size_t>(x) + static_cast<size_t>(y) * hw;
      float* o = out->data.data() + cell * out->dims + dim_offset;
      double t1 = 0, t2 = 0, t3 = 0, t4 = 0;
      for (int k = 0; k < kHogOrientations; ++k) {
        const double ha = hist[static_cast<size_t>(k) * stride + cell];
        const double hb = hist[static_cast<size_t>(k + kHogOrientations) * stride + cell];
        double ha1 = f1 * ha, ha2 = f2 * ha, ha3 = f3 * ha, ha4 = f4 * ha;
        double hb1 = f1 * hb, hb2 = f2 * hb, hb3 = f3 * hb, hb4 = f4 * hb;
        double hc1 = ha1 + hb1, hc2 = ha2 + hb2, hc3 = ha3 + hb3, hc4 = ha4 + hb4;
        ha1 = std::min(0.2, ha1), ha2 = std::min(0.2, ha2);
        ha3 = std::min(0.2, ha3), ha4 = std::min(0.2, ha4);
        hb1 = std::min(0.2, hb1), hb2 = std::min(0.2, hb2);
        hb3 = std::min(0.2, hb3), hb4 = std::min(0.2, hb4);
        hc1 = std::min(0.2, hc1), hc2 = std::min(0.2, hc2);
        hc3 = std::min(0.2, hc3), hc4 = std::min(0.2, hc4);
        t1 += hc1, t2 += hc2, t3 += hc3, t4 += hc4;
        o[kHogFirstDirectedBin + k] = static_cast<float>(0.5 * (ha1 + ha2 + ha3 + ha4));
        o[kHogFirstDirectedBin + kHogOrientations + k] =
            static_cast<float>(0.5 * (hb1 + hb2 + hb3 + hb4));
        o[kHogFirstUndirectedBin + k] = static_cast<float>(0.5 * (hc1 + hc2 + hc3 + hc4));
      }
      o[kHogFirstTextureBin + 0] = static_cast<float>(texture_scale * t1);
      o[kHogFirstTextureBin + 1] = static_cast<float>(texture_scale * t2);
      o[kHogFirstTextureBin + 2] = static_cast<float>(texture_scale * t3);
      o[kHogFirstTextureBin + 3] = static_cast<float>(texture_scale * t4);
    }
  }
}

namespace {

// HOG of a gradient field (CV_32FC1 components, size a multiple of
// cell_size) into `out` from value `dim_offset` of each cell on. We compute
// the gradients ourselves and bin the polar field: VLFeat's
// vl_hog_put_image, with its per-pixel loop over channels and 9
// orientation dot products, took 38 % of a Detect (measured with perf);
// OpenCV's vectorised cartToPolar plus the binning of the angle gives the
// same bins (nearest orientation, hard assignment) several times faster,
// and lets the depth HOG apply its noise dead zone.
void HogOfGradients(const cv::Mat& gx,
                    const cv::Mat& gy,
                    int cell_size,
                    int dim_offset,
                    HogFeatures* out) {
  cv::Mat modulus;
  cv::Mat angle;
  cv::cartToPolar(gx, gy, modulus, angle, false);  // angle in [0, 2 pi)
  HogFromPolarField(modulus, angle, cell_size, dim_offset, out);
}

// Colour gradients as VLFeat computes them: central differences, at each
// pixel those of the channel with the largest gradient (Felzenszwalb's DPM
// rule for colour), intensities in [0, 1]; zero on the outermost pixels.
void ColorGradients(const cv::Mat& bgr, cv::Mat* gx, cv::Mat* gy) {
  *gx = cv::Mat::zeros(bgr.size(), CV_32FC1);
  *gy = cv::Mat::zeros(bgr.size(), CV_32FC1);
  constexpr float kScale = 1.0f / 255.0f;
  // Planes first, so that the loop below has no interleaved loads and no
  // branches: the compiler vectorises it (the first largest channel wins a
  // tie, as in the scalar rule).
  cv::Mat planes[3];
  cv::split(bgr, planes);
  for (int y = 1; y + 1 < bgr.rows; ++y) {
    const uchar* up[3];
    const uchar* row[3];
    const uchar* down[3];
    for (int c = 0; c < 3; ++c) {
      up[c] = planes[c].ptr<uchar>(y - 1);
      row[c] = planes[c].ptr<uchar>(y);
      down[c] = planes[c].ptr<uchar>(y + 1);
    }
    float* ox = gx->ptr<float>(y);
    float* oy = gy->ptr<float>(y);
    for (int x = 1; x + 1 < bgr.cols; ++x) {
      int bx = row[0][x + 1] - row[0][x - 1];
      int by = down[0][x] - up[0][x];
      int best = bx * bx + by * by;
      for (int c = 1; c < 3; ++c) {
        const int dx = row[c][x + 1] - row[c][x - 1];
        const int dy = down[c][x] - up[c][x];
        const int g2 = dx * dx + dy * dy;
        const bool larger = g2 > best;
        best = larger ? g2 : best;
        bx = larger ? dx : bx;
        by = larger ? dy : by;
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
    // Branch-free, so that it vectorises: a gradient inside the dead zone
    // is 0, as the zeros it would have been left at.
    for (int x = 1; x + 1 < mm.cols; ++x) {
      const float dx = row[x + 1] - row[x - 1];
      const float dy = down[x] - up[x];
      const float m = std::sqrt(dx * dx + dy * dy);
      const float dead =
          static_cast<float>(options.depth_noise_sigmas * KinectDepthSigmaMm(row[x]));
      const bool live = m > dead;
      const float k = (m - dead) / m * scale;
      ox[x] = live ? dx * k : 0.0f;
      oy[x] = live ? dy * k : 0.0f;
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
    HogOfGradients(gx, gy, cs, 0, &padded);
  }

  if (options.use_depth) {
    const ScopedStage stage(Stage::kHogDepth);
    // Nearest neighbour: interpolating across a hole would invent depths.
    cv::Mat depth_patch;
    cv::warpAffine(
        depth, depth_patch, to_source, patch_size, flags_nearest, cv::BORDER_REPLICATE);
    const cv::Mat mm = FillDepthForHog(depth_patch, options);
    DepthGradients(mm, options, &gx, &gy);
    HogOfGradients(gx, gy, cs, kHogCellDims, &padded);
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
