#include "tracking/synth/synth_scene_internal.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

// The room (floor, walls, decor) and the furniture and clutter placed in it
// clear of the target, the other actors and the camera's view of them.

namespace rgbd::tracking {
namespace synth_internal {
namespace {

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

}  // namespace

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

}  // namespace synth_internal

using Eigen::Vector2d;
using Eigen::Vector3d;
using synth_internal::Actor;
using synth_internal::Bounds;
using synth_internal::BoundsOf;
using synth_internal::Furniture;
using synth_internal::KeepOut;
using synth_internal::MakeFurniture;
using synth_internal::Place;
using synth_internal::Pose;
using synth_internal::Rng;
using synth_internal::RotZ;
using synth_internal::Xy;
using synth_internal::kPi;
using synth_internal::kRoomBack;
using synth_internal::kRoomHalfWidth;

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

}  // namespace rgbd::tracking
