#include "tracking/synth/synth_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "tracking/core/logging.h"
#include "tracking/io/ptb_format.h"

// Category thresholds (synth_scene.h), and why:
// - kSynthFastSpeed = 0.3: the paper's per-sequence target speed (max over
//   frames of 1 - IoU of consecutive boxes) spans 0.057 .. 0.599 in PTB; 0.3
//   splits that range near its middle, and it is the evaluator's threshold
//   (DatasetOptions::fast_speed). Speed is measured as the paper defines it,
//   on unoccluded frames only: the evaluator's TargetSpeed, which sees only
//   the ground-truth file, also counts the slivers of a target sliding
//   behind an occluder and rates most occlusion sequences fast. At 30 fps
//   a person walking across the view 3 m away scores ~0.15-0.2 (slow), a
//   person running or a thrown ball 0.4-0.9 (fast); swinging limbs count,
//   so a small walking figure scores higher than a large one. The suite
//   test checks every built-in label against the generated ground truth,
//   with a margin of 0.04 from the threshold.
// - kSynthLargeAreaFraction = 0.04 (12288 px at 640 x 480, a ~110 px
//   square): a standing person within ~4 m or a dog within ~2 m is large, a
//   person farther away, a small animal or a hand-sized object is small.
//   It is the median over the unoccluded frames (all frames with a box when
//   there are none): the size of the target, not of its visible part.
// - kSynthOccludedBelow = 0.95: a frame counts as occluded when another
//   object hides at least 5 % of the target's image; the built-in
//   no_occlusion sequences have every frame fully (100 %) visible.

