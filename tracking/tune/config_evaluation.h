#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tracking/core/progress.h"
#include "tracking/eval/evaluation.h"
#include "tracking/io/dataset.h"
#include "tracking/trackers/baseline_tracker.h"

namespace rgbd::tracking {

// Scores several configurations of the baseline on a dataset in one pass,
// the objective of `rgbdtrack tune`. Decoding a frame costs more than one
// tracker's update on it, so each sequence's frames are read once and fed
// to one tracker per configuration; sequences run in parallel. The score of
// a configuration is what `rgbdtrack track` then `rgbdtrack eval` would give
// it: the frames of every sequence pooled (ScoreFrames, CountSuccesses).

struct ConfigEvaluationOptions {
  // DIR/<seq>/ and a manifest (see ReadDataset).
  std::filesystem::path dataset_dir;
  // How the dataset is read (follow_links).
  DatasetOptions dataset;
  // The baseline variant the configurations are options of; it names the
  // trackers (CreateTunedBaselineTracker).
  std::string variant = "rgbdocc";
  // The first N sequences of the dataset, in manifest order; 0: all.
  int max_sequences = 0;
  // Sequences in parallel; 0: one per core. Each worker holds one tracker
  // per configuration.
  int num_threads = 2;
  // Threshold (0.5) and comparison (>=), as `rgbdtrack eval`'s defaults.
  EvaluationOptions evaluation;

  bool Check() const;
};

struct ConfigEvaluation {
  // Per configuration, every frame of every sequence pooled.
  std::vector<SuccessCounts> pooled;
  // [configuration][sequence], sequences in dataset order.
  std::vector<std::vector<SuccessCounts>> per_sequence;
};

class ConfigEvaluator {
 public:
  // Reads the dataset and its ground truth. Throws std::invalid_argument for
  // failed Check() or an unknown variant, DataError for a bad dataset.
  explicit ConfigEvaluator(ConfigEvaluationOptions options);

  const std::vector<DatasetSequence>& Sequences() const { return sequences_; }
  const ConfigEvaluationOptions& Options() const { return options_; }
  // The ground truth of Sequences()[s], one entry per frame.
  const std::vector<MaybeBox>& Truth(int s) const { return truth_[s]; }

  // Every configuration over every sequence. The result does not depend on
  // num_threads (each sequence's counts are stored at its index and pooled
  // in order). `progress` is called on the calling thread; returning false
  // stops the workers after their current frame and Evaluate returns none.
  // Throws std::invalid_argument for a configuration failing Check() (before
  // any frame is read), DataError for an unreadable sequence.
  std::optional<ConfigEvaluation> Evaluate(const std::vector<BaselineOptions>& configs,
                                           const ProgressCallback& progress = {}) const;

 private:
  ConfigEvaluationOptions options_;
  std::vector<DatasetSequence> sequences_;
  std::vector<std::vector<MaybeBox>> truth_;
};

}  // namespace rgbd::tracking
