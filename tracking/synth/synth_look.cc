#include "tracking/synth/synth_scene_internal.h"

#include <algorithm>
#include <cmath>
#include <vector>

// How things look: colours, materials and the random look of an actor.

namespace rgbd::tracking::synth_internal {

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

}  // namespace rgbd::tracking::synth_internal