namespace rgbd::tracking {
namespace {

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

// Colours are chosen in display (gamma) space and stored linear.
Vector3f Linear(double r, double g, double b) {
  auto f = [](double c) {
    return static_cast<float>(std::pow(std::clamp(c, 0.0, 1.0), 2.2));
  };
  return {f(r), f(g), f(b)};
}

Vector3f Hsv(double h, double s, double v) {
  h = std::fmod(std::fmod(h, 1.0) + 1.0, 1.0) * 6.0;
  const int i = static_cast<int>(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i) {
    case 0:
      return Linear(v, t, p);
    case 1:
      return Linear(q, v, p);
    case 2:
      return Linear(p, v, t);
    case 3:
      return Linear(p, q, v);
    case 4:
      return Linear(t, p, v);
    default:
      return Linear(v, p, q);
  }
}

SynthMaterial Plain(const Vector3f& c) {
  SynthMaterial m;
  m.color = c;
  m.color2 = c;
  return m;
}

SynthMaterial Textured(const Vector3f& c1,
                       const Vector3f& c2,
                       SynthTexture tex,
                       float scale) {
  SynthMaterial m;
  m.color = c1;
  m.color2 = c2;
  m.texture = tex;
  m.scale = scale;
  return m;
}

Isometry3d Pose(const Vector3d& t, const Matrix3d& r = Matrix3d::Identity()) {
  Isometry3d p = Isometry3d::Identity();
  p.linear() = r;
  p.translation() = t;
  return p;
}

Matrix3d RotZ(double a) {
  return Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix();
}

// Body frame with columns (right, forward, up) for a forward direction on
// the floor: right-handed because (f x up) x f = up.
Matrix3d BodyFrame(const Vector3d& forward) {
  Vector3d f(forward.x(), forward.y(), 0.0);
  if (f.norm() < 1e-9) f = Vector3d::UnitY();
  f.normalize();
  Matrix3d r;
  r.col(0) = f.cross(Vector3d::UnitZ());
  r.col(1) = f;
  r.col(2) = Vector3d::UnitZ();
  return r;
}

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

Look RandomLook(Rng& rng, bool textured) {
  Look l;
  static const std::vector<Vector3f> skins = {Linear(0.93, 0.76, 0.64),
                                              Linear(0.85, 0.65, 0.5),
                                              Linear(0.7, 0.5, 0.36),
                                              Linear(0.5, 0.34, 0.24),
                                              Linear(0.36, 0.24, 0.17)};
  static const std::vector<Vector3f> hairs = {Linear(0.08, 0.06, 0.05),
                                              Linear(0.3, 0.2, 0.12),
                                              Linear(0.75, 0.6, 0.35),
                                              Linear(0.55, 0.55, 0.55),
                                              Linear(0.45, 0.2, 0.1)};
  l.skin = Plain(rng.Pick(skins));
  l.hair = Textured(rng.Pick(hairs), Vector3f::Zero(), SynthTexture::kNoise, 0.05f);
  l.hair.color2 = l.hair.color * 0.7f;
  const double hue = rng.Uniform();
  const Vector3f shirt = Hsv(hue, rng.Uniform(0.45, 0.85), rng.Uniform(0.45, 0.85));
  if (textured) {
    l.shirt = Textured(shirt, Hsv(hue + 0.5, 0.3, 0.92), SynthTexture::kStripes, 0.07f);
  } else {
    l.shirt = Textured(shirt, shirt * 0.85f, SynthTexture::kNoise, 0.15f);
  }
  l.long_sleeves = rng.Chance(0.6);
  l.sleeves = l.shirt;
  const Vector3f trousers =
      rng.Chance(0.5)
          ? Hsv(0.6, 0.5, rng.Uniform(0.25, 0.5))  // denim
          : Hsv(rng.Uniform(), rng.Uniform(0.1, 0.4), rng.Uniform(0.15, 0.55));
  l.trousers = Textured(trousers, trousers * 0.8f, SynthTexture::kNoise, 0.08f);
  l.shoes = Plain(rng.Chance(0.5) ? Linear(0.1, 0.1, 0.1) : Linear(0.85, 0.85, 0.82));
  const Vector3f bag = Hsv(rng.Uniform(), rng.Uniform(0.3, 0.8), rng.Uniform(0.25, 0.6));
  l.bag = Textured(bag, bag * 0.75f, SynthTexture::kNoise, 0.06f);

  static const std::vector<Vector3f> coats = {Linear(0.55, 0.35, 0.18),
                                              Linear(0.85, 0.7, 0.45),
                                              Linear(0.15, 0.12, 0.1),
                                              Linear(0.9, 0.88, 0.82),
                                              Linear(0.45, 0.42, 0.4)};
  const Vector3f coat = rng.Pick(coats);
  const Vector3f coat2 =
      rng.Chance(0.5) ? Linear(0.95, 0.93, 0.88) : Linear(0.2, 0.14, 0.1);
  l.coat = textured ? Textured(coat, coat2, SynthTexture::kNoise, 0.12f)
                    : Textured(coat, coat * 0.85f, SynthTexture::kNoise, 0.05f);
  l.coat2 = Plain(coat * 0.8f + coat2 * 0.2f);
  l.dark = Plain(Linear(0.08, 0.06, 0.05));

  const Vector3f main =
      Hsv(rng.Uniform(), rng.Uniform(0.55, 0.9), rng.Uniform(0.55, 0.9));
  const Vector3f second =
      Hsv(rng.Uniform(), rng.Uniform(0.0, 0.6), rng.Uniform(0.7, 0.95));
  l.main = textured ? Textured(main, second, SynthTexture::kChecker, 0.06f) : Plain(main);
  l.second = Plain(second);
  return l;
}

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

void Actor::Append(double t, std::vector<SynthPrimitive>* out) const {
  switch (kind) {
    case SynthTargetKind::kHuman:
      AppendHuman(t, out);
      break;
    case SynthTargetKind::kAnimal:
      AppendAnimal(t, out);
      break;
    case SynthTargetKind::kRigid:
      AppendRigid(t, out);
      break;
  }
}

// Direction of a limb swung by `angle` (forward positive) from hanging down,
// in the plane of `forward` and `up`.
Vector3d Swing(double angle, const Vector3d& forward, const Vector3d& up) {
  return -std::cos(angle) * up + std::sin(angle) * forward;
}

void Actor::AppendHuman(double t, std::vector<SynthPrimitive>* out) const {
  const double h = 1.75 * scale;
  const Matrix3d frame = BodyFrame(Forward(t));
  const Vector3d right = frame.col(0), fwd = frame.col(1), up = frame.col(2);
  const double gait = Gait(t);  // 1 walking, 0 standing
  const double idle = 1.0 - gait;
  const bool running = speed > 2.2;
  const double s = Travelled(t);
  const double stride = (running ? 1.25 : 0.8) * h;
  const double phase_walk = 2.0 * kPi * s / stride;
  const double amplitude =
      gait * (running ? 40.0 : 16.0 + 7.0 * std::min(speed, 2.0)) * kDeg;
  const double lean = gait * (running ? 10.0 * kDeg : 0.0);
  const Vector3d torso_up = std::cos(lean) * up + std::sin(lean) * fwd;

  // Idle motion: weight shift, a slow sway and a periodic gesture of the
  // right arm, so that a standing person still changes shape.
  const double ti = t + phase;
  const double gesture = idle * std::pow(0.5 - 0.5 * std::cos(2.0 * kPi * ti / 4.5), 2.0);
  const double sway = idle * 0.025 * h * std::sin(2.0 * kPi * ti / 3.1);

  struct Leg {
    Vector3d hip, knee, ankle, heel, toe;
  };
  Leg legs[2];
  double lowest = std::numeric_limits<double>::infinity();
  const double foot_r = 0.022 * h, shin_r = 0.032 * h;
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1.0 : 1.0;
    const double ph = phase_walk + (i == 0 ? 0.0 : kPi);
    const double hip = amplitude * std::sin(ph) +
                       idle * 3.0 * kDeg * side * std::sin(2.0 * kPi * ti / 3.1);
    const double knee = gait * ((running ? 95.0 : 55.0) * kDeg *
                                    std::pow(std::max(0.0, std::cos(ph)), 1.5) +
                                4.0 * kDeg) +
                        idle * 3.0 * kDeg;
    Leg& leg = legs[i];
    leg.hip = side * 0.055 * h * right;
    leg.knee = leg.hip + 0.245 * h * Swing(hip, fwd, up);
    leg.ankle = leg.knee + 0.245 * h * Swing(hip - knee, fwd, up);
    const double foot_pitch = 0.5 * (hip - knee) + 90.0 * kDeg;
    const Vector3d foot_dir = Swing(foot_pitch, fwd, up);
    leg.heel = leg.ankle - 0.025 * h * foot_dir;
    leg.toe = leg.ankle + 0.1 * h * foot_dir;
    lowest = std::min(
        {lowest, leg.ankle.z() - shin_r, leg.heel.z() - foot_r, leg.toe.z() - foot_r});
  }
  // The pelvis sits so that the lowest surface of a leg just clears the
  // floor (and a rug on it).
  const Vector3d position = Position(t);
  const Vector3d pelvis(position.x(), position.y(), -lowest + 0.008);
  const Vector3d base = pelvis + sway * right;
  const Look& l = look;
  for (const Leg& leg : legs) {
    out->push_back(
        SynthCapsule(base + leg.hip, base + leg.knee, 0.042 * h, l.trousers, id));
    out->push_back(
        SynthCapsule(base + leg.knee, base + leg.ankle, shin_r, l.trousers, id));
    out->push_back(SynthCapsule(base + leg.heel, base + leg.toe, foot_r, l.shoes, id));
  }
  Matrix3d torso_frame;
  torso_frame.col(0) = right;
  torso_frame.col(1) = torso_up.cross(right);
  torso_frame.col(2) = torso_up;
  out->push_back(SynthEllipsoid(Pose(base + 0.02 * h * up, torso_frame),
                                {0.095 * h, 0.064 * h, 0.075 * h},
                                l.trousers,
                                id));
  out->push_back(SynthEllipsoid(Pose(base + 0.175 * h * torso_up, torso_frame),
                                {0.1 * h, 0.062 * h, 0.17 * h},
                                l.shirt,
                                id));
  out->push_back(SynthCapsule(
      base + 0.31 * h * torso_up, base + 0.37 * h * torso_up, 0.024 * h, l.skin, id));
  // The head turns a little as people look around.
  const double head_yaw = 20.0 * kDeg * std::sin(2.0 * kPi * ti / 5.3);
  Matrix3d head_frame =
      Eigen::AngleAxisd(head_yaw, torso_up).toRotationMatrix() * torso_frame;
  const Vector3d head = base + 0.415 * h * torso_up;
  out->push_back(SynthEllipsoid(
      Pose(head, head_frame), {0.047 * h, 0.055 * h, 0.064 * h}, l.skin, id));
  out->push_back(SynthEllipsoid(
      Pose(head - 0.013 * h * head_frame.col(1) + 0.02 * h * torso_up, head_frame),
      {0.05 * h, 0.056 * h, 0.052 * h},
      l.hair,
      id));
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1.0 : 1.0;
    const double ph = phase_walk + (i == 0 ? 0.0 : kPi);
    const double shoulder =
        -0.8 * amplitude * std::sin(ph) +
        (side > 0 ? 75.0 * kDeg * gesture
                  : idle * 6.0 * kDeg * std::sin(2.0 * kPi * ti / 3.3));
    const double elbow =
        gait *
            (running ? 85.0 * kDeg : (15.0 + 15.0 * (0.5 + 0.5 * std::sin(ph))) * kDeg) +
        idle * (side > 0 ? (8.0 + 35.0 * gesture) * kDeg : 8.0 * kDeg);
    const Vector3d joint = base + 0.3 * h * torso_up + side * 0.118 * h * right;
    const Vector3d out_dir = 0.1 * side * right;
    const Vector3d upper = (Swing(shoulder, fwd, torso_up) + out_dir).normalized();
    const Vector3d elbow_p = joint + 0.165 * h * upper;
    const Vector3d lower =
        (Swing(shoulder + elbow, fwd, torso_up) + 0.5 * out_dir).normalized();
    const Vector3d wrist = elbow_p + 0.145 * h * lower;
    out->push_back(SynthCapsule(joint, elbow_p, 0.025 * h, l.sleeves, id));
    out->push_back(
        SynthCapsule(elbow_p, wrist, 0.02 * h, l.long_sleeves ? l.sleeves : l.skin, id));
    out->push_back(SynthSphere(wrist + 0.03 * h * lower, 0.027 * h, l.skin, id));
  }
  if (backpack) {
    out->push_back(SynthBox(
        Pose(base + 0.2 * h * torso_up - 0.1 * h * torso_frame.col(1), torso_frame),
        {0.085 * h, 0.045 * h, 0.12 * h},
        l.bag,
        id));
  }
}

