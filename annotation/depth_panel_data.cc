#include "annotation/depth_panel_data.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace rgbd::annotation {
namespace {

constexpr uint8_t kTargetTint[3] = {0, 200, 90};
constexpr uint8_t kOccluderTint[3] = {240, 90, 0};
constexpr double kTintWeight = 0.7;

uint8_t Mix(uint8_t own, uint8_t tint) {
  return static_cast<uint8_t>(std::lround((1.0 - kTintWeight) * own + kTintWeight * tint));
}

}  // namespace

double DepthPanelData::ExpectedCount(const tracking::DepthGaussian& g, double depth_mm) const {
  if (!g.IsValid()) return 0.0;
  // weight is the fraction of the box's (sampled) pixels the Gaussian holds.
  const double n = g.weight > 0.0 ? g.weight * histogram.pixels : histogram.valid;
  return g.Density(depth_mm) * n * histogram.bin_mm;
}

std::pair<double, double> DepthPanelData::RangeMm() const {
  const tracking::DepthHistogram& h = histogram;
  double lo = h.first_mm;
  double hi = h.first_mm + h.bin_mm * static_cast<double>(h.counts.size());
  for (const tracking::DepthGaussian* g : {&target, &occluder}) {
    if (!g->IsValid()) continue;
    lo = std::min(lo, g->mean_mm - 3.0 * g->sigma_mm);
    hi = std::max(hi, g->mean_mm + 3.0 * g->sigma_mm);
  }
  lo = std::max(0.0, lo - h.bin_mm);
  hi += h.bin_mm;
  return {lo, hi};
}

std::vector<std::pair<double, double>> DepthPanelData::Curve(const tracking::DepthGaussian& g,
                                                             double lo_mm, double hi_mm) const {
  std::vector<std::pair<double, double>> points;
  if (!g.IsValid()) return points;
  const double from = std::max(lo_mm, g.mean_mm - 4.0 * g.sigma_mm);
  const double to = std::min(hi_mm, g.mean_mm + 4.0 * g.sigma_mm);
  points.reserve(kDepthPanelCurveSteps + 1);
  for (int i = 0; i <= kDepthPanelCurveSteps; ++i) {
    const double mm = from + (to - from) * i / kDepthPanelCurveSteps;
    points.emplace_back(mm, ExpectedCount(g, mm));
  }
  return points;
}

DepthPanelData ComputeDepthPanelData(const cv::Mat& depth,
                                     const std::optional<tracking::Box>& box,
                                     int max_samples) {
  DepthPanelData data;
  data.histogram.bin_mm = kDepthPanelBinMm;
  if (!box || !box->IsValid()) return data;
  data.has_box = true;
  if (depth.empty() || depth.type() != CV_16UC1) return data;
  data.histogram = tracking::ComputeDepthHistogram(depth, *box, kDepthPanelBinMm, max_samples);
  if (data.histogram.valid == 0) return data;
  tracking::DepthModelOptions options;
  options.max_samples = max_samples;
  // The box is the minimal box around the visible target (drawn or proposed).
  data.target = tracking::FitVisibleTargetDepth(depth, *box, options, /*whole_surface=*/true);
  if (!data.target.IsValid()) return data;
  data.occluder = tracking::FitOccluderDepth(depth, *box, data.target, options);
  data.occlusion = tracking::OcclusionLikelihood(depth, *box, data.target, max_samples);
  return data;
}

DepthCloud ComputeDepthCloud(const tracking::RgbdFrame& frame,
                             const std::optional<tracking::Box>& box,
                             const tracking::PointCloudOptions& options) {
  DepthCloud out;
  if (!frame.camera.Check() || frame.depth.empty() || frame.depth.type() != CV_16UC1) return out;
  const DepthPanelData depth = ComputeDepthPanelData(frame.depth, box);
  out.target = depth.target;
  out.occluder = depth.occluder;
  const std::optional<tracking::DepthGaussian> target =
      out.target.IsValid() ? std::optional<tracking::DepthGaussian>(out.target) : std::nullopt;
  const bool color_fits = frame.color.empty() || (frame.color.type() == CV_8UC3 &&
                                                  frame.color.size() == frame.depth.size());
  tracking::RgbdFrame view = frame;  // shares the pixels
  if (!color_fits) view.color = cv::Mat();
  out.cloud = tracking::BuildPointCloud(view, frame.camera, box, target, options);
  return out;
}

std::vector<std::array<uint8_t, 3>> PointColors(const tracking::PointCloud& cloud,
                                                bool highlight) {
  std::vector<std::array<uint8_t, 3>> colors(cloud.rgb.size());
  for (size_t k = 0; k < colors.size(); ++k) {
    const std::array<uint8_t, 3>& c = cloud.rgb[k];
    const tracking::PointLabel label = cloud.labels[k];
    const uint8_t* tint = !highlight                                  ? nullptr
                          : label == tracking::PointLabel::kTarget   ? kTargetTint
                          : label == tracking::PointLabel::kOccluder ? kOccluderTint
                                                                     : nullptr;
    for (size_t j = 0; j < 3; ++j) colors[k][j] = tint ? Mix(c[j], tint[j]) : c[j];
  }
  return colors;
}

Eigen::Vector3d ViewFocus(const tracking::PointCloud& cloud) {
  Eigen::Vector3d focus(0.0, 0.0, 2.0);
  const int targets = cloud.Count(tracking::PointLabel::kTarget);
  if (targets > 0) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < cloud.labels.size(); ++i) {
      if (cloud.labels[i] == tracking::PointLabel::kTarget) sum += cloud.xyz[i].cast<double>();
    }
    focus = sum / targets;
  } else if (cloud.Size() > 0) {
    std::vector<float> z(cloud.xyz.size());
    std::transform(cloud.xyz.begin(), cloud.xyz.end(), z.begin(),
                   [](const Eigen::Vector3f& p) { return p.z(); });
    std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2), z.end());
    focus.z() = z[z.size() / 2];
  }
  return focus;
}

}  // namespace rgbd::annotation
