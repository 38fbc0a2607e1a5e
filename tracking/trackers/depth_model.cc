#include "tracking/trackers/depth_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "tracking/trackers/hog_features.h"

namespace rgbd::tracking {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The pixels of a box inside the image, on a regular grid of at most
// max_samples points.
struct BoxGrid {
  cv::Rect rect;
  int step = 1;

  BoxGrid(const cv::Mat& depth, const Box& box, int max_samples) {
    if (depth.type() != CV_16UC1) {
      throw std::invalid_argument("depth model: depth must be CV_16UC1 millimetres");
    }
    const cv::Rect image(0, 0, depth.cols, depth.rows);
    if (box.IsValid()) {
      const int x0 = static_cast<int>(std::floor(box.x));
      const int y0 = static_cast<int>(std::floor(box.y));
      const int x1 = static_cast<int>(std::ceil(box.Right()));
      const int y1 = static_cast<int>(std::ceil(box.Bottom()));
      rect = cv::Rect(x0, y0, x1 - x0, y1 - y0) & image;
    }
    const double area = static_cast<double>(rect.area());
    if (max_samples > 0 && area > max_samples) {
      step = static_cast<int>(std::ceil(std::sqrt(area / max_samples)));
    }
  }

  // Sampled columns and rows.
  int Cols() const { return (rect.width + step - 1) / step; }
  int Rows() const { return (rect.height + step - 1) / step; }

  // f(x, y, depth) for every sampled pixel, depth 0 when missing.
  template <typename F>
  void ForEach(const cv::Mat& depth, F&& f) const {
    for (int y = rect.y; y < rect.y + rect.height; y += step) {
      const uint16_t* row = depth.ptr<uint16_t>(y);
      for (int x = rect.x; x < rect.x + rect.width; x += step) f(x, y, row[x]);
    }
  }
};

// The fraction of the box's sampled pixels (inside the image, missing depth
// counted as 0) for which `counts(depth)` holds; 0 for a box outside.
template <typename Predicate>
double FractionOfBox(const cv::Mat& depth, const Box& box, int max_samples, Predicate&& counts) {
  const BoxGrid grid(depth, box, max_samples);
  int pixels = 0, counted = 0;
  grid.ForEach(depth, [&](int, int, uint16_t d) {
    ++pixels;
    if (counts(d)) ++counted;
  });
  return pixels > 0 ? static_cast<double>(counted) / pixels : 0.0;
}

// TightenToDepth: a pixel within this of a row's plane depth (or three
// times the Kinect's noise there) lies on the plane.
constexpr double kPlaneToleranceMm = 40.0;

float Median(std::vector<float>& values) {
  auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// Ground cells of a grid: the depth falls steadily going down the image (a
// horizontal surface seen from above: the floor, a table top) by more than
// the noise and less than a jump, kGroundStepPx above and below; those
// connected to the grid's sides or bottom are the ground the target stands
// on (a ball's upper half falls the same way but is surrounded by the
// background). 1 for a ground cell.
constexpr double kGroundStepPx = 18.0;
constexpr double kGroundMaxJump = 0.12;  // of the depth, per 8 pixels of step

cv::Mat GroundCells(const cv::Mat& depth, const BoxGrid& grid) {
  const int nx = grid.Cols();
  const int ny = grid.Rows();
  const int k = std::max(1, static_cast<int>(std::lround(kGroundStepPx / grid.step)));
  const double step_px = static_cast<double>(k) * grid.step;
  const auto at = [&](int cx, int cy) -> double {
    return depth.at<uint16_t>(grid.rect.y + cy * grid.step, grid.rect.x + cx * grid.step);
  };
  cv::Mat falling(ny, nx, CV_8UC1, cv::Scalar(0));
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      const double d = at(cx, cy);
      if (d <= 0.0) continue;
      const double noise = 3.0 * std::sqrt(2.0) * KinectDepthSigmaMm(d);
      const double jump = kGroundMaxJump * d * step_px / 8.0;
      const auto falls = [&](double nearer, double farther) {
        return farther - nearer > noise && farther - nearer < jump;
      };
      // The neighbours with a depth (inside the grid, no hole) all agree.
      const double above = cy - k >= 0 ? at(cx, cy - k) : 0.0;
      const double below = cy + k < ny ? at(cx, cy + k) : 0.0;
      if (above <= 0.0 && below <= 0.0) continue;
      if ((above <= 0.0 || falls(d, above)) && (below <= 0.0 || falls(below, d))) {
        falling.at<uint8_t>(cy, cx) = 255;
      }
    }
  }
  cv::Mat labels;
  const int n = cv::connectedComponents(falling, labels, 8, CV_32S);
  std::vector<uint8_t> grounded(static_cast<size_t>(n), 0);
  const auto mark = [&](int cx, int cy) {
    grounded[static_cast<size_t>(labels.at<int>(cy, cx))] = 1;
  };
  for (int cy = 0; cy < ny; ++cy) mark(0, cy), mark(nx - 1, cy);
  for (int cx = 0; cx < nx; ++cx) mark(cx, ny - 1);
  grounded[0] = 0;  // not falling
  // `falling` becomes the answer, cell by cell.
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      falling.at<uint8_t>(cy, cx) = grounded[static_cast<size_t>(labels.at<int>(cy, cx))];
    }
  }
  return falling;
}

