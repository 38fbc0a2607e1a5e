#include "tracking/eval/eval_staging.h"

#include <algorithm>

#include "tracking/core/data_error.h"
#include "tracking/core/text_io.h"
#include "tracking/io/dataset.h"

namespace rgbd::tracking {

std::string StagedTrackerName(const std::string& name,
                              const std::vector<std::string>& taken) {
  std::string base;
  for (const char c : name) base += c == '/' || c == '\\' || c == '\0' ? '_' : c;
  if (base.empty() || base == "." || base == "..") base = "tracker";
  const auto is_taken = [&taken](const std::string& n) {
    return std::find(taken.begin(), taken.end(), n) != taken.end();
  };
  std::string out = base;
  for (int i = 2; is_taken(out); ++i) out = base + "_" + std::to_string(i);
  return out;
}

StagedEvaluation StageSequenceEvaluation(const std::filesystem::path& root,
                                         const std::string& sequence,
                                         const std::vector<std::string>& categories,
                                         const std::vector<MaybeBox>& ground_truth,
                                         const std::vector<StagedTracker>& trackers) {
  if (!IsPlainName(sequence)) {
    throw DataError(sequence, "not a plain folder name for a sequence");
  }
  if (ground_truth.empty()) {
    throw DataError(sequence, "the sequence has no ground truth to evaluate against");
  }
  if (trackers.empty()) throw DataError(sequence, "no tracker results to evaluate");
  StagedEvaluation staged;
  staged.dataset_dir = root / "dataset";
  staged.results_dir = root / "results";
  std::filesystem::create_directories(staged.dataset_dir / sequence);
  WritePtbGroundTruth(staged.dataset_dir / sequence / (sequence + ".txt"), ground_truth);
  WriteManifest(staged.dataset_dir / "manifest.json",
                {ManifestEntry{sequence, categories}});
  for (const StagedTracker& tracker : trackers) {
    const std::string name = StagedTrackerName(tracker.name, staged.tracker_names);
    staged.tracker_names.push_back(name);
    std::filesystem::create_directories(staged.results_dir / name);
    WritePtbResults(ResultsFile(staged.results_dir, name, sequence), tracker.results);
  }
  return staged;
}

}  // namespace rgbd::tracking
