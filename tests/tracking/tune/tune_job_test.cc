// The tune job on a tiny tune split: its files, its determinism over
// threads, a start file, and bad input.
#include "tracking/tune/tune_job.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/tracking/tune/tune_fixtures.h"
#include "tracking/core/data_error.h"
#include "tracking/core/text_io.h"
#include "tracking/trackers/baseline_params.h"

namespace rgbd::tracking {
namespace {

class TuneJobTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("rgbdtrack_tune_job");
    ASSERT_TRUE(testing::WriteTinyTuneSplit(dir_->path()));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  static TuneJobOptions Options(const std::filesystem::path& out, int threads) {
    TuneJobOptions options;
    options.dataset_dir = dir_->path();
    options.variant = "rgbdocc";
    options.search.parameters = {"alpha"};
    options.search.rounds = 1;
    options.search.min_gain = 0.0;  // any gain: the tiny split has few frames
    options.num_threads = threads;
    options.out_dir = out;
    return options;
  }

  static test::TempDir* dir_;
};

test::TempDir* TuneJobTest::dir_ = nullptr;

TEST_F(TuneJobTest, WritesParamsAndLogTheSameWithOneAndTwoThreads) {
  test::TempDir out1("rgbdtrack_tune_out1"), out2("rgbdtrack_tune_out2");
  const std::optional<TuneReport> one = TuneJob(Options(out1.path(), 1)).Run();
  const std::optional<TuneReport> two = TuneJob(Options(out2.path(), 2)).Run();
  ASSERT_TRUE(one && two);
  EXPECT_EQ(one->num_sequences, 3);
  const std::string log = test::ReadFile(out1 / "tune_log.tsv");
  EXPECT_EQ(log, test::ReadFile(out2 / "tune_log.tsv"));
  EXPECT_EQ(test::ReadFile(out1 / "params.json"), test::ReadFile(out2 / "params.json"));

  // A header and one row per configuration: alpha at its default 0 and 5,
  // 10 and 25 % of its range [0, 4].
  const std::vector<std::string> lines = ReadLines(out1 / "tune_log.tsv");
  ASSERT_EQ(lines.size(), 5u) << log;
  EXPECT_EQ(lines[0], "round\tparameter\tvalue\tsuccess\tauc\tcurrent\taccepted");
  EXPECT_EQ(lines[1].substr(0, 10), "1\talpha\t0\t") << lines[1];
  EXPECT_EQ(lines[2].substr(0, 12), "1\talpha\t0.2\t") << lines[2];

  // params.json holds the chosen values and loads as track --params does.
  const BaselineParameterFile params = ReadBaselineParameterFile(out1 / "params.json");
  EXPECT_EQ(params.tracker, "rgbdocc");
  EXPECT_EQ(params.parameters.size(), BaselineParameterNames().size());
  const BaselineOptions loaded =
      ApplyBaselineParameters(BaselineVariant("rgbdocc"), params.parameters);
  EXPECT_EQ(loaded.alpha, one->search.best.alpha);
  // best is the start unless a change was accepted, and then scores higher.
  if (one->search.changes.empty()) {
    EXPECT_EQ(loaded.alpha, BaselineVariant("rgbdocc").alpha);
  } else {
    EXPECT_GT(one->search.best_score.success, one->search.start_score.success);
  }
  const std::string summary = FormatTuneSummary(*one);
  EXPECT_NE(summary.find("rgbdocc on 3 sequences: success "), std::string::npos)
      << summary;
}

TEST_F(TuneJobTest, StartFileAndBadInput) {
  test::TempDir out("rgbdtrack_tune_out");
  BaselineParameterFile start{"rgbdocc", {{"alpha", 0.7}, {"lost_confidence", 0.2}}};
  WriteBaselineParameterFile(out / "start.json", start);
  TuneJobOptions options = Options(out / "result", 2);
  options.start_file = out / "start.json";
  options.max_sequences = 1;
  options.search.parameters = {"update_interval"};
  const std::optional<TuneReport> report = TuneJob(options).Run();
  ASSERT_TRUE(report);
  EXPECT_EQ(report->num_sequences, 1);
  EXPECT_EQ(report->search.start.alpha, 0.7);
  EXPECT_EQ(report->search.best.lost_confidence, 0.2);
  EXPECT_FALSE(TuneJob(options).Run([](const TuneProgress&) { return false; }));

  // Stopped in its second pass: the first pass's log is kept, no params.json.
  TuneJobOptions two_params = Options(out / "stopped", 1);
  two_params.max_sequences = 1;
  two_params.search.parameters = {"alpha", "update_interval"};
  EXPECT_FALSE(TuneJob(two_params).Run([](const TuneProgress& p) { return p.step < 2; }));
  EXPECT_EQ(ReadLines(out / "stopped" / "tune_log.tsv").size(), 1u + 4u);
  EXPECT_FALSE(IsFile(out / "stopped" / "params.json"));

  test::WriteFile(out / "bad.json", "{\"parameters\": {\"alpha\": -1}}");
  options.start_file = out / "bad.json";
  EXPECT_THROW(TuneJob(options).Run(), DataError);
  options = Options(out / "result", 1);
  options.variant = "kcf";
  EXPECT_THROW(TuneJob(options).Run(), std::invalid_argument);
  options = Options(out / "result", 1);
  options.search.parameters = {"alpah"};
  EXPECT_THROW(TuneJob(options).Run(), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