// FitVisibleTargetDepth: the edge strips are this fraction of the box; a
// surface touches a side when this share of the strip's samples (and at
// least two) are nearer its depths than any other's (a thin arm is a few
// samples); surfaces under kVisibleModeMinMass of the biggest are noise.
constexpr double kEdgeFraction = 0.1;
constexpr double kEdgeMinShare = 0.005;
constexpr double kVisibleModeMinMass = 0.08;
// Modes closer than kSurfaceGapMm are one surface (one object's parts),
// which spans at most kSurfaceSpanMm (no chains through a floor; an animal
// walking away spans 500 mm from rump to head).
constexpr double kSurfaceGapMm = 300.0;
constexpr double kSurfaceSpanMm = 700.0;

double SigmaFloor(double mean_mm, const DepthModelOptions& options) {
  return options.min_sigma_mm + 2.0 * KinectDepthSigmaMm(mean_mm);
}

struct Mode {
  double depth_mm = 0.0;
  double mass = 0.0;
};

// Local maxima of the [1 2 1]-smoothed histogram of `depths`, nearest first,
// each with the mass of the bins up to the neighbouring valleys.
std::vector<Mode> FindModes(const std::vector<float>& depths, double bin_mm) {
  std::vector<Mode> modes;
  if (depths.empty()) return modes;
  const auto [lo_it, hi_it] = std::minmax_element(depths.begin(), depths.end());
  const double lo = *lo_it;
  const int bins = static_cast<int>((*hi_it - lo) / bin_mm) + 1;
  std::vector<double> counts(static_cast<size_t>(bins) + 2, 0.0);  // padded
  for (float d : depths) counts[static_cast<size_t>((d - lo) / bin_mm) + 1] += 1.0;
  std::vector<double> smooth(counts.size(), 0.0);
  for (size_t i = 1; i + 1 < counts.size(); ++i) {
    smooth[i] = 0.25 * counts[i - 1] + 0.5 * counts[i] + 0.25 * counts[i + 1];
  }
  for (size_t i = 1; i + 1 < smooth.size(); ++i) {
    // A plateau counts once, at its first bin.
    if (smooth[i] <= 0.0 || smooth[i] < smooth[i + 1] || smooth[i] <= smooth[i - 1]) continue;
    size_t left = i, right = i;
    while (left > 1 && smooth[left - 1] <= smooth[left] && smooth[left - 1] > 0.0) --left;
    while (right + 2 < smooth.size() && smooth[right + 1] <= smooth[right] &&
           smooth[right + 1] > 0.0) {
      ++right;
    }
    double mass = 0.0;
    for (size_t k = left; k <= right; ++k) mass += counts[k];
    modes.push_back({lo + (static_cast<double>(i) - 0.5) * bin_mm, mass});
  }
  return modes;
}

