#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tracking/trackers/baseline_params.h"
#include "tracking/tune/config_evaluation.h"
#include "tracking/tune/coordinate_search.h"
#include "tracking/tune/recovery_fit.h"

namespace rgbd::tracking {

// `rgbdtrack tune`: a coordinate search of the baseline's parameters on a
// tune split, scored by ConfigEvaluator, writing the chosen values and a log
// of every configuration tried. The dataset must be one that no reported
// figure comes from (DESIGN.md: values are chosen on the tune split only).

struct TuneJobOptions {
  std::filesystem::path dataset_dir;
  // How the dataset is read: only follow_links is used (the tune split's
  // categories play no part in the search).
  DatasetOptions dataset;
  // A baseline variant: its defaults are the start, unless start_file.
  std::string variant = "rgbdocc";
  // A parameter file whose values override the variant's defaults at the
  // start; empty: none.
  std::filesystem::path start_file;
  CoordinateSearchOptions search;
  // The first N sequences; 0: all.
  int max_sequences = 0;
  int num_threads = 2;
  // Before the search: this many rounds of fitting the learned recovery
  // test (recovery_fit.h), each collecting the candidates of the current
  // values over the dataset, fitting on all rounds' samples, and switching
  // the test on with the fitted model; 0: none.
  int fit_recovery_rounds = 0;
  // OUT/params.json at the end and OUT/tune_log.tsv after every pass of
  // the search (a stopped search keeps its log); empty: nothing written.
  std::filesystem::path out_dir;

  bool Check() const;
};

struct TuneReport {
  std::string variant;
  int num_sequences = 0;
  std::vector<RecoveryFit> recovery_fits;  // one per fitting round
  CoordinateSearchResult search;
  double seconds = 0.0;  // wall time of the fits and the search
};

class TuneJob {
 public:
  explicit TuneJob(TuneJobOptions options);

  // Throws std::invalid_argument for failed Check(), DataError for a bad
  // dataset or start file. None when cancelled (params.json not written,
  // tune_log.tsv holds the passes done).
  std::optional<TuneReport> Run(const TuneProgressCallback& progress = {}) const;

 private:
  TuneJobOptions options_;
};

// The objective of a ConfigEvaluator: success and AUC of the pooled frames.
TuneObjective EvaluatorObjective(const ConfigEvaluator& evaluator);

// One row per configuration scored: round, parameter, value, success and
// AUC in points (percent), current, accepted (0/1); a header line first.
std::string TuneLogTsv(const CoordinateSearchResult& result);

// The chosen values (every registered parameter) as a parameter file of
// `variant`.
BaselineParameterFile TunedParameterFile(const std::string& variant,
                                         const CoordinateSearchResult& result);

// For a terminal: start success -> end success and each accepted change.
std::string FormatTuneSummary(const TuneReport& report);

}  // namespace rgbd::tracking
