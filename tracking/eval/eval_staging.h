#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::tracking {

// One sequence's ground truth and some trackers' results held in memory (the
// annotator's loaded results, or a run from the GUI that was never saved),
// laid out on disk as a one-sequence dataset and a results folder, so that
// the real EvalJob evaluates them exactly as `rgbdtrack eval` would:
//   ROOT/dataset/manifest.json, ROOT/dataset/<sequence>/<sequence>.txt,
//   ROOT/results/<tracker>/<sequence>.txt.
struct StagedTracker {
  // Any text; the folder gets StagedTrackerName(name).
  std::string name;
  std::vector<TrackResult> results;
};

struct StagedEvaluation {
  std::filesystem::path dataset_dir;
  std::filesystem::path results_dir;
  // Aligned with the trackers given: each one's folder (and report) name.
  std::vector<std::string> tracker_names;
};

// A plain folder name (IsPlainName) for `name`: '/', '\\' and NUL become
// '_', "", "." and ".." become "tracker"; a name already in `taken` gets
// "_2", "_3", ....
std::string StagedTrackerName(const std::string& name,
                              const std::vector<std::string>& taken);

// Writes the layout above under `root` (created; existing files replaced).
// Throws DataError when the sequence name is not a plain folder name, the
// ground truth is empty, there is no tracker, or a file cannot be written.
StagedEvaluation StageSequenceEvaluation(const std::filesystem::path& root,
                                         const std::string& sequence,
                                         const std::vector<std::string>& categories,
                                         const std::vector<MaybeBox>& ground_truth,
                                         const std::vector<StagedTracker>& trackers);

}  // namespace rgbd::tracking
