#include "tracking/trackers/hog_features.h"

extern "C" {
#include <vl/hog.h>
}

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace rgbd::tracking {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Sinusoidal stripes: intensity varies along x (vertical stripes) or y.
cv::Mat Stripes(int width, int height, bool vertical) {
  cv::Mat image(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double t = vertical ? x : y;
      const auto v =
          cv::saturate_cast<uchar>(128.0 + 100.0 * std::sin(2.0 * kPi * t / 16.0));
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(v, v, v);
    }
  }
  return image;
}

// Sum over all cells of one value of the cell.
double Energy(const HogFeatures& f, int d) {
  double e = 0.0;
  for (int y = 0; y < f.cells_y; ++y) {
    for (int x = 0; x < f.cells_x; ++x) e += f.At(y, x, d);
  }
  return e;
}

// Sum of the depth part of one cell.
double DepthEnergy(const HogFeatures& f, int cy, int cx) {
  double e = 0.0;
  for (int d = kHogCellDims; d < 2 * kHogCellDims; ++d) e += f.At(cy, cx, d);
  return e;
}

HogOptions RgbOptions() {
  HogOptions o;
  o.use_depth = false;
  return o;
}

TEST(HogFeaturesTest, RespondsToOrientation) {
  const cv::Rect region(0, 0, 64, 64);
  const HogFeatures vertical =
      ComputeHog(Stripes(64, 64, true), {}, region, RgbOptions());
  const HogFeatures horizontal =
      ComputeHog(Stripes(64, 64, false), {}, region, RgbOptions());
  // Vertical stripes: horizontal gradients, undirected bin 0 (0 degrees).
  // Horizontal stripes: vertical gradients at 90 degrees, which fall
  // between undirected bins 4 (80) and 5 (100).
  const int bin0 = kHogFirstUndirectedBin;
  const int bin4 = kHogFirstUndirectedBin + 4;
  const int bin5 = kHogFirstUndirectedBin + 5;
  const double v0 = Energy(vertical, bin0);
  const double v45 = Energy(vertical, bin4) + Energy(vertical, bin5);
  const double h0 = Energy(horizontal, bin0);
  const double h45 = Energy(horizontal, bin4) + Energy(horizontal, bin5);
  EXPECT_GT(v0, 10.0);
  EXPECT_GT(h45, 10.0);
  EXPECT_GT(v0, 20.0 * v45);
  EXPECT_GT(h45, 20.0 * h0);
  // The directed bins see both signs of the sinusoid's slope: 0 and 180
  // degrees (directed bins 0 and 9) share the vertical stripes' energy.
  const double d0 = Energy(vertical, kHogFirstDirectedBin);
  const double d9 = Energy(vertical, kHogFirstDirectedBin + 9);
  EXPECT_GT(d0, 0.5 * d9);
  EXPECT_GT(d9, 0.5 * d0);
}

TEST(HogFeaturesTest, DimensionsPerCell) {
  const cv::Mat color = Stripes(80, 64, true);
  const cv::Mat depth(64, 80, CV_16UC1, cv::Scalar(1500));
  const HogFeatures rgb = ComputeHog(color, depth, cv::Rect(0, 0, 80, 64), RgbOptions());
  EXPECT_EQ(rgb.dims, 31);
  EXPECT_EQ(rgb.cells_x, 10);
  EXPECT_EQ(rgb.cells_y, 8);
  EXPECT_EQ(rgb.data.size(), 10u * 8u * 31u);
  const HogFeatures rgbd = ComputeHog(color, depth, cv::Rect(0, 0, 80, 64), HogOptions());
  EXPECT_EQ(rgbd.dims, 62);
  EXPECT_EQ(rgbd.data.size(), 10u * 8u * 62u);
  // The colour half of the RGBD feature is the RGB feature.
  for (int d = 0; d < kHogCellDims; ++d)
    EXPECT_FLOAT_EQ(rgbd.At(3, 4, d), rgb.At(3, 4, d));
  // Rounded down to whole cells; a resized region has cells of 8 * 2 px.
  const HogFeatures partial =
      ComputeHog(color, depth, cv::Rect(0, 0, 79, 63), HogOptions());
  EXPECT_EQ(partial.cells_x, 9);
  EXPECT_EQ(partial.cells_y, 7);
  const HogFeatures half =
      ComputeHogScaled(color, depth, cv::Rect2d(0, 0, 80, 64), 2.0, HogOptions());
  EXPECT_EQ(half.cells_x, 5);
  EXPECT_EQ(half.cells_y, 4);
  EXPECT_DOUBLE_EQ(half.pixels_per_cell, 16.0);
  const auto pyramid = ComputeHogPyramid(
      color, depth, cv::Rect2d(0, 0, 80, 64), {1.0, 1.25, 2.0}, HogOptions());
  ASSERT_EQ(pyramid.size(), 3u);
  EXPECT_EQ(pyramid[1].cells_x, 8);
  EXPECT_THROW(ComputeHog(color, cv::Mat(), cv::Rect(0, 0, 80, 64), HogOptions()),
               std::invalid_argument);
  EXPECT_THROW(ComputeHog(color, depth, cv::Rect(0, 0, 0, 64), HogOptions()),
               std::invalid_argument);
}

