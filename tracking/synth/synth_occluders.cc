#include "tracking/synth/synth_scene_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

// What hides the target or looks like it: the static occluder, the person
// who walks in front of the target, the distractor.

namespace rgbd::tracking {
namespace synth_internal {
namespace {

Vector3d ActorCenter(const Actor& a, double t) {
  std::vector<SynthPrimitive> prims;
  a.Append(t, &prims);
  return BoundsOf(prims).Center();
}

}  // namespace
}  // namespace synth_internal

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::Vector3f;
using synth_internal::Actor;
using synth_internal::ActorCenter;
using synth_internal::Bounds;
using synth_internal::BoundsOf;
using synth_internal::Hsv;
using synth_internal::PathTrack;
using synth_internal::Pose;
using synth_internal::RandomLook;
using synth_internal::Rng;
using synth_internal::Textured;
using synth_internal::WrapAngle;
using synth_internal::Xy;
using synth_internal::kRoomBack;

// A static box between the camera and the target when it is at the middle
// of the occlusion: sized from the rays to the target's bounds over the
// occlusion window so that it hides the whole target (kFull) or its lower
// half (kPartial) for occlusion_frames frames.
void SynthScene::Impl::PlaceStaticOccluder(Rng& rng) {
  const int n = horizon;
  const bool full = spec.occlusion == SynthOcclusion::kFull;
  const int fc = std::min(OcclusionFrame(), n - 1);
  const int half_window = spec.occlusion_frames / 2;
  const int f0 = std::max(0, fc - half_window), f1 = std::min(n - 1, fc + half_window);
  std::vector<Bounds> target_bounds(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::vector<SynthPrimitive> p;
    AppendTarget(i, &p);
    target_bounds[static_cast<size_t>(i)] = BoundsOf(p);
  }
  const Vector3d cam_c = CameraPosition(fc);
  const Vector3d tgt_c = target_bounds[static_cast<size_t>(fc)].Center();
  Vector2d dir = Xy(tgt_c - cam_c);
  const double dist = dir.norm();
  dir /= std::max(dist, 1e-9);
  const Vector3d normal(dir.x(), dir.y(), 0.0);
  const Vector3d lateral(dir.y(), -dir.x(), 0.0);

  // kFull: the rays to every corner of the target's bounds over the window
  // pass through the box; kPartial: the rays to the middle of the target
  // (so it is partly hidden for about the window), below half its height.
  Vector3d center;
  double half_width = 0.3, top = 1.0;
  // Nearer the target than the camera: less parallax when the camera moves,
  // and the box blocks less of the view.
  for (double frac = full ? 0.7 : 0.6; frac >= 0.25; frac -= 0.05) {
    const Vector3d plane_point =
        Vector3d(cam_c.x(), cam_c.y(), 0.0) + frac * dist * normal;
    double lat_min = std::numeric_limits<double>::infinity(), lat_max = -lat_min;
    top = full ? 0.0 : std::numeric_limits<double>::infinity();
    for (int f = f0; f <= f1; ++f) {
      const Vector3d c = CameraPosition(f);
      const Bounds& b = target_bounds[static_cast<size_t>(f)];
      auto hit_plane = [&](const Vector3d& p, Vector3d* q) {
        const double den = (p - c).dot(normal);
        if (den <= 1e-9) return false;
        const double s = (plane_point - c).dot(normal) / den;
        if (s <= 0.0 || s >= 1.0) return false;
        *q = c + s * (p - c);
        return true;
      };
      Vector3d q;
      if (full) {
        for (int k = 0; k < 8; ++k) {
          if (!hit_plane(b.Corner(k), &q)) continue;
          const double lat = (q - plane_point).dot(lateral);
          lat_min = std::min(lat_min, lat);
          lat_max = std::max(lat_max, lat);
          top = std::max(top, q.z());
        }
      } else {
        Vector3d mid = b.Center();
        mid.z() = b.lo.z() + 0.5 * (b.hi.z() - b.lo.z());
        if (!hit_plane(mid, &q)) continue;
        const double lat = (q - plane_point).dot(lateral);
        lat_min = std::min(lat_min, lat);
        lat_max = std::max(lat_max, lat);
        top = std::min(top, q.z());
      }
    }
    if (!std::isfinite(lat_min)) lat_min = lat_max = 0.0;
    if (!std::isfinite(top)) top = 0.5;
    center = plane_point + 0.5 * (lat_min + lat_max) * lateral;
    half_width = 0.5 * (lat_max - lat_min) + (full ? 0.04 : 0.02);
    if (full) top += 0.04;
    // Keep it clear of the target's path and of the camera.
    bool clear = true;
    for (int f = 0; f < n && clear; ++f) {
      const Bounds& b = target_bounds[static_cast<size_t>(f)];
      const Vector2d d = Xy(b.Center() - center);
      const double along = std::abs(d.dot(dir)),
                   side = std::abs(d.x() * lateral.x() + d.y() * lateral.y());
      const double r = b.FloorRadius();
      if (along < 0.2 + r && side < half_width + r) clear = false;
      const Vector2d dc = Xy(CameraPosition(f) - center);
      if (std::abs(dc.dot(dir)) < 0.5 &&
          std::abs(dc.x() * lateral.x() + dc.y() * lateral.y()) < half_width + 0.3) {
        clear = false;
      }
    }
    if (clear) break;
  }
  Vector3f color;
  SynthMaterial m;
  if (spec.occluder_like_target) {
    color = target.look.MainColor(spec.target);
    m = Textured(color, color * 0.92f, SynthTexture::kNoise, 0.3f);
  } else {
    color = Hsv(rng.Uniform(0.04, 0.12), rng.Uniform(0.3, 0.6), rng.Uniform(0.3, 0.7));
    m = Textured(color, color * 0.75f, SynthTexture::kPlanks, 0.2f);
  }
  Matrix3d r;
  r.col(0) = lateral;
  r.col(1) = normal;
  r.col(2) = Vector3d::UnitZ();
  statics.push_back(SynthBox(Pose(center + Vector3d(0, 0, 0.5 * top), r),
                             {half_width, 0.15, 0.5 * top},
                             m,
                             kSynthOccluderId));
}

// A person with a backpack who walks slowly across in front of the target
// and passes its line of sight at occlusion_time_s, at a speed relative to
// the target such that the occlusion, from first contact until the target
// is clear again, lasts about occlusion_frames frames.
void SynthScene::Impl::PlaceWalker(Rng& rng) {
  const int n = horizon;
  const int fc = std::min(OcclusionFrame(), n - 1);
  const double tc = Time(fc);
  const Vector3d cam_c = CameraPosition(fc);
  const Vector3d tgt_c = ActorCenter(target, tc);
  Vector2d dir = Xy(tgt_c - cam_c);
  const double dist = dir.norm();
  dir /= std::max(dist, 1e-9);
  const Vector2d lateral(dir.y(), -dir.x());  // to the right
  auto bearing = [&](int f) {
    const Vector2d d = Xy(ActorCenter(target, Time(f)) - CameraPosition(f));
    return std::atan2(d.x(), d.y());
  };
  const int fa = std::max(0, fc - 3), fb = std::min(n - 1, fc + 3);
  const double omega_t =
      fb > fa ? WrapAngle(bearing(fb) - bearing(fa)) / (Time(fb) - Time(fa)) : 0.0;
  // Angular width of the target at fc.
  std::vector<SynthPrimitive> prims;
  AppendTarget(fc, &prims);
  const Bounds b = BoundsOf(prims);
  double amin = 1e9, amax = -1e9;
  for (int k = 0; k < 8; ++k) {
    const Vector2d d = Xy(b.Corner(k) - cam_c);
    const double a = std::atan2(d.x() * lateral.x() + d.y() * lateral.y(), d.dot(dir));
    amin = std::min(amin, a);
    amax = std::max(amax, a);
  }
  // The walker's own width in profile (stride and backpack), from a trial
  // walk: the occlusion lasts while the angular gap closes over both widths.
  Actor probe;
  probe.kind = SynthTargetKind::kHuman;
  probe.backpack = true;
  probe.path = PathTrack({Vector3d(0, 0, 0), Vector3d(0, 10, 0)});
  probe.speed = 0.5;
  double walker_width = 0.0;
  for (int k = 0; k < 12; ++k) {
    std::vector<SynthPrimitive> q;
    probe.Append(0.15 * k, &q);
    const Bounds pb = BoundsOf(q);
    walker_width = std::max(walker_width, pb.hi.y() - pb.lo.y());
  }
  const double frac0 = 0.7;
  const double omega_rel = ((amax - amin) + walker_width / (frac0 * dist)) /
                           (spec.occlusion_frames / spec.fps);
  double omega_o = omega_t + rng.Sign() * omega_rel;
  if (std::abs(omega_t - omega_rel) < std::abs(omega_t + omega_rel))
    omega_o = omega_t - omega_rel;
  if (std::abs(omega_t + omega_rel) < std::abs(omega_o)) omega_o = omega_t + omega_rel;

  Actor w;
  w.kind = SynthTargetKind::kHuman;
  w.scale = 1.0;
  w.backpack = true;
  w.id = kSynthOccluderId;
  w.phase = rng.Uniform(0, 10);
  w.look = RandomLook(rng, rng.Chance(0.5));
  if (spec.occluder_like_target) {
    if (spec.target == SynthTargetKind::kHuman) {
      w.look.shirt = w.look.sleeves = target.look.shirt;
      w.look.trousers = target.look.trousers;
    } else {
      const Vector3f c = target.look.MainColor(spec.target);
      w.look.shirt = w.look.sleeves = Textured(c, c * 0.9f, SynthTexture::kNoise, 0.15f);
      w.look.bag = w.look.shirt;
    }
  }
  for (double frac = frac0; frac >= 0.3; frac -= 0.1) {
    const Vector2d o = Xy(cam_c) + frac * dist * dir;
    double v = omega_o * frac * dist;                  // along `lateral`
    if (std::abs(v) < 0.08) v = v < 0 ? -0.08 : 0.08;  // shuffling at least
    const double duration = Time(n - 1) + 1.0;
    // Long enough that the walker never brakes within the sequence.
    const double sign = v < 0.0 ? -1.0 : 1.0;
    const Vector2d start = o - v * tc * lateral;
    const Vector2d end = o + (v * (duration - tc) + sign * 1.0) * lateral;
    w.path =
        PathTrack({Vector3d(start.x(), start.y(), 0.0), Vector3d(end.x(), end.y(), 0.0)});
    w.speed = std::abs(v);
    bool clear = true;
    for (int f = 0; f < n && clear; f += 2) {
      std::vector<SynthPrimitive> a, c;
      AppendTarget(f, &a);
      w.Append(Time(f), &c);
      const Bounds ba = BoundsOf(a), bc = BoundsOf(c);
      if ((Xy(ba.Center()) - Xy(bc.Center())).norm() <
          0.8 * (ba.FloorRadius() + bc.FloorRadius()) + 0.1)
        clear = false;
    }
    if (clear) break;
  }
  walker = w;
}

// The distractor looks like the target and moves on the target's path moved
// farther away, so that it can pass behind the target but never in front.
void SynthScene::Impl::PlaceDistractor() {
  Actor d = target;
  d.id = kSynthDistractorId;
  d.phase = target.phase + 2.7;
  std::vector<Vector3d> pts = spec.path;
  if (pts.empty()) pts = {Vector3d(-1.5, 3.0, 1.0), Vector3d(1.5, 3.0, 1.0)};
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const Vector3d& p : pts) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  if (pts.size() == 1) {  // a standing target: walk across behind it
    pts = {pts[0] + Vector3d(-1.6, 0, 0), pts[0] + Vector3d(1.6, 0, 0)};
    xmin -= 1.6;
    xmax += 1.6;
    if (d.speed <= 0.0) d.speed = 0.8;
  }
  const bool lateral = xmax - xmin >= ymax - ymin;
  double shift = std::min((ymax - ymin) + 1.2, kRoomBack - 0.5 - ymax);
  if (spec.distractor_depth == SynthDistractorDepth::kNear) {
    // Close behind, or close in front when the back wall is near.
    shift = kRoomBack - 0.5 - ymax >= 0.4 ? 0.4 : -0.4;
  } else if (spec.distractor_depth == SynthDistractorDepth::kInFront && ymin >= 1.5) {
    // Half-way to the camera, not nearer than 0.8 m to it.
    shift = -std::min(0.5 * ymin, ymin - 0.8);
  }
  if (lateral) std::reverse(pts.begin(), pts.end());  // crosses the target in the image
  for (Vector3d& p : pts) {
    p.y() += shift;
    if (!lateral) p.x() += (p.x() > 0 ? -1.0 : 1.0);
  }
  d.path = PathTrack(pts);
  distractor = d;
}

}  // namespace rgbd::tracking
