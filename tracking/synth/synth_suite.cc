#include "tracking/synth/synth_suite.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

#include "tracking/core/parallel_for.h"
#include "tracking/io/dataset.h"

namespace rgbd::tracking {
namespace {

using Eigen::Vector3d;

// A floor waypoint (people and animals) or a centre at height z (objects).
Vector3d P(double x, double y, double z = 0.0) { return {x, y, z}; }

SynthSpec Base(const std::string& name,
               uint64_t seed,
               int frames,
               SynthTargetKind kind,
               SynthSizeClass size,
               SynthSpeedClass speed) {
  SynthSpec s;
  s.name = name;
  s.seed = seed;
  s.num_frames = frames;
  s.target = kind;
  s.expected_size = size;
  s.expected_speed = speed;
  return s;
}

constexpr auto kHuman = SynthTargetKind::kHuman;
constexpr auto kAnimal = SynthTargetKind::kAnimal;
constexpr auto kRigid = SynthTargetKind::kRigid;
constexpr auto kLarge = SynthSizeClass::kLarge;
constexpr auto kSmall = SynthSizeClass::kSmall;
constexpr auto kSlow = SynthSpeedClass::kSlow;
constexpr auto kFast = SynthSpeedClass::kFast;

}  // namespace

std::vector<SynthSpec> BuiltInSuite() {
  std::vector<SynthSpec> suite;

  {  // A person walks across the room and disappears behind a cabinet.
    SynthSpec s = Base("synth_human_walk_occ", 101, 150, kHuman, kLarge, kSlow);
    s.path = {P(-1.6, 3.0), P(1.5, 3.1)};
    s.target_speed = 0.8;
    s.occlusion = SynthOcclusion::kFull;
    s.occlusion_time_s = 2.2;
    s.occlusion_frames = 16;
    s.clutter = 8;
    suite.push_back(s);
  }
  {  // The paper's "student with bag": someone walks slowly in front of a
     // person who stands and gestures, covering them bit by bit.
    SynthSpec s = Base("synth_human_bag_gradual", 102, 180, kHuman, kLarge, kSlow);
    s.path = {P(0.2, 3.3), P(0.5, 3.4)};
    s.target_speed = 0.15;
    s.occlusion = SynthOcclusion::kGradual;
    s.occlusion_time_s = 3.0;
    s.occlusion_frames = 100;
    s.clutter = 7;
    suite.push_back(s);
  }
  {  // A striped shirt; a low sofa-like box hides the legs for a while.
    SynthSpec s = Base("synth_human_partial_textured", 103, 150, kHuman, kLarge, kSlow);
    s.path = {P(1.5, 2.8), P(-1.5, 2.9)};
    s.target_speed = 0.75;
    s.textured_target = true;
    s.occlusion = SynthOcclusion::kPartial;
    s.occlusion_time_s = 2.5;
    s.occlusion_frames = 30;
    s.clutter = 6;
    suite.push_back(s);
  }
  {  // Walks from the back of the room up to the camera: a large depth and
     // scale change.
    SynthSpec s = Base("synth_human_toward_camera", 104, 150, kHuman, kLarge, kSlow);
    s.path = {P(0.4, 4.8), P(-0.2, 3.4), P(0.1, 1.7)};
    s.target_speed = 0.85;
    s.clutter = 8;
    suite.push_back(s);
  }
  {  // Runs across while the operator pans after them with a hand-held camera.
    SynthSpec s = Base("synth_human_run_active", 105, 120, kHuman, kLarge, kFast);
    s.path = {P(-2.2, 3.3), P(2.1, 3.3), P(2.2, 4.1), P(-2.2, 4.2)};
    s.target_speed = 3.4;
    s.camera_motion.follow = 0.08;
    s.camera_motion.shake_deg = 0.8;
    s.clutter = 10;
    suite.push_back(s);
  }
  {  // A child running to and fro at the back of the room.
    SynthSpec s = Base("synth_human_child_far", 106, 150, kHuman, kSmall, kFast);
    s.path = {P(-1.6, 4.9), P(1.4, 5.0), P(1.6, 4.4), P(-1.4, 4.3), P(-1.6, 4.8)};
    s.target_scale = 0.62;
    s.target_speed = 2.4;
    s.clutter = 8;
    suite.push_back(s);
  }
  {  // A look-alike in the same clothes walks the other way behind.
    SynthSpec s = Base("synth_human_distractor", 107, 150, kHuman, kLarge, kSlow);
    s.path = {P(-1.3, 2.7), P(1.3, 2.7)};
    s.target_speed = 0.6;
    s.distractor = true;
    s.clutter = 5;
    suite.push_back(s);
  }
  {  // A cluttered room filmed by someone following the target.
    SynthSpec s = Base("synth_human_clutter_active", 108, 180, kHuman, kLarge, kSlow);
    s.path = {P(-1.0, 3.0), P(0.5, 2.6), P(1.4, 3.4), P(0.2, 4.2), P(-1.2, 3.6)};
    s.target_speed = 0.9;
    s.clutter = 18;
    s.camera_motion.follow = 0.15;
    s.camera_motion.shake_deg = 0.6;
    suite.push_back(s);
  }
  {  // A dog trotting along the room.
    SynthSpec s = Base("synth_animal_trot", 201, 150, kAnimal, kLarge, kSlow);
    s.path = {P(-1.0, 2.2), P(1.0, 2.3), P(1.2, 3.0), P(-0.6, 3.2)};
    s.target_speed = 0.9;
    s.clutter = 8;
    suite.push_back(s);
  }
  {  // A dog walks behind a low box while the camera pans.
    SynthSpec s = Base("synth_animal_occ_active", 202, 150, kAnimal, kLarge, kSlow);
    s.path = {P(-1.3, 2.5), P(1.3, 2.6)};
    s.target_speed = 0.7;
    s.textured_target = true;
    s.occlusion = SynthOcclusion::kPartial;
    s.occlusion_frames = 25;
    s.camera_motion.pan_amplitude_deg = 8.0;
    s.camera_motion.pan_period_s = 5.0;
    s.clutter = 8;
    suite.push_back(s);
  }
  {  // A small animal dashing across the floor.
    SynthSpec s = Base("synth_animal_small_fast", 203, 120, kAnimal, kSmall, kFast);
    s.path = {P(-1.1, 2.6), P(1.1, 2.5), P(1.4, 3.2), P(-1.3, 3.3)};
    s.target_scale = 0.45;
    s.target_speed = 3.0;
    s.clutter = 8;
    suite.push_back(s);
  }
  {  // A dog trots behind a cabinet coloured like its coat; the camera
     // follows it.
    SynthSpec s = Base("synth_animal_full_occ_active", 204, 150, kAnimal, kLarge, kSlow);
    s.path = {P(-1.8, 2.9), P(2.2, 2.9)};
    s.target_scale = 0.95;
    s.target_speed = 1.0;
    s.occlusion = SynthOcclusion::kFull;
    s.occlusion_time_s = 1.9;
    s.occlusion_frames = 8;
    s.camera_motion.follow = 0.12;
    s.occluder_like_target = true;
    s.clutter = 6;
    suite.push_back(s);
  }
  {  // A ball thrown across the room, bouncing.
    SynthSpec s = Base("synth_rigid_ball_fast", 301, 120, kRigid, kSmall, kFast);
    s.rigid_shape = SynthRigidShape::kBall;
    s.path = {
        P(-1.3, 2.3, 0.15), P(1.3, 2.4, 0.15), P(1.3, 2.9, 0.15), P(-1.3, 3.0, 0.15)};
    s.target_speed = 2.6;
    s.bounce_height_m = 0.45;
    s.bounce_period_s = 0.5;
    s.tumble_deg_per_s = 360.0;
    s.textured_target = true;
    s.clutter = 8;
    suite.push_back(s);
  }
  {  // A checkered box carried slowly and turned in front of the camera.
    SynthSpec s = Base("synth_rigid_box_textured", 302, 150, kRigid, kLarge, kSlow);
    s.rigid_shape = SynthRigidShape::kBox;
    s.path = {P(-0.3, 1.3, 1.0), P(0.3, 1.4, 1.15), P(0.1, 1.6, 0.95)};
    s.target_speed = 0.15;
    s.spin_deg_per_s = 35.0;
    s.tumble_deg_per_s = 12.0;
    s.textured_target = true;
    s.clutter = 6;
    suite.push_back(s);
  }
  {  // A toy moved around a cluttered room, filmed with a panning camera.
    SynthSpec s = Base("synth_rigid_toy_clutter_active", 303, 180, kRigid, kSmall, kSlow);
    s.rigid_shape = SynthRigidShape::kToy;
    s.path = {P(-0.8, 2.4, 1.0), P(0.4, 2.2, 0.9), P(0.9, 2.8, 1.2), P(-0.3, 3.0, 1.1)};
    s.target_speed = 0.35;
    s.spin_deg_per_s = 25.0;
    s.clutter = 20;
    s.camera_motion.pan_amplitude_deg = 6.0;
    s.camera_motion.pan_period_s = 5.0;
    s.camera_motion.shake_deg = 0.5;
    suite.push_back(s);
  }
  {  // A can carried away from the camera and back: depth change.
    SynthSpec s = Base("synth_rigid_depth_change", 304, 180, kRigid, kSmall, kSlow);
    s.rigid_shape = SynthRigidShape::kCan;
    s.path = {P(0.0, 1.2, 1.0),
              P(0.2, 2.6, 1.0),
              P(0.3, 3.8, 1.0),
              P(-0.1, 2.6, 1.0),
              P(0.0, 1.4, 1.0)};
    s.target_speed = 0.8;
    s.textured_target = true;
    s.spin_deg_per_s = 40.0;
    s.clutter = 8;
    suite.push_back(s);
  }
  {  // The light dims and brightens while a box moves slowly.
    SynthSpec s = Base("synth_rigid_illumination", 305, 150, kRigid, kLarge, kSlow);
    s.rigid_shape = SynthRigidShape::kBox;
    s.target_scale = 1.3;
    s.path = {P(-0.4, 1.5, 0.9), P(0.4, 1.6, 1.0)};
    s.target_speed = 0.2;
    s.spin_deg_per_s = 20.0;
    s.illumination_change = 0.45;
    s.illumination_period_s = 3.0;
    s.clutter = 8;
    suite.push_back(s);
  }
  {  // An object passes behind a screen of its own colour while the camera
     // slides sideways.
    SynthSpec s =
        Base("synth_rigid_similar_occluder_active", 306, 150, kRigid, kSmall, kSlow);
    s.rigid_shape = SynthRigidShape::kBox;
    s.path = {P(-1.2, 2.6, 1.0), P(1.2, 2.6, 1.05)};
    s.target_speed = 0.5;
    s.spin_deg_per_s = 30.0;
    s.occlusion = SynthOcclusion::kFull;
    s.occlusion_frames = 20;
    s.occluder_like_target = true;
    s.camera_motion.dolly_amplitude = Vector3d(0.3, 0.0, 0.0);
    s.camera_motion.dolly_period_s = 6.0;
    s.clutter = 8;
    suite.push_back(s);
  }
  return suite;
}

SynthSpec DemoSpec() {
  SynthSpec s = Base("synth_demo", 7, 150, kHuman, kLarge, kSlow);
  s.path = {P(-1.3, 3.4), P(1.2, 3.4), P(1.6, 2.8), P(1.2, 2.3)};  // fully in view at frame 0
  s.target_speed = 0.9;
  s.textured_target = true;
  s.occlusion = SynthOcclusion::kFull;
  s.occlusion_time_s = 1.9;
  s.occlusion_frames = 5;
  s.clutter = 10;
  return s;
}

namespace {

// Uniform numbers from std::mt19937_64, converted here for portability (the
// standard distributions differ between standard libraries).
class Draw {
 public:
  explicit Draw(uint64_t seed) : engine_(seed) {}
  double operator()() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double operator()(double a, double b) { return a + (b - a) * (*this)(); }
  bool Chance(double p) { return (*this)() < p; }
  int Int(int lo, int hi) {
    return lo + std::min(hi - lo, static_cast<int>((*this)() * (hi - lo + 1)));
  }

