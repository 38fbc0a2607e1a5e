#include "tracking/synth/synth_random.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "tracking/core/text_io.h"
#include "tracking/synth/synth_scene_internal.h"
#include "tracking/synth/synth_suite.h"

namespace rgbd::tracking {
namespace {

using Eigen::Vector3d;

using synth_internal::Rng;

// Log-uniform in [a, b], a > 0: as many small values as large ones.
double LogUniform(Rng& rng, double a, double b) { return a * std::pow(b / a, rng.Uniform()); }

// Stratified draws: in every block of pattern.size() consecutive seeds
// (1-10, 11-20, ...) each entry of `pattern` is taken exactly once, in an
// order shuffled by the block, so that every split of whole blocks has the
// same mix of kinds and occlusions.
int Stratified(uint64_t seed, uint64_t salt, std::vector<int> pattern) {
  const uint64_t n = pattern.size();
  const uint64_t index = seed > 0 ? seed - 1 : 0;
  Rng shuffle(SynthHash(index / n, salt));
  for (size_t i = pattern.size() - 1; i > 0; --i) {
    std::swap(pattern[i], pattern[static_cast<size_t>(shuffle.Int(0, static_cast<int>(i)))]);
  }
  return pattern[index % n];
}

// Heights at target_scale 1 (metres): a 1.75 m person, a dog ~0.55 m at
// the shoulders with its head up, an object ~0.35 m. Used only to aim the
// drawn image height; the categories are measured on the ground truth.
double NaturalHeight(SynthTargetKind kind) {
  switch (kind) {
    case SynthTargetKind::kHuman:
      return 1.75;
    case SynthTargetKind::kAnimal:
      return 0.6;
    case SynthTargetKind::kRigid:
      return 0.35;
  }
  return 1.0;
}

const char* ShapeName(SynthRigidShape shape) {
  switch (shape) {
    case SynthRigidShape::kBox:
      return "box";
    case SynthRigidShape::kBall:
      return "ball";
    case SynthRigidShape::kCan:
      return "can";
    case SynthRigidShape::kToy:
      return "toy";
  }
  return "box";
}

const char* OcclusionName(SynthOcclusion o) {
  switch (o) {
    case SynthOcclusion::kNone:
      return "none";
    case SynthOcclusion::kPartial:
      return "partial";
    case SynthOcclusion::kFull:
      return "full";
    case SynthOcclusion::kGradual:
      return "gradual";
  }
  return "none";
}

std::string FamilyName(uint64_t seed) {
  char name[32];
  std::snprintf(name, sizeof(name), "rand_%04llu", static_cast<unsigned long long>(seed));
  return name;
}

// Keeps a floor point (or an object's centre) inside the room, 0.6 m from
// the side walls for people and animals, in front of the camera.
Vector3d Inside(Vector3d p, bool walker) {
  const double side = walker ? 2.6 : 2.9;
  p.x() = std::clamp(p.x(), -side, side);
  p.y() = std::clamp(p.y(), 0.8, walker ? 4.9 : 5.2);
  return p;
}

SynthSpec DrawFamilySpec(uint64_t seed, int attempt, SynthFactors* f) {
  // The kind and the occlusion come from the seed alone (stratified, 4
  // people, 3 animals, 3 objects in ten; 7 without occlusion, 5 partial,
  // 5 full and 3 gradual in twenty): redrawing the rest until the scene is
  // well posed must not favour what is easier to pose.
  Rng head(SynthHash(seed, 0xFA111E5));
  Rng d(SynthHash(seed, 0xFA111E6, static_cast<uint64_t>(attempt)));
  SynthSpec s;
  s.name = FamilyName(seed);
  s.seed = seed;
  s.num_frames = 120;
  *f = SynthFactors{};
  f->name = s.name;
  f->seed = seed;

  const int kind = Stratified(seed, 0xC1, {0, 0, 0, 0, 1, 1, 1, 2, 2, 2});
  s.target = kind == 0 ? SynthTargetKind::kHuman
                       : (kind == 1 ? SynthTargetKind::kAnimal : SynthTargetKind::kRigid);
  s.rigid_shape = static_cast<SynthRigidShape>(head.Int(0, 3));
  const bool walker = s.target != SynthTargetKind::kRigid;
  f->target = s.target == SynthTargetKind::kHuman    ? "human"
              : s.target == SynthTargetKind::kAnimal ? "animal"
                                                     : ShapeName(s.rigid_shape);

  // Size: people from a child far away to an adult close by; animals and
  // objects from 20 px to half the image height.
  const double fx = s.camera.fx;
  double depth = 3.0;
  if (s.target == SynthTargetKind::kHuman) {
    s.target_scale = d.Uniform(0.55, 1.15);
    depth = d.Uniform(2.2, 4.9);
  } else {
    const double height_px = LogUniform(d, 20.0, 240.0);
    depth = s.target == SynthTargetKind::kAnimal ? d.Uniform(1.2, 4.8) : d.Uniform(0.9, 5.0);
    const double lo = s.target == SynthTargetKind::kAnimal ? 0.35 : 0.25;
    const double hi = s.target == SynthTargetKind::kAnimal ? 1.6 : 2.5;
    s.target_scale = std::clamp(height_px * depth / (fx * NaturalHeight(s.target)), lo, hi);
    // Whatever the clamp left of the drawn height is made up by the depth.
    depth = std::clamp(fx * NaturalHeight(s.target) * s.target_scale / height_px, 0.9, 5.0);
  }
  f->height_px = fx * NaturalHeight(s.target) * s.target_scale / depth;
  s.textured_target = d.Chance(0.45);
  f->textured = s.textured_target;

  // Occlusion (the occluder is placed on the line of sight at
  // occlusion_time_s, so the target must move across it).
  s.occlusion = static_cast<SynthOcclusion>(Stratified(
      seed, 0xC2, {0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 3, 3, 3}));
  s.occlusion_time_s = d.Uniform(0.8, 2.8);
  switch (s.occlusion) {
    case SynthOcclusion::kPartial:
      s.occlusion_frames = d.Int(8, 45);
      break;
    case SynthOcclusion::kFull:
      s.occlusion_frames = d.Int(4, 40);
      break;
    case SynthOcclusion::kGradual:
      s.occlusion_frames = d.Int(30, 90);
      break;
    case SynthOcclusion::kNone:
      break;
  }
  s.occluder_like_target = s.occlusion != SynthOcclusion::kNone && d.Chance(0.3);
  f->occlusion = OcclusionName(s.occlusion);
  f->occlusion_frames = s.occlusion == SynthOcclusion::kNone ? 0 : s.occlusion_frames;
  f->occluder_like_target = s.occluder_like_target;

  // Speed in the image: a quarter of the sequences slow (under 2 px a
  // frame), the rest up to 40 px, more of them slow than fast.
  double speed_px = d.Chance(0.25) ? d.Uniform(0.0, 2.0) : 2.0 + 38.0 * std::pow(d.Uniform(), 1.6);
  if (s.occlusion == SynthOcclusion::kGradual) speed_px = std::min(speed_px, d.Uniform(0.0, 3.0));
  const double max_speed = s.target == SynthTargetKind::kHuman ? 4.0 : 5.0;
  s.target_speed = std::min(max_speed, speed_px * depth * s.fps / fx);
  f->speed_px = s.target_speed * fx / (depth * s.fps);

  // The path. Long enough for the whole sequence at that speed: back and
  // forth across the view, turning sharply at the ends.
  const double height =
      walker ? 0.0 : (d.Chance(0.2) ? 0.2 * s.target_scale + 0.05 : d.Uniform(0.5, 1.6));
  const double run = s.target_speed * s.num_frames / s.fps;
  const double u_path = d.Uniform();
  std::string path_kind;
  if (s.occlusion != SynthOcclusion::kNone || u_path < 0.45) {
    path_kind = "across";
    const double a = d.Uniform(0.3, 0.45) * depth;
    const double sign = d.Chance(0.5) ? 1.0 : -1.0;
    s.path = {Vector3d(-sign * a, depth, height)};
    double length = 0.0;
    for (int leg = 0; leg < 10 && length < run; ++leg) {
      const double x = (leg % 2 == 0 ? sign : -sign) * a * d.Uniform(0.7, 1.0);
      const Vector3d next(x, depth + d.Uniform(-0.3, 0.3), height);
      length += (next - s.path.back()).norm();
      s.path.push_back(next);
    }
  } else if (u_path < 0.65) {
    path_kind = "depth";
    const double near = std::max(walker ? 1.8 : 0.9, depth - d.Uniform(0.8, 2.0));
    const double far = std::min(walker ? 4.9 : 5.2, depth + d.Uniform(0.5, 1.5));
    const double x = d.Uniform(-0.3, 0.3) * depth;
    s.path = {Vector3d(x, far, height), Vector3d(-0.5 * x, near, height)};
    if (d.Chance(0.5)) std::reverse(s.path.begin(), s.path.end());
    s.target_speed = std::min(s.target_speed, d.Uniform(0.3, 2.5));
  } else if (u_path < 0.9) {
    path_kind = "wander";
    s.path = {Vector3d(d.Uniform(-0.3, 0.3) * depth, depth, height)};
    double length = 0.0;
    for (int i = 0; i < 10 && (i < 3 || length < run); ++i) {
      const double y = d.Uniform(std::max(walker ? 1.8 : 0.9, depth - 1.2), depth + 1.2);
      const Vector3d next(d.Uniform(-0.38, 0.38) * y, y, walker ? 0.0 : d.Uniform(0.5, 1.6));
      length += (next - s.path.back()).norm();
      s.path.push_back(next);
    }
  } else {
    path_kind = "still";
    s.path = {Vector3d(d.Uniform(-0.3, 0.3) * depth, depth, height)};
    s.target_speed = 0.0;
  }
  for (Vector3d& p : s.path) p = Inside(p, walker);
  f->path = path_kind;
  if (path_kind != "across") f->speed_px = s.target_speed * fx / (depth * s.fps);

  if (s.target == SynthTargetKind::kRigid) {
    if (d.Chance(0.7)) s.spin_deg_per_s = d.Uniform(-180.0, 180.0);
    if (d.Chance(0.4)) s.tumble_deg_per_s = d.Uniform(-120.0, 120.0);
    if (height < 0.5 && d.Chance(0.6)) {
      s.bounce_height_m = d.Uniform(0.05, 0.4);
      s.bounce_period_s = d.Uniform(0.3, 1.2);
    }
  }

  s.clutter = d.Int(0, 24);
  s.distractor = d.Chance(0.35);
  f->clutter = s.clutter;
  f->distractor = s.distractor;
  if (d.Chance(0.3)) {
    s.illumination_change = d.Uniform(0.1, 0.6);
    s.illumination_period_s = d.Uniform(1.0, 6.0);
  }
  f->illumination_change = s.illumination_change;

  // The camera: still in about half the sequences; otherwise any mix of a
  // pan (up to ~125 degrees a second), a dolly, an operator following the
  // target and hand-held shake.
  SynthCameraMotion& m = s.camera_motion;
  // From a robot's height to a tall person's hand, aimed near the target's
  // middle in the first frame (not centred on it).
  m.position.z() = d.Uniform(0.6, 1.8);
  const double middle = s.target == SynthTargetKind::kHuman    ? 0.9 * s.target_scale
                        : s.target == SynthTargetKind::kAnimal ? 0.3 * s.target_scale
                                                               : s.path.front().z();
  const Vector3d start = s.path.front();
  m.pitch_deg = std::atan2(m.position.z() - middle, start.y()) * 180.0 / 3.14159265358979323846 +
                d.Uniform(-6.0, 6.0);
  m.yaw_deg = d.Uniform(-8.0, 8.0);
  std::string camera;
  const auto add = [&camera](const char* what) {
    camera += camera.empty() ? what : std::string("+") + what;
  };
  if (d.Chance(0.5)) {
    if (d.Chance(0.4)) {
      m.pan_amplitude_deg = LogUniform(d, 3.0, 30.0);
      m.pan_period_s = d.Uniform(1.5, 8.0);
      add("pan");
    }
    if (d.Chance(0.3)) {
      m.dolly_amplitude = Vector3d(d.Uniform(0.1, 0.8), d.Uniform(-0.3, 0.3), d.Uniform(-0.1, 0.1));
      m.dolly_period_s = d.Uniform(2.0, 8.0);
      add("dolly");
    }
    if (d.Chance(0.4)) {
      m.follow = d.Uniform(0.05, 0.35);
      add("follow");
    }
    if (camera.empty() || d.Chance(0.4)) {
      m.shake_deg = LogUniform(d, 0.2, 3.0);
      add("shake");
    }
  }
  f->camera = camera.empty() ? "still" : camera;

  // The sensor: Kinect noise from clean to poor, at times a short range
  // that loses a far target's depth altogether.
  SynthDepthNoise& n = s.depth_noise;
  n.noise_coefficient *= d.Uniform(0.8, 2.5);
  n.dropout_probability = LogUniform(d, 0.001, 0.05);
  n.edge_hole_probability = d.Uniform(0.2, 0.9);
  n.max_range_m = d.Chance(0.1) ? d.Uniform(3.5, 5.0) : d.Uniform(5.0, 8.0);
  f->depth_dropout = n.dropout_probability;
  s.color_noise.sigma = d.Uniform(0.5, 8.0);
  s.color_noise.blur_sigma = d.Uniform(0.3, 1.8);
  f->color_noise = s.color_noise.sigma;

  // What real Kinect footage adds (tum_fr1 sequences): motion blur from a
  // hand-held camera, black or shiny targets the depth sensor barely reads.
  if (d.Chance(0.35)) s.motion_blur = d.Uniform(0.2, 0.9);
  if (d.Chance(0.15)) {
    s.dark_target = true;
    s.dark_target_gain = d.Uniform(0.1, 0.35);
    s.target_depth_dropout = d.Uniform(0.4, 0.95);
  } else if (d.Chance(0.15)) {
    s.target_depth_dropout = d.Uniform(0.05, 0.3);
  }
  const double u_distractor = d.Uniform();
  s.distractor_depth = u_distractor < 0.4   ? SynthDistractorDepth::kBehind
                       : u_distractor < 0.7 ? SynthDistractorDepth::kNear
                                            : SynthDistractorDepth::kInFront;
  f->motion_blur = s.motion_blur;
  f->dark_target = s.dark_target;
  f->target_depth_dropout = s.target_depth_dropout;
  if (s.distractor) {
    f->distractor_depth = u_distractor < 0.4 ? "behind" : u_distractor < 0.7 ? "near" : "in_front";
  }
  return s;
}

// The target is inside frame 0 and has a box in at least 40 % of the
// frames (ground truth rendered small, which is cheap).
bool WellPosed(const SynthSpec& spec) {
  if (!spec.Check()) return false;
  const SynthSpec small = spec.WithImageSize(160, 120);
  const SynthScene scene(small);
  const SynthTruth first = scene.RenderTruth(0);
  if (!first.box || first.visible_fraction < 0.95 || first.box->x <= 0 || first.box->y <= 0 ||
      first.box->Right() >= 160 || first.box->Bottom() >= 120) {
    return false;
  }
  int with_box = 0, sampled = 0;
  for (int i = 0; i < spec.num_frames; i += 4, ++sampled) {
    if (scene.RenderTruth(i).box) ++with_box;
  }
  return with_box >= 0.4 * sampled;
}

nlohmann::ordered_json ToJson(const SynthFactors& f) {
  nlohmann::ordered_json j;
  j["name"] = f.name;
  j["seed"] = f.seed;
  j["target"] = f.target;
  j["height_px"] = std::round(f.height_px * 10.0) / 10.0;
  j["speed_px"] = std::round(f.speed_px * 10.0) / 10.0;
  j["path"] = f.path;
  j["occlusion"] = f.occlusion;
  j["occlusion_frames"] = f.occlusion_frames;
  j["occluder_like_target"] = f.occluder_like_target;
  j["distractor"] = f.distractor;
  j["textured"] = f.textured;
  j["clutter"] = f.clutter;
  j["camera"] = f.camera;
  j["illumination_change"] = std::round(f.illumination_change * 100.0) / 100.0;
  j["depth_dropout"] = std::round(f.depth_dropout * 10000.0) / 10000.0;
  j["color_noise"] = std::round(f.color_noise * 10.0) / 10.0;
  j["motion_blur"] = std::round(f.motion_blur * 100.0) / 100.0;
  j["dark_target"] = f.dark_target;
  j["target_depth_dropout"] = std::round(f.target_depth_dropout * 100.0) / 100.0;
  j["distractor_depth"] = f.distractor_depth;
  return j;
}

}  // namespace

std::optional<SynthSplit> FindSynthSplit(const std::string& name) {
  const std::string key = ToLower(name);
  for (const SynthSplit& split : {kTuneSplit, kTestSplit}) {
    if (key == split.name) return split;
  }
  return std::nullopt;
}

SynthSpec FamilySpec(uint64_t seed, SynthFactors* factors) {
  SynthFactors drawn;
  for (int attempt = 0; attempt < 100; ++attempt) {
    SynthSpec spec = DrawFamilySpec(seed, attempt, &drawn);
    if (WellPosed(spec)) {
      if (factors) *factors = drawn;
      return spec;
    }
  }
  // Not reached in practice (about one draw in three is redrawn); still a
  // valid scene under the promised name.
  SynthSpec spec = DemoSpec();
  spec.name = FamilyName(seed);
  spec.seed = seed;
  spec.num_frames = 120;
  if (factors) {
    *factors = SynthFactors{};
    factors->name = spec.name;
    factors->seed = seed;
    factors->target = "human";
    factors->path = "across";
    factors->occlusion = "full";
    factors->camera = "still";
  }
  return spec;
}

std::vector<SynthSpec> FamilySpecs(uint64_t first_seed,
                                   int count,
                                   std::vector<SynthFactors>* factors) {
  if (count < 0) throw std::invalid_argument("FamilySpecs: negative count");
  std::vector<SynthSpec> specs;
  if (factors) factors->clear();
  for (int i = 0; i < count; ++i) {
    SynthFactors f;
    specs.push_back(FamilySpec(first_seed + static_cast<uint64_t>(i), &f));
    if (factors) factors->push_back(std::move(f));
  }
  return specs;
}

std::optional<std::vector<SynthSequenceSummary>> WriteSynthFamily(
    uint64_t first_seed,
    int count,
    const std::filesystem::path& dir,
    int threads,
    const ProgressCallback& progress,
    int num_frames) {
  std::vector<SynthFactors> factors;
  std::vector<SynthSpec> specs = FamilySpecs(first_seed, count, &factors);
  if (num_frames > 0) {
    for (SynthSpec& s : specs) s.num_frames = num_frames;
  }
  auto written = WriteSynthDataset(specs, dir, threads, progress);
  if (!written) return written;
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const SynthFactors& f : factors) all.push_back(ToJson(f));
  WriteFileAtomically(dir / "factors.json", all.dump(1) + "\n");
  return written;
}

}  // namespace rgbd::tracking
