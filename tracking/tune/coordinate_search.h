#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tracking/core/progress.h"
#include "tracking/trackers/baseline_tracker.h"

namespace rgbd::tracking {

// Coordinate search over the baseline's parameters (baseline_params.h):
// one parameter at a time, a handful of values around the current one, all
// scored in one pass of the objective, moving to the best only when it
// beats the current value by a margin. Without a gradient and at minutes a
// pass, this is the search that tells what each change bought.

// The score of one configuration, as fractions in [0, 1]; NaN when there
// was nothing to score.
struct ConfigScore {
  double success = 0.0;  // at r_t = 0.5, as eval's "success" column
  double auc = 0.0;
};

// Scores configurations, one score per configuration in order; none when
// cancelled through `progress`. ConfigEvaluator in the tune job, a synthetic
// function in the tests.
using TuneObjective = std::function<std::optional<std::vector<ConfigScore>>(
    const std::vector<BaselineOptions>& configs, const ProgressCallback& progress)>;

struct CoordinateSearchOptions {
  // Registry names, searched in this order each round; empty:
  // DefaultTuneParameters().
  std::vector<std::string> parameters;
  // Passes over the parameters; a round that changes nothing ends the search.
  int rounds = 2;
  // A value replaces the current one only when its success is higher by at
  // least this many points (percent): differences of a few frames on a tune
  // split are noise, and chasing them overfits it. 1 point: on 50 sequences
  // of the tune split, values one step apart scored up to 2.5 points apart
  // with no trend (occlusion_enter 0.49, 0.55, 0.7: 66.1, 64.7, 66.7).
  double min_gain = 1.0;

  // rounds >= 1, min_gain >= 0, and known, distinct parameter names.
  bool Check() const;
};

// The ~12 parameters that decide most of the baseline's success: fusion,
// search region, the occlusion and lost thresholds, the detector's C and
// confidence map, the depth model's agreement and rate, the flow's
// reliability test.
std::vector<std::string> DefaultTuneParameters();

// The values tried for `parameter` besides its current value v, ascending:
//  - v x {0.5, 0.7, 1.4, 2};
//  - for a parameter whose range lies in [0, 1] (thresholds, rates,
//    shares), also v +- 0.1 and v +- 0.2, which move a value near 0 (where
//    factors do not) and one near 1 (where they overshoot);
//  - for one whose range has negative values (offsets), v +- 0.1 and
//    +- 0.2 of the range's width, as factors of 0 are 0;
//  - for an integer below 10, also v +- 1 (factors round back to v);
//  - for a switch, the other state;
// integers rounded, clamped to the range, deduplicated, without v, and
// without values for which `current` with that value fails Check().
std::vector<double> CandidateValues(const BaselineOptions& current,
                                    const std::string& parameter);

// One scored configuration of the log.
struct TuneLogRow {
  int round = 0;  // 1-based
  std::string parameter;
  double value = 0.0;
  ConfigScore score;
  bool is_current = false;  // the value the pass started from
  bool accepted = false;    // the value the search moved to
};

struct TuneChange {
  int round = 0;
  std::string parameter;
  double from = 0.0;
  double to = 0.0;
  double success_before = 0.0;
  double success_after = 0.0;
};

struct CoordinateSearchResult {
  BaselineOptions start;
  BaselineOptions best;
  ConfigScore start_score;
  ConfigScore best_score;
  // Every configuration scored, in order.
  std::vector<TuneLogRow> log;
  std::vector<TuneChange> changes;
  int rounds_run = 0;
  int passes = 0;  // calls of the objective
};

struct TuneProgress {
  // Of the whole search, as if every round ran.
  double fraction = 0.0;
  int round = 0;  // 1-based
  int rounds = 0;
  int step = 0;  // 1-based index of the parameter in the round
  int steps = 0;
  std::string parameter;
};

// Returns false to cancel.
using TuneProgressCallback = std::function<bool(const TuneProgress&)>;

// Called after each pass of the objective with the search so far (rounds_run
// counts the round under way), so that a long search can keep its log.
using TunePassCallback = std::function<void(const CoordinateSearchResult& so_far)>;

// Searches from `start`. Throws std::invalid_argument when the options fail
// Check() or `start` fails BaselineOptions::Check(), and passes on what the
// objective throws. None when cancelled.
std::optional<CoordinateSearchResult> CoordinateSearch(
    const BaselineOptions& start,
    const CoordinateSearchOptions& options,
    const TuneObjective& objective,
    const TuneProgressCallback& progress = {},
    const TunePassCallback& after_pass = {});

}  // namespace rgbd::tracking