void Actor::AppendAnimal(double t, std::vector<SynthPrimitive>* out) const {
  const double k = scale;
  const Matrix3d frame = BodyFrame(Forward(t));
  const Vector3d right = frame.col(0), fwd = frame.col(1), up = frame.col(2);
  const double gait = Gait(t);  // 1 moving, 0 standing
  const double idle = 1.0 - gait;
  const double s = Travelled(t);
  const bool galloping = speed > 1.8 * k;
  const double phase_walk = 2.0 * kPi * s / ((galloping ? 1.4 : 0.9) * k);
  const double amplitude = gait * (galloping ? 38.0 : 26.0) * kDeg;
  const double ti = t + phase;
  const Look& l = look;

  // Trot: diagonal pairs in phase (front-left with hind-right). A gallop
  // moves the front pair and the hind pair together.
  struct LegSpec {
    double along, side, phase;
    bool front;
  };
  const LegSpec specs[4] = {{0.26, -1.0, 0.0, true},
                            {0.26, 1.0, kPi, true},
                            {-0.26, -1.0, galloping ? 0.6 * kPi : kPi, false},
                            {-0.26, 1.0, galloping ? 0.6 * kPi : 0.0, false}};
  Vector3d hips[4], knees[4], paws[4];
  double lowest = std::numeric_limits<double>::infinity();
  const double paw_r = 0.035 * k;
  for (int i = 0; i < 4; ++i) {
    const LegSpec& leg = specs[i];
    const double ph = phase_walk + leg.phase;
    const double swing =
        amplitude * std::sin(ph) + idle * 2.0 * kDeg * std::sin(2.0 * kPi * ti / 2.0 + i);
    const double bend = gait * 45.0 * kDeg * std::max(0.0, std::cos(ph)) + 5.0 * kDeg;
    hips[i] = leg.along * k * fwd + leg.side * 0.085 * k * right - 0.03 * k * up;
    knees[i] = hips[i] + 0.19 * k * Swing(swing, fwd, up);
    paws[i] =
        knees[i] + 0.19 * k * Swing(leg.front ? swing - bend : swing + bend, fwd, up);
    lowest = std::min({lowest, paws[i].z() - paw_r, knees[i].z() - 0.045 * k});
  }
  const Vector3d position = Position(t);
  const Vector3d body(position.x(), position.y(), -lowest + 0.008);
  for (int i = 0; i < 4; ++i) {
    out->push_back(SynthCapsule(body + hips[i], body + knees[i], 0.045 * k, l.coat, id));
    out->push_back(SynthCapsule(body + knees[i], body + paws[i], 0.034 * k, l.coat, id));
    out->push_back(SynthSphere(body + paws[i], paw_r, l.coat2, id));
  }
  // The body flexes with the gait and breathes; the head looks around.
  const double flex =
      (gait * 7.0 * std::sin(phase_walk) + idle * 2.0 * std::sin(2.0 * kPi * ti / 3.0)) *
      kDeg;
  const double breathe = 1.0 + 0.035 * std::sin(2.0 * kPi * ti / 1.3);
  const Matrix3d chest_frame = RotZ(flex) * frame;
  const Matrix3d hind_frame = RotZ(-flex) * frame;
  out->push_back(SynthEllipsoid(Pose(body + 0.13 * k * fwd + 0.035 * k * up, chest_frame),
                                {0.12 * k * breathe, 0.22 * k, 0.135 * k * breathe},
                                l.coat,
                                id));
  out->push_back(SynthEllipsoid(
      Pose(body - 0.15 * k * (hind_frame.col(1)) + 0.01 * k * up, hind_frame),
      {0.11 * k, 0.2 * k, 0.12 * k},
      l.coat,
      id));
  const double head_yaw = (15.0 + 20.0 * idle) * kDeg * std::sin(2.0 * kPi * ti / 4.0);
  const double head_pitch = (gait * 6.0 * std::sin(2.0 * phase_walk) +
                             idle * 10.0 * std::sin(2.0 * kPi * ti / 6.0)) *
                            kDeg;
  const Matrix3d head_frame =
      RotZ(head_yaw) * chest_frame *
      Eigen::AngleAxisd(head_pitch, Vector3d::UnitX()).toRotationMatrix();
  const Vector3d neck = body + 0.3 * k * (chest_frame.col(1)) + 0.09 * k * up;
  const Vector3d head = neck + head_frame * Vector3d(0.0, 0.1 * k, 0.15 * k);
  out->push_back(SynthCapsule(neck, head - 0.03 * k * up, 0.065 * k, l.coat, id));
  out->push_back(SynthEllipsoid(
      Pose(head, head_frame), {0.085 * k, 0.1 * k, 0.085 * k}, l.coat, id));
  out->push_back(SynthEllipsoid(
      Pose(head + head_frame * Vector3d(0, 0.11 * k, -0.03 * k), head_frame),
      {0.045 * k, 0.07 * k, 0.042 * k},
      l.coat2,
      id));
  out->push_back(SynthSphere(
      head + head_frame * Vector3d(0, 0.18 * k, -0.02 * k), 0.022 * k, l.dark, id));
  for (const double side : {-1.0, 1.0}) {
    out->push_back(
        SynthSphere(head + head_frame * Vector3d(side * 0.045 * k, 0.075 * k, 0.03 * k),
                    0.014 * k,
                    l.dark,
                    id));
    const double flop = 20.0 * kDeg * std::sin(2.0 * kPi * ti / 0.9 + side);
    const Matrix3d ear =
        head_frame *
        Eigen::AngleAxisd(side * (0.35 + flop), Vector3d::UnitY()).toRotationMatrix();
    out->push_back(SynthEllipsoid(
        Pose(head + head_frame * Vector3d(side * 0.06 * k, -0.01 * k, 0.075 * k), ear),
        {0.018 * k, 0.035 * k, 0.055 * k},
        l.coat2,
        id));
  }
  // The tail wags.
  const double wag = 30.0 * kDeg * std::sin(2.0 * kPi * 2.5 * ti);
  const Vector3d tail_base = body - 0.33 * k * hind_frame.col(1) + 0.07 * k * up;
  const Vector3d tail_dir = RotZ(wag) * (-std::cos(40.0 * kDeg) * hind_frame.col(1) +
                                         std::sin(40.0 * kDeg) * up);
  out->push_back(
      SynthCapsule(tail_base, tail_base + 0.28 * k * tail_dir, 0.025 * k, l.coat, id));
}

void Actor::AppendRigid(double t, std::vector<SynthPrimitive>* out) const {
  const double k = scale;
  Vector3d c = Position(t);
  if (bounce_height > 0.0)
    c.z() += bounce_height * std::abs(std::sin(kPi * t / bounce_period));
  const Vector3d f = Forward(t);
  const double heading = std::atan2(-f.x(), f.y());  // local y along the travel
  const Matrix3d r = RotZ(heading + spin * t) *
                     Eigen::AngleAxisd(tumble * t, Vector3d::UnitX()).toRotationMatrix();
  const Look& l = look;
  switch (shape) {
    case SynthRigidShape::kBox:
      out->push_back(SynthBox(Pose(c, r), {0.18 * k, 0.13 * k, 0.12 * k}, l.main, id));
      break;
    case SynthRigidShape::kBall: {
      SynthMaterial m = l.main;
      if (m.texture != SynthTexture::kPlain) {
        m.texture = SynthTexture::kStripes;  // a beach ball
        m.scale = static_cast<float>(0.06 * k);
      }
      out->push_back(SynthEllipsoid(Pose(c, r), Vector3d::Constant(0.12 * k), m, id));
      break;
    }
    case SynthRigidShape::kCan: {
      SynthMaterial m = l.main;
      if (m.texture != SynthTexture::kPlain) {
        m.texture = SynthTexture::kStripes;
        m.scale = static_cast<float>(0.05 * k);
      }
      out->push_back(SynthCylinder(
          c - r.col(2) * 0.13 * k, c + r.col(2) * 0.13 * k, 0.075 * k, m, id));
      break;
    }
    case SynthRigidShape::kToy: {  // a teddy bear
      SynthMaterial fur = l.main;
      if (fur.texture != SynthTexture::kPlain) {
        fur.texture = SynthTexture::kNoise;
        fur.scale = static_cast<float>(0.03 * k);
      }
      auto at = [&](double x, double y, double z) {
        return Vector3d(c + r * Vector3d(x * k, y * k, z * k));
      };
      out->push_back(
          SynthEllipsoid(Pose(c, r), {0.1 * k, 0.085 * k, 0.125 * k}, fur, id));
      const Vector3d head = at(0, 0.01, 0.19);
      out->push_back(SynthSphere(head, 0.085 * k, fur, id));
      out->push_back(SynthSphere(at(0, 0.08, 0.17), 0.035 * k, l.second, id));
      for (const double side : {-1.0, 1.0}) {
        out->push_back(SynthSphere(at(side * 0.06, 0.0, 0.26), 0.032 * k, fur, id));
        out->push_back(SynthCapsule(at(side * 0.09, 0.0, 0.06),
                                    at(side * 0.15, 0.05, -0.02),
                                    0.035 * k,
                                    fur,
                                    id));
        out->push_back(SynthCapsule(
            at(side * 0.05, 0.0, -0.1), at(side * 0.06, 0.1, -0.13), 0.042 * k, fur, id));
      }
      break;
    }
  }
}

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