TEST(HogFeaturesTest, DepthStepEdgeHasEnergyOnlyAtTheEdge) {
  // A flat colour image; depth 1 m on the left, 2 m on the right of x = 64,
  // with +-2 mm of noise.
  const cv::Mat color(64, 128, CV_8UC3, cv::Scalar(90, 120, 150));
  cv::Mat depth(64, 128, CV_16UC1);
  cv::RNG rng(3);
  for (int y = 0; y < depth.rows; ++y) {
    for (int x = 0; x < depth.cols; ++x) {
      depth.at<uint16_t>(y, x) =
          static_cast<uint16_t>((x < 64 ? 1000 : 2000) + rng.uniform(-2, 3));
    }
  }
  const HogFeatures f = ComputeHog(color, depth, cv::Rect(0, 0, 128, 64), HogOptions());
  ASSERT_EQ(f.cells_x, 16);
  for (int cy = 1; cy < f.cells_y - 1; ++cy) {
    const double edge = DepthEnergy(f, cy, 7) + DepthEnergy(f, cy, 8);
    const double flat_left = DepthEnergy(f, cy, 2);
    const double flat_right = DepthEnergy(f, cy, 13);
    EXPECT_GT(edge, 1.0) << "row " << cy;
    EXPECT_LT(flat_left, 0.05 * edge) << "row " << cy;
    EXPECT_LT(flat_right, 0.05 * edge) << "row " << cy;
  }
  // Without the noise dead zone, block normalisation blows the 2 mm noise
  // up to about half an edge's energy (measured 0.7-1.1 against 2.0).
  HogOptions plain;
  plain.depth_noise_sigmas = 0.0;
  const HogFeatures p = ComputeHog(color, depth, cv::Rect(0, 0, 128, 64), plain);
  EXPECT_GT(DepthEnergy(p, 3, 2), 0.25 * (DepthEnergy(p, 3, 7) + DepthEnergy(p, 3, 8)));
  // The colour part of a flat colour image is empty.
  EXPECT_NEAR(Energy(f, kHogFirstTextureBin), 0.0, 1e-6);
}

TEST(HogFeaturesTest, MissingDepthInAFlatRegionMakesNoEdge) {
  const cv::Mat color(64, 64, CV_8UC3, cv::Scalar(60, 60, 60));
  cv::Mat depth(64, 64, CV_16UC1, cv::Scalar(1500));
  depth(cv::Rect(20, 24, 14, 10)).setTo(0);
  depth(cv::Rect(50, 5, 3, 30)).setTo(0);
  const HogFeatures f = ComputeHog(color, depth, cv::Rect(0, 0, 64, 64), HogOptions());
  double total = 0.0;
  for (int cy = 0; cy < f.cells_y; ++cy) {
    for (int cx = 0; cx < f.cells_x; ++cx) total += DepthEnergy(f, cy, cx);
  }
  EXPECT_LT(total, 1e-6);
  // Without the filling the hole would be a 1.5 m edge: check that the
  // grey image is flat.
  const cv::Mat filled = FillDepthForHog(depth, HogOptions());
  double lo = 0.0;
  double hi = 0.0;
  cv::minMaxLoc(filled, &lo, &hi);
  EXPECT_DOUBLE_EQ(lo, 1500.0);
  EXPECT_DOUBLE_EQ(hi, 1500.0);
  // A hole beside a depth edge takes the depth of the nearer side.
  cv::Mat step(16, 16, CV_16UC1, cv::Scalar(1000));
  step(cv::Rect(8, 0, 8, 16)).setTo(3000);
  step.at<uint16_t>(5, 6) = 0;
  step.at<uint16_t>(5, 10) = 0;
  HogOptions no_median;
  no_median.depth_median_size = 0;
  const cv::Mat g = FillDepthForHog(step, no_median);
  EXPECT_FLOAT_EQ(g.at<float>(5, 6), 1000.0f);
  EXPECT_FLOAT_EQ(g.at<float>(5, 10), 3000.0f);
}

