#pragma once

// A tiny tune split for the tests of tracking/tune: three short 160 x 120
// sequences of a person walking across the room (behind a tall occluder,
// behind a low one, in the open; tests/tracking/synth's WalkBehind), with a manifest,
// written once per test binary.

#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/tracking/synth/synth_fixtures.h"
#include "tracking/io/dataset.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd::tracking::testing {

inline constexpr int kTuneFrames = 30;

// Writes the dataset into `dir` (which must exist); false on failure.
inline bool WriteTinyTuneSplit(const std::filesystem::path& dir) {
  std::vector<ManifestEntry> manifest;
  const struct {
    const char* name;
    SynthOcclusion occlusion;
    uint64_t seed;
  } kScenes[] = {{"walk_full", SynthOcclusion::kFull, 1},
                 {"walk_partial", SynthOcclusion::kPartial, 2},
                 {"walk_open", SynthOcclusion::kNone, 3}};
  for (const auto& scene : kScenes) {
    // The occlusion is centred on frame 20 and lasts 6 frames.
    SynthSpec spec = WalkBehind(scene.occlusion, 40);
    spec.name = scene.name;
    spec.seed = scene.seed;
    spec.occlusion_frames = 6;
    spec.num_frames = kTuneFrames;
    if (!WriteSynthSequence(spec, dir / scene.name)) return false;
    manifest.push_back({scene.name, spec.Categories()});
  }
  WriteManifest(dir / "manifest.json", manifest);
  return true;
}

}  // namespace rgbd::tracking::testing