 private:
  std::mt19937_64 engine_;
};

SynthSpec DrawRandomSpec(uint64_t seed, int attempt) {
  Draw d(SynthHash(seed, 0xC0FFEE, static_cast<uint64_t>(attempt)));
  SynthSpec s;
  s.name = "synth_" + std::to_string(seed);
  s.seed = seed;
  s.num_frames = 150;
  const int kind = d.Int(0, 2);
  s.target = kind == 0 ? kHuman : (kind == 1 ? kAnimal : kRigid);
  s.rigid_shape = static_cast<SynthRigidShape>(d.Int(0, 3));
  const double u = d();
  s.occlusion =
      u < 0.35
          ? SynthOcclusion::kNone
          : (u < 0.55 ? SynthOcclusion::kPartial
                      : (u < 0.8 ? SynthOcclusion::kFull : SynthOcclusion::kGradual));
  s.occlusion_time_s = d(2.0, 3.2);
  s.occlusion_frames = d.Int(12, 30);
  s.occluder_like_target = d.Chance(0.3);

  double depth = 3.0, speed = 1.0, height = 0.0;
  switch (s.target) {
    case kHuman:
      s.target_scale = d(0.85, 1.1);
      depth = d(2.3, 4.3);
      speed = d.Chance(0.15) ? d(2.5, 3.5) : d(0.5, 1.5);
      break;
    case kAnimal:
      s.target_scale = d(0.45, 1.2);
      depth = d(1.6, 3.5);
      speed = d(0.4, 2.2);
      break;
    case kRigid:
      s.target_scale = d(0.7, 1.5);
      depth = d(1.2, 3.0);
      speed = d(0.2, 2.2);
      height = d(0.6, 1.5);
      s.spin_deg_per_s = d(0.0, 120.0);
      if (d.Chance(0.5)) s.tumble_deg_per_s = d(0.0, 90.0);
      if (d.Chance(0.2)) {
        s.bounce_height_m = d(0.1, 0.4);
        s.bounce_period_s = d(0.4, 1.0);
        height = 0.2 * s.target_scale + 0.05;
      }
      break;
  }
  s.target_speed = speed;
  // Occluders need a target that moves across the line of sight; otherwise
  // the path is across, along the line of sight, or a wander.
  const int path_kind = s.occlusion == SynthOcclusion::kNone ? d.Int(0, 2) : 0;
  const double sign = d.Chance(0.5) ? 1.0 : -1.0;
  auto clamp_point = [](Vector3d p) {
    p.x() = std::clamp(p.x(), -2.9, 2.9);
    p.y() = std::clamp(p.y(), 0.9, 5.4);
    return p;
  };
  if (path_kind == 0) {
    const double a = 0.42 * depth;
    s.path = {P(-sign * a, depth, height), P(sign * a, depth + d(-0.2, 0.2), height)};
    if (d.Chance(0.5)) {
      s.path.push_back(P(sign * (a + 0.3), depth + 0.6, height));
      s.path.push_back(P(-sign * a * 0.5, depth + 0.8, height));
    }
  } else if (path_kind == 1) {
    const double x = d(-0.5, 0.5);
    s.path = {P(x, depth + 1.2, height), P(-x, std::max(1.3, depth - 1.2), height)};
    if (d.Chance(0.5)) std::reverse(s.path.begin(), s.path.end());
  } else {
    for (int i = 0; i < 4; ++i) {
      const double y = d(std::max(1.4, depth - 1.0), depth + 1.0);
      s.path.push_back(P(d(-0.35, 0.35) * y, y, height > 0.0 ? d(0.6, 1.5) : 0.0));
    }
  }
  for (Vector3d& p : s.path) p = clamp_point(p);

  s.textured_target = d.Chance(0.4);
  s.clutter = d.Int(3, 14);
  s.distractor = d.Chance(0.3);
  if (d.Chance(0.25)) {
    s.illumination_change = d(0.2, 0.5);
    s.illumination_period_s = d(2.0, 6.0);
  }
  if (d.Chance(0.5)) {
    SynthCameraMotion& m = s.camera_motion;
    switch (d.Int(0, 3)) {
      case 0:
        m.pan_amplitude_deg = d(4.0, 12.0);
        m.pan_period_s = d(4.0, 8.0);
        break;
      case 1:
        m.dolly_amplitude = Vector3d(d(0.2, 0.6), 0.0, 0.0);
        m.dolly_period_s = d(4.0, 8.0);
        break;
      case 2:
        m.follow = d(0.08, 0.3);
        break;
      default:
        m.follow = d(0.1, 0.2);
        m.shake_deg = d(0.3, 1.0);
        break;
    }
  }
  return s;
}

}  // namespace

SynthSpec RandomSpec(uint64_t seed) {
  // Redraw until the target is well inside the first frame (checked on a
  // small rendering of the ground truth, which is cheap).
  SynthSpec spec;
  for (int attempt = 0; attempt < 50; ++attempt) {
    spec = DrawRandomSpec(seed, attempt);
    if (!spec.Check()) continue;
    const SynthSpec small = spec.WithImageSize(160, 120);
    const SynthTruth truth = SynthScene(small).RenderTruth(0);
    if (truth.box && truth.visible_fraction >= 0.95 && truth.box->x > 0 &&
        truth.box->y > 0 && truth.box->Right() < 160 && truth.box->Bottom() < 120) {
      return spec;
    }
  }
  // Practically unreachable; still a valid scene under the promised name.
  spec = DemoSpec();
  spec.name = "synth_" + std::to_string(seed);
  spec.seed = seed;
  return spec;
}

std::optional<std::vector<SynthSequenceSummary>> WriteSynthDataset(
    const std::vector<SynthSpec>& specs,
    const std::filesystem::path& dir,
    int threads,
    const ProgressCallback& progress) {
  std::set<std::string> names;
  // Progress counts frames, so that a long sequence weighs more.
  std::vector<double> frames;
  for (const SynthSpec& s : specs) {
    if (!s.Check())
      throw std::invalid_argument("synthetic dataset: invalid spec '" + s.name + "'");
    if (!names.insert(s.name).second) {
      throw std::invalid_argument("synthetic dataset: sequence name '" + s.name +
                                  "' used twice");
    }
    frames.push_back(s.num_frames);
  }
  std::filesystem::create_directories(dir);
  const int n = static_cast<int>(specs.size());
  std::vector<std::optional<SynthSequenceSummary>> results(n);
  const bool finished = ParallelFor(
      n,
      std::max(threads, 1),
      [&](int k, const ItemProgress& sequence_progress) {
        results[k] = WriteSynthSequence(specs[k], dir / specs[k].name, sequence_progress);
        return results[k].has_value();
      },
      progress,
      frames);
  if (!finished) return std::nullopt;

  std::vector<SynthSequenceSummary> summaries;
  std::vector<ManifestEntry> entries;
  for (auto& r : results) {
    entries.push_back({r->name, r->categories});
    summaries.push_back(std::move(*r));
  }
  WriteManifest(dir / "manifest.json", entries);
  return summaries;
}

std::optional<std::vector<SynthSequenceSummary>> WriteSuite(
    const std::filesystem::path& dir,
    int threads,
    const ProgressCallback& progress,
    int num_frames) {
  std::vector<SynthSpec> specs = BuiltInSuite();
  if (num_frames > 0) {
    for (SynthSpec& s : specs) s.num_frames = num_frames;
  }
  return WriteSynthDataset(specs, dir, threads, progress);
}

}  // namespace rgbd::tracking