Bounds BoundsOf(const std::vector<SynthPrimitive>& prims) {
  Bounds b;
  for (const SynthPrimitive& p : prims) b.Add(p);
  return b;
}

double DistanceToSegment(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

// Floor regions furniture must stay out of: where the target, the occluder
// and the distractor move, the camera and its lines of sight to the
// target (so that nothing but the intended occluder ever hides it).
struct KeepOut {
  struct Disc {
    Vector2d c;
    double r;
  };
  struct Corridor {
    Vector2d a, b;
    double r;
  };
  std::vector<Disc> discs;
  std::vector<Corridor> corridors;

  bool Blocks(const Vector2d& c, double r) const {
    for (const Disc& d : discs) {
      if ((d.c - c).norm() < d.r + r) return true;
    }
    for (const Corridor& k : corridors) {
      if (DistanceToSegment(c, k.a, k.b) < k.r + r) return true;
    }
    return false;
  }
};

Vector2d Xy(const Vector3d& v) { return {v.x(), v.y()}; }

// The room: floor, walls, ceiling and decor, all with the room's id.
void BuildRoom(Rng& rng, std::vector<SynthPrimitive>* out) {
  const uint16_t id = kSynthRoomId;
  const double w = kRoomHalfWidth, yb = kRoomBack, yf = kRoomFront, hc = kRoomHeight;
  const double ym = 0.5 * (yb + yf), hy = 0.5 * (yb - yf);
  const Vector3d ex = Vector3d::UnitX(), ey = Vector3d::UnitY(), ez = Vector3d::UnitZ();

  SynthMaterial floor;
  const int floor_kind = rng.Int(0, 2);
  if (floor_kind == 0) {  // wooden boards
    const Vector3f wood =
        Hsv(rng.Uniform(0.05, 0.1), rng.Uniform(0.45, 0.7), rng.Uniform(0.45, 0.75));
    floor = Textured(wood,
                     wood * 0.7f,
                     SynthTexture::kPlanks,
                     static_cast<float>(rng.Uniform(0.12, 0.2)));
  } else if (floor_kind == 1) {  // tiles
    const Vector3f tile =
        Hsv(rng.Uniform(), rng.Uniform(0.0, 0.25), rng.Uniform(0.6, 0.85));
    floor = Textured(tile,
                     tile * 0.8f,
                     SynthTexture::kChecker,
                     static_cast<float>(rng.Uniform(0.3, 0.5)));
  } else {  // carpet
    const Vector3f carpet =
        Hsv(rng.Uniform(), rng.Uniform(0.1, 0.4), rng.Uniform(0.3, 0.6));
    floor = Textured(carpet, carpet * 0.8f, SynthTexture::kNoise, 0.08f);
  }
  out->push_back(SynthQuad({0, ym, 0}, ex, ey, w, hy, floor, id));

  const Vector3f wall_color =
      Hsv(rng.Uniform(), rng.Uniform(0.03, 0.2), rng.Uniform(0.75, 0.92));
  SynthMaterial wall =
      Textured(wall_color, wall_color * 0.93f, SynthTexture::kNoise, 0.7f);
  SynthMaterial ceiling = Textured(
      Linear(0.93, 0.93, 0.9), Linear(0.88, 0.88, 0.86), SynthTexture::kNoise, 1.0f);
  out->push_back(SynthQuad({0, yb, 0.5 * hc}, ex, ez, w, 0.5 * hc, wall, id));
  out->push_back(SynthQuad({0, yf, 0.5 * hc}, ex, ez, w, 0.5 * hc, wall, id));
  out->push_back(SynthQuad({-w, ym, 0.5 * hc}, ey, ez, hy, 0.5 * hc, wall, id));
  out->push_back(SynthQuad({w, ym, 0.5 * hc}, ey, ez, hy, 0.5 * hc, wall, id));
  out->push_back(SynthQuad({0, ym, hc}, ex, ey, w, hy, ceiling, id));

  // Skirting boards.
  const SynthMaterial skirting =
      Plain(Linear(0.9, 0.9, 0.88) * static_cast<float>(rng.Uniform(0.6, 1.0)));
  out->push_back(SynthBox(Pose({0, yb - 0.01, 0.04}), {w, 0.01, 0.04}, skirting, id));
  out->push_back(SynthBox(Pose({-w + 0.01, ym, 0.04}), {0.01, hy, 0.04}, skirting, id));
  out->push_back(SynthBox(Pose({w - 0.01, ym, 0.04}), {0.01, hy, 0.04}, skirting, id));

  // A door on one side wall, a window on the other.
  const double door_side = rng.Sign();
  const double door_y = rng.Uniform(1.5, 4.5);
  const Vector3f wood =
      Hsv(rng.Uniform(0.05, 0.1), rng.Uniform(0.3, 0.6), rng.Uniform(0.35, 0.8));
  out->push_back(SynthQuad({door_side * (w - 0.012), door_y, 1.0},
                           ey,
                           ez,
                           0.45,
                           1.0,
                           Textured(wood, wood * 0.8f, SynthTexture::kPlanks, 0.3f),
                           id));
  out->push_back(SynthSphere({door_side * (w - 0.05), door_y + 0.35, 1.0},
                             0.03,
                             Plain(Linear(0.8, 0.75, 0.5)),
                             id));
  const double window_y = rng.Uniform(1.5, 4.5);
  SynthMaterial glass = Plain(Linear(0.75, 0.85, 0.95));
  glass.emission = 0.7f;
  out->push_back(
      SynthQuad({-door_side * (w - 0.012), window_y, 1.55}, ey, ez, 0.6, 0.5, glass, id));
  const SynthMaterial frame = Plain(Linear(0.95, 0.95, 0.93));
  for (const double dz : {-0.52, 0.52}) {
    out->push_back(SynthBox(Pose({-door_side * (w - 0.03), window_y, 1.55 + dz}),
                            {0.03, 0.64, 0.03},
                            frame,
                            id));
  }
  for (const double dy : {-0.62, 0.0, 0.62}) {
    out->push_back(SynthBox(Pose({-door_side * (w - 0.03), window_y + dy, 1.55}),
                            {0.03, 0.025, 0.5},
                            frame,
                            id));
  }

  // Pictures on the back wall.
  const int pictures = rng.Int(1, 3);
  for (int i = 0; i < pictures; ++i) {
    const double x = -w + (i + 0.5) * 2.0 * w / pictures + rng.Uniform(-0.3, 0.3);
    const double hw = rng.Uniform(0.25, 0.5), hh = rng.Uniform(0.2, 0.4);
    const SynthTexture tex = rng.Chance(0.5) ? SynthTexture::kNoise
                                             : (rng.Chance(0.5) ? SynthTexture::kStripes
                                                                : SynthTexture::kChecker);
    SynthMaterial art = Textured(Hsv(rng.Uniform(), 0.7, 0.8),
                                 Hsv(rng.Uniform(), 0.6, 0.5),
                                 tex,
                                 static_cast<float>(rng.Uniform(0.06, 0.2)));
    art.stripe_axis = Vector3f(1.0f, 1.0f, 0.0f).normalized();
    out->push_back(SynthBox(Pose({x, yb - 0.015, 1.6}),
                            {hw + 0.03, 0.012, hh + 0.03},
                            Plain(Linear(0.2, 0.15, 0.1)),
                            id));
    out->push_back(SynthQuad({x, yb - 0.03, 1.6}, ex, ez, hw, hh, art, id));
  }
  // A rug.
  if (rng.Chance(0.7)) {
    SynthMaterial rug =
        Textured(Hsv(rng.Uniform(), 0.5, 0.6),
                 Hsv(rng.Uniform(), 0.4, 0.85),
                 rng.Chance(0.5) ? SynthTexture::kStripes : SynthTexture::kChecker,
                 0.25f);
    rug.stripe_axis = Vector3f::UnitX();
    out->push_back(SynthQuad({rng.Uniform(-1.0, 1.0), rng.Uniform(2.0, 4.0), 0.004},
                             ex,
                             ey,
                             rng.Uniform(0.8, 1.4),
                             rng.Uniform(0.6, 1.0),
                             rug,
                             id));
  }
  // A ceiling lamp.
  SynthMaterial lamp = Plain(Linear(1.0, 0.97, 0.9));
  lamp.emission = 1.2f;
  out->push_back(SynthCylinder({0, 2.8, hc - 0.04}, {0, 2.8, hc}, 0.25, lamp, id));
}

// One piece of furniture or clutter: its primitives around the origin,
// then placed.
struct Furniture {
  std::vector<SynthPrimitive> prims;
  double radius = 0.3;  // footprint
  bool against_wall = false;
  double depth = 0.0;  // against a wall: distance of its centre from the wall
};

Furniture MakeFurniture(Rng& rng, uint16_t id) {
  Furniture f;
  auto wood_color = [&] {
    return Hsv(rng.Uniform(0.04, 0.11), rng.Uniform(0.3, 0.7), rng.Uniform(0.25, 0.8));
  };
  auto any_color = [&] {
    return Hsv(rng.Uniform(), rng.Uniform(0.2, 0.8), rng.Uniform(0.3, 0.85));
  };
  auto wood = [&] {
    const Vector3f c = wood_color();
    SynthMaterial m = Textured(c, c * 0.75f, SynthTexture::kNoise, 0.2f);
    return m;
  };
  auto& p = f.prims;
  switch (rng.Int(0, 9)) {
    case 0: {  // table with things on it
      const double hx = rng.Uniform(0.45, 0.7), hy = rng.Uniform(0.35, 0.45),
                   h = rng.Uniform(0.7, 0.78);
      const SynthMaterial m = wood();
      p.push_back(SynthBox(Pose({0, 0, h - 0.02}), {hx, hy, 0.02}, m, id));
      for (const double sx : {-1.0, 1.0}) {
        for (const double sy : {-1.0, 1.0}) {
          p.push_back(
              SynthBox(Pose({sx * (hx - 0.05), sy * (hy - 0.05), 0.5 * (h - 0.04)}),
                       {0.025, 0.025, 0.5 * (h - 0.04)},
                       m,
                       id));
        }
      }
      const Vector3d mug(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.2, 0.2), h);
      p.push_back(
          SynthCylinder(mug, mug + Vector3d(0, 0, 0.1), 0.04, Plain(any_color()), id));
      p.push_back(
          SynthBox(Pose({rng.Uniform(-0.3, 0.3), rng.Uniform(-0.2, 0.2), h + 0.02},
                        RotZ(rng.Uniform(0, kPi))),
                   {0.12, 0.09, 0.02},
                   Plain(any_color()),
                   id));
      f.radius = std::hypot(hx, hy);
      break;
    }
    case 1: {  // chair
      const SynthMaterial m = rng.Chance(0.5) ? wood() : Plain(any_color());
      p.push_back(SynthBox(Pose({0, 0, 0.45}), {0.22, 0.22, 0.025}, m, id));
      p.push_back(SynthBox(Pose({0, 0.2, 0.72}), {0.22, 0.02, 0.25}, m, id));
      for (const double sx : {-1.0, 1.0}) {
        for (const double sy : {-1.0, 1.0}) {
          p.push_back(
              SynthBox(Pose({sx * 0.19, sy * 0.19, 0.22}), {0.02, 0.02, 0.22}, m, id));
        }
      }
      f.radius = 0.33;
      break;
    }
    case 2: {  // bookshelf against a wall
      const double hw = rng.Uniform(0.4, 0.7), h = rng.Uniform(1.2, 1.9);
      const SynthMaterial m = wood();
      p.push_back(SynthBox(Pose({0, 0.16, 0.5 * h}), {hw, 0.01, 0.5 * h}, m, id));
      for (const double sx : {-1.0, 1.0})
        p.push_back(SynthBox(Pose({sx * hw, 0, 0.5 * h}), {0.015, 0.17, 0.5 * h}, m, id));
      const int shelves = static_cast<int>(h / 0.38);
      for (int i = 0; i <= shelves; ++i) {
        const double z = 0.02 + i * (h - 0.04) / shelves;
        p.push_back(SynthBox(Pose({0, 0, z}), {hw, 0.17, 0.015}, m, id));
        if (i == shelves) break;
        double x = -hw + 0.03;
        while (x < hw - 0.08 && rng.Chance(0.93)) {
          const double bw = rng.Uniform(0.015, 0.035), bh = rng.Uniform(0.1, 0.15);
          p.push_back(SynthBox(Pose({x + bw, rng.Uniform(-0.03, 0.02), z + 0.015 + bh}),
                               {bw, 0.11, bh},
                               Plain(any_color()),
                               id));
          x += 2.0 * bw + 0.004;
        }
      }
      f.radius = hw + 0.1;
      f.against_wall = true;
      f.depth = 0.18;
      break;
    }
    case 3: {  // pot plant
      const Vector3f pot = any_color();
      p.push_back(SynthCylinder({0, 0, 0},
                                {0, 0, 0.35},
                                0.16,
                                Textured(pot, pot * 0.85f, SynthTexture::kNoise, 0.1f),
                                id));
      const SynthMaterial leaves = Textured(
          Linear(0.2, 0.45, 0.15), Linear(0.1, 0.3, 0.08), SynthTexture::kNoise, 0.06f);
      const int blobs = rng.Int(2, 4);
      for (int i = 0; i < blobs; ++i) {
        const double a = rng.Uniform(0, 2 * kPi);
        p.push_back(SynthEllipsoid(
            Pose({0.1 * std::cos(a), 0.1 * std::sin(a), rng.Uniform(0.55, 0.9)}),
            {rng.Uniform(0.15, 0.25), rng.Uniform(0.15, 0.25), rng.Uniform(0.2, 0.35)},
            leaves,
            id));
      }
      f.radius = 0.35;
      break;
    }
    case 4: {  // floor lamp
      const SynthMaterial metal = Plain(Linear(0.3, 0.3, 0.32));
      p.push_back(SynthCylinder({0, 0, 0}, {0, 0, 0.03}, 0.15, metal, id));
      p.push_back(SynthCapsule({0, 0, 0.03}, {0, 0, 1.45}, 0.015, metal, id));
      SynthMaterial shade = Plain(Linear(0.95, 0.9, 0.75));
      shade.emission = 0.5f;
      p.push_back(SynthCylinder({0, 0, 1.4}, {0, 0, 1.65}, 0.2, shade, id));
      f.radius = 0.25;
      break;
    }
    case 5: {  // cardboard boxes
      const SynthMaterial card = Textured(
          Linear(0.7, 0.55, 0.35), Linear(0.6, 0.45, 0.28), SynthTexture::kNoise, 0.15f);
      double z = 0.0;
      const int n = rng.Int(1, 3);
      for (int i = 0; i < n; ++i) {
        const double s = rng.Uniform(0.15, 0.3) * (1.0 - 0.15 * i);
        p.push_back(
            SynthBox(Pose({rng.Uniform(-0.03, 0.03), rng.Uniform(-0.03, 0.03), z + s},
                          RotZ(rng.Uniform(-0.3, 0.3))),
                     {s * 1.2, s, s},
                     card,
                     id));
        z += 2.0 * s;
      }
      f.radius = 0.45;
      break;
    }
    case 6: {  // ball
      const double r = rng.Uniform(0.1, 0.2);
      p.push_back(SynthSphere({0, 0, r},
                              r,
                              Textured(any_color(),
                                       Linear(0.95, 0.95, 0.95),
                                       SynthTexture::kStripes,
                                       static_cast<float>(r * 0.5)),
                              id));
      f.radius = r + 0.05;
      break;
    }
    case 7: {  // sofa against a wall
      const Vector3f c = any_color();
      const SynthMaterial m = Textured(c, c * 0.8f, SynthTexture::kNoise, 0.1f);
      const double hw = rng.Uniform(0.8, 1.1);
      p.push_back(SynthBox(Pose({0, 0, 0.22}), {hw, 0.42, 0.22}, m, id));
      p.push_back(SynthBox(Pose({0, 0.32, 0.55}), {hw, 0.1, 0.33}, m, id));
      for (const double sx : {-1.0, 1.0})
        p.push_back(
            SynthBox(Pose({sx * (hw - 0.1), -0.05, 0.55}), {0.1, 0.37, 0.12}, m, id));
      f.radius = hw + 0.1;
      f.against_wall = true;
      f.depth = 0.45;
      break;
    }
    case 8: {  // cabinet against a wall
      const double hw = rng.Uniform(0.3, 0.6), h = rng.Uniform(0.8, 1.8);
      const SynthMaterial m = wood();
      p.push_back(SynthBox(Pose({0, 0, 0.5 * h}), {hw, 0.25, 0.5 * h}, m, id));
      p.push_back(SynthSphere(
          {hw * 0.6, -0.26, 0.5 * h}, 0.02, Plain(Linear(0.8, 0.75, 0.5)), id));
      f.radius = hw + 0.1;
      f.against_wall = true;
      f.depth = 0.26;
      break;
    }
    default: {  // bin
      const Vector3f c = any_color();
      p.push_back(SynthCylinder({0, 0, 0},
                                {0, 0, rng.Uniform(0.3, 0.6)},
                                rng.Uniform(0.12, 0.2),
                                Plain(c),
                                id));
      f.radius = 0.25;
      break;
    }
  }
  return f;
}