TEST(HogFeaturesTest, RegionEqualsCropOfWholeImage) {
  cv::Mat color(120, 160, CV_8UC3);
  cv::Mat depth(120, 160, CV_16UC1);
  cv::RNG rng(7);
  cv::Mat small(15, 20, CV_8UC3);
  rng.fill(small, cv::RNG::UNIFORM, 0, 255);
  cv::resize(small, color, color.size(), 0, 0, cv::INTER_LINEAR);
  for (int y = 0; y < depth.rows; ++y) {
    for (int x = 0; x < depth.cols; ++x) {
      depth.at<uint16_t>(y, x) =
          static_cast<uint16_t>(1200 + 400 * std::sin(x / 9.0) + 300 * std::cos(y / 7.0));
    }
  }
  const HogOptions options;
  const HogFeatures whole = ComputeHog(color, depth, cv::Rect(0, 0, 160, 120), options);
  const HogFeatures region = ComputeHog(color, depth, cv::Rect(40, 32, 64, 48), options);
  const HogFeatures crop = whole.Crop(5, 4, 8, 6);
  ASSERT_EQ(region.cells_x, 8);
  ASSERT_EQ(region.cells_y, 6);
  EXPECT_DOUBLE_EQ(region.origin.x, crop.origin.x);
  EXPECT_DOUBLE_EQ(region.origin.y, crop.origin.y);
  double max_diff = 0.0;
  double sum = 0.0;
  for (size_t i = 0; i < region.data.size(); ++i) {
    max_diff =
        std::max(max_diff, static_cast<double>(std::abs(region.data[i] - crop.data[i])));
    sum += region.data[i];
  }
  EXPECT_LT(max_diff, 1e-5);
  EXPECT_GT(sum, 100.0);  // not trivially equal
}

