#pragma once

// Internal to tracking/synth, not part of the API (include
// tracking/synth/synth_scene.h): what SynthScene's source files share, the
// look of actors (synth_look.cc), the actors themselves (synth_actor.cc),
// the room and clutter (synth_room.cc), the camera trajectory
// (synth_camera_trajectory.cc), the occluders and the distractor
// (synth_occluders.cc) and the scene (synth_scene.cc).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracking/synth/synth_render.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd::tracking {
namespace synth_internal {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Room extents (metres, room coordinates).
constexpr double kRoomHalfWidth = 3.2;
constexpr double kRoomBack = 5.5;
constexpr double kRoomFront = -1.5;
constexpr double kRoomHeight = 2.7;

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::Vector3f;

// Deterministic random numbers. std::mt19937_64 is fully specified by the
// standard, but the standard distributions are not (libstdc++ and libc++
// differ), so the conversions to doubles are done here.
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Uniform(double a, double b) { return a + (b - a) * Uniform(); }
  int Int(int lo, int hi) {  // inclusive
    const int n = hi - lo + 1;
    return lo + std::min(n - 1, static_cast<int>(Uniform() * n));
  }
  bool Chance(double p) { return Uniform() < p; }
  double Sign() { return Chance(0.5) ? 1.0 : -1.0; }
  template <typename T>
  const T& Pick(const std::vector<T>& v) {
    return v[static_cast<size_t>(Int(0, static_cast<int>(v.size()) - 1))];
  }

 private:
  std::mt19937_64 engine_;
};

// Colours and materials (synth_look.cc). Colours are chosen in display
// (gamma) space and stored linear.
Vector3f Linear(double r, double g, double b);
Vector3f Hsv(double h, double s, double v);
SynthMaterial Plain(const Vector3f& c);
SynthMaterial Textured(const Vector3f& c1,
                       const Vector3f& c2,
                       SynthTexture tex,
                       float scale);

inline Isometry3d Pose(const Vector3d& t, const Matrix3d& r = Matrix3d::Identity()) {
  Isometry3d p = Isometry3d::Identity();
  p.linear() = r;
  p.translation() = t;
  return p;
}

inline Matrix3d RotZ(double a) {
  return Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix();
}

inline Vector2d Xy(const Vector3d& v) { return {v.x(), v.y()}; }

// Wraps an angle to [-pi, pi] (synth_camera_trajectory.cc).
double WrapAngle(double a);

// A smooth path through waypoints (Catmull-Rom), parametrised by arc length.
class PathTrack {
 public:
  PathTrack() = default;
  explicit PathTrack(const std::vector<Vector3d>& w) {
    if (w.empty()) return;
    if (w.size() == 1) {
      points_ = {w[0]};
      cumulative_ = {0.0};
      return;
    }
    constexpr int kSamples = 40;
    const size_t n = w.size();
    for (size_t i = 0; i + 1 < n; ++i) {
      const Vector3d p1 = w[i], p2 = w[i + 1];
      const Vector3d p0 = i > 0 ? w[i - 1] : 2.0 * p1 - p2;
      const Vector3d p3 = i + 2 < n ? w[i + 2] : 2.0 * p2 - p1;
      for (int k = 0; k < kSamples; ++k) {
        const double u = static_cast<double>(k) / kSamples;
        const double u2 = u * u, u3 = u2 * u;
        points_.push_back(0.5 * ((2.0 * p1) + (-p0 + p2) * u +
                                 (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * u2 +
                                 (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * u3));
      }
    }
    points_.push_back(w.back());
    cumulative_.assign(points_.size(), 0.0);
    for (size_t i = 1; i < points_.size(); ++i) {
      cumulative_[i] = cumulative_[i - 1] + (points_[i] - points_[i - 1]).norm();
    }
    tangents_.resize(points_.size());
    for (size_t i = 0; i < points_.size(); ++i) {
      const Vector3d a = points_[i > 0 ? i - 1 : 0];
      const Vector3d b = points_[std::min(i + 1, points_.size() - 1)];
      Vector3d t = b - a;
      t.z() = 0.0;
      tangents_[i] = t.norm() > 1e-12 ? Vector3d(t.normalized()) : Vector3d::UnitY();
    }
  }

  double Length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  bool Empty() const { return points_.empty(); }

  Vector3d At(double s) const {
    if (points_.size() == 1) return points_[0];
    size_t i;
    double f;
    Locate(s, &i, &f);
    return points_[i] + f * (points_[i + 1] - points_[i]);
  }
  // Unit direction of travel on the floor plane.
  Vector3d Tangent(double s) const {
    if (points_.size() < 2) return Vector3d::UnitY();
    size_t i;
    double f;
    Locate(s, &i, &f);
    const Vector3d t = (1.0 - f) * tangents_[i] + f * tangents_[i + 1];
    return t.norm() > 1e-12 ? Vector3d(t.normalized()) : tangents_[i];
  }

 private:
  void Locate(double s, size_t* i, double* f) const {
    s = std::clamp(s, 0.0, Length());
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
    size_t k =
        static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - cumulative_.begin()) - 1));
    k = std::min(k, points_.size() - 2);
    const double len = cumulative_[k + 1] - cumulative_[k];
    *i = k;
    *f = len > 1e-12 ? std::clamp((s - cumulative_[k]) / len, 0.0, 1.0) : 0.0;
  }

  std::vector<Vector3d> points_;
  std::vector<double> cumulative_;
  std::vector<Vector3d> tangents_;
};

