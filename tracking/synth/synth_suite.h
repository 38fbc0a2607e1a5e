#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "tracking/core/progress.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd::tracking {

// The built-in synthetic benchmark: 18 sequences of 120-180 frames that
// cover every category of the paper's Table 1 (human animal rigid, large
// small, slow fast, occlusion no_occlusion, passive active) plus textured
// targets, background clutter, look-alike distractors, occluders coloured
// like the target, depth changes and illumination changes. Every spec sets
// expected_size and expected_speed, so Categories() lists all five
// category words; the suite test checks them against the generated ground
// truth.
std::vector<SynthSpec> BuiltInSuite();

// The annotator's demo: a person walking across a furnished room behind a
// cabinet that hides them completely for a moment (150 frames).
SynthSpec DemoSpec();

// Writes every spec to dir/<spec.name>/ (WriteSynthSequence) with `threads`
// sequences rendered at once, then dir/manifest.json with the measured
// categories, in the order of `specs`. Progress is the fraction of all
// frames written, reported on the calling thread; returning false
// cancels (running sequences stop at their next frame and are removed,
// finished ones stay, no manifest is written) and the result is
// std::nullopt.
// Throws what WriteSynthSequence throws (after the other threads stop).
std::optional<std::vector<SynthSequenceSummary>> WriteSynthDataset(
    const std::vector<SynthSpec>& specs,
    const std::filesystem::path& dir,
    int threads,
    const ProgressCallback& progress = {});

// WriteSynthDataset(BuiltInSuite()), with every sequence shortened or
// lengthened to `num_frames` frames when it is positive.
std::optional<std::vector<SynthSequenceSummary>> WriteSuite(
    const std::filesystem::path& dir,
    int threads,
    const ProgressCallback& progress = {},
    int num_frames = 0);

}  // namespace rgbd::tracking