void Place(std::vector<SynthPrimitive>* prims, const Isometry3d& where) {
  for (SynthPrimitive& p : *prims) p.pose = where * p.pose;
}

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

double WrapAngle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

Vector3d ActorCenter(const Actor& a, double t) {
  std::vector<SynthPrimitive> prims;
  a.Append(t, &prims);
  return BoundsOf(prims).Center();
}

}  // namespace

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

MaybeBox SynthBoxOfId(const cv::Mat& ids, uint16_t id, int* count) {
  CV_Assert(ids.type() == CV_16UC1);
  int x0 = ids.cols, y0 = ids.rows, x1 = -1, y1 = -1, n = 0;
  for (int v = 0; v < ids.rows; ++v) {
    const uint16_t* row = ids.ptr<uint16_t>(v);
    for (int u = 0; u < ids.cols; ++u) {
      if (row[u] != id) continue;
      ++n;
      x0 = std::min(x0, u);
      x1 = std::max(x1, u);
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
  }
  if (count) *count = n;
  if (n == 0) return std::nullopt;
  return Box{static_cast<double>(x0),
             static_cast<double>(y0),
             static_cast<double>(x1 - x0 + 1),
             static_cast<double>(y1 - y0 + 1)};
}

struct SynthScene::Impl {
  SynthSpec spec;
  std::vector<SynthPrimitive> statics;  // room, furniture, a static occluder
  Actor target;
  std::optional<Actor> walker;  // the person who occludes gradually
  std::optional<Actor> distractor;
  // Frames over which the scene is laid out: the sequence, or longer when
  // the target's walk or the occlusion lasts longer, so that the layout
  // does not depend on num_frames.
  int horizon = 0;
  std::vector<Isometry3d> camera_from_world;  // `horizon` poses
  std::vector<float> gains;

  double Time(int i) const { return i / spec.fps; }
  int OcclusionFrame() const {
    return static_cast<int>(std::lround(spec.occlusion_time_s * spec.fps));
  }
  void AppendTarget(int i, std::vector<SynthPrimitive>* out) const {
    target.Append(Time(i), out);
  }
  void AppendOthers(int i, std::vector<SynthPrimitive>* out) const {
    out->insert(out->end(), statics.begin(), statics.end());
    if (walker) walker->Append(Time(i), out);
    if (distractor) distractor->Append(Time(i), out);
  }
  Vector3d CameraPosition(int i) const {
    return camera_from_world[static_cast<size_t>(i)].inverse().translation();
  }

  void BuildCamera(Rng& rng);
  void PlaceStaticOccluder(Rng& rng);
  void PlaceWalker(Rng& rng);
  void PlaceDistractor();
  void PlaceClutter(Rng& rng);
};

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
  const double shift = std::min((ymax - ymin) + 1.2, kRoomBack - 0.5 - ymax);
  if (lateral) std::reverse(pts.begin(), pts.end());  // crosses the target in the image
  for (Vector3d& p : pts) {
    p.y() += shift;
    if (!lateral) p.x() += (p.x() > 0 ? -1.0 : 1.0);
  }
  d.path = PathTrack(pts);
  distractor = d;
}

