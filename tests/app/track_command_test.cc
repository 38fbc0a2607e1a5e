// `rgbdtrack track` on the real binary: the contract of DESIGN.md section 8
// (the forms, the results files, the "fps: <number>" last line, one clear
// message and a non-zero exit on bad input).
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/app/run_rgbdtrack.h"
#include "tests/test_support.h"
#include "tests/tracking/synth/synth_fixtures.h"
#include "tracking/io/dataset.h"
#include "tracking/io/ptb_format.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 6;

using test::CommandRun;
using test::RunRgbdtrack;

std::string LastLine(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// "fps: <number>" with a positive number; -1 when the line is malformed.
double FpsOf(const std::string& line) {
  static const std::regex kFps(R"(^fps: ([0-9]+(\.[0-9]+)?)$)");
  std::smatch match;
  if (!std::regex_match(line, match, kFps)) return -1.0;
  return std::stod(match[1]);
}

class TrackCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("rgbdtrack_track_cli");
    // Both with the default seed.
    const uint64_t seed = tracking::SynthSpec().seed;
    ASSERT_TRUE(tracking::testing::WriteTinyDataset(Dataset(), {{"a", seed}, {"b", seed}}, 320,
                                                    240, kFrames, /*textured_target=*/false));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path Dataset() { return dir_->path() / "dataset"; }

  CommandRun Run(const std::string& args) { return RunRgbdtrack(args); }

  static test::TempDir* dir_;
  test::TempDir out_{"rgbdtrack_track_cli_out"};
};

test::TempDir* TrackCommandTest::dir_ = nullptr;

TEST_F(TrackCommandTest, OneSequence) {
  const fs::path file = out_ / "a.txt";
  const CommandRun run = Run("track --tracker KCF --sequence " + (Dataset() / "a").string() +
                             " --out " + file.string());
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  EXPECT_GT(FpsOf(LastLine(run.out)), 0.0) << run.out;
  const std::vector<tracking::TrackResult> results = tracking::ReadPtbResults(file);
  ASSERT_EQ(static_cast<int>(results.size()), kFrames);
  ASSERT_TRUE(results[0].box);
  EXPECT_EQ(*results[0].box, tracking::ReadPtbInit(Dataset() / "a" / "init.txt"));
  // Six columns: the confidence is written.
  const std::string text = test::ReadFile(file);
  const std::string first = text.substr(0, text.find('\n'));
  EXPECT_EQ(std::count(first.begin(), first.end(), ','), 5) << first;
}

TEST_F(TrackCommandTest, DatasetWithSeveralTrackers) {
  const fs::path results = out_ / "results";
  const CommandRun run = Run("track --tracker kcf,MOSSE --dataset " + Dataset().string() +
                             " --out " + results.string() + " --threads 2");
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  EXPECT_GT(FpsOf(LastLine(run.out)), 0.0) << run.out;
  // The per-tracker table precedes the last line.
  EXPECT_NE(run.out.find("kcf"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("mosse"), std::string::npos) << run.out;
  for (const char* tracker : {"kcf", "mosse"}) {
    for (const char* sequence : {"a", "b"}) {
      const fs::path file = tracking::ResultsFile(results, tracker, sequence);
      ASSERT_TRUE(fs::exists(file)) << file;
      EXPECT_EQ(static_cast<int>(tracking::ReadPtbResults(file).size()), kFrames);
    }
  }
}

TEST_F(TrackCommandTest, TraceWritesTheBaselinesStatePerFrame) {
  const fs::path trace = out_ / "a.tsv";
  CommandRun run = Run("track --tracker rgbdocc --sequence " + (Dataset() / "a").string() +
                       " --out " + (out_ / "a.txt").string() + " --trace " + trace.string());
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  const std::string text = test::ReadFile(trace);
  EXPECT_EQ(text.rfind("frame\toutcome\t", 0), 0u) << text.substr(0, 80);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), kFrames + 1);
  EXPECT_NE(text.find("\n0\tstarted\t"), std::string::npos);
  // A dataset: TRACEDIR/<tracker>/<seq>.tsv, only for trackers with a state.
  const fs::path traces = out_ / "traces";
  run = Run("track --tracker rgbd,kcf --dataset " + Dataset().string() + " --out " +
            (out_ / "results").string() + " --trace " + traces.string());
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  EXPECT_TRUE(fs::exists(traces / "rgbd" / "a.tsv"));
  EXPECT_TRUE(fs::exists(traces / "rgbd" / "b.tsv"));
  EXPECT_FALSE(fs::exists(traces / "kcf"));
}

TEST_F(TrackCommandTest, BadInputIsOneMessageAndNonZeroExit) {
  CommandRun run = Run("track --tracker nosuch --sequence " + (Dataset() / "a").string() +
                       " --out " + (out_ / "x.txt").string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("unknown tracker \"nosuch\""), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("medianflow"), std::string::npos) << run.err;

  run = Run("track --tracker kcf --sequence " + (out_ / "missing").string() + " --out " +
            (out_ / "x.txt").string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("missing"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out_ / "x.txt"));

  // Neither or both of --sequence and --dataset; several trackers on one
  // sequence.
  run = Run("track --tracker kcf --out " + (out_ / "x.txt").string());
  EXPECT_NE(run.status, 0);
  run = Run("track --tracker kcf,mil --sequence " + (Dataset() / "a").string() + " --out " +
            (out_ / "x.txt").string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("--dataset"), std::string::npos) << run.err;
}

// A TUM RGB-D recording has no ground truth: `track` starts from --init,
// on --init-frame, or from an init.txt in the folder.
TEST_F(TrackCommandTest, TumRecordingFromInitOption) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const fs::path tum = data / "tum-sample";
  const fs::path file = out_ / "tum.txt";
  CommandRun run = Run("track --tracker kcf --sequence " + tum.string() + " --out " +
                       file.string());
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("no init box"), std::string::npos) << run.err;

  run = Run("track --tracker kcf --sequence " + tum.string() + " --out " + file.string() +
            " --init 250,150,120,140 --init-frame 2");
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  const std::vector<tracking::TrackResult> results = tracking::ReadPtbResults(file);
  ASSERT_EQ(results.size(), 17u);
  EXPECT_FALSE(results[0].box);
  EXPECT_FALSE(results[1].box);
  ASSERT_TRUE(results[2].box);
  EXPECT_EQ(*results[2].box, (tracking::Box{250, 150, 120, 140}));
  EXPECT_TRUE(results[16].box);

  run = Run("track --tracker kcf --sequence " + tum.string() + " --out " + file.string() +
            " --init 250,150,120");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("--init: expected x,y,w,h (four numbers), got \"250,150,120\""),
            std::string::npos)
      << run.err;
  run = Run("track --tracker kcf --sequence " + tum.string() + " --out " + file.string() +
            " --init 250,150,120,x");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("--init"), std::string::npos) << run.err;
  run = Run("track --tracker kcf --sequence " + tum.string() + " --out " + file.string() +
            " --init 700,10,20,20");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("start box 700,10,20,20 does not overlap the 640x480 image"),
            std::string::npos)
      << run.err;
  run = Run("track --tracker kcf --sequence " + tum.string() + " --out " + file.string() +
            " --init 250,150,120,140 --init-frame 17");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("start frame 17 is not in the sequence (frames 0 to 16)"),
            std::string::npos)
      << run.err;
  run = Run("track --tracker kcf --dataset " + Dataset().string() + " --out " +
            (out_ / "r").string() + " --init-frame 2");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("start one sequence (--sequence)"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace rgbd
