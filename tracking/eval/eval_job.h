#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tracking/core/progress.h"
#include "tracking/core/shard.h"
#include "tracking/eval/evaluation.h"
#include "tracking/io/dataset.h"

namespace rgbd::tracking {

// Evaluation of many trackers on many sequences (`rgbdtrack eval`): reads a
// dataset and a results folder RESDIR/<tracker>/<seq>.txt, scores every
// frame, and pools the scores into success curves, type errors, the category
// table with ranks, and the VOT long-term measures. A run can cover one shard
// of the sequences; shard reports merge into the report of the whole run,
// identical to the one a single run gives.

// A sequence as a report records it.
struct EvalSequence {
  std::string name;
  std::vector<std::string> categories;
  // Position in the dataset: orders the sequences of merged shards.
  int index = 0;
  // Target speed, when it was derived from the ground truth.
  std::optional<double> speed;

  bool HasCategory(const std::string& category) const;
};

// One tracker on one sequence.
struct SequenceEvaluation {
  // Per frame, over min(len(ground truth), len(results)) frames.
  FrameScores frames;
  // Filled by Summarize().
  SuccessCounts counts;
  // There was no results file (allowed by EvalJobOptions::allow_missing):
  // every frame was scored as "no box".
  bool missing_results = false;
};

struct TrackerEvaluation {
  std::string name;
  // Aligned with EvalReport::sequences.
  std::vector<SequenceEvaluation> sequences;

  // Filled by Summarize(), pooling the frames of the sequences:
  // all sequences (the paper's "all test cases");
  SuccessCounts all;
  // per TableCategories() word, in its order (occlusion and no_occlusion
  // give the paper's other two success plots and error bars);
  std::vector<SuccessCounts> categories;
  // the mean centre error over the frames where both boxes exist;
  double mean_center_error = 0.0;
  // the VOT long-term precision, recall and F-score.
  LongTermScores long_term;

  // The pooled counts of one TableCategories() word; throws
  // std::invalid_argument for another word.
  const SuccessCounts& Category(const std::string& category) const;
};

struct EvalReport {
  EvaluationOptions options;
  // The part of the dataset evaluated; {0, 1} for all of it.
  Shard shard;
  std::vector<EvalSequence> sequences;
  std::vector<TrackerEvaluation> trackers;
  // Filled by Summarize(): Table 1, with a row per tracker in `trackers`
  // order.
  CategoryTable table;

  // Nullptr / -1 when absent.
  const TrackerEvaluation* FindTracker(const std::string& name) const;
  int FindSequence(const std::string& name) const;
};

// Recomputes every pooled number of `report` (the counts of each sequence,
// the trackers' summaries, the long-term scores, the table) from the
// per-frame scores and report->options.
void Summarize(EvalReport* report);

struct EvalJobOptions {
  // The dataset folder (DIR/<seq>/ and a manifest; see ReadDataset).
  std::filesystem::path dataset_dir;
  // RESDIR/<tracker>/<seq>.txt.
  std::filesystem::path results_dir;
  // The trackers to evaluate; empty: every subfolder of results_dir.
  std::vector<std::string> trackers;
  // Threshold and comparison.
  EvaluationOptions evaluation;
  // Categories: derived speed.
  DatasetOptions dataset;
  // The sequences this run covers.
  Shard shard;
  // A missing results file is an error by default, as for the official
  // evaluator, which needs every sequence; when set it is scored as "no box"
  // on every frame (Type III where the target is visible), with a warning.
  bool allow_missing = false;
  // Worker threads; 0: one per core.
  int num_threads = 0;

  bool Check() const;
};

class EvalJob {
 public:
  explicit EvalJob(EvalJobOptions options);

  // Evaluates every tracker on every sequence of the shard, in parallel.
  // `progress` is called on the calling thread; returning false cancels, and
  // Run then returns none. Throws DataError for bad input (a malformed file
  // names the file and line; all missing results files are named in one
  // message) and std::invalid_argument when the options fail Check().
  std::optional<EvalReport> Run(const ProgressCallback& progress = {}) const;

 private:
  EvalJobOptions options_;
};

// JSON (DESIGN.md section 8 and more; see the README for the schema). With
// `include_frames` every sequence also carries its per-frame arrays ("cases",
// "overlaps", "center_errors", "confidences"), which ReadReportJson and the
// merge need.
std::string ReportToJson(const EvalReport& report, bool include_frames);
void WriteReportJson(const std::filesystem::path& file,
                     const EvalReport& report,
                     bool include_frames);
// Reads a report written with include_frames and recomputes its summaries.
// Throws DataError naming the file.
EvalReport ReadReportJson(const std::filesystem::path& file);

// Merges the reports of the shards 1/N .. N/N (any order) into the report of
// the whole dataset. Throws DataError naming the offending file when a shard
// is missing or given twice, or the shards disagree on N, the options or the
// trackers.
EvalReport MergeShards(const std::vector<EvalReport>& shards,
                       const std::vector<std::string>& sources);
EvalReport MergeShardFiles(const std::vector<std::filesystem::path>& files);

// One row per tracker: success, AUC, type errors, average rank, and the
// success and rank in each category column.
std::string CategoryTableCsv(const EvalReport& report);
// One row per tracker and sequence.
std::string SequencesCsv(const EvalReport& report);

// The category table as the paper's Table 1 prints it, "82.0(1)" (success in
// % and rank), with the average rank and the overall success and AUC; rows by
// average rank. For a terminal.
std::string FormatCategoryTable(const EvalReport& report);

}  // namespace rgbd::tracking
