// `rgbdtrack tune` and `rgbdtrack track --params` on the real binary: the
// files tune writes, track applying them, and one clear message on bad input.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/app/run_rgbdtrack.h"
#include "tests/test_support.h"
#include "tests/tracking/synth/synth_fixtures.h"
#include "tracking/core/text_io.h"
#include "tracking/io/dataset.h"
#include "tracking/io/ptb_format.h"
#include "tracking/synth/synth_scene.h"
#include "tracking/trackers/baseline_params.h"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 10;

using test::CommandRun;
using test::RunRgbdtrack;

class TuneCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("rgbdtrack_tune_cli");
    ASSERT_TRUE(tracking::testing::WriteTinyDataset(Dataset(), {{"a", 1}, {"b", 2}}, 160, 120,
                                                    kFrames, /*textured_target=*/true));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path Dataset() { return dir_->path() / "dataset"; }

  static test::TempDir* dir_;
  test::TempDir out_{"rgbdtrack_tune_cli_out"};
};

test::TempDir* TuneCommandTest::dir_ = nullptr;

int BoxesAfterFirstFrame(const fs::path& results_file) {
  int boxes = 0;
  const std::vector<tracking::TrackResult> results =
      tracking::ReadTrackerResults(results_file);
  for (std::size_t i = 1; i < results.size(); ++i) boxes += results[i].box.has_value();
  return boxes;
}

TEST_F(TuneCommandTest, TuneWritesParamsThatTrackApplies) {
  const fs::path out = out_ / "tuned";
  const CommandRun run =
      RunRgbdtrack("tune --dataset " + Dataset().string() + " --out " + out.string() +
                   " --params alpha,lost_confidence --rounds 1 --min-gain 0 "
                   "--threads 1");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.out.find("rgbdocc on 2 sequences: success "), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("wrote " + (out / "params.json").string()), std::string::npos)
      << run.out;
  const tracking::BaselineParameterFile params =
      tracking::ReadBaselineParameterFile(out / "params.json");
  EXPECT_EQ(params.tracker, "rgbdocc");
  // alpha: 0 and 3 shares of its range; lost_confidence: 8 and the
  // current value.
  const std::vector<std::string> log = tracking::ReadLines(out / "tune_log.tsv");
  ASSERT_EQ(log.size(), 1u + 4u + 9u) << test::ReadFile(out / "tune_log.tsv");
  EXPECT_EQ(log[1].rfind("1\talpha\t0\t", 0), 0u) << log[1];

  const CommandRun tracked = RunRgbdtrack(
      "track --tracker rgbdocc --dataset " + Dataset().string() + " --out " +
      (out_ / "results").string() + " --params " + (out / "params.json").string());
  ASSERT_EQ(tracked.status, 0) << tracked.output;
  EXPECT_TRUE(tracking::IsFile(out_ / "results" / "rgbdocc" / "a.txt"));
}

TEST_F(TuneCommandTest, TrackParamsChangeTheBoxes) {
  // No box is confident enough at lost_confidence 1: every frame after the
  // first is "no box", where the defaults track the walking person.
  tracking::WriteBaselineParameterFile(out_ / "lost.json",
                                       {"rgbd", {{"lost_confidence", 1.0}}});
  const std::string sequence = (Dataset() / "a").string();
  const CommandRun plain = RunRgbdtrack("track --tracker rgbd --sequence " + sequence +
                                        " --out " + (out_ / "plain.txt").string());
  ASSERT_EQ(plain.status, 0) << plain.output;
  const CommandRun lost = RunRgbdtrack("track --tracker rgbd --sequence " + sequence +
                                       " --out " + (out_ / "lost.txt").string() +
                                       " --params " + (out_ / "lost.json").string());
  ASSERT_EQ(lost.status, 0) << lost.output;
  EXPECT_GT(BoxesAfterFirstFrame(out_ / "plain.txt"), kFrames / 2);
  EXPECT_EQ(BoxesAfterFirstFrame(out_ / "lost.txt"), 0);

  // Values chosen for another variant are applied, with a warning.
  const CommandRun other = RunRgbdtrack("track --tracker rgb --sequence " + sequence +
                                        " --out " + (out_ / "rgb.txt").string() +
                                        " --params " + (out_ / "lost.json").string());
  ASSERT_EQ(other.status, 0) << other.output;
  EXPECT_NE(other.err.find("chosen for rgbd"), std::string::npos) << other.err;
}

TEST_F(TuneCommandTest, BadInputIsOneClearMessage) {
  tracking::WriteBaselineParameterFile(out_ / "p.json", {"rgbdocc", {{"alpha", 0.7}}});
  CommandRun run = RunRgbdtrack(
      "track --tracker kcf --sequence " + (Dataset() / "a").string() + " --out " +
      (out_ / "k.txt").string() + " --params " + (out_ / "p.json").string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("\"kcf\" is not a baseline variant"), std::string::npos)
      << run.err;
  EXPECT_FALSE(tracking::IsFile(out_ / "k.txt"));

  test::WriteFile(out_ / "broken.json", "{\"parameters\": {\"alpha\": 0.5,}}");
  run = RunRgbdtrack("track --tracker rgbdocc --sequence " + (Dataset() / "a").string() +
                     " --out " + (out_ / "b.txt").string() + " --params " +
                     (out_ / "broken.json").string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find((out_ / "broken.json").string() + ":1:"), std::string::npos)
      << run.err;

  run = RunRgbdtrack("tune --dataset " + Dataset().string() + " --out " +
                     (out_ / "t").string() + " --params alpah");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("did you mean: alpha"), std::string::npos) << run.err;
  EXPECT_FALSE(tracking::IsFolder(out_ / "t"));

  run = RunRgbdtrack("tune --dataset " + Dataset().string() + " --out " +
                     (out_ / "t").string() + " --tracker kcf");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("baseline variant"), std::string::npos) << run.err;

  run = RunRgbdtrack("tune --out " + (out_ / "t").string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("--dataset"), std::string::npos) << run.err;
}

TEST_F(TuneCommandTest, ListsParametersAndExplainsTheSplit) {
  CommandRun run = RunRgbdtrack("tune --list-params");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.out.find("*alpha\t0\t[0, 4]\treal\t"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("depth.agree_sigmas"), std::string::npos);
  run = RunRgbdtrack("tune --help");
  ASSERT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("never the data\nyou report"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace rgbd
