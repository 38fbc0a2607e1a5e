#include "tracking/tune/config_evaluation.h"

#include <memory>
#include <stdexcept>
#include <utility>

#include "tracking/core/parallel_for.h"
#include "tracking/io/sequence.h"
#include "tracking/trackers/baseline_params.h"
#include "tracking/trackers/track_job.h"

namespace rgbd::tracking {

bool ConfigEvaluationOptions::Check() const {
  return !dataset_dir.empty() && dataset.Check() && IsBaselineVariant(variant) &&
         max_sequences >= 0 && num_threads >= 0 && evaluation.Check();
}

ConfigEvaluator::ConfigEvaluator(ConfigEvaluationOptions options)
    : options_(std::move(options)) {
  if (!options_.Check()) throw std::invalid_argument("ConfigEvaluator: invalid options");
  Dataset dataset = ReadDataset(options_.dataset_dir, options_.dataset);
  sequences_ = std::move(dataset.sequences);
  if (options_.max_sequences > 0 &&
      options_.max_sequences < static_cast<int>(sequences_.size())) {
    sequences_.resize(options_.max_sequences);
  }
  // As EvalJob reads it: the sequence folder's ground-truth file.
  for (const DatasetSequence& sequence : sequences_)
    truth_.push_back(ReadGroundTruth(sequence.dir));
}

std::optional<ConfigEvaluation> ConfigEvaluator::Evaluate(
    const std::vector<BaselineOptions>& configs, const ProgressCallback& progress) const {
  const int num_configs = static_cast<int>(configs.size());
  const int n = static_cast<int>(sequences_.size());
  if (configs.empty()) return ConfigEvaluation{};
  for (const BaselineOptions& config : configs) {
    CreateTunedBaselineTracker(options_.variant, config);  // throws for bad options
  }
  std::vector<std::vector<SuccessCounts>> counts(n,
                                                 std::vector<SuccessCounts>(num_configs));
  const bool finished = ParallelFor(
      n,
      options_.num_threads,
      [&](int s, const ItemProgress& item_progress) {
        const DatasetSequence& entry = sequences_[s];
        std::unique_ptr<Sequence> sequence = Sequence::Open(entry.dir);
        const int length = sequence->Length();
        if (length == 0) return true;
        const Box init = InitBox(sequence->Info());
        std::vector<std::unique_ptr<Tracker>> trackers;
        std::vector<std::vector<TrackResult>> results(num_configs);
        const std::shared_ptr<const RgbdFrame> first = sequence->Frame(0);
        for (int k = 0; k < num_configs; ++k) {
          trackers.push_back(CreateTunedBaselineTracker(options_.variant, configs[k]));
          // As RunTracker does before each run. The baseline's only random
          // draws are the SVM's, which reseeds rand() at every training, so
          // interleaving K trackers frame by frame gives each the boxes of
          // a run alone (config_evaluation_test checks it).
          ResetRunRandomness();
          trackers[k]->Init(*first, init);
          results[k].reserve(length);
          results[k].push_back({init, 1.0});
        }
        if (!item_progress(1.0 / length)) return false;
        for (int i = 1; i < length; ++i) {
          const std::shared_ptr<const RgbdFrame> frame = sequence->Frame(i);
          for (int k = 0; k < num_configs; ++k)
            results[k].push_back(trackers[k]->Update(*frame));
          if (!item_progress(static_cast<double>(i + 1) / length)) return false;
        }
        for (int k = 0; k < num_configs; ++k) {
          const FrameScores scores =
              ScoreFrames(results[k], truth_[s], options_.variant + " on " + entry.name);
          counts[s][k] = CountSuccesses(scores, options_.evaluation);
        }
        return true;
      },
      progress);
  if (!finished) return std::nullopt;

  ConfigEvaluation evaluation;
  evaluation.pooled.assign(num_configs, SuccessCounts{});
  evaluation.per_sequence.assign(num_configs, std::vector<SuccessCounts>(n));
  for (int k = 0; k < num_configs; ++k) {
    for (int s = 0; s < n; ++s) {
      evaluation.per_sequence[k][s] = counts[s][k];
      evaluation.pooled[k] += counts[s][k];
    }
  }
  return evaluation;
}

}  // namespace rgbd::tracking
