// rgbdtrack project, run as users' scripts run it.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/app/run_rgbdtrack.h"
#include "tests/test_support.h"
#include "tracking/core/text_io.h"

namespace rgbd::test {
namespace {

TEST(ProjectCommandTest, WritesGroundTruthOfTheCartonAndRefusesToOverwrite) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const std::filesystem::path seq = data / "real" / "tum_fr1_rpy_carton";
  TempDir out;
  // The carton's own ground truth on frames 12, 60 and 145, as drawn boxes.
  const std::string args = "project --sequence " + seq.string() + " --poses " +
                           (seq / "poses.txt").string() +
                           " --box 12:142,224,113,125 --box 60:174,213,105,120"
                           " --box 145:170,171,109,120 --margin 2 --format vot --out " +
                           out.path().string();
  const CommandRun run = RunRgbdtrack(args);
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.out.find("time offset: -0.0"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("estimated from depth consistency"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("against the sequence's ground truth: mean IoU 0.8"), std::string::npos)
      << run.out;
  const std::vector<std::string> lines =
      tracking::ReadFrameLines(out.path() / "groundtruth.txt");
  EXPECT_EQ(lines.size(), 150u);
  EXPECT_EQ(lines[30], "nan,nan,nan,nan");  // the carton is out of view (VOT writes nan)
  EXPECT_TRUE(std::filesystem::exists(out.path() / "partial-occlusion.tag"));

  // Again: refused without --force, done with it.
  const CommandRun again = RunRgbdtrack(args + " --time-offset -0.02");
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.err.find("groundtruth.txt: exists; give --force to overwrite it"),
            std::string::npos)
      << again.err;
  const CommandRun forced = RunRgbdtrack(args + " --time-offset -0.02 --force");
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_NE(forced.out.find("time offset: -0.0200 s (given)"), std::string::npos) << forced.out;
}

TEST(ProjectCommandTest, BadBoxesAreUsageErrors) {
  TempDir out;
  for (const char* box : {"12", "x:1,2,3,4", "3:1,2,3", "3:1,2,-3,4", "-1:1,2,3,4"}) {
    const CommandRun run = RunRgbdtrack("project --sequence " + out.path().string() +
                                        " --poses p.txt --out " + out.path().string() +
                                        " --box " + box);
    EXPECT_NE(run.status, 0) << box;
    EXPECT_NE(run.err.find("--box"), std::string::npos) << box << ": " << run.err;
  }
}

}  // namespace
}  // namespace rgbd::test
