#include "tracking/project/time_offset.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace rgbd::tracking {
namespace {

struct PreparedPair {
  std::vector<Eigen::Vector3d> points;  // of the first frame, its camera's coordinates
  cv::Mat second;
  int64_t first_us = 0;
  int64_t second_us = 0;
};

// Sum of the costs and count of the compared points of one pair at one
// offset; false when a pose is missing.
bool PairCost(const PreparedPair& pair,
              const std::vector<TimedPose>& trajectory,
              const Intrinsics& camera,
              double offset_s,
              const TimeOffsetOptions& options,
              double* sum,
              int* count) {
  PoseInterpolationOptions interpolation = options.interpolation;
  interpolation.time_offset_s = offset_s;
  const std::optional<Eigen::Isometry3d> a = InterpolatePose(trajectory, pair.first_us, interpolation);
  const std::optional<Eigen::Isometry3d> b =
      InterpolatePose(trajectory, pair.second_us, interpolation);
  if (!a || !b) return false;
  const Eigen::Isometry3d second_from_first = b->inverse() * *a;
  for (const Eigen::Vector3d& p : pair.points) {
    const Eigen::Vector3d q = second_from_first * p;
    if (q.z() < 0.1) continue;
    const Eigen::Vector2d uv = camera.Project(q);
    const long u = std::lround(uv.x());
    const long v = std::lround(uv.y());
    if (u < 0 || v < 0 || u >= pair.second.cols || v >= pair.second.rows) continue;
    const uint16_t d = pair.second.at<uint16_t>(static_cast<int>(v), static_cast<int>(u));
    if (d == 0 || d > options.max_depth_m * 1000.0) continue;
    const double tau = options.tolerance_m + options.tolerance_per_m * q.z();
    const double r = (d / 1000.0 - q.z()) / tau;
    *sum += std::min(r * r, 1.0);
    ++*count;
  }
  return true;
}

}  // namespace

bool TimeOffsetOptions::Check() const {
  return std::isfinite(min_offset_s) && std::isfinite(max_offset_s) &&
         min_offset_s <= max_offset_s && step_s > 0.0 &&
         (max_offset_s - min_offset_s) / step_s <= 10000.0 && pixel_stride >= 1 &&
         tolerance_m > 0.0 && tolerance_per_m >= 0.0 && max_depth_m > 0.0 &&
         interpolation.Check();
}

TimeOffsetEstimate EstimateTimeOffset(
    const std::vector<std::pair<TimedDepth, TimedDepth>>& pairs,
    const std::vector<TimedPose>& trajectory,
    const Intrinsics& camera,
    const TimeOffsetOptions& options) {
  if (!options.Check()) throw std::invalid_argument("EstimateTimeOffset: invalid options");
  TimeOffsetEstimate estimate;
  const int steps =
      static_cast<int>(std::floor((options.max_offset_s - options.min_offset_s) / options.step_s +
                                  1e-9)) + 1;
  for (int i = 0; i < steps; ++i) {
    estimate.offsets_s.push_back(options.min_offset_s + i * options.step_s);
  }

  std::vector<PreparedPair> prepared;
  for (const auto& [first, second] : pairs) {
    for (const cv::Mat* depth : {&first.depth, &second.depth}) {
      if (depth->type() != CV_16UC1 || depth->cols != camera.width ||
          depth->rows != camera.height) {
        throw std::invalid_argument(
            "EstimateTimeOffset: depth must be CV_16UC1 of the intrinsics' size");
      }
    }
    // Only pairs with poses at both ends of the range: otherwise the mean
    // would be over different pairs at different offsets.
    PoseInterpolationOptions at = options.interpolation;
    bool posed = true;
    for (double offset : {estimate.offsets_s.front(), estimate.offsets_s.back()}) {
      at.time_offset_s = offset;
      posed = posed && InterpolatePose(trajectory, first.time_us, at) &&
              InterpolatePose(trajectory, second.time_us, at);
    }
    if (!posed) continue;
    PreparedPair p;
    p.second = second.depth;
    p.first_us = first.time_us;
    p.second_us = second.time_us;
    for (int v = 0; v < first.depth.rows; v += options.pixel_stride) {
      const uint16_t* row = first.depth.ptr<uint16_t>(v);
      for (int u = 0; u < first.depth.cols; u += options.pixel_stride) {
        if (row[u] == 0 || row[u] > options.max_depth_m * 1000.0) continue;
        const double z = row[u] / 1000.0;
        p.points.push_back(camera.BackProject(u, v, z));
      }
    }
    if (!p.points.empty()) prepared.push_back(std::move(p));
  }
  estimate.pairs_used = static_cast<int>(prepared.size());
  if (prepared.empty()) return estimate;

  // Each pair weighs the same, whatever its number of compared points.
  for (double offset : estimate.offsets_s) {
    double total = 0.0;
    int used = 0;
    for (const PreparedPair& pair : prepared) {
      double sum = 0.0;
      int count = 0;
      if (!PairCost(pair, trajectory, camera, offset, options, &sum, &count) || count == 0) {
        continue;
      }
      total += sum / count;
      ++used;
    }
    estimate.costs.push_back(used > 0 ? total / used : 1.0);
  }
  const auto best = std::min_element(estimate.costs.begin(), estimate.costs.end());
  const std::size_t i = static_cast<std::size_t>(best - estimate.costs.begin());
  estimate.offset_s = estimate.offsets_s[i];
  if (i > 0 && i + 1 < estimate.costs.size()) {
    const double c0 = estimate.costs[i - 1];
    const double c1 = estimate.costs[i];
    const double c2 = estimate.costs[i + 1];
    const double curvature = c0 - 2.0 * c1 + c2;
    if (curvature > 0.0) {
      estimate.offset_s += 0.5 * options.step_s * (c0 - c2) / curvature;
    }
  }
  estimate.found = true;
  return estimate;
}

}  // namespace rgbd::tracking
