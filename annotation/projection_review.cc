#include "annotation/projection_review.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace rgbd::annotation {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
  char text[200];
  std::snprintf(text, sizeof(text), format, a, b, c);
  return text;
}

}  // namespace

bool ProjectionReviewOptions::Check() const {
  return max_behind_share > 0.0 && max_behind_share <= 1.0 && min_measured_points >= 1 &&
         max_rotation_deg > 0.0 && max_translation_m > 0.0;
}

std::vector<ReviewFlag> ReviewProjection(const tracking::ProjectJobResult& result,
                                         const ProjectionReviewOptions& options) {
  if (!options.Check()) throw std::invalid_argument("ReviewProjection: invalid options");
  const std::size_t n = result.frames.size();
  if (result.has_pose.size() != n || result.poses.size() != n) {
    throw std::invalid_argument(
        "ReviewProjection: frames, has_pose and poses differ in length");
  }
  std::vector<ReviewFlag> flags;
  for (std::size_t i = 0; i < n; ++i) {
    const int frame = static_cast<int>(i);
    const tracking::ProjectedObject& p = result.frames[i];
    if (result.has_pose[i] && p.box && p.measured_points >= options.min_measured_points) {
      const double share = static_cast<double>(p.behind_points) / p.measured_points;
      if (share > options.max_behind_share) {
        flags.push_back(
            {frame,
             FlagKind::kProjectionDepth,
             Format("%.0f %% of the projected points with depth lie in front of "
                    "the measured surface (%.0f of %.0f points)",
                    100.0 * share,
                    p.behind_points,
                    p.measured_points) +
                 Format("; the bound is %.0f %%", 100.0 * options.max_behind_share),
             FlagStatus::kOpen});
      }
    }
    if (i == 0 || !result.poses[i] || !result.poses[i - 1]) continue;
    const Eigen::Isometry3d step = result.poses[i - 1]->inverse() * *result.poses[i];
    const double angle_deg = Eigen::AngleAxisd(step.rotation()).angle() * 180.0 / kPi;
    const double moved_m = step.translation().norm();
    if (angle_deg > options.max_rotation_deg || moved_m > options.max_translation_m) {
      flags.push_back(
          {frame,
           FlagKind::kFastCamera,
           Format("the camera turned %.1f degrees and moved %.1f cm since the "
                  "previous frame",
                  angle_deg,
                  100.0 * moved_m) +
               Format(" (bounds %.1f degrees, %.1f cm)",
                      options.max_rotation_deg,
                      100.0 * options.max_translation_m),
           FlagStatus::kOpen});
    }
  }
  return flags;
}

}  // namespace rgbd::annotation
