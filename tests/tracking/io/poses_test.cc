#include "tracking/io/poses.h"

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tracking/core/data_error.h"

namespace rgbd::tracking {
namespace {

using rgbd::test::TempDir;
using rgbd::test::WriteFile;

constexpr double kPi = 3.14159265358979323846;

// The DataError's text for reading `contents` as a TUM trajectory, "" when
// it reads.
std::string TumError(const std::string& contents) {
  TempDir dir;
  WriteFile(dir / "poses.txt", contents);
  try {
    ReadTumTrajectory(dir / "poses.txt");
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

std::string MatrixError(const std::string& contents) {
  TempDir dir;
  WriteFile(dir / "0.txt", contents);
  try {
    ReadPoseMatrix(dir / "0.txt");
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(PosesTest, ReadsTumTrajectoryExactly) {
  TempDir dir;
  WriteFile(dir / "poses.txt",
            "# comment\n"
            "1305031236.0030 1.2719 0.6524 1.4235 0.7318 0.6535 -0.1586 -0.1108\n"
            "\n"
            "1305031236.013100\t1 2 3 0 0 0.7071068 0.7071068\n");
  const CameraTrajectory t = ReadTumTrajectory(dir / "poses.txt");
  ASSERT_TRUE(t.IsTimed());
  ASSERT_EQ(t.Count(), 2);
  EXPECT_EQ(t.timed[0].timestamp_us, 1305031236003000);
  EXPECT_EQ(t.timed[1].timestamp_us, 1305031236013100);
  EXPECT_DOUBLE_EQ(t.timed[0].translation.x(), 1.2719);
  EXPECT_DOUBLE_EQ(t.timed[0].translation.z(), 1.4235);
  // Stored normalised, w last in the file and first in Eigen.
  EXPECT_NEAR(t.timed[0].rotation.norm(), 1.0, 1e-12);
  EXPECT_NEAR(t.timed[0].rotation.x(), 0.7318 / std::sqrt(0.7318 * 0.7318 + 0.6535 * 0.6535 +
                                                         0.1586 * 0.1586 + 0.1108 * 0.1108),
              1e-12);
  EXPECT_LT(t.timed[0].rotation.w(), 0.0);
  // 90 degrees about z.
  const Eigen::Vector3d x = t.timed[1].rotation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x.y(), 1.0, 1e-6);
}

TEST(PosesTest, BadTumLinesNameFileAndLine) {
  const std::string good = "1.0 0 0 0 0 0 0 1\n";
  EXPECT_EQ(TumError(good), "");
  std::string e = TumError(good + "2.0 0 0 0 0 0 1\n");
  EXPECT_NE(e.find("poses.txt:2: expected \"timestamp tx ty tz qx qy qz qw\" (8 numbers), found 7"),
            std::string::npos)
      << e;
  e = TumError(good + "# c\n2.0 0 zero 0 0 0 0 1\n");
  EXPECT_NE(e.find("poses.txt:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("ty"), std::string::npos) << e;
  e = TumError(good + "2.0 0 0 0 0 0 0 0\n");
  EXPECT_NE(e.find("poses.txt:2: the quaternion qx qy qz qw is not a rotation: its norm is 0"),
            std::string::npos)
      << e;
  e = TumError(good + "1.0 0 0 0 0 0 0 1\n");
  EXPECT_NE(e.find("poses.txt:2: timestamp 1.0 does not come after"), std::string::npos) << e;
  e = TumError(good + "2.0 0 0 1e9 0 0 0 1\n");
  EXPECT_NE(e.find("poses.txt:2: translation tz"), std::string::npos) << e;
  e = TumError(good + "2.0 0 0 nan 0 0 0 1\n");
  EXPECT_NE(e.find("poses.txt:2: tz is NaN"), std::string::npos) << e;
  e = TumError("# nothing\n\n");
  EXPECT_NE(e.find("poses.txt: no poses"), std::string::npos) << e;
  e = TumError("1305031102175304 0 0 0 0 0 0 1\n");  // microseconds without the dot
  EXPECT_NE(e.find("poses.txt:1: timestamp"), std::string::npos) << e;
}

TEST(PosesTest, ReadsPoseMatrices) {
  TempDir dir;
  WriteFile(dir / "0.txt",
            "0 -1 0 1.5\n"
            "1 0 0 -2\n"
            "0 0 1 0.25\n"
            "0 0 0 1\n");
  const std::optional<Eigen::Isometry3d> pose = ReadPoseMatrix(dir / "0.txt");
  ASSERT_TRUE(pose);
  const Eigen::Vector3d p = *pose * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR(p.x(), 1.5, 1e-12);
  EXPECT_NEAR(p.y(), -1.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.25, 1e-12);
  // ScanNet's failed frames.
  WriteFile(dir / "1.txt", "-inf -inf -inf -inf\n-inf -inf -inf -inf\n"
                           "-inf -inf -inf -inf\n-inf -inf -inf -inf\n");
  EXPECT_FALSE(ReadPoseMatrix(dir / "1.txt"));

  EXPECT_EQ(MatrixError("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n"), "");
  std::string e = MatrixError("1 0 0 0\n0 1 0 0\n0 0 1 0\n");
  EXPECT_NE(e.find("0.txt:3: expected 4 rows of 4 numbers"), std::string::npos) << e;
  e = MatrixError("1 0 0 0\n0 1 0\n0 0 1 0\n0 0 0 1\n");
  EXPECT_NE(e.find("0.txt:2: expected 4 numbers in a row"), std::string::npos) << e;
  e = MatrixError("2 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  EXPECT_NE(e.find("0.txt:1: the top-left 3x3 block is not a rotation"), std::string::npos) << e;
  e = MatrixError("-1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");  // a mirror
  EXPECT_NE(e.find("not a rotation"), std::string::npos) << e;
  e = MatrixError("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n");
  EXPECT_NE(e.find("0.txt:4: the last row of a rigid transform must be 0 0 0 1"),
            std::string::npos)
      << e;
  e = MatrixError(std::string(5000, '#') + "\n");
  EXPECT_NE(e.find("too big for a 4x4 pose"), std::string::npos) << e;
}

TEST(PosesTest, ReadsPerFrameFoldersInsideTheFolderOnly) {
  TempDir dir;
  const std::string identity = "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n";
  std::filesystem::create_directories(dir / "pose");
  WriteFile(dir / "pose" / "0.txt", identity);
  WriteFile(dir / "pose" / "frame-000002.pose.txt", "1 0 0 3\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  WriteFile(dir / "pose" / "3.txt", "nan nan nan nan\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  const CameraTrajectory t = ReadTrajectory(dir / "pose", 5);
  EXPECT_FALSE(t.IsTimed());
  ASSERT_EQ(t.per_frame.size(), 5u);
  EXPECT_TRUE(t.per_frame[0]);
  EXPECT_FALSE(t.per_frame[1]);  // no file
  ASSERT_TRUE(t.per_frame[2]);
  EXPECT_DOUBLE_EQ(t.per_frame[2]->translation().x(), 3.0);
  EXPECT_FALSE(t.per_frame[3]);  // invalid pose
  EXPECT_EQ(t.Count(), 2);
  EXPECT_TRUE(PoseOfFrame(t, 2, 0));
  EXPECT_FALSE(PoseOfFrame(t, 7, 0));

  // A symlink out of the folder is refused, not read.
  WriteFile(dir / "outside.txt", identity);
  std::filesystem::create_symlink(dir / "outside.txt", dir / "pose" / "1.txt");
  try {
    ReadPerFramePoses(dir / "pose", 5);
    ADD_FAILURE() << "read a pose outside the folder";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("pose"), std::string::npos) << e.what();
  }
  std::filesystem::create_directories(dir / "empty");
  EXPECT_THROW(ReadPerFramePoses(dir / "empty", 5), DataError);
  EXPECT_THROW(ReadPerFramePoses(dir / "pose", 300000), DataError);  // too many frames
}

TimedPose Sample(int64_t us, const Eigen::Vector3d& t, double yaw) {
  TimedPose p;
  p.timestamp_us = us;
  p.translation = t;
  p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

TEST(PosesTest, InterpolatesLinearlyAndBySlerp) {
  const std::vector<TimedPose> poses = {
      Sample(1'000'000, {0, 0, 0}, 0.0),
      Sample(1'010'000, {1, 2, -4}, kPi / 2),
      Sample(1'020'000, {1, 2, -4}, kPi / 2),
  };
  // A quarter of the way: translation a quarter, rotation 22.5 degrees.
  std::optional<Eigen::Isometry3d> p = InterpolatePose(poses, 1'002'500);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->translation().x(), 0.25, 1e-12);
  EXPECT_NEAR(p->translation().y(), 0.5, 1e-12);
  EXPECT_NEAR(p->translation().z(), -1.0, 1e-12);
  const Eigen::AngleAxisd angle(p->linear());
  EXPECT_NEAR(angle.angle(), kPi / 8, 1e-9);
  EXPECT_NEAR(std::fabs(angle.axis().z()), 1.0, 1e-9);

  // The offset moves the lookup: frame time 1.0125 s - 0.0100 s = 1.0025 s.
  PoseInterpolationOptions options;
  options.time_offset_s = -0.010;
  std::optional<Eigen::Isometry3d> q = InterpolatePose(poses, 1'012'500, options);
  ASSERT_TRUE(q);
  EXPECT_TRUE(q->isApprox(*p, 1e-9));

  // Samples themselves, and no extrapolation beyond half the gap.
  EXPECT_TRUE(InterpolatePose(poses, 1'010'000)->translation().isApprox(Eigen::Vector3d(1, 2, -4)));
  EXPECT_TRUE(InterpolatePose(poses, 1'000'000 - 40'000));  // within max_gap_s / 2
  EXPECT_FALSE(InterpolatePose(poses, 1'000'000 - 60'000));
  EXPECT_FALSE(InterpolatePose(poses, 1'020'000 + 60'000));
  EXPECT_FALSE(InterpolatePose({}, 0));

  // Slerp takes the short way even when the quaternions' signs differ.
  std::vector<TimedPose> flipped = poses;
  flipped[1].rotation.coeffs() *= -1.0;
  const Eigen::AngleAxisd short_way(InterpolatePose(flipped, 1'005'000)->linear());
  EXPECT_NEAR(short_way.angle(), kPi / 4, 1e-9);

  // A gap in the capture gives no pose.
  const std::vector<TimedPose> gap = {Sample(0, {0, 0, 0}, 0), Sample(500'000, {1, 0, 0}, 0)};
  EXPECT_FALSE(InterpolatePose(gap, 250'000));
  options = {};
  options.max_gap_s = 1.0;
  EXPECT_NEAR(InterpolatePose(gap, 250'000, options)->translation().x(), 0.5, 1e-12);
  options.max_gap_s = 0.0;
  EXPECT_THROW(InterpolatePose(gap, 0, options), std::invalid_argument);
}

TEST(PosesTest, ReadsTheRealCartonTrajectory) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const CameraTrajectory t =
      ReadTrajectory(data / "real" / "tum_fr1_rpy_carton" / "poses.txt", 150);
  ASSERT_TRUE(t.IsTimed());
  EXPECT_EQ(t.Count(), 610);  // 613 lines, three of them comments
  // 100 Hz.
  const double span_s = (t.timed.back().timestamp_us - t.timed.front().timestamp_us) / 1e6;
  EXPECT_NEAR(span_s / (t.Count() - 1), 0.01, 0.001);
}

}  // namespace
}  // namespace rgbd::tracking
