#include "tracking/synth/synth_suite.h"

#include <algorithm>
#include <cmath>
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