// Mean and deviation (at least the sigma floor) of the depths in [lo, hi],
// and their share of the box's pixels; nothing when there are none.
std::optional<DepthGaussian> FitRange(const std::vector<float>& depths,
                                      double lo,
                                      double hi,
                                      int pixels,
                                      const DepthModelOptions& options) {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (float d : depths) {
    if (d < lo || d > hi) continue;
    sum += d;
    sum2 += static_cast<double>(d) * d;
    ++n;
  }
  if (n == 0) return std::nullopt;
  DepthGaussian g;
  g.mean_mm = sum / n;
  const double var = std::max(0.0, sum2 / n - g.mean_mm * g.mean_mm);
  g.sigma_mm = std::max(std::sqrt(var), SigmaFloor(g.mean_mm, options));
  g.weight = pixels > 0 ? static_cast<double>(n) / pixels : 0.0;
  return g;
}

// Mean and deviation of the depths within fit_sigmas of the estimate,
// iterated from `start`.
DepthGaussian Refine(const std::vector<float>& depths,
                     double start_mm,
                     int pixels,
                     const DepthModelOptions& options) {
  DepthGaussian g;
  g.mean_mm = start_mm;
  g.sigma_mm = std::max(options.bin_mm, SigmaFloor(start_mm, options));
  for (int iteration = 0; iteration < 4; ++iteration) {
    const std::optional<DepthGaussian> fit =
        FitRange(depths, g.mean_mm - options.fit_sigmas * g.sigma_mm,
                 g.mean_mm + options.fit_sigmas * g.sigma_mm, pixels, options);
    if (!fit) break;
    g = *fit;
  }
  return g;
}

// Mean and deviation of all the depths of a surface whose modes lie from
// near_mm to far_mm (a mode reaches about two bins either side).
DepthGaussian SurfaceGaussian(const std::vector<float>& depths,
                              double near_mm,
                              double far_mm,
                              int pixels,
                              const DepthModelOptions& options) {
  return FitRange(depths, near_mm - 2 * options.bin_mm, far_mm + 2 * options.bin_mm, pixels,
                  options)
      .value_or(DepthGaussian{});
}

int CountPixels(const BoxGrid& grid) { return grid.Cols() * grid.Rows(); }

std::vector<float> Sample(const cv::Mat& depth, const BoxGrid& grid) {
  std::vector<float> out;
  out.reserve(static_cast<size_t>(CountPixels(grid)));
  grid.ForEach(depth, [&](int, int, uint16_t d) {
    if (d > 0) out.push_back(static_cast<float>(d));
  });
  return out;
}

DepthGaussian FitDominantNearest(const std::vector<float>& depths,
                                 int pixels,
                                 const DepthModelOptions& options) {
  const std::vector<Mode> modes = FindModes(depths, options.bin_mm);
  if (modes.empty()) return {};
  double biggest = 0.0;
  for (const Mode& m : modes) biggest = std::max(biggest, m.mass);
  for (const Mode& m : modes) {  // nearest first
    if (m.mass >= options.mode_min_mass * biggest) {
      return Refine(depths, m.depth_mm, pixels, options);
    }
  }
  return {};
}

}  // namespace

double DepthGaussian::Density(double depth_mm) const {
  if (!IsValid()) return 0.0;
  const double z = (depth_mm - mean_mm) / sigma_mm;
  return std::exp(-0.5 * z * z) / (sigma_mm * std::sqrt(2.0 * kPi));
}

bool DepthModelOptions::Check() const {
  return bin_mm > 0.0 && mode_min_mass > 0.0 && mode_min_mass <= 1.0 && fit_sigmas > 0.0 &&
         min_sigma_mm >= 0.0 && learning_rate >= 0.0 && learning_rate <= 1.0 &&
         search_sigmas > 0.0 && max_jump_mm >= 0.0 && agree_sigmas > 0.0 &&
         min_agreement >= 0.0 && min_agreement <= 1.0 && recentre_context >= 0.0 &&
         recentre_rate >= 0.0 && recentre_rate <= 1.0 && max_recentre >= 0.0 &&
         max_samples > 0;
}

std::vector<float> DepthsInBox(const cv::Mat& depth, const Box& box, int max_samples) {
  return Sample(depth, BoxGrid(depth, box, max_samples));
}

