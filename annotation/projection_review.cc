#include "annotation/projection_review.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tracking/core/text_io.h"

namespace rgbd::annotation {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

bool ProjectionReviewOptions::Check() const {
  return max_behind_share > 0.0 && max_behind_share <= 1.0 && min_measured_points >= 1 &&
         max_rotation_deg > 0.0 && max_translation_m > 0.0;
}

std::vector<ReviewFlag> ReviewProjection(const tracking::ProjectJobResult& result,
                                         const ProjectionReviewOptions& options) {
  if (!options.Check()) throw std::invalid_argument("ReviewProjection: invalid options");
  const std::size_t n = result.frames.size();
  if (result.poses.size() != n) {
    throw std::invalid_argument("ReviewProjection: frames and poses differ in length");
  }
  std::vector<ReviewFlag> flags;
  for (std::size_t i = 0; i < n; ++i) {
    const int frame = static_cast<int>(i);
    const tracking::ProjectedObject& p = result.frames[i];
    if (result.poses[i] && p.box && p.measured_points >= options.min_measured_points) {
      const double share = static_cast<double>(p.behind_points) / p.measured_points;
      if (share > options.max_behind_share) {
        flags.push_back({frame,
                         FlagKind::kProjectionDepth,
                         tracking::FormatDoubles(
                             "%.0f %% of the projected points with depth lie in front of "
                             "the measured surface (%.0f of %.0f points)",
                             100.0 * share,
                             p.behind_points,
                             p.measured_points) +
                             tracking::FormatDoubles("; the bound is %.0f %%",
                                                     100.0 * options.max_behind_share),
                         FlagStatus::kOpen});
      }
    }
    if (i == 0 || !result.poses[i] || !result.poses[i - 1]) continue;
    const Eigen::Isometry3d step = result.poses[i - 1]->inverse() * *result.poses[i];
    const double angle_deg = Eigen::AngleAxisd(step.rotation()).angle() * 180.0 / kPi;
    const double moved_m = step.translation().norm();
    if (angle_deg > options.max_rotation_deg || moved_m > options.max_translation_m) {
      flags.push_back({frame,
                       FlagKind::kFastCamera,
                       tracking::FormatDoubles(
                           "the camera turned %.1f degrees and moved %.1f cm since the "
                           "previous frame",
                           angle_deg,
                           100.0 * moved_m) +
                           tracking::FormatDoubles(" (bounds %.1f degrees, %.1f cm)",
                                                   options.max_rotation_deg,
                                                   100.0 * options.max_translation_m),
                       FlagStatus::kOpen});
    }
  }
  return flags;
}

}  // namespace rgbd::annotation
