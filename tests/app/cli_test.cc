// The command-line contract of DESIGN.md section 8, on the real binary.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/app/run_rgbdtrack.h"
#include "tests/test_support.h"
#include "tests/tracking/synth/synth_fixtures.h"
#include "tracking/io/dataset.h"
#include "tracking/io/ptb_format.h"
#include "tracking/io/sequence.h"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

using test::CommandRun;
using test::RunRgbdtrack;

TEST(CliTest, HelpListsTheSubcommands) {
  const CommandRun run = RunRgbdtrack("--help");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.output.find("annotate"), std::string::npos);
  EXPECT_NE(run.output.find("synth"), std::string::npos);
}

TEST(CliTest, AnUnknownSubcommandFailsWithAMessage) {
  const CommandRun run = RunRgbdtrack("frobnicate");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("frobnicate"), std::string::npos);
}

TEST(CliTest, SynthWritesAPtbSequenceThatReadsBack) {
  test::TempDir dir;
  const auto out = dir / "seq";
  const CommandRun run = RunRgbdtrack("synth --out " + out.string() + " --seed 7 --frames 12");
  ASSERT_EQ(run.status, 0) << run.output;
  const auto sequence = tracking::Sequence::Open(out);
  EXPECT_EQ(sequence->Length(), 12);
  EXPECT_EQ(sequence->Info().ground_truth.size(), 12u);
  ASSERT_TRUE(sequence->Info().init_box.has_value());
  const auto frame = sequence->Frame(5);
  EXPECT_EQ(frame->color.cols, 640);
  EXPECT_EQ(frame->color.rows, 480);
  EXPECT_GT(cv::countNonZero(frame->depth), 640 * 480 / 2);
  // The same seed gives the same frames.
  const auto again = dir / "again";
  ASSERT_EQ(RunRgbdtrack("synth --out " + again.string() + " --seed 7 --frames 12").status, 0);
  const auto other = tracking::Sequence::Open(again);
  EXPECT_EQ(cv::norm(other->Frame(5)->depth, frame->depth, cv::NORM_INF), 0.0);
}

TEST(CliTest, InfoDescribesASequenceAndCheckNamesTheBadFrame) {
  test::TempDir dir;
  const auto out = dir / "seq";
  ASSERT_EQ(RunRgbdtrack("synth --out " + out.string() + " --seed 3 --frames 6").status, 0);
  CommandRun run = RunRgbdtrack("info --check " + out.string());
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("frames:       6"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("checked 6 frames: 0 unreadable"), std::string::npos);
  // Truncate one depth PNG: --check names it and fails; the other frames read.
  const auto info = tracking::ReadSequenceInfo(out);
  const auto depth = info.frames[4].depth;
  const std::string bytes = test::ReadFile(depth);
  test::WriteFile(depth, bytes.substr(0, bytes.size() / 2));
  run = RunRgbdtrack("info --check " + out.string());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(depth.filename().string()), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("checked 6 frames: 1 unreadable"), std::string::npos);
}

TEST(CliTest, SynthWithoutOutFailsWithOneClearMessage) {
  const CommandRun run = RunRgbdtrack("synth");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("--out"), std::string::npos) << run.output;
}

TEST(CliTest, AnnotateWithoutADisplaySaysHowToRunHeadless) {
  const CommandRun run =
      RunRgbdtrack("annotate", "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM");
  EXPECT_EQ(run.status, 2);
#ifdef RGBD_WITH_GUI
  EXPECT_NE(run.output.find("no display"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("xvfb-run"), std::string::npos);
#else
  EXPECT_NE(run.output.find("no GUI"), std::string::npos) << run.output;
#endif
}

TEST(CliTest, AnnotateOnABadFolderFailsBeforeOpeningAWindow) {
  const CommandRun run = RunRgbdtrack("annotate /nonexistent/sequence", "QT_QPA_PLATFORM=offscreen");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.output.find("/nonexistent/sequence"), std::string::npos) << run.output;
}

#ifdef RGBD_WITH_GUI
// A child that opens a QApplication, offscreen. Under the sanitizer build
// its exit status would be LeakSanitizer's: Qt's platform plugin keeps
// process-lifetime allocations (the GUI tests run without leak checks too).
const std::string kQtChildEnv = "QT_QPA_PLATFORM=offscreen ASAN_OPTIONS=detect_leaks=0";

// A scripted run (--screenshot) on a folder that is not a sequence exited 0;
// now it exits 1, with the reader's message on stderr (once) and the
// screenshot of the window showing it.
TEST(CliTest, AScriptedAnnotateOnAFolderThatIsNoSequenceFails) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "empty");
  const std::string shot = (dir / "shot.png").string();
  const CommandRun run =
      RunRgbdtrack("annotate " + (dir / "empty").string() + " --screenshot " + shot +
                       " --quit-after-ms 20000",
                   kQtChildEnv + " XDG_CONFIG_HOME=" + dir.path().string());
  EXPECT_EQ(run.status, 1) << run.output;
  const auto at = run.err.find("not an RGBD sequence");
  EXPECT_NE(at, std::string::npos) << run.output;
  EXPECT_EQ(run.err.find("not an RGBD sequence", at + 1), std::string::npos) << run.output;
  EXPECT_TRUE(std::filesystem::exists(shot));
}
#endif

