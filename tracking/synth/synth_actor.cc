#include "tracking/synth/synth_scene_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

// The actors' primitives at a time: a walking person, a quadruped, a rigid
// object.

namespace rgbd::tracking::synth_internal {
namespace {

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

// Direction of a limb swung by `angle` (forward positive) from hanging down,
// in the plane of `forward` and `up`.
Vector3d Swing(double angle, const Vector3d& forward, const Vector3d& up) {
  return -std::cos(angle) * up + std::sin(angle) * forward;
}

}  // namespace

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

Bounds BoundsOf(const std::vector<SynthPrimitive>& prims) {
  Bounds b;
  for (const SynthPrimitive& p : prims) b.Add(p);
  return b;
}

}  // namespace rgbd::tracking::synth_internal