DepthHistogram ComputeDepthHistogram(const cv::Mat& depth,
                                     const Box& box,
                                     double bin_mm,
                                     int max_samples) {
  if (!(bin_mm > 0.0)) throw std::invalid_argument("ComputeDepthHistogram: bin_mm <= 0");
  const BoxGrid grid(depth, box, max_samples);
  const std::vector<float> depths = Sample(depth, grid);
  DepthHistogram hist;
  hist.bin_mm = bin_mm;
  hist.pixels = CountPixels(grid);
  hist.valid = static_cast<int>(depths.size());
  if (depths.empty()) return hist;
  const auto [lo, hi] = std::minmax_element(depths.begin(), depths.end());
  hist.first_mm = std::floor(*lo / bin_mm) * bin_mm;
  hist.counts.assign(static_cast<size_t>((*hi - hist.first_mm) / bin_mm) + 1, 0);
  for (float d : depths) ++hist.counts[static_cast<size_t>((d - hist.first_mm) / bin_mm)];
  return hist;
}

DepthGaussian FitTargetDepth(const cv::Mat& depth,
                             const Box& box,
                             const DepthModelOptions& options) {
  if (!options.Check()) throw std::invalid_argument("FitTargetDepth: invalid options");
  const BoxGrid grid(depth, box, options.max_samples);
  return FitDominantNearest(Sample(depth, grid), CountPixels(grid), options);
}

DepthGaussian FitTargetDepthPast(const cv::Mat& depth,
                                 const Box& box,
                                 const DepthGaussian& occluder,
                                 double occluder_sigmas,
                                 const DepthModelOptions& options) {
  if (!options.Check()) throw std::invalid_argument("FitTargetDepthPast: invalid options");
  const BoxGrid grid(depth, box, options.max_samples);
  std::vector<float> depths = Sample(depth, grid);
  if (occluder.IsValid()) {
    const double reach = occluder_sigmas * occluder.sigma_mm;
    depths.erase(std::remove_if(depths.begin(), depths.end(),
                                [&](float d) { return std::abs(d - occluder.mean_mm) < reach; }),
                 depths.end());
  }
  return FitDominantNearest(depths, CountPixels(grid), options);
}

