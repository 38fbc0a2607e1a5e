// The coordinate search against synthetic objectives: which values it
// tries, when it moves, when it stops, cancelling and bad input.
#include "tracking/tune/coordinate_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tracking/trackers/baseline_params.h"

namespace rgbd::tracking {
namespace {

// An objective of a function of the options, recording every batch.
struct FakeObjective {
  std::function<double(const BaselineOptions&)> success;
  std::vector<std::vector<BaselineOptions>> batches;

  TuneObjective Get() {
    return
        [this](
            const std::vector<BaselineOptions>& configs,
            const ProgressCallback& progress) -> std::optional<std::vector<ConfigScore>> {
          batches.push_back(configs);
          std::vector<ConfigScore> scores;
          for (const BaselineOptions& config : configs) {
            scores.push_back({success(config), success(config) / 2});
          }
          if (progress && !progress(1.0)) return std::nullopt;
          return scores;
        };
  }
};

CoordinateSearchOptions Search(std::vector<std::string> parameters,
                               double min_gain = 0.3) {
  CoordinateSearchOptions options;
  options.parameters = std::move(parameters);
  options.min_gain = min_gain;
  return options;
}

// The defaults with the paper's alpha of 0.5 (the tuned default is 0, whose
// candidates are shares of the range), so that the figures below stay put.
BaselineOptions PaperAlpha() {
  BaselineOptions options;
  options.alpha = 0.5;
  return options;
}

TEST(CoordinateSearchTest, CandidateValues) {
  const BaselineOptions defaults = PaperAlpha();
  // alpha (0.5, range [0, 4]): the factors, and 0 (the term off).
  EXPECT_EQ(CandidateValues(defaults, "alpha"),
            (std::vector<double>{0.0, 0.25, 0.35, 0.7, 1.0}));
  // A term switched off (speed_search_margin 0 in [0, 6]): shares of the
  // range, as multiples of 0 are 0.
  EXPECT_EQ(CandidateValues(defaults, "speed_search_margin"),
            (std::vector<double>{0.3, 0.6, 1.5}));
  // A threshold in [0, 1]: factors and +- 0.1, 0.2, clamped at 0.
  EXPECT_EQ(CandidateValues(defaults, "lost_confidence"),
            (std::vector<double>{0.0, 0.05, 0.075, 0.105, 0.21, 0.25, 0.3, 0.35}));
  // A small integer: rounded factors and +- 1, deduplicated.
  EXPECT_EQ(CandidateValues(defaults, "update_interval"), (std::vector<double>{2, 4, 6}));
  // A switch: the other state.
  EXPECT_EQ(CandidateValues(defaults, "tighten_output"), (std::vector<double>{0}));
  // An offset at 0: steps of a tenth of its range's width.
  EXPECT_EQ(CandidateValues(defaults, "detector.confidence_offset"),
            (std::vector<double>{-1.2, -0.6, 0.6, 1.2}));
  // Values that break Check() with the other fields are left out.
  BaselineOptions options;
  options.detector.min_template_cells = 8;
  EXPECT_EQ(CandidateValues(options, "detector.max_template_cells"),
            (std::vector<double>{14, 20}));
  // Clamped to the range: flow.max_scale_step 1.15 in [1, 2].
  EXPECT_EQ(CandidateValues(defaults, "flow.max_scale_step"),
            (std::vector<double>{1.0, 1.61, 2.0}));
  EXPECT_THROW(CandidateValues(defaults, "nope"), std::invalid_argument);
}

TEST(CoordinateSearchTest, MovesOnlyAboveTheMinimumGain) {
  for (const double bonus : {0.002, 0.004}) {  // 0.2 and 0.4 points
    FakeObjective objective;
    objective.success = [bonus](const BaselineOptions& o) {
      return 0.5 + (o.alpha == 0.7 ? bonus : 0.0);
    };
    const std::optional<CoordinateSearchResult> result =
        CoordinateSearch(PaperAlpha(), Search({"alpha"}), objective.Get());
    ASSERT_TRUE(result);
    EXPECT_DOUBLE_EQ(result->start_score.success, 0.5);
    // Every batch holds the current value and its candidates, ascending.
    ASSERT_FALSE(objective.batches.empty());
    ASSERT_EQ(objective.batches[0].size(), 6u);  // 0, 0.25, 0.35, 0.5, 0.7, 1
    EXPECT_EQ(objective.batches[0][3].alpha, 0.5);
    if (bonus < 0.003) {
      EXPECT_TRUE(result->changes.empty());
      EXPECT_EQ(result->best.alpha, 0.5);
      EXPECT_EQ(result->rounds_run, 1);  // nothing changed: no second round
      EXPECT_EQ(result->passes, 1);
      for (const TuneLogRow& row : result->log) EXPECT_FALSE(row.accepted);
    } else {
      ASSERT_EQ(result->changes.size(), 1u);
      EXPECT_EQ(result->changes[0].from, 0.5);
      EXPECT_EQ(result->changes[0].to, 0.7);
      EXPECT_EQ(result->best.alpha, 0.7);
      EXPECT_DOUBLE_EQ(result->best_score.success, 0.504);
      EXPECT_DOUBLE_EQ(result->best_score.auc, 0.252);
      // Round 2 starts from 0.7 and finds nothing better.
      EXPECT_EQ(result->rounds_run, 2);
      EXPECT_EQ(result->passes, 2);
      EXPECT_EQ(objective.batches[1][3].alpha, 0.7);
      int accepted = 0;
      for (const TuneLogRow& row : result->log) accepted += row.accepted;
      EXPECT_EQ(accepted, 1);
    }
    ASSERT_EQ(result->log.size(), 6u * result->passes);
    EXPECT_TRUE(result->log[3].is_current);
    EXPECT_EQ(result->log[3].value, 0.5);
  }
}

TEST(CoordinateSearchTest, ClimbsSeveralParametersAndStopsWhenARoundChangesNothing) {
  // Peaks at alpha = 1 and lost_confidence = 0.35 (both reachable in one
  // step), 10 points each.
  FakeObjective objective;
  objective.success = [](const BaselineOptions& o) {
    return 0.4 + 0.1 * std::exp(-std::pow(o.alpha - 1.0, 2) / 0.02) +
           0.1 * std::exp(-std::pow(o.lost_confidence - 0.35, 2) / 0.002);
  };
  CoordinateSearchOptions options = Search({"alpha", "lost_confidence"});
  options.rounds = 5;
  std::vector<double> fractions;
  std::vector<std::size_t> logged;  // log rows at each after_pass
  const std::optional<CoordinateSearchResult> result = CoordinateSearch(
      PaperAlpha(),
      options,
      objective.Get(),
      [&](const TuneProgress& p) {
        fractions.push_back(p.fraction);
        EXPECT_EQ(p.rounds, 5);
        return true;
      },
      [&](const CoordinateSearchResult& so_far) { logged.push_back(so_far.log.size()); });
  ASSERT_TRUE(result);
  ASSERT_EQ(logged.size(), 4u);
  EXPECT_EQ(logged.back(), result->log.size());
  EXPECT_TRUE(std::is_sorted(logged.begin(), logged.end()));
  EXPECT_EQ(result->best.alpha, 1.0);
  EXPECT_EQ(result->best.lost_confidence, 0.35);
  ASSERT_EQ(result->changes.size(), 2u);
  EXPECT_EQ(result->changes[0].parameter, "alpha");
  EXPECT_EQ(result->changes[1].parameter, "lost_confidence");
  // The second change was scored with the first in place.
  EXPECT_EQ(objective.batches[1][0].alpha, 1.0);
  EXPECT_EQ(result->rounds_run, 2);
  EXPECT_EQ(result->passes, 4);
  EXPECT_NEAR(result->best_score.success - result->start_score.success,
              objective.success(result->best) - objective.success(PaperAlpha()),
              1e-12);
  // The start is not changed; progress never decreases and ends at 1.
  EXPECT_EQ(result->start.alpha, 0.5);
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);
}

TEST(CoordinateSearchTest, NaNNeverWinsAndTiesGoToTheSmallerValue) {
  FakeObjective objective;
  objective.success = [](const BaselineOptions& o) {
    if (o.alpha == 0.25) return std::nan("");
    return o.alpha == 0.35 || o.alpha == 1.0 ? 0.6 : 0.5;
  };
  const std::optional<CoordinateSearchResult> result =
      CoordinateSearch(PaperAlpha(), Search({"alpha"}), objective.Get());
  ASSERT_TRUE(result);
  ASSERT_EQ(result->changes.size(), 1u);
  EXPECT_EQ(result->changes[0].to, 0.35);
}

TEST(CoordinateSearchTest, CancelAndBadInput) {
  FakeObjective objective;
  objective.success = [](const BaselineOptions& o) { return o.alpha; };
  EXPECT_FALSE(CoordinateSearch(
      PaperAlpha(), Search({"alpha"}), objective.Get(), [](const TuneProgress&) {
        return false;
      }));
  const TuneObjective cancelled = [](const std::vector<BaselineOptions>&,
                                     const ProgressCallback&) {
    return std::optional<std::vector<ConfigScore>>();
  };
  EXPECT_FALSE(CoordinateSearch(PaperAlpha(), Search({"alpha"}), cancelled));
  const TuneObjective short_answer = [](const std::vector<BaselineOptions>&,
                                        const ProgressCallback&) {
    return std::optional<std::vector<ConfigScore>>(std::vector<ConfigScore>(1));
  };
  EXPECT_THROW(CoordinateSearch(PaperAlpha(), Search({"alpha"}), short_answer),
               std::logic_error);
  EXPECT_THROW(CoordinateSearch(PaperAlpha(), Search({"alpah"}), objective.Get()),
               std::invalid_argument);
  EXPECT_THROW(
      CoordinateSearch(PaperAlpha(), Search({"alpha", "alpha"}), objective.Get()),
      std::invalid_argument);
  CoordinateSearchOptions no_rounds = Search({"alpha"});
  no_rounds.rounds = 0;
  EXPECT_THROW(CoordinateSearch(PaperAlpha(), no_rounds, objective.Get()),
               std::invalid_argument);
  EXPECT_THROW(
      CoordinateSearch(PaperAlpha(), Search({"alpha"}, -1.0), objective.Get()),
      std::invalid_argument);
  // The default list names registered parameters.
  EXPECT_TRUE(Search(DefaultTuneParameters()).Check());
  EXPECT_EQ(DefaultTuneParameters().size(), 12u);
}

}  // namespace
}  // namespace rgbd::tracking