// How a person, animal or object looks.
struct Look {
  SynthMaterial skin, hair, shirt, sleeves, trousers, shoes, bag;  // people
  SynthMaterial coat, coat2, dark;                                 // animals
  SynthMaterial main, second;                                      // objects
  bool long_sleeves = true;
  // The colour an occluder "like the target" copies.
  Vector3f MainColor(SynthTargetKind kind) const {
    switch (kind) {
      case SynthTargetKind::kHuman:
        return shirt.color;
      case SynthTargetKind::kAnimal:
        return coat.color;
      case SynthTargetKind::kRigid:
        return main.color;
    }
    return main.color;
  }
};

// A random look (synth_look.cc); `textured` patterns the clothes, coat or
// object.
Look RandomLook(Rng& rng, bool textured);

// Something that moves along a path: the target, the distractor, the
// person who occludes gradually.
struct Actor {
  SynthTargetKind kind = SynthTargetKind::kHuman;
  SynthRigidShape shape = SynthRigidShape::kBox;
  double scale = 1.0;
  Look look;
  PathTrack path;
  double speed = 0.0;
  double spin = 0.0, tumble = 0.0;  // rad/s
  double bounce_height = 0.0, bounce_period = 1.0;
  double phase = 0.0;  // offsets the idle motion between actors
  bool backpack = false;
  uint16_t id = kSynthTargetId;

  // Distance along the path at time t: full speed, then a smooth stop over
  // the last kBrake metres (constant deceleration), so that the gait winds
  // down instead of snapping from mid-stride to standing.
  static constexpr double kBrake = 0.35;
  double Travelled(double t) const {
    const double length = path.Length();
    if (speed <= 0.0 || length <= 0.0) return 0.0;
    const double brake = std::min(kBrake, 0.5 * length);
    const double tb = (length - brake) / speed;
    if (t <= tb) return std::max(0.0, speed * t);
    const double tau = std::min(t - tb, 2.0 * brake / speed);
    return length - brake + speed * tau - speed * speed * tau * tau / (4.0 * brake);
  }
  // Current speed / cruising speed, in [0, 1]: weights walking against idle
  // motion.
  double Gait(double t) const {
    const double length = path.Length();
    if (speed <= 0.0 || length <= 0.0) return 0.0;
    const double brake = std::min(kBrake, 0.5 * length);
    const double tb = (length - brake) / speed;
    if (t <= tb) return 1.0;
    return std::max(0.0, 1.0 - (t - tb) * speed / (2.0 * brake));
  }
  Vector3d Forward(double t) const {
    if (path.Length() <= 0.0) return -Vector3d::UnitY();  // stands facing the camera
    return path.Tangent(Travelled(t));
  }
  // Where the actor is, on the floor (people, animals) or its centre.
  Vector3d Position(double t) const { return path.At(Travelled(t)); }
  // A point in the middle of the body, for aiming a camera.
  Vector3d Center(double t) const {
    Vector3d p = Position(t);
    switch (kind) {
      case SynthTargetKind::kHuman:
        p.z() = 0.95 * scale;
        break;
      case SynthTargetKind::kAnimal:
        p.z() = 0.4 * scale;
        break;
      case SynthTargetKind::kRigid:
        break;
    }
    return p;
  }