DepthGaussian FitVisibleTargetDepth(const cv::Mat& depth,
                                    const Box& box,
                                    const DepthModelOptions& options,
                                    bool whole_surface) {
  if (!options.Check()) throw std::invalid_argument("FitVisibleTargetDepth: invalid options");
  const BoxGrid grid(depth, box, options.max_samples);
  const std::vector<float> depths = Sample(depth, grid);
  const int pixels = CountPixels(grid);
  const std::vector<Mode> modes = FindModes(depths, options.bin_mm);
  if (modes.empty()) return {};
  // Surfaces: runs of modes less than kSurfaceGapMm apart and within
  // kSurfaceSpanMm (a person's torso and legs are two modes), nearest
  // first, each with its depth range, mass and biggest mode.
  struct Surface {
    double near_mm, far_mm, mass, peak_mm, peak_mass;
  };
  std::vector<Surface> surfaces;
  for (const Mode& m : modes) {
    if (surfaces.empty() || m.depth_mm - surfaces.back().far_mm >= kSurfaceGapMm ||
        m.depth_mm - surfaces.back().near_mm > kSurfaceSpanMm) {
      surfaces.push_back({m.depth_mm, m.depth_mm, 0.0, m.depth_mm, 0.0});
    }
    Surface& s = surfaces.back();
    s.far_mm = m.depth_mm;
    s.mass += m.mass;
    if (m.mass > s.peak_mass) s.peak_mm = m.depth_mm, s.peak_mass = m.mass;
  }
  double biggest = 0.0;
  for (const Surface& s : surfaces) biggest = std::max(biggest, s.mass);
  // Each sample of the four edge strips goes to the surface nearest its
  // depth; hits[surface][side] counts them.
  const int nx = grid.Cols();
  const int ny = grid.Rows();
  const int edge_x = std::max(1, static_cast<int>(std::lround(kEdgeFraction * nx)));
  const int edge_y = std::max(1, static_cast<int>(std::lround(kEdgeFraction * ny)));
  std::vector<std::array<int, 4>> hits(surfaces.size(), std::array<int, 4>{});
  std::array<int, 4> sizes{};
  grid.ForEach(depth, [&](int x, int y, uint16_t d) {
    const int cx = (x - grid.rect.x) / grid.step;
    const int cy = (y - grid.rect.y) / grid.step;
    const std::array<bool, 4> in = {cx < edge_x, cx >= nx - edge_x, cy < edge_y, cy >= ny - edge_y};
    if (!(in[0] || in[1] || in[2] || in[3])) return;
    size_t nearest = surfaces.size();
    if (d > 0) {
      double best = 0.0;
      for (size_t k = 0; k < surfaces.size(); ++k) {
        const double distance = std::max({0.0, surfaces[k].near_mm - d, d - surfaces[k].far_mm});
        if (nearest == surfaces.size() || distance < best) nearest = k, best = distance;
      }
    }
    for (size_t side = 0; side < 4; ++side) {
      if (!in[side]) continue;
      ++sizes[side];
      if (nearest < surfaces.size()) ++hits[nearest][side];
    }
  });
  // The nearest surface touching all four sides; else one touching three
  // (a depth shadow or an arm swung behind the body can leave a side
  // without): the box's dominant nearest mode if it is one of those (an
  // occluder over one side touches three too), else the nearest.
  const auto fit = [&](const Surface& s) {
    return whole_surface ? SurfaceGaussian(depths, s.near_mm, s.far_mm, pixels, options)
                         : Refine(depths, s.peak_mm, pixels, options);
  };
  std::vector<size_t> three_sided;
  for (size_t k = 0; k < surfaces.size(); ++k) {  // nearest first
    if (surfaces[k].mass < kVisibleModeMinMass * biggest) continue;
    int sides = 0;
    for (size_t side = 0; side < 4; ++side) {
      sides += hits[k][side] >= 2 && hits[k][side] >= kEdgeMinShare * sizes[side];
    }
    if (sides == 4) return fit(surfaces[k]);
    if (sides == 3) three_sided.push_back(k);
  }
  const DepthGaussian dominant = FitDominantNearest(depths, pixels, options);
  if (three_sided.empty()) return dominant;
  for (size_t k : three_sided) {
    const Surface& s = surfaces[k];
    if (dominant.IsValid() && dominant.mean_mm >= s.near_mm - 2 * options.bin_mm &&
        dominant.mean_mm <= s.far_mm + 2 * options.bin_mm) {
      return whole_surface ? fit(s) : dominant;
    }
  }
  return fit(surfaces[three_sided.front()]);
}

DepthGaussian FitDepthNear(const cv::Mat& depth,
                           const Box& box,
                           const DepthGaussian& prior,
                           const DepthModelOptions& options) {
  if (!options.Check()) throw std::invalid_argument("FitDepthNear: invalid options");
  if (!prior.IsValid()) return FitTargetDepth(depth, box, options);
  const BoxGrid grid(depth, box, options.max_samples);
  const std::vector<float> depths = Sample(depth, grid);
  // Farther modes within search_sigmas (at least max_jump_mm); nearer ones
  // only within two sigmas, since what suddenly appears in front of the
  // target is an occluder, not the target.
  const double far = std::max(options.search_sigmas * prior.sigma_mm, options.max_jump_mm);
  const double near = 2.0 * prior.sigma_mm;
  const double min_mass = 0.05 * static_cast<double>(depths.size());
  const Mode* best = nullptr;
  const std::vector<Mode> modes = FindModes(depths, options.bin_mm);
  for (const Mode& m : modes) {
    const double offset = m.depth_mm - prior.mean_mm;
    if (offset > far || offset < -near || m.mass < min_mass) continue;
    if (!best || std::abs(offset) < std::abs(best->depth_mm - prior.mean_mm)) best = &m;
  }
  if (!best) return {};
  return Refine(depths, best->depth_mm, CountPixels(grid), options);
}

DepthGaussian FitOccluderDepth(const cv::Mat& depth,
                               const Box& box,
                               const DepthGaussian& target,
                               const DepthModelOptions& options) {
  if (!options.Check()) throw std::invalid_argument("FitOccluderDepth: invalid options");
  if (!target.IsValid()) return {};
  const BoxGrid grid(depth, box, options.max_samples);
  std::vector<float> front = Sample(depth, grid);
  const double threshold = target.mean_mm - target.sigma_mm;
  front.erase(std::remove_if(front.begin(), front.end(), [&](float d) { return d >= threshold; }),
              front.end());
  DepthGaussian g = FitDominantNearest(front, CountPixels(grid), options);
  return g;
}