void SynthScene::Impl::PlaceClutter(Rng& rng) {
  const int n = horizon;
  KeepOut keep;
  for (int f = 0; f < n; f += 2) {
    const Vector3d cam = CameraPosition(f);
    keep.discs.push_back({Xy(cam), 0.6});
    std::vector<SynthPrimitive> p;
    AppendTarget(f, &p);
    const Bounds b = BoundsOf(p);
    keep.discs.push_back({Xy(b.Center()), b.FloorRadius() + 0.15});
    keep.corridors.push_back({Xy(cam), Xy(b.Center()), b.FloorRadius() + 0.1});
    for (const std::optional<Actor>* other : {&walker, &distractor}) {
      if (!*other) continue;
      std::vector<SynthPrimitive> q;
      (*other)->Append(Time(f), &q);
      const Bounds bo = BoundsOf(q);
      keep.discs.push_back({Xy(bo.Center()), bo.FloorRadius() + 0.15});
    }
  }
  for (const SynthPrimitive& p : statics) {
    if (p.id != kSynthOccluderId) continue;
    Bounds b;
    b.Add(p);
    keep.discs.push_back({Xy(b.Center()), b.FloorRadius() + 0.1});
  }
  uint16_t id = kSynthFirstClutterId;
  for (int item = 0; item < spec.clutter; ++item) {
    Furniture f = MakeFurniture(rng, id);
    bool placed = false;
    for (int attempt = 0; attempt < 60 && !placed; ++attempt) {
      Vector2d c;
      double yaw;
      if (f.against_wall) {
        const int wall = rng.Int(0, 2);  // back, left, right
        if (wall == 0) {
          c = {rng.Uniform(-kRoomHalfWidth + f.radius, kRoomHalfWidth - f.radius),
               kRoomBack - f.depth};
          yaw = 0.0;
        } else {
          const double side = wall == 1 ? -1.0 : 1.0;
          c = {side * (kRoomHalfWidth - f.depth),
               rng.Uniform(0.5 + f.radius, kRoomBack - f.radius)};
          yaw = -side * 0.5 * kPi;  // its back (local +y) towards the wall
        }
      } else {
        c = {rng.Uniform(-kRoomHalfWidth + f.radius, kRoomHalfWidth - f.radius),
             rng.Uniform(0.8 + f.radius, kRoomBack - f.radius)};
        yaw = rng.Uniform(0, 2 * kPi);
      }
      if (keep.Blocks(c, f.radius)) continue;
      Place(&f.prims, Pose(Vector3d(c.x(), c.y(), 0.0), RotZ(yaw)));
      statics.insert(statics.end(), f.prims.begin(), f.prims.end());
      keep.discs.push_back({c, f.radius});
      placed = true;
    }
    ++id;
  }
}

