#include "tracking/synth/synth_scene_internal.h"

#include <cmath>
#include <vector>

// The camera's pose per frame: panning, dolly, following the target and
// hand-held shake.

namespace rgbd::tracking {
namespace synth_internal {
namespace {

// Camera orientation from yaw (right positive), pitch (down positive) and
// roll: columns are the camera's x (right), y (down) and z (forward).
Matrix3d CameraRotation(double yaw, double pitch, double roll) {
  const Vector3d f(
      std::sin(yaw) * std::cos(pitch), std::cos(yaw) * std::cos(pitch), -std::sin(pitch));
  const Vector3d r0(std::cos(yaw), -std::sin(yaw), 0.0);
  const Vector3d d0 = f.cross(r0);
  Matrix3d m;
  m.col(0) = std::cos(roll) * r0 + std::sin(roll) * d0;
  m.col(1) = -std::sin(roll) * r0 + std::cos(roll) * d0;
  m.col(2) = f;
  return m;
}

}  // namespace

double WrapAngle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

}  // namespace synth_internal

using Eigen::Isometry3d;
using Eigen::Vector3d;
using synth_internal::CameraRotation;
using synth_internal::Rng;
using synth_internal::WrapAngle;
using synth_internal::kDeg;
using synth_internal::kPi;

void SynthScene::Impl::BuildCamera(Rng& rng) {
  const SynthCameraMotion& m = spec.camera_motion;
  const int n = horizon;
  // Hand-held jitter: three incommensurate sinusoids per axis.
  struct Wave {
    double amplitude, frequency, phase;
  };
  std::vector<Wave> shake[3];
  for (auto& axis : shake) {
    for (int k = 0; k < 3; ++k) {
      axis.push_back({m.shake_deg * kDeg * rng.Uniform(0.4, 0.8),
                      rng.Uniform(0.4, 2.5),
                      rng.Uniform(0, 2 * kPi)});
    }
  }
  auto jitter = [&](int axis, double t) {
    double v = 0.0;
    for (const Wave& w : shake[axis])
      v += w.amplitude * std::sin(2 * kPi * w.frequency * t + w.phase);
    return v;
  };
  camera_from_world.resize(static_cast<size_t>(n));
  double follow_yaw = 0.0, follow_pitch = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = Time(i);
    const Vector3d position =
        m.position + m.dolly_amplitude * std::sin(2 * kPi * t / m.dolly_period_s);
    const double base_yaw = m.yaw_deg * kDeg + m.pan_amplitude_deg * kDeg *
                                                   std::sin(2 * kPi * t / m.pan_period_s);
    const double base_pitch = m.pitch_deg * kDeg;
    if (m.follow > 0.0) {
      const Vector3d d = target.Center(t) - position;
      const double bearing = std::atan2(d.x(), d.y());
      const double elevation = std::atan2(-d.z(), std::hypot(d.x(), d.y()));
      if (i == 0) {
        follow_yaw = WrapAngle(bearing - base_yaw);
        follow_pitch = elevation - base_pitch;
      } else {
        follow_yaw += m.follow * WrapAngle(bearing - base_yaw - follow_yaw);
        follow_pitch += m.follow * (elevation - base_pitch - follow_pitch);
      }
    }
    Isometry3d world_from_camera = Isometry3d::Identity();
    world_from_camera.linear() = CameraRotation(base_yaw + follow_yaw + jitter(0, t),
                                                base_pitch + follow_pitch + jitter(1, t),
                                                0.5 * jitter(2, t));
    world_from_camera.translation() = position;
    camera_from_world[static_cast<size_t>(i)] = world_from_camera.inverse();
  }
}

}  // namespace rgbd::tracking
