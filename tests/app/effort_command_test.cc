// rgbdtrack effort, run as users' scripts run it: the tracker's replay, and
// with --project the projection from each sequence's camera poses beside it.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/app/run_rgbdtrack.h"
#include "tests/test_support.h"
#include "tests/tracking/project/project_fixtures.h"
#include "tracking/io/dataset.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd::test {
namespace {

TEST(EffortCommandTest, ProjectPrintsBothFiguresAndRefusesMissingPoses) {
  TempDir dir;
  const tracking::SynthSpec spec = tracking::testing::StaticTargetSpec(40);
  ASSERT_TRUE(tracking::WriteSynthSequence(spec, dir / "data" / spec.name));
  tracking::testing::WriteTumTrajectory(
      tracking::SynthScene(spec), 0.02, dir / "data" / spec.name / "poses.txt", 0.0);
  tracking::WriteManifest(dir / "data" / "manifest.json", {{spec.name, {"rigid"}}});
  const std::string base =
      "effort --tracker csrt --dataset " + (dir / "data").string() + " --threads 2";

  const CommandRun run = RunRgbdtrack(base + " --project poses.txt");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.out.find("tracker proposing: corrections per 100 frames: "),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("projection from camera poses (poses.txt, 3 drawn boxes"),
            std::string::npos)
      << run.out;
  // The last line is the projection's figure: the two drawn boxes beyond the
  // first in 40 frames are 5 per 100; at most one correction more (2.5).
  const std::string key = "\ncorrections per 100 frames: ";
  const std::size_t at = run.out.rfind(key);
  ASSERT_NE(at, std::string::npos) << run.out;
  EXPECT_EQ(run.out.find('\n', at + key.size()), run.out.size() - 1)
      << "not the last line";
  const double figure = std::stod(run.out.substr(at + key.size()));
  EXPECT_GE(figure, 5.0);
  EXPECT_LE(figure, 7.5) << run.out;

  // Without --project: the tracker's table and figure only.
  const CommandRun tracker = RunRgbdtrack(base);
  ASSERT_EQ(tracker.status, 0) << tracker.output;
  EXPECT_EQ(tracker.out.find("projection"), std::string::npos) << tracker.out;

  const CommandRun missing = RunRgbdtrack(base + " --project nowhere.txt");
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.err.find("nowhere.txt"), std::string::npos) << missing.err;
  const CommandRun bad = RunRgbdtrack(base + " --project poses.txt --drawn 4");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("--drawn"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace rgbd::test
