#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tracking/core/progress.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd::tracking {

// Randomized scene families: every factor of a sequence drawn from wide
// ranges, so that a tracker's values can be chosen on one set of seeds and
// judged on another it never saw (DESIGN.md section 5, "How values are
// chosen"). A sequence is a pure function of its seed.
//
// The factors (SynthFactors) and their ranges: target kind (person, animal,
// rigid object of four shapes); its height in the image, 20 px to half the
// image; texture; image speed 0 to 40 px a frame, with sudden turns and
// paths across, towards or away from the camera (scale change) or
// wandering; rigid spin, tumble and bounce; occlusion (none, partial, full,
// gradual; short or long; occluders coloured like the target); look-alike
// distractors; 0-24 pieces of clutter; light changes; a still, panning,
// dollying, following or shaking camera; Kinect depth noise, dropouts and
// edge holes, and colour noise and blur of every strength; motion blur;
// dark targets whose depth is mostly missing; distractors behind, at the
// target's depth or in front.

// A split of seeds, written down once: values are chosen on kTuneSplit only;
// kTestSplit is run after each change and reported, never used to choose.
struct SynthSplit {
  const char* name;
  uint64_t first_seed;
  int count;
};
inline constexpr SynthSplit kTuneSplit{"tune", 1, 100};
inline constexpr SynthSplit kTestSplit{"test", 1001, 100};
// The split by name ("tune", "test"); none for another name.
std::optional<SynthSplit> FindSynthSplit(const std::string& name);

// What was drawn for one sequence, in words and numbers, for reading
// results by factor (DIR/factors.json).
struct SynthFactors {
  std::string name;
  uint64_t seed = 0;
  std::string target;     // "human", "animal", "box", "ball", "can", "toy"
  double height_px = 0.0;  // intended target height in the first frame
  double speed_px = 0.0;   // intended image speed, pixels a frame
  std::string path;       // "across", "depth", "wander", "still"
  std::string occlusion;  // "none", "partial", "full", "gradual"
  int occlusion_frames = 0;
  bool occluder_like_target = false;
  bool distractor = false;
  bool textured = false;
  int clutter = 0;
  std::string camera;  // "still", "pan", "dolly", "follow", "shake", or a '+' list
  double illumination_change = 0.0;
  double depth_dropout = 0.0;
  double color_noise = 0.0;
  double motion_blur = 0.0;  // exposure, fraction of the frame interval
  bool dark_target = false;
  double target_depth_dropout = 0.0;
  std::string distractor_depth;  // "behind", "near", "in_front"; empty without one
};

// The family member of `seed`, named "rand_<seed>" (zero-padded to 4 digits):
// a well-posed scene whose target is inside the first frame and has a box
// in at least 40 % of the frames (redrawn from the seed until it is).
SynthSpec FamilySpec(uint64_t seed, SynthFactors* factors = nullptr);

// The members of seeds first_seed .. first_seed + count - 1.
std::vector<SynthSpec> FamilySpecs(uint64_t first_seed,
                                   int count,
                                   std::vector<SynthFactors>* factors = nullptr);

// Writes FamilySpecs(first_seed, count) to dir/<name>/ with dir/manifest.json
// (WriteSynthDataset: categories measured on the ground truth) and
// dir/factors.json (the SynthFactors of every sequence). std::nullopt when
// cancelled.
std::optional<std::vector<SynthSequenceSummary>> WriteSynthFamily(
    uint64_t first_seed,
    int count,
    const std::filesystem::path& dir,
    int threads,
    const ProgressCallback& progress = {},
    int num_frames = 0);

}  // namespace rgbd::tracking