// Our colour gradients handed to vl_hog_put_polar_field (for speed) give
// VLFeat's own vl_hog_put_image features: the same per-cell values except
// at the few pixels whose angle sits on a bin boundary, where OpenCV's fast
// atan2 may pick the neighbouring bin (measured mean difference 0.0015 for
// values averaging 0.2).
TEST(HogFeaturesTest, MatchesVlHogPutImage) {
  cv::Mat small(30, 40, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(small, cv::RNG::UNIFORM, 0, 255);
  cv::Mat color;
  cv::resize(small, color, cv::Size(160, 120), 0, 0, cv::INTER_LINEAR);
  const HogFeatures ours = ComputeHog(color, {}, cv::Rect(0, 0, 160, 120), RgbOptions());

  cv::Mat as_float;
  color.convertTo(as_float, CV_32FC3, 1.0 / 255.0);
  std::vector<cv::Mat> channels;
  cv::split(as_float, channels);
  const size_t plane = 160 * 120;
  std::vector<float> planar(3 * plane);
  for (size_t c = 0; c < 3; ++c) {
    std::copy(channels[c].begin<float>(),
              channels[c].end<float>(),
              planar.begin() + static_cast<std::ptrdiff_t>(c * plane));
  }
  VlHog* hog = vl_hog_new(VlHogVariantUoctti, 9, VL_FALSE);
  vl_hog_put_image(hog, planar.data(), 160, 120, 3, 8);
  ASSERT_EQ(vl_hog_get_width(hog), 20u);
  ASSERT_EQ(vl_hog_get_height(hog), 15u);
  std::vector<float> reference(20 * 15 * 31);
  vl_hog_extract(hog, reference.data());
  vl_hog_delete(hog);

  // Interior cells: VLFeat's own border handling differs from our padding.
  double total_diff = 0.0;
  double total = 0.0;
  int n = 0;
  for (int y = 2; y < 13; ++y) {
    for (int x = 2; x < 18; ++x) {
      for (int d = 0; d < kHogCellDims; ++d) {
        const double r = reference[static_cast<size_t>(x + 20 * y + 300 * d)];
        total_diff += std::abs(ours.At(y, x, d) - r);
        total += std::abs(r);
        ++n;
      }
    }
  }
  EXPECT_GT(total / n, 0.1);
  EXPECT_LT(total_diff / n, 0.005);
}

// HogFromPolarField is VLFeat's vl_hog_put_polar_field + vl_hog_extract
// bit for bit: random fields (a fifth of the pixels without gradient,
// angles on and next to the bin boundaries, at 0 and just under 2 pi), cell
// sizes 4, 6 and 8, sizes that are and are not multiples of the cell.
TEST(HogFeaturesTest, PolarFieldCellsAreVlFeatsBitForBit) {
  cv::RNG rng(11);
  const double step = CV_PI / 9.0;
  int compared = 0;
  for (const cv::Size size : {cv::Size(160, 120), cv::Size(37, 29), cv::Size(8, 8),
                              cv::Size(96, 200)}) {
    for (const int cell : {4, 6, 8}) {
      cv::Mat modulus(size, CV_32FC1);
      cv::Mat angle(size, CV_32FC1);
      for (int y = 0; y < size.height; ++y) {
        for (int x = 0; x < size.width; ++x) {
          const int kind = rng.uniform(0, 10);
          modulus.at<float>(y, x) = kind < 2 ? 0.0f : static_cast<float>(rng.uniform(0.0, 2.0));
          double a = rng.uniform(0.0, 2.0 * CV_PI);
          if (kind == 2) a = step * rng.uniform(0, 18);                   // on a boundary
          if (kind == 3) a = std::nextafter(static_cast<float>(step * rng.uniform(1, 18)), 0.0f);
          if (kind == 4) a = std::nextafter(static_cast<float>(2.0 * CV_PI), 0.0f);
          angle.at<float>(y, x) = static_cast<float>(a);
        }
      }
      VlHog* hog = vl_hog_new(VlHogVariantUoctti, 9, VL_FALSE);
      vl_hog_put_polar_field(hog, modulus.ptr<float>(), angle.ptr<float>(), VL_TRUE,
                             static_cast<vl_size>(size.width), static_cast<vl_size>(size.height),
                             static_cast<vl_size>(cell));
      const int hw = static_cast<int>(vl_hog_get_width(hog));
      const int hh = static_cast<int>(vl_hog_get_height(hog));
      std::vector<float> reference(static_cast<size_t>(hw) * hh * kHogCellDims);
      vl_hog_extract(hog, reference.data());
      vl_hog_delete(hog);

      // Into the second half of two-channel cells, the first left alone.
      HogFeatures ours;
      ours.cells_x = hw;
      ours.cells_y = hh;
      ours.dims = 2 * kHogCellDims;
      ours.data.assign(static_cast<size_t>(hw) * hh * ours.dims, -7.0f);
      HogFromPolarField(modulus, angle, cell, kHogCellDims, &ours);
      const size_t plane = static_cast<size_t>(hw) * hh;
      double energy = 0.0;
      for (int y = 0; y < hh; ++y) {
        for (int x = 0; x < hw; ++x) {
          for (int d = 0; d < kHogCellDims; ++d) {
            const float r = reference[static_cast<size_t>(x + hw * y) + plane * d];
            const float o = ours.At(y, x, kHogCellDims + d);
            ASSERT_EQ(std::memcmp(&r, &o, sizeof(float)), 0)
                << size << " cell " << cell << " at (" << x << ", " << y << ") value " << d
                << ": " << o << " against VLFeat's " << r;
            ASSERT_EQ(ours.At(y, x, d), -7.0f);
            energy += r;
            ++compared;
          }
        }
      }
      EXPECT_GT(energy, 0.0) << size << " cell " << cell;
    }
  }
  EXPECT_GT(compared, 20000);
}

TEST(HogFeaturesTest, OptionsCheck) {
  EXPECT_TRUE(HogOptions().Check());
  HogOptions o;
  o.cell_size = 1;
  EXPECT_FALSE(o.Check());
  o = HogOptions();
  o.depth_median_size = 4;
  EXPECT_FALSE(o.Check());
  o = HogOptions();
  o.depth_scale_mm = 0.0;
  EXPECT_FALSE(o.Check());
  EXPECT_THROW(ComputeHog(Stripes(32, 32, true), {}, cv::Rect(0, 0, 32, 32), o),
               std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