DepthGaussian BlendDepth(const DepthGaussian& model, const DepthGaussian& fit, double rate) {
  if (!fit.IsValid()) return model;
  if (!model.IsValid()) return fit;
  DepthGaussian out;
  out.mean_mm = (1.0 - rate) * model.mean_mm + rate * fit.mean_mm;
  out.sigma_mm = (1.0 - rate) * model.sigma_mm + rate * fit.sigma_mm;
  out.weight = (1.0 - rate) * model.weight + rate * fit.weight;
  return out;
}

double OcclusionLikelihood(const cv::Mat& depth,
                           const Box& box,
                           const DepthGaussian& target,
                           int max_samples) {
  if (!target.IsValid()) return 0.0;
  const double threshold = target.mean_mm - target.sigma_mm;
  return FractionOfBox(depth, box, max_samples, [&](uint16_t d) { return d > 0 && d < threshold; });
}

double ValidDepthFraction(const cv::Mat& depth, const Box& box, int max_samples) {
  return FractionOfBox(depth, box, max_samples, [](uint16_t d) { return d > 0; });
}

double DepthAgreement(const cv::Mat& depth,
                      const Box& box,
                      const DepthGaussian& target,
                      double sigmas,
                      int max_samples) {
  if (!target.IsValid()) return 0.0;
  const double reach = sigmas * target.sigma_mm;
  return FractionOfBox(depth, box, max_samples, [&](uint16_t d) {
    return d > 0 && std::abs(d - target.mean_mm) <= reach;
  });
}

