#include "tracking/eval/eval_staging.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tracking/core/data_error.h"
#include "tracking/eval/eval_job.h"
#include "tracking/io/dataset.h"

namespace rgbd::tracking {
namespace {

std::vector<MaybeBox> Truth() {
  return {Box{10, 10, 20, 20}, Box{12, 10, 20, 20}, std::nullopt, Box{16, 10, 20, 20}};
}

std::vector<TrackResult> Results(double dx) {
  std::vector<TrackResult> r;
  for (const MaybeBox& box : Truth()) {
    TrackResult result;
    if (box) result.box = Box{box->x + dx, box->y, box->w, box->h};
    r.push_back(result);
  }
  return r;
}

TEST(EvalStagingTest, TrackerNamesArePlainAndDistinct) {
  EXPECT_EQ(StagedTrackerName("kcf", {}), "kcf");
  EXPECT_EQ(StagedTrackerName("my tracker", {}), "my tracker");
  EXPECT_EQ(StagedTrackerName("a/b\\c", {}), "a_b_c");
  EXPECT_EQ(StagedTrackerName("..", {}), "tracker");
  EXPECT_EQ(StagedTrackerName("", {}), "tracker");
  EXPECT_EQ(StagedTrackerName("kcf", {"kcf"}), "kcf_2");
  EXPECT_EQ(StagedTrackerName("kcf", {"kcf", "kcf_2"}), "kcf_3");
}

TEST(EvalStagingTest, TheStagedFoldersEvaluateAsTheResultsInMemory) {
  test::TempDir dir;
  const StagedEvaluation staged = StageSequenceEvaluation(
      dir / "stage",
      "seq",
      {"rigid", "occlusion"},
      Truth(),
      {{"exact", Results(0)}, {"far/off", Results(100)}, {"exact", Results(0)}});
  EXPECT_EQ(staged.tracker_names,
            (std::vector<std::string>{"exact", "far_off", "exact_2"}));
  EXPECT_TRUE(std::filesystem::is_regular_file(staged.dataset_dir / "manifest.json"));
  EXPECT_EQ(ReadGroundTruth(staged.dataset_dir / "seq"), Truth());

  EvalJobOptions options;
  options.dataset_dir = staged.dataset_dir;
  options.results_dir = staged.results_dir;
  options.trackers = staged.tracker_names;
  options.num_threads = 1;
  const auto report = EvalJob(options).Run();
  ASSERT_TRUE(report);
  ASSERT_EQ(report->sequences.size(), 1u);
  EXPECT_EQ(report->sequences[0].name, "seq");
  EXPECT_TRUE(report->sequences[0].HasCategory("occlusion"));
  ASSERT_EQ(report->trackers.size(), 3u);
  EXPECT_DOUBLE_EQ(report->trackers[0].all.Success(), 1.0);
  EXPECT_DOUBLE_EQ(report->trackers[1].all.Success(), 0.25);  // only the absent frame
  EXPECT_DOUBLE_EQ(report->trackers[2].all.Success(), 1.0);
}

TEST(EvalStagingTest, NothingToEvaluateIsAnError) {
  test::TempDir dir;
  EXPECT_THROW(StageSequenceEvaluation(dir / "a", "seq", {}, {}, {{"kcf", Results(0)}}),
               DataError);
  EXPECT_THROW(StageSequenceEvaluation(dir / "b", "seq", {}, Truth(), {}), DataError);
  EXPECT_THROW(
      StageSequenceEvaluation(dir / "c", "../seq", {}, Truth(), {{"kcf", Results(0)}}),
      DataError);
}

}  // namespace
}  // namespace rgbd::tracking