SynthScene::SynthScene(const SynthSpec& spec) {
  if (!spec.Check())
    throw std::invalid_argument("synthetic scene '" + spec.name + "': invalid spec");
  auto impl = std::make_shared<Impl>();
  impl->spec = spec;
  // Independent streams, so that switching one feature on (a distractor,
  // an occluder) leaves the room, the target and the camera as they were.
  Rng room_rng(SynthHash(spec.seed, 1)), look_rng(SynthHash(spec.seed, 2)),
      clutter_rng(SynthHash(spec.seed, 3)), occluder_rng(SynthHash(spec.seed, 4)),
      camera_rng(SynthHash(spec.seed, 5));

  BuildRoom(room_rng, &impl->statics);

  Actor& t = impl->target;
  t.kind = spec.target;
  t.shape = spec.rigid_shape;
  t.scale = spec.target_scale;
  t.look = RandomLook(look_rng, spec.textured_target);
  t.phase = look_rng.Uniform(0, 10);
  std::vector<Vector3d> path = spec.path;
  if (path.empty()) path = {Vector3d(-1.5, 3.0, 1.0), Vector3d(1.5, 3.0, 1.0)};
  t.path = PathTrack(path);
  t.speed = spec.target_speed;
  t.spin = spec.spin_deg_per_s * kDeg;
  t.tumble = spec.tumble_deg_per_s * kDeg;
  t.bounce_height = spec.bounce_height_m;
  t.bounce_period = spec.bounce_period_s;

  impl->horizon = spec.num_frames;
  if (t.speed > 0.0) {
    const double walk_s = t.path.Length() / t.speed + 1.0;
    impl->horizon =
        std::max(impl->horizon, static_cast<int>(std::ceil(walk_s * spec.fps)));
  }
  if (spec.occlusion != SynthOcclusion::kNone) {
    impl->horizon =
        std::max(impl->horizon, impl->OcclusionFrame() + spec.occlusion_frames + 1);
  }
  impl->horizon = std::min(impl->horizon, std::max(spec.num_frames, 20000));
  impl->BuildCamera(camera_rng);
  switch (spec.occlusion) {
    case SynthOcclusion::kNone:
      break;
    case SynthOcclusion::kPartial:
    case SynthOcclusion::kFull:
      impl->PlaceStaticOccluder(occluder_rng);
      break;
    case SynthOcclusion::kGradual:
      impl->PlaceWalker(occluder_rng);
      break;
  }
  if (spec.distractor) impl->PlaceDistractor();
  impl->PlaceClutter(clutter_rng);

  impl->gains.resize(static_cast<size_t>(spec.num_frames));
  for (int i = 0; i < spec.num_frames; ++i) {
    const double g =
        1.0 + spec.illumination_change *
                  std::sin(2 * kPi * impl->Time(i) / spec.illumination_period_s);
    impl->gains[static_cast<size_t>(i)] = static_cast<float>(std::max(0.1, g));
  }
  impl_ = std::move(impl);
}

SynthScene::~SynthScene() = default;
SynthScene::SynthScene(const SynthScene&) = default;
SynthScene& SynthScene::operator=(const SynthScene&) = default;
SynthScene::SynthScene(SynthScene&&) noexcept = default;
SynthScene& SynthScene::operator=(SynthScene&&) noexcept = default;

const SynthSpec& SynthScene::Spec() const { return impl_->spec; }
int SynthScene::NumFrames() const { return impl_->spec.num_frames; }

namespace {
void CheckIndex(int index, int n) {
  if (index < 0 || index >= n) {
    throw std::out_of_range("synthetic scene: frame " + std::to_string(index) + " of " +
                            std::to_string(n));
  }
}
}  // namespace

std::vector<SynthPrimitive> SynthScene::TargetPrimitives(int index) const {
  CheckIndex(index, NumFrames());
  std::vector<SynthPrimitive> p;
  impl_->AppendTarget(index, &p);
  return p;
}

std::vector<SynthPrimitive> SynthScene::Primitives(int index) const {
  CheckIndex(index, NumFrames());
  std::vector<SynthPrimitive> p;
  impl_->AppendTarget(index, &p);
  impl_->AppendOthers(index, &p);
  return p;
}

Eigen::Isometry3d SynthScene::CameraFromWorld(int index) const {
  CheckIndex(index, NumFrames());
  return impl_->camera_from_world[static_cast<size_t>(index)];
}

SynthLighting SynthScene::Lighting(int index) const {
  CheckIndex(index, NumFrames());
  SynthLighting l;
  l.gain = impl_->gains[static_cast<size_t>(index)];
  return l;
}

SynthFrame SynthScene::Render(int index, bool with_buffers) const {
  CheckIndex(index, NumFrames());
  const SynthSpec& spec = impl_->spec;
  std::vector<SynthPrimitive> target;
  impl_->AppendTarget(index, &target);
  std::vector<SynthPrimitive> all = target;
  impl_->AppendOthers(index, &all);
  const Isometry3d& pose = impl_->camera_from_world[static_cast<size_t>(index)];

  thread_local SynthRendering scratch;  // reused across frames (see RenderSynth)
  RenderSynth(all, spec.camera, pose, Lighting(index), SynthRenderOptions{}, &scratch);

  SynthFrame frame;
  frame.truth.box =
      SynthBoxOfId(scratch.ids, kSynthTargetId, &frame.truth.visible_pixels);
  frame.truth.unoccluded_pixels = CountSynthCoverage(target, spec.camera, pose);
  if (frame.truth.unoccluded_pixels > 0) {
    frame.truth.visible_fraction =
        static_cast<double>(frame.truth.visible_pixels) / frame.truth.unoccluded_pixels;
  }
  RgbdFrame& rgbd = frame.rgbd;
  rgbd.index = index;
  rgbd.camera = spec.camera;
  rgbd.color_timestamp_us = std::llround(index * 1e6 / spec.fps);
  rgbd.depth_timestamp_us = rgbd.color_timestamp_us;
  rgbd.color =
      SimulateSynthColor(scratch.color,
                         spec.color_noise,
                         SynthHash(spec.seed, 100, static_cast<uint64_t>(index)));
  rgbd.depth =
      SimulateSynthDepth(scratch,
                         spec.camera,
                         spec.depth_noise,
                         SynthHash(spec.seed, 101, static_cast<uint64_t>(index)));
  if (with_buffers) {
    frame.ids = scratch.ids.clone();
    frame.true_depth = scratch.depth.clone();
  }
  return frame;
}

