#include "tracking/synth/synth_scene.h"

#include <cmath>
#include <string>
#include <vector>

#include "tracking/synth/synth_scene_internal.h"

// The spec's checks, its declared categories and the same scene at another
// image size.

namespace rgbd::tracking {

using Eigen::Vector3d;
using synth_internal::kRoomBack;
using synth_internal::kRoomFront;
using synth_internal::kRoomHalfWidth;
using synth_internal::kRoomHeight;

bool SynthCameraMotion::IsStatic() const {
  return pan_amplitude_deg == 0.0 && dolly_amplitude.isZero() && follow == 0.0 &&
         shake_deg == 0.0;
}

bool SynthCameraMotion::Check() const {
  return position.allFinite() && std::isfinite(yaw_deg) && std::abs(pitch_deg) < 80.0 &&
         pan_amplitude_deg >= 0.0 && pan_amplitude_deg <= 90.0 && pan_period_s > 0.0 &&
         dolly_amplitude.allFinite() && dolly_amplitude.norm() <= 3.0 &&
         dolly_period_s > 0.0 && follow >= 0.0 && follow <= 1.0 && shake_deg >= 0.0 &&
         shake_deg <= 10.0;
}

bool SynthSpec::Check() const {
  if (name.empty() || num_frames < 1 || num_frames > 100000 || !(fps > 0.0) ||
      fps > 1000.0)
    return false;
  if (!camera.Check() || !(target_scale >= 0.05 && target_scale <= 5.0)) return false;
  if (!(target_speed >= 0.0 && target_speed <= 20.0)) return false;
  for (const Vector3d& p : path) {
    if (!p.allFinite() || std::abs(p.x()) > kRoomHalfWidth - 0.2 ||
        p.y() < kRoomFront + 0.3 || p.y() > kRoomBack - 0.2 || p.z() < 0.0 ||
        p.z() > kRoomHeight - 0.1) {
      return false;
    }
  }
  if (!std::isfinite(spin_deg_per_s) || !std::isfinite(tumble_deg_per_s)) return false;
  if (!(bounce_height_m >= 0.0 && bounce_height_m < 2.0 && bounce_period_s > 0.0))
    return false;
  if (!(occlusion_time_s >= 0.0 && occlusion_time_s <= 3600.0) || occlusion_frames < 1 ||
      occlusion_frames > 100000) {
    return false;
  }
  if (clutter < 0 || clutter > 40) return false;
  if (!(dark_target_gain > 0.0 && dark_target_gain <= 1.0) ||
      !(target_depth_dropout >= 0.0 && target_depth_dropout <= 1.0) ||
      !(motion_blur >= 0.0 && motion_blur <= 1.0) || motion_blur_samples < 2 ||
      motion_blur_samples > 16) {
    return false;
  }
  if (!(illumination_change >= 0.0 && illumination_change <= 0.9 &&
        illumination_period_s > 0.0))
    return false;
  return camera_motion.Check() && depth_noise.Check() && color_noise.Check();
}

std::vector<std::string> SynthSpec::Categories() const {
  std::vector<std::string> c;
  switch (target) {
    case SynthTargetKind::kHuman:
      c.push_back("human");
      break;
    case SynthTargetKind::kAnimal:
      c.push_back("animal");
      break;
    case SynthTargetKind::kRigid:
      c.push_back("rigid");
      break;
  }
  if (expected_size != SynthSizeClass::kAuto)
    c.push_back(expected_size == SynthSizeClass::kLarge ? "large" : "small");
  if (expected_speed != SynthSpeedClass::kAuto)
    c.push_back(expected_speed == SynthSpeedClass::kFast ? "fast" : "slow");
  c.push_back(occlusion == SynthOcclusion::kNone ? "no_occlusion" : "occlusion");
  c.push_back(camera_motion.IsStatic() ? "passive" : "active");
  return c;
}

SynthSpec SynthSpec::WithImageSize(int width, int height) const {
  SynthSpec s = *this;
  const double sx = static_cast<double>(width) / camera.width;
  const double sy = static_cast<double>(height) / camera.height;
  // Pixel centres sit at integer coordinates: scale about the image corner.
  s.camera.fx = camera.fx * sx;
  s.camera.fy = camera.fy * sy;
  s.camera.cx = (camera.cx + 0.5) * sx - 0.5;
  s.camera.cy = (camera.cy + 0.5) * sy - 0.5;
  s.camera.width = width;
  s.camera.height = height;
  return s;
}

}  // namespace rgbd::tracking