#ifdef RGBD_WITH_GUI
// Without XDG_RUNTIME_DIR (cron, containers, CI) Qt printed a warning into
// every command that opens a QApplication (keys, eval --report, annotate).
TEST(CliTest, NoQtRuntimeDirWarningWithoutXdgRuntimeDir) {
  const CommandRun run = RunRgbdtrack("keys", "env -u XDG_RUNTIME_DIR " + kQtChildEnv);
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(run.err.find("XDG_RUNTIME_DIR"), std::string::npos) << run.err;
}
#endif

// .ci/run must call the README's test command exactly as written.
TEST(CliTest, CiRunsTheReadmeTestCommand) {
  const std::filesystem::path root = RGBD_SOURCE_DIR;
  const std::string readme = test::ReadFile(root / "README.md");
  const std::string ci = test::ReadFile(root / ".ci" / "run");
  // The README's test command is the line that builds and runs ctest.
  const auto at = readme.find("./scripts/build.sh && ctest");
  ASSERT_NE(at, std::string::npos) << "README has no test command";
  const std::string command = readme.substr(at, readme.find('\n', at) - at);
  EXPECT_NE(ci.find("\n" + command + "\n"), std::string::npos)
      << ".ci/run does not run: " << command;
}

// Issue 15: every command that reads a dataset refuses one whose sequence
// folders are symlinks to folders outside it, naming the link and the flag,
// and reads it with --follow-links; a link inside the dataset needs none.
TEST(CliTest, EveryDatasetCommandRefusesSequencesLinkedFromOutsideUnlessFollowLinks) {
  test::TempDir dir;
  const fs::path store = dir / "store";
  ASSERT_TRUE(tracking::testing::WriteTinyDataset(store,
                                                  {{"a", 1}, {"b", 2}},
                                                  160,
                                                  120,
                                                  6,
                                                  /*textured_target=*/true));
  const fs::path split = dir / "split";
  fs::create_directories(split);
  fs::create_directory_symlink(store / "a", split / "a");
  fs::create_directory_symlink(store / "b", split / "b");
  tracking::WriteManifest(split / "manifest.json", {{"a", {"human"}}, {"b", {"human"}}});
  const std::string results = (dir / "results").string();
  const std::string on_split = " --dataset " + split.string();
  // Each command as it reads the split; the results come from `track`.
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"track", "track --tracker csrt" + on_split + " --out " + results},
      {"eval", "eval" + on_split + " --results " + results},
      {"tune",
       "tune" + on_split + " --out " + (dir / "tuned").string() +
           " --params alpha --rounds 1 --threads 1"},
      {"effort", "effort --tracker csrt" + on_split},
      {"convert", "convert" + on_split + " --to vot --out " + (dir / "vot").string()},
  };
  const std::string refused = (split / "a").string() + ": a symlink to " +
                              fs::weakly_canonical(store / "a").string() +
                              ", outside the dataset folder " + split.string() +
                              "; refused";
  for (const auto& [name, command] : commands) {
    const CommandRun help = RunRgbdtrack(name + " --help");
    EXPECT_NE(help.out.find("--follow-links"), std::string::npos)
        << name << ": " << help.out;
    const CommandRun followed = RunRgbdtrack(command + " --follow-links");
    EXPECT_EQ(followed.status, 0) << command << ": " << followed.output;
    const CommandRun run = RunRgbdtrack(command);
    EXPECT_NE(run.status, 0) << command << ": " << run.output;
    EXPECT_NE(run.err.find(refused), std::string::npos) << command << ": " << run.err;
    EXPECT_NE(run.err.find("pass --follow-links"), std::string::npos) << run.err;
  }
  EXPECT_TRUE(fs::is_regular_file(dir / "results" / "csrt" / "a.txt"));

  // A link whose target is inside the dataset folder is read without the flag.
  const fs::path inner = dir / "inner";
  ASSERT_TRUE(tracking::testing::WriteTinyDataset(inner / "pool",
                                                  {{"c", 3}},
                                                  160,
                                                  120,
                                                  6,
                                                  /*textured_target=*/true));
  fs::create_directory_symlink("pool/c", inner / "c");
  tracking::WriteManifest(inner / "manifest.json", {{"c", {"human"}}});
  const CommandRun inside =
      RunRgbdtrack("convert --dataset " + inner.string() + " --to vot --out " +
                   (dir / "vot_inside").string());
  EXPECT_EQ(inside.status, 0) << inside.output;
  EXPECT_TRUE(fs::is_directory(dir / "vot_inside" / "c")) << inside.output;
}

}  // namespace
}  // namespace rgbd
