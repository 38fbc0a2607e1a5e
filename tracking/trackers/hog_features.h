#pragma once

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

namespace rgbd::tracking {

// Dimensions of one HOG cell: VLFeat's UoCTTI variant with 9 orientations
// (18 directed + 9 undirected orientation bins + 4 texture energies).
inline constexpr int kHogCellDims = 31;
// Index ranges inside a cell of kHogCellDims values. Bin k of the directed
// block is a gradient at angle k * 20 degrees (clockwise, y down, 0 =
// pointing right); undirected bin k covers angles k * 20 and k * 20 + 180.
inline constexpr int kHogFirstDirectedBin = 0;
inline constexpr int kHogFirstUndirectedBin = 18;
inline constexpr int kHogFirstTextureBin = 27;

struct HogOptions {
  // Cell size in pixels of the (resized) image.
  int cell_size = 8;
  // RGBD features (colour HOG followed by depth HOG, 62 values a cell) or
  // colour HOG alone (31 values a cell).
  bool use_depth = true;
  // Depth (mm) that maps to grey 1.0 for the depth HOG, colour being in
  // [0, 1]. HOG is block-normalised, so only the ratio of the gradients to
  // VLFeat's normalisation epsilon matters: weaker gradients are damped.
  double depth_scale_mm = 10000.0;
  // Depth gradients smaller than this many Kinect noise sigmas
  // (sigma(d) = 2.3 + 0.00055 d + 2.35e-6 d^2 mm) count as flat: their
  // magnitude is reduced by that much. Without it HOG's block normalisation
  // blows a flat surface's sensor noise and depth quantisation up to the
  // energy of a real edge. 0 = plain HOG of the grey depth image.
  double depth_noise_sigmas = 1.0;
  // Median filter (odd size, 0 or 1 = none) applied to depth before its HOG,
  // against speckle noise at the depth edges.
  int depth_median_size = 5;
  // Cells of context computed around a region and dropped afterwards, so
  // that a region's cells equal the same cells of a whole-image computation
  // (the gradient, the bilinear cell assignment and the block normalisation
  // reach 1.5 cells out).
  int padding_cells = 2;

  // Values per cell.
  int Dims() const { return use_depth ? 2 * kHogCellDims : kHogCellDims; }
  bool Check() const;
};

// A HOG feature map in height x width x dims order (row-major cells, a
// cell's values contiguous): a template row of tw cells is then tw * dims
// contiguous floats in both the template and the map, which makes the
// sliding-window correlation a sequence of long dot products.
struct HogFeatures {
  int cells_x = 0;
  int cells_y = 0;
  int dims = 0;
  std::vector<float> data;  // cells_y * cells_x * dims
  // Image position of cell (0, 0)'s top-left corner and the size of a cell
  // in image pixels (cell_size * downscale): cell (cx, cy) covers
  // [origin + c * pixels_per_cell, origin + (c + 1) * pixels_per_cell).
  cv::Point2d origin;
  double pixels_per_cell = 0.0;

  bool Empty() const { return data.empty(); }
  const float* Cell(int cy, int cx) const {
    return data.data() + (static_cast<size_t>(cy) * cells_x + cx) * dims;
  }
  float At(int cy, int cx, int d) const { return Cell(cy, cx)[d]; }
  // The sub-map of cells [cx, cx + w) x [cy, cy + h), which must lie inside.
  HogFeatures Crop(int cx, int cy, int w, int h) const;
};

// UoCTTI HOG cells (kHogCellDims values) of a polar gradient field into
// the cells of `out` (cells_x * cell_size by cells_y * cell_size pixels,
// already sized), from value `dim_offset` of each cell on. `modulus` and
// `angle` are continuous CV_32FC1; the angle is in radians in [0, 2 pi),
// clockwise with y down. The same cells as VLFeat's vl_hog_put_polar_field
// (directed, nearest orientation, bilinear in space) followed by
// vl_hog_extract, bit for bit (the same operations in the same order, a
// test compares the two), 1.4-1.7x faster (BM_HogCells against
// BM_HogCellsVlFeat in tracker_bench): the spatial weights are per row and
// column instead of per pixel, there are no bounds tests inside the map,
// and the cells are written in place.
void HogFromPolarField(const cv::Mat& modulus,
                       const cv::Mat& angle,
                       int cell_size,
                       int dim_offset,
                       HogFeatures* out);

// HOG of `region` of the frame at its own resolution: region.width /
// cell_size by region.height / cell_size cells (rounded down). `color` is
// CV_8UC3 BGR; `depth` is CV_16UC1 millimetres (0 = missing), required when
// options.use_depth. Parts of the region outside the image replicate the
// border. Throws std::invalid_argument on bad options, images or an empty
// region.
HogFeatures ComputeHog(const cv::Mat& color,
                       const cv::Mat& depth,
                       const cv::Rect& region,
                       const HogOptions& options);

// HOG of `region` resized by 1 / downscale (downscale > 1 shrinks it): the
// cells are cell_size * downscale image pixels wide; the map covers
// floor(region.width / (cell_size * downscale)) cells from region's corner.
HogFeatures ComputeHogScaled(const cv::Mat& color,
                             const cv::Mat& depth,
                             const cv::Rect2d& region,
                             double downscale,
                             const HogOptions& options);

// ComputeHogScaled of the same region at each downscale (a HOG pyramid).
std::vector<HogFeatures> ComputeHogPyramid(const cv::Mat& color,
                                           const cv::Mat& depth,
                                           const cv::Rect2d& region,
                                           const std::vector<double>& downscales,
                                           const HogOptions& options);

// Depth prepared for the depth HOG, CV_32FC1 in millimetres: missing
// pixels (0) take the depth of the nearest valid pixel (so holes add no
// gradient of their own), then the median filter. All missing: zeros.
cv::Mat FillDepthForHog(const cv::Mat& depth, const HogOptions& options);

// The Kinect's axial depth noise (mm) at depth d (mm), used by the HOG
// dead zone.
double KinectDepthSigmaMm(double depth_mm);

}  // namespace rgbd::tracking