  void Append(double t, std::vector<SynthPrimitive>* out) const;

 private:
  void AppendHuman(double t, std::vector<SynthPrimitive>* out) const;
  void AppendAnimal(double t, std::vector<SynthPrimitive>* out) const;
  void AppendRigid(double t, std::vector<SynthPrimitive>* out) const;
};

// Axis-aligned world bounds of primitives (conservative).
struct Bounds {
  Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity());
  Vector3d hi = Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void Add(const SynthPrimitive& p) {
    Vector3d e;
    switch (p.shape) {
      case SynthShape::kCapsule:
        e = {p.size.x(), p.size.x(), p.size.z() + p.size.x()};
        break;
      case SynthShape::kCylinder:
        e = {p.size.x(), p.size.x(), p.size.z()};
        break;
      case SynthShape::kQuad:
        e = {p.size.x(), p.size.y(), 0.0};
        break;
      default:
        e = p.size;
        break;
    }
    const Vector3d half = p.pose.linear().cwiseAbs() * e;
    lo = lo.cwiseMin(p.pose.translation() - half);
    hi = hi.cwiseMax(p.pose.translation() + half);
  }
  Vector3d Center() const { return 0.5 * (lo + hi); }
  // Radius of the footprint on the floor.
  double FloorRadius() const {
    return 0.5 * Vector2d(hi.x() - lo.x(), hi.y() - lo.y()).norm();
  }
  Vector3d Corner(int i) const {
    return {
        (i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z()};
  }
};

Bounds BoundsOf(const std::vector<SynthPrimitive>& prims);  // synth_actor.cc

// The room: floor, walls, ceiling and decor, all with the room's id
// (synth_room.cc).
void BuildRoom(Rng& rng, std::vector<SynthPrimitive>* out);

}  // namespace synth_internal

// Defined here so that its parts can be built in separate files:
// BuildCamera in synth_camera_trajectory.cc, PlaceStaticOccluder,
// PlaceWalker and PlaceDistractor in synth_occluders.cc, PlaceClutter in
// synth_room.cc.
struct SynthScene::Impl {
  SynthSpec spec;
  std::vector<SynthPrimitive> statics;  // room, furniture, a static occluder
  synth_internal::Actor target;
  std::optional<synth_internal::Actor> walker;  // the person who occludes gradually
  std::optional<synth_internal::Actor> distractor;
  // Frames over which the scene is laid out: the sequence, or longer when
  // the target's walk or the occlusion lasts longer, so that the layout
  // does not depend on num_frames.
  int horizon = 0;
  std::vector<Eigen::Isometry3d> camera_from_world;  // `horizon` poses
  std::vector<float> gains;

  double Time(int i) const { return i / spec.fps; }
  int OcclusionFrame() const {
    return static_cast<int>(std::lround(spec.occlusion_time_s * spec.fps));
  }
  void AppendTarget(int i, std::vector<SynthPrimitive>* out) const {
    target.Append(Time(i), out);
  }
  void AppendOthers(int i, std::vector<SynthPrimitive>* out) const { AppendOthersAt(Time(i), out); }
  // At any time t (seconds), for motion blur's views between frames.
  void AppendOthersAt(double t, std::vector<SynthPrimitive>* out) const {
    out->insert(out->end(), statics.begin(), statics.end());
    if (walker) walker->Append(t, out);
    if (distractor) distractor->Append(t, out);
  }
  Eigen::Vector3d CameraPosition(int i) const {
    return camera_from_world[static_cast<size_t>(i)].inverse().translation();
  }

  // The colour of frame `index` exposed for spec.motion_blur (synth_scene.cc).
  cv::Mat BlurredColor(int index, const cv::Mat& sharp) const;
  // Removes target_depth_dropout of the target's depth pixels (synth_scene.cc).
  void DropTargetDepth(int index, const cv::Mat& ids, cv::Mat* depth) const;

  void BuildCamera(synth_internal::Rng& rng);
  void PlaceStaticOccluder(synth_internal::Rng& rng);
  void PlaceWalker(synth_internal::Rng& rng);
  void PlaceDistractor();
  void PlaceClutter(synth_internal::Rng& rng);
};

}  // namespace rgbd::tracking