MaybeBox TightenToDepth(const cv::Mat& depth,
                        const Box& box,
                        const DepthGaussian& target,
                        const DepthModelOptions& options,
                        double context,
                        double min_fill,
                        bool skip_planes) {
  if (!target.IsValid() || !box.IsValid()) return std::nullopt;
  const Box grown{box.x - context * box.w,
                  box.y - context * box.h,
                  box.w * (1 + 2 * context),
                  box.h * (1 + 2 * context)};
  const BoxGrid grid(depth, grown, options.max_samples);
  if (grid.rect.area() == 0) return std::nullopt;
  const int step = grid.step;
  const int nx = grid.Cols();
  const int ny = grid.Rows();
  const double reach = options.agree_sigmas * target.sigma_mm;
  // A row's background: where both ends of the grown region (its outer
  // context) have the same depth, the row crosses a plane at that depth
  // (the floor a person stands on, a frontal wall). Pixels on that plane
  // are not the target even where they agree with its depth, which keeps
  // the floor at a person's feet from widening the box.
  const int end_cells = std::max(
      1, static_cast<int>(std::lround(0.5 * context / (1 + 2 * context) * nx)));
  const double plane_tolerance =
      std::max(kPlaneToleranceMm, 3.0 * KinectDepthSigmaMm(target.mean_mm));
  std::vector<double> plane(static_cast<size_t>(ny), -1.0);
  if (skip_planes) {
    std::vector<float> left, right;
    for (int cy = 0; cy < ny; ++cy) {
      const int y = grid.rect.y + cy * step;
      const uint16_t* row = depth.ptr<uint16_t>(y);
      left.clear();
      right.clear();
      for (int cx = 0; cx < end_cells; ++cx) {
        const uint16_t l = row[grid.rect.x + cx * step];
        const uint16_t r = row[grid.rect.x + (nx - 1 - cx) * step];
        if (l > 0) left.push_back(l);
        if (r > 0) right.push_back(r);
      }
      if (left.empty() || right.empty()) continue;
      const double l = Median(left), r = Median(right);
      if (std::abs(l - r) < plane_tolerance) plane[static_cast<size_t>(cy)] = 0.5 * (l + r);
    }
  }
  const cv::Mat ground = skip_planes ? GroundCells(depth, grid) : cv::Mat();
  cv::Mat agree(ny, nx, CV_8UC1, cv::Scalar(0));
  int count = 0;
  grid.ForEach(depth, [&](int x, int y, uint16_t d) {
    if (d == 0 || std::abs(d - target.mean_mm) > reach) return;
    const int cy = (y - grid.rect.y) / step;
    if (!ground.empty() && ground.at<uint8_t>(cy, (x - grid.rect.x) / step)) return;
    const double background = plane[static_cast<size_t>(cy)];
    if (background > 0 && std::abs(d - background) < plane_tolerance) return;
    agree.at<uint8_t>(cy, (x - grid.rect.x) / step) = 1;
    ++count;
  });
  const double box_cells = box.Area() / (static_cast<double>(step) * step);
  if (count == 0 || count < options.min_agreement * box_cells) return std::nullopt;
  // The run of cells around `centre` whose count reaches min_fill of the
  // biggest, bridging gaps of a few cells.
  const auto run = [min_fill](const std::vector<int>& counts, int centre) {
    const int biggest = *std::max_element(counts.begin(), counts.end());
    const int n = static_cast<int>(counts.size());
    const auto on = [&](int i) { return counts[static_cast<size_t>(i)] >= min_fill * biggest; };
    int seed = -1;
    for (int r = 0; r < n && seed < 0; ++r) {
      if (centre - r >= 0 && centre - r < n && on(centre - r)) seed = centre - r;
      else if (centre + r < n && centre + r >= 0 && on(centre + r)) seed = centre + r;
    }
    if (seed < 0) return std::pair<int, int>(0, -1);
    const int gap = std::max(2, n / 20);
    int lo = seed, hi = seed;
    for (int i = seed - 1, miss = 0; i >= 0 && miss <= gap; --i) {
      if (on(i)) lo = i, miss = 0; else ++miss;
    }
    for (int i = seed + 1, miss = 0; i < n && miss <= gap; ++i) {
      if (on(i)) hi = i, miss = 0; else ++miss;
    }
    return std::pair<int, int>(lo, hi);
  };
  std::vector<int> columns(static_cast<size_t>(nx), 0);
  for (int y = 0; y < ny; ++y) {
    const uint8_t* row = agree.ptr<uint8_t>(y);
    for (int x = 0; x < nx; ++x) columns[static_cast<size_t>(x)] += row[x];
  }
  const int cx = static_cast<int>((box.CenterX() - grid.rect.x) / step);
  const auto [x0, x1] = run(columns, cx);
  if (x1 < x0) return std::nullopt;
  std::vector<int> rows(static_cast<size_t>(ny), 0);
  for (int y = 0; y < ny; ++y) {
    const uint8_t* row = agree.ptr<uint8_t>(y);
    for (int x = x0; x <= x1; ++x) rows[static_cast<size_t>(y)] += row[x];
  }
  const int cy = static_cast<int>((box.CenterY() - grid.rect.y) / step);
  const auto [y0, y1] = run(rows, cy);
  if (y1 < y0) return std::nullopt;
  return ClipToImage(Box{static_cast<double>(grid.rect.x + x0 * step),
                         static_cast<double>(grid.rect.y + y0 * step),
                         static_cast<double>((x1 - x0 + 1) * step),
                         static_cast<double>((y1 - y0 + 1) * step)},
                     depth.cols, depth.rows);
}

Box RecentreOnDepth(const cv::Mat& depth,
                    const Box& box,
                    const DepthGaussian& target,
                    const DepthModelOptions& options) {
  // Without skipping planes: the tracker's dynamics were tuned on this
  // (skipping them here cost RGBOcc 4 points of success on the suite).
  const MaybeBox region = TightenToDepth(depth, box, target, options, options.recentre_context,
                                         0.2, /*skip_planes=*/false);
  if (!region) return box;
  const double dx = std::clamp(options.recentre_rate * (region->CenterX() - box.CenterX()),
                               -options.max_recentre * box.w,
                               options.max_recentre * box.w);
  const double dy = std::clamp(options.recentre_rate * (region->CenterY() - box.CenterY()),
                               -options.max_recentre * box.h,
                               options.max_recentre * box.h);
  return Box{box.x + dx, box.y + dy, box.w, box.h};
}

}  // namespace rgbd::tracking