SynthTruth SynthScene::RenderTruth(int index) const {
  CheckIndex(index, NumFrames());
  const SynthSpec& spec = impl_->spec;
  std::vector<SynthPrimitive> target;
  impl_->AppendTarget(index, &target);
  const Isometry3d& pose = impl_->camera_from_world[static_cast<size_t>(index)];
  cv::Rect region;
  for (const SynthPrimitive& p : target) region |= SynthScreenRect(p, spec.camera, pose);
  SynthTruth truth;
  if (region.empty()) return truth;
  std::vector<SynthPrimitive> all = target;
  impl_->AppendOthers(index, &all);
  SynthRenderOptions options;
  options.shade = false;
  options.region = region;
  thread_local SynthRendering scratch;
  RenderSynth(all, spec.camera, pose, Lighting(index), options, &scratch);
  truth.box = SynthBoxOfId(scratch.ids(region), kSynthTargetId, &truth.visible_pixels);
  if (truth.box) {
    truth.box->x += region.x;
    truth.box->y += region.y;
  }
  truth.unoccluded_pixels = CountSynthCoverage(target, spec.camera, pose);
  if (truth.unoccluded_pixels > 0) {
    truth.visible_fraction =
        static_cast<double>(truth.visible_pixels) / truth.unoccluded_pixels;
  }
  return truth;
}

SynthSequenceStats ComputeSynthStats(const std::vector<SynthTruth>& truth,
                                     const Intrinsics& camera) {
  SynthSequenceStats s;
  const double image_area = static_cast<double>(camera.width) * camera.height;
  std::vector<double> areas, all_areas;  // unoccluded frames, all frames with a box
  s.min_aspect = std::numeric_limits<double>::infinity();
  s.max_aspect = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const SynthTruth& g = truth[i];
    if (g.InView()) {
      s.min_visible_fraction = std::min(s.min_visible_fraction, g.visible_fraction);
      if (g.visible_fraction < kSynthOccludedBelow) ++s.occluded_frames;
    } else {
      ++s.out_of_view_frames;
    }
    if (!g.box) {
      ++s.no_box_frames;
      continue;
    }
    all_areas.push_back(g.box->Area() / image_area);
    if (g.visible_fraction >= kSynthOccludedBelow) areas.push_back(all_areas.back());
    const double aspect = g.box->w / g.box->h;
    s.min_aspect = std::min(s.min_aspect, aspect);
    s.max_aspect = std::max(s.max_aspect, aspect);
    if (i + 1 < truth.size() && truth[i + 1].box) {
      const double change = 1.0 - Iou(*g.box, *truth[i + 1].box);
      s.speed_all_boxes = std::max(s.speed_all_boxes, change);
      if (g.visible_fraction >= kSynthOccludedBelow &&
          truth[i + 1].visible_fraction >= kSynthOccludedBelow) {
        s.speed = std::max(s.speed, change);
      }
    }
  }
  if (areas.empty()) areas = all_areas;
  if (all_areas.empty()) s.min_aspect = 0.0;
  if (!areas.empty()) {
    std::sort(areas.begin(), areas.end());
    const size_t m = areas.size() / 2;
    s.median_area_fraction =
        areas.size() % 2 ? areas[m] : 0.5 * (areas[m - 1] + areas[m]);
  }
  return s;
}

std::vector<std::string> SynthCategories(const SynthSpec& spec,
                                         const SynthSequenceStats& stats) {
  std::vector<std::string> c;
  switch (spec.target) {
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
  c.push_back(stats.median_area_fraction >= kSynthLargeAreaFraction ? "large" : "small");
  c.push_back(stats.speed > kSynthFastSpeed ? "fast" : "slow");
  c.push_back(stats.occluded_frames > 0 ? "occlusion" : "no_occlusion");
  c.push_back(spec.camera_motion.IsStatic() ? "passive" : "active");
  return c;
}

namespace {
SynthSequenceSummary Summarize(const SynthSpec& spec,
                               const std::vector<SynthTruth>& truth) {
  SynthSequenceSummary s;
  s.name = spec.name;
  s.stats = ComputeSynthStats(truth, spec.camera);
  s.categories = SynthCategories(spec, s.stats);
  s.num_frames = static_cast<int>(truth.size());
  // Declared intentions that the ground truth contradicts are a scene
  // design error worth a warning (the suite test makes them failures).
  for (const std::string& declared : spec.Categories()) {
    if (std::find(s.categories.begin(), s.categories.end(), declared) ==
        s.categories.end()) {
      std::ostringstream m;
      m << "synthetic sequence '" << spec.name << "' is meant to be '" << declared
        << "' but measures as " << s.categories[1] << "/" << s.categories[2] << "/"
        << s.categories[3] << " (speed " << s.stats.speed << ", area "
        << s.stats.median_area_fraction << ")";
      LogWarning(m.str());
    }
  }
  return s;
}
}  // namespace

std::optional<SynthSequenceSummary> MeasureSynthScene(const SynthScene& scene,
                                                      const ProgressCallback& progress) {
  std::vector<SynthTruth> truth;
  const int n = scene.NumFrames();
  truth.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    truth.push_back(scene.RenderTruth(i));
    if (progress && !progress(static_cast<double>(i + 1) / n)) return std::nullopt;
  }
  return Summarize(scene.Spec(), truth);
}

std::optional<SynthSequenceSummary> WriteSynthSequence(const SynthSpec& spec,
                                                       const std::filesystem::path& dir,
                                                       const ProgressCallback& progress) {
  const SynthScene scene(spec);
  if (!scene.RenderTruth(0).box) {
    throw std::invalid_argument("synthetic sequence '" + spec.name +
                                "': the target is not visible in frame 0");
  }
  std::error_code ec;
  const bool existed = std::filesystem::exists(dir, ec);
  PtbSequenceWriter writer(dir, spec.camera);
  std::vector<SynthTruth> truth;
  truth.reserve(static_cast<size_t>(spec.num_frames));
  for (int i = 0; i < spec.num_frames; ++i) {
    SynthFrame frame = scene.Render(i, /*with_buffers=*/false);
    writer.Append(frame.rgbd);
    truth.push_back(frame.truth);
    if (progress && !progress(static_cast<double>(i + 1) / spec.num_frames)) {
      if (!existed) std::filesystem::remove_all(dir, ec);
      return std::nullopt;
    }
  }
  std::vector<MaybeBox> boxes;
  boxes.reserve(truth.size());
  for (const SynthTruth& g : truth) boxes.push_back(g.box);
  SynthSequenceSummary summary = Summarize(spec, truth);
  summary.name = dir.filename().string();
  writer.SetGroundTruth(boxes);
  writer.SetInitBox(*boxes.front());
  writer.SetCategories(summary.categories);
  writer.Finish();
  return summary;
}

}  // namespace rgbd::tracking
