// `rgbdtrack eval` on the real binary: the contract of DESIGN.md section 8
// (flags, JSON fields, exit codes, one clear message on bad input).
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_rgbdtrack.h"
#include "tests/test_support.h"
#include "tracking/io/ptb_format.h"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

using test::CommandRun;
using test::RunRgbdtrack;

// A two-sequence dataset of synthetic ground truths (one with a gap), a CSV
// manifest, and results: "exact" (the ground truth, flag column), "blind"
// (NaN rows only).
class EvalCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dataset_ = dir_ / "dataset";
    results_ = dir_ / "results";
    // a: 4 frames, the 3rd without a box; b: 6 frames all with a box.
    const std::vector<std::vector<tracking::MaybeBox>> truth = {
        {tracking::Box{10, 10, 20, 30},
         tracking::Box{12, 10, 20, 30},
         std::nullopt,
         tracking::Box{16, 11, 20, 30}},
        std::vector<tracking::MaybeBox>(6, tracking::Box{100, 50, 40, 40})};
    const std::vector<std::string> names = {"a", "b"};
    for (int s = 0; s < 2; ++s) {
      fs::create_directories(dataset_ / names[s]);
      tracking::WritePtbGroundTruth(dataset_ / names[s] / (names[s] + ".txt"), truth[s]);
      std::vector<tracking::TrackResult> exact;
      for (const auto& box : truth[s]) exact.push_back({box, 1.0});
      fs::create_directories(results_ / "exact");
      fs::create_directories(results_ / "blind");
      tracking::WritePtbResults(results_ / "exact" / (names[s] + ".txt"), exact, false);
      tracking::WritePtbResults(results_ / "blind" / (names[s] + ".txt"),
                                std::vector<tracking::TrackResult>(truth[s].size()),
                                false);
    }
    test::WriteFile(dataset_ / "manifest.csv",
                    "name,categories\na,human,small,slow,occlusion,active\n"
                    "b,rigid,large,fast,no_occlusion,passive\n");
  }

  std::string Base() const {
    return "eval --dataset " + dataset_.string() + " --results " + results_.string();
  }

  test::TempDir dir_;
  fs::path dataset_;
  fs::path results_;
};

TEST_F(EvalCommandTest, HelpNamesTheFlags) {
  const CommandRun run = RunRgbdtrack("eval --help");
  EXPECT_EQ(run.status, 0);
  for (const char* flag : {"--dataset",
                           "--results",
                           "--json",
                           "--csv",
                           "--threshold",
                           "--trackers",
                           "--shard",
                           "--out-shard",
                           "--merge"}) {
    EXPECT_NE(run.output.find(flag), std::string::npos) << flag;
  }
}

TEST_F(EvalCommandTest, PrintsTheTableAndWritesJsonAndCsv) {
  const fs::path json = dir_ / "eval.json";
  const fs::path csv = dir_ / "table.csv";
  const CommandRun run =
      RunRgbdtrack(Base() + " --json " + json.string() + " --csv " + csv.string());
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("avg.rank"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("100.0(1)"), std::string::npos) << run.output;
  // blind: a succeeds on its one absent frame of 4 (25.0 %); b on none.
  EXPECT_NE(run.output.find("25.0(2)"), std::string::npos) << run.output;

  const nlohmann::json doc = nlohmann::json::parse(test::ReadFile(json));
  const auto& exact = doc.at("trackers").at("exact");
  EXPECT_EQ(exact.at("success").get<double>(), 1.0);
  EXPECT_EQ(exact.at("success_curve").size(), 101u);
  EXPECT_EQ(exact.at("avg_rank").get<double>(), 1.0);
  const auto& blind = doc.at("trackers").at("blind");
  // 1 success in 10 pooled frames; 9 Type III.
  EXPECT_DOUBLE_EQ(blind.at("success").get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(blind.at("type_errors").at("III").get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(blind.at("categories").at("human").get<double>(), 0.25);
  EXPECT_EQ(blind.at("categories").at("rigid").get<double>(), 0.0);
  EXPECT_EQ(blind.at("sequences").at("b").at("frames").get<int>(), 6);
  EXPECT_EQ(blind.at("avg_rank").get<double>(), 2.0);
  EXPECT_NE(test::ReadFile(csv).find("\nblind,2,0.1,"), std::string::npos)
      << test::ReadFile(csv);
}

TEST_F(EvalCommandTest, ThresholdComparisonAndTrackerChoice) {
  const fs::path json = dir_ / "eval.json";
  const CommandRun run =
      RunRgbdtrack(Base() +
                   " --trackers exact --threshold 1 --comparison greater"
                   " --json " +
                   json.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const nlohmann::json doc = nlohmann::json::parse(test::ReadFile(json));
  EXPECT_EQ(doc.at("trackers").size(), 1u);
  // Nothing is > 1: the paper's rule at r_t = 1.
  EXPECT_EQ(doc.at("trackers").at("exact").at("success").get<double>(), 0.0);
  EXPECT_EQ(doc.at("options").at("comparison"), "greater");
}

TEST_F(EvalCommandTest, ShardsMergeToTheSameJson) {
  const fs::path whole = dir_ / "whole.json";
  ASSERT_EQ(RunRgbdtrack(Base() + " --json " + whole.string()).status, 0);
  std::string shards;
  for (int i = 1; i <= 2; ++i) {
    const fs::path shard = dir_ / ("shard" + std::to_string(i) + ".json");
    const CommandRun run = RunRgbdtrack(Base() + " --shard " + std::to_string(i) +
                                        "/2 --out-shard " + shard.string());
    ASSERT_EQ(run.status, 0) << run.output;
    shards += " " + shard.string();
  }
  const fs::path merged = dir_ / "merged.json";
  const CommandRun run =
      RunRgbdtrack("eval --merge" + shards + " --json " + merged.string());
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(test::ReadFile(merged), test::ReadFile(whole));
  // A merge without all shards names the missing one.
  const CommandRun partial =
      RunRgbdtrack("eval --merge " + (dir_ / "shard1.json").string());
  EXPECT_EQ(partial.status, 1);
  EXPECT_NE(partial.output.find("shard 2/2 is missing"), std::string::npos)
      << partial.output;
}

TEST_F(EvalCommandTest, BadInputGetsOneClearMessage) {
  CommandRun run = RunRgbdtrack("eval --dataset " + dataset_.string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("--results"), std::string::npos) << run.output;

  run = RunRgbdtrack(Base() + " --shard 3/2 --out-shard x.json");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("--shard"), std::string::npos) << run.output;

  run = RunRgbdtrack(Base() + " --threshold 1.5");
  EXPECT_NE(run.status, 0);

  // A malformed results line: file and line.
  test::WriteFile(results_ / "blind" / "b.txt", "NaN,NaN,NaN,NaN\n1,2,3\n");
  run = RunRgbdtrack(Base());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find((results_ / "blind" / "b.txt").string() + ":2:"),
            std::string::npos)
      << run.output;

  // A missing results file: an error, or "no box" with --allow-missing.
  fs::remove(results_ / "blind" / "b.txt");
  run = RunRgbdtrack(Base());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find("b.txt"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("--allow-missing"), std::string::npos) << run.output;
  run = RunRgbdtrack(Base() + " --allow-missing");
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("25.0(2)"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace rgbd
