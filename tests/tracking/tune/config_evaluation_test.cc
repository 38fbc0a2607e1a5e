// K configurations in one pass: the same counts as one pass per
// configuration, as TrackBatchJob + EvalJob, and with any number of threads.
#include "tracking/tune/config_evaluation.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/tracking/tune/tune_fixtures.h"
#include "tracking/core/data_error.h"
#include "tracking/eval/eval_job.h"
#include "tracking/trackers/baseline_params.h"
#include "tracking/trackers/track_job.h"

namespace rgbd::tracking {
namespace {

namespace fs = std::filesystem;

class ConfigEvaluationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("rgbdtrack_config_eval");
    ASSERT_TRUE(testing::WriteTinyTuneSplit(dir_->path()));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  static ConfigEvaluationOptions Options(int threads) {
    ConfigEvaluationOptions options;
    options.dataset_dir = dir_->path();
    options.variant = "rgbdocc";
    options.num_threads = threads;
    return options;
  }

  // Three configurations that track differently: the defaults, a tight
  // search region and a high "lost" threshold.
  static std::vector<BaselineOptions> Configs() {
    const BaselineOptions defaults = BaselineVariant("rgbdocc");
    return {defaults,
            ApplyBaselineParameters(defaults, {{"search_factor", 1.2}, {"alpha", 0.1}}),
            ApplyBaselineParameters(defaults, {{"lost_confidence", 0.7}})};
  }

  static test::TempDir* dir_;
};

test::TempDir* ConfigEvaluationTest::dir_ = nullptr;

void ExpectSameCounts(const SuccessCounts& a,
                      const SuccessCounts& b,
                      const std::string& what) {
  EXPECT_EQ(a.frames, b.frames) << what;
  EXPECT_EQ(a.successes, b.successes) << what;
  EXPECT_EQ(a.curve, b.curve) << what;
  EXPECT_EQ(a.type1, b.type1) << what;
  EXPECT_EQ(a.type2, b.type2) << what;
  EXPECT_EQ(a.type3, b.type3) << what;
}

TEST_F(ConfigEvaluationTest, OnePassEqualsOnePassPerConfigAndAnyThreads) {
  const std::vector<BaselineOptions> configs = Configs();
  const ConfigEvaluator two(Options(2));
  ASSERT_EQ(two.Sequences().size(), 3u);
  const std::optional<ConfigEvaluation> together = two.Evaluate(configs);
  ASSERT_TRUE(together);
  ASSERT_EQ(together->pooled.size(), configs.size());
  const ConfigEvaluator one(Options(1));
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const std::optional<ConfigEvaluation> alone = one.Evaluate({configs[k]});
    ASSERT_TRUE(alone);
    ExpectSameCounts(
        together->pooled[k], alone->pooled[0], "config " + std::to_string(k));
    for (std::size_t s = 0; s < 3; ++s) {
      ExpectSameCounts(together->per_sequence[k][s],
                       alone->per_sequence[0][s],
                       "config " + std::to_string(k) + " sequence " + std::to_string(s));
    }
    EXPECT_EQ(together->pooled[k].frames, 3 * testing::kTuneFrames);
  }
  // The configurations really differ, or the comparison above proves little.
  EXPECT_NE(together->pooled[0].curve, together->pooled[1].curve);
  EXPECT_NE(together->pooled[0].curve, together->pooled[2].curve);
}

TEST_F(ConfigEvaluationTest, SameSuccessAsTrackThenEval) {
  const std::vector<BaselineOptions> configs = Configs();
  const std::optional<ConfigEvaluation> together =
      ConfigEvaluator(Options(2)).Evaluate(configs);
  ASSERT_TRUE(together);
  for (std::size_t k = 0; k < configs.size(); ++k) {
    test::TempDir results("rgbdtrack_config_eval_results");
    TrackBatchOptions track;
    track.dataset_dir = dir_->path();
    track.trackers = {"rgbdocc"};
    track.results_dir = results.path();
    track.num_threads = 2;
    const BaselineOptions config = configs[k];
    track.create_tracker = [config](const std::string& name) {
      return CreateTunedBaselineTracker(name, config);
    };
    ASSERT_TRUE(TrackBatchJob(track).Run());
    EvalJobOptions eval;
    eval.dataset_dir = dir_->path();
    eval.results_dir = results.path();
    eval.num_threads = 2;
    const std::optional<EvalReport> report = EvalJob(eval).Run();
    ASSERT_TRUE(report);
    const TrackerEvaluation* tracker = report->FindTracker("rgbdocc");
    ASSERT_NE(tracker, nullptr);
    ExpectSameCounts(together->pooled[k], tracker->all, "config " + std::to_string(k));
    EXPECT_EQ(together->pooled[k].Success(), tracker->all.Success());
    EXPECT_EQ(together->pooled[k].Auc(), tracker->all.Auc());
  }
}

TEST_F(ConfigEvaluationTest, FirstSequencesCancelAndBadInput) {
  ConfigEvaluationOptions options = Options(1);
  options.max_sequences = 2;
  const ConfigEvaluator first_two(options);
  ASSERT_EQ(first_two.Sequences().size(), 2u);
  EXPECT_EQ(first_two.Sequences()[1].name, "walk_partial");
  const std::optional<ConfigEvaluation> evaluation =
      first_two.Evaluate({BaselineVariant("rgbdocc")});
  ASSERT_TRUE(evaluation);
  EXPECT_EQ(evaluation->pooled[0].frames, 2 * testing::kTuneFrames);

  int calls = 0;
  EXPECT_FALSE(first_two.Evaluate({BaselineVariant("rgbdocc")},
                                  [&](double) { return ++calls < 3; }));
  EXPECT_EQ(calls, 3);

  BaselineOptions bad = BaselineVariant("rgbdocc");
  bad.search_factor = 0.5;
  EXPECT_THROW(first_two.Evaluate({bad}), std::invalid_argument);
  // An RGB configuration under the name rgbdocc would be mislabelled.
  EXPECT_THROW(first_two.Evaluate({BaselineVariant("rgb")}), std::invalid_argument);
  options.variant = "kcf";
  EXPECT_THROW(ConfigEvaluator{options}, std::invalid_argument);
  options = Options(1);
  options.dataset_dir = dir_->path() / "missing";
  EXPECT_THROW(ConfigEvaluator{options}, DataError);
}

}  // namespace
}  // namespace rgbd::tracking
