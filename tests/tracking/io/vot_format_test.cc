#include "tests/warning_capture.h"
#include "tracking/io/vot_format.h"

#include <cstdio>

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/test_support.h"
#include "tests/tracking/io/io_fixtures.h"
#include "tracking/core/logging.h"
#include "tracking/io/frame_loader.h"

namespace rgbd::tracking {
namespace {

using ::rgbd::test::ReadFile;
using ::rgbd::test::TempDir;
using ::rgbd::test::WriteFile;
using testing::DataErrorOf;
using testing::TestColor;
using testing::TestDepth;

constexpr int kWidth = 80;
constexpr int kHeight = 60;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string Numbered(const char* pattern, int n) {
  char name[64];
  std::snprintf(name, sizeof(name), pattern, n);
  return name;
}

// Frames `first`..`last` as `color_pattern` / `depth_pattern` (printf
// patterns, relative to `dir`).
void WriteFrames(const std::filesystem::path& dir,
                 int first,
                 int last,
                 const char* color_pattern = "color/%08d.jpg",
                 const char* depth_pattern = "depth/%08d.png") {
  for (int n = first; n <= last; ++n) {
    const std::filesystem::path color = dir / Numbered(color_pattern, n);
    const std::filesystem::path depth = dir / Numbered(depth_pattern, n);
    std::filesystem::create_directories(color.parent_path());
    std::filesystem::create_directories(depth.parent_path());
    ASSERT_TRUE(cv::imwrite(color.string(), TestColor(kWidth, kHeight, n)));
    ASSERT_TRUE(cv::imwrite(depth.string(), TestDepth(kWidth, kHeight, n)));
  }
}

using test::WarningCapture;

TEST(VotFormatTest, ReadsASequenceWithChannelPatterns) {
  TempDir dir;
  const std::filesystem::path seq = dir / "bag_outside";
  std::filesystem::create_directories(seq);
  WriteFile(
      seq / "sequence",
      "# written by hand\nchannels.color = rgb/%06d.png\nchannels.depth=d/%06d.png\n"
      "fps=30\nformat=default\n");
  WriteFrames(seq, 1, 4, "rgb/%06d.png", "d/%06d.png");
  WriteFile(seq / "groundtruth.txt",
            "10,20,30,40\nnan,nan,nan,nan\n10,20,50,20,50,60,10,60\n1.5,2.5,3,4\n");
  WriteFile(seq / "full-occlusion.tag", "0\n1\n0\n0\n");
  WriteFile(seq / "partial-occlusion.tag", "1\n0\n0\n1\n");

  const SequenceInfo info = ReadVotSequence(seq);
  EXPECT_EQ(info.name, "bag_outside");
  EXPECT_EQ(info.format, SequenceFormat::kVot);
  EXPECT_EQ(info.depth_encoding, DepthEncoding::kMillimetres);
  ASSERT_EQ(info.Length(), 4);
  EXPECT_EQ(info.frames[0].color, seq / "rgb/000001.png");
  EXPECT_EQ(info.frames[3].depth, seq / "d/000004.png");
  ASSERT_EQ(info.ground_truth.size(), 4u);
  EXPECT_EQ(info.ground_truth[0], MaybeBox(Box{10, 20, 30, 40}));
  EXPECT_FALSE(info.ground_truth[1].has_value());
  EXPECT_EQ(info.ground_truth[2], MaybeBox(Box{10, 20, 40, 40}));  // polygon -> bounds
  EXPECT_EQ(info.ground_truth[3], MaybeBox(Box{1.5, 2.5, 3, 4}));
  EXPECT_EQ(info.init_box, MaybeBox(Box{10, 20, 30, 40}));
  ASSERT_EQ(info.tags.size(), 2u);
  EXPECT_EQ(info.tags.at("full-occlusion"),
            (std::vector<bool>{false, true, false, false}));
  EXPECT_EQ(info.tags.at("partial-occlusion"),
            (std::vector<bool>{true, false, false, true}));

  for (int i = 0; i < 4; ++i) {
    const RgbdFrame frame = LoadFrame(info, i);
    EXPECT_EQ(cv::norm(frame.color, TestColor(kWidth, kHeight, i + 1), cv::NORM_INF),
              0.0);
    EXPECT_EQ(cv::norm(frame.depth, TestDepth(kWidth, kHeight, i + 1), cv::NORM_INF), 0.0)
        << "VOT depth is millimetres as stored";
  }
}

TEST(VotFormatTest, CameraSizeComesFromTheFirstImage) {
  TempDir dir;
  WriteFrames(dir.path(), 1, 2);
  const SequenceInfo info = ReadVotSequence(dir.path());
  EXPECT_EQ(info.camera.width, kWidth);
  EXPECT_EQ(info.camera.height, kHeight);
  EXPECT_DOUBLE_EQ(info.camera.fx, 575.8157496 * kWidth / 640.0);
  EXPECT_DOUBLE_EQ(info.camera.fy, info.camera.fx);
  EXPECT_DOUBLE_EQ(info.camera.cx, 40.0);
  EXPECT_DOUBLE_EQ(info.camera.cy, 30.0);
}

TEST(VotFormatTest, DefaultsToColorJpgAndDepthPngWithoutChannels) {
  TempDir dir;
  WriteFrames(dir.path(), 1, 3);
  EXPECT_EQ(ReadVotSequence(dir.path()).Length(), 3) << "no sequence file";
  WriteFile(dir / "sequence", "fps=30\n");
  const SequenceInfo info = ReadVotSequence(dir.path());
  ASSERT_EQ(info.Length(), 3) << "sequence file without channels";
  EXPECT_EQ(info.frames[2].color, dir / "color/00000003.jpg");
  EXPECT_EQ(info.frames[2].depth, dir / "depth/00000003.png");
  const RgbdFrame frame = LoadFrame(info, 2);
  EXPECT_EQ(frame.color.size(), cv::Size(kWidth, kHeight));
  EXPECT_EQ(cv::norm(frame.depth, TestDepth(kWidth, kHeight, 3), cv::NORM_INF), 0.0);
  EXPECT_TRUE(info.ground_truth.empty());
  EXPECT_FALSE(info.init_box.has_value());
}

TEST(VotFormatTest, LengthStopsAtTheFirstMissingFrameAndLongerFilesAreCut) {
  TempDir dir;
  WriteFrames(dir.path(), 1, 5);
  WriteFrames(dir.path(), 7, 8);                        // frame 6 missing
  std::filesystem::remove(dir / "depth/00000005.png");  // and frame 5's depth
  std::string gt;
  for (int i = 0; i < 8; ++i) gt += "1,2,3,4\n";
  WriteFile(dir / "groundtruth.txt", gt);
  WriteFile(dir / "out-of-frame.tag", "0\n0\n0\n0\n0\n0\n1\n1\n");
  WarningCapture log;
  const SequenceInfo info = ReadVotSequence(dir.path());
  EXPECT_EQ(info.Length(), 4);
  EXPECT_EQ(info.ground_truth.size(), 4u);
  EXPECT_EQ(info.tags.at("out-of-frame").size(), 4u);
  ASSERT_EQ(log.Warnings().size(), 2u);
  for (const std::string& warning : log.Warnings()) {
    EXPECT_TRUE(Contains(warning, "depth/00000005.png is missing")) << warning;
  }
}

TEST(VotFormatTest, GroundTruthShorterThanTheFramesIsKept) {
  TempDir dir;
  WriteFrames(dir.path(), 1, 3);
  WriteFile(dir / "groundtruth.txt", "1,2,3,4\n");
  const SequenceInfo info = ReadVotSequence(dir.path());
  EXPECT_EQ(info.Length(), 3);
  EXPECT_EQ(info.ground_truth.size(), 1u);
}

// A FIFO at a frame's name is refused by name; it was taken for the end of
// the frames and the sequence cut there with a warning that it was missing.
TEST(VotFormatTest, AFrameThatIsAFifoIsRefusedNotTakenForTheEnd) {
  TempDir dir;
  WriteFrames(dir.path(), 1, 2);
  WriteFile(dir / "groundtruth.txt", "1,2,3,4\n1,2,3,4\n1,2,3,4\n");
  ASSERT_EQ(::mkfifo((dir / "color" / "00000003.jpg").c_str(), 0600), 0);
  ASSERT_TRUE(cv::imwrite((dir / "depth" / "00000003.png").string(), TestDepth(kWidth, kHeight, 3)));
  const std::string message = DataErrorOf([&] { ReadVotSequence(dir.path()); });
  EXPECT_TRUE(Contains(message, "color/00000003.jpg: is a FIFO (named pipe), not a regular file"))
      << message;
}

TEST(VotFormatTest, NoFirstFrameNamesTheMissingFile) {
  TempDir dir;
  WriteFile(dir / "sequence", "channels.color=color/%08d.jpg\n");
  const std::string message = DataErrorOf([&] { ReadVotSequence(dir.path()); });
  EXPECT_TRUE(Contains(message, "color/00000001.jpg: image file not found")) << message;
}

TEST(VotFormatTest, BadSequenceFiles) {
  TempDir dir;
  WriteFrames(dir.path(), 1, 1);
  WriteFile(dir / "sequence", "fps=30\nchannels.color=color/%s.jpg\n");
  std::string message = DataErrorOf([&] { ReadVotSequence(dir.path()); });
  EXPECT_TRUE(
      Contains(message, "sequence:2: \"color/%s.jpg\" must hold one frame number"))
      << message;
  WriteFile(dir / "sequence", "channels.depth=depth/%08d_%08d.png\n");
  message = DataErrorOf([&] { ReadVotSequence(dir.path()); });
  EXPECT_TRUE(Contains(message, "sequence:1:")) << message;
  WriteFile(dir / "sequence", "fps=30\n\njust words\n");
  message = DataErrorOf([&] { ReadVotSequence(dir.path()); });
  EXPECT_TRUE(Contains(message, "sequence:3: expected key=value")) << message;
}

// A pattern once read and tracked frames outside the folder, with exit 0.
TEST(VotFormatTest, ChannelPatternsOutsideTheSequenceFolderAreRefused) {
  TempDir outside;
  WriteFrames(outside.path(), 1, 2);
  TempDir dir;
  const std::filesystem::path seq = dir / "seq";
  WriteFrames(seq, 1, 2);
  const std::string up =
      "../../" + outside.path().filename().string() + "/color/%08d.jpg";
  const std::string absolute = (outside / "color").string() + "/%08d.jpg";
  for (const std::string& pattern : {up, absolute}) {
    WriteFile(seq / "sequence", "fps=30\nchannels.color=" + pattern + "\n");
    const std::string message = DataErrorOf([&] { ReadVotSequence(seq); });
    EXPECT_TRUE(Contains(message, "sequence:2:")) << message;
    EXPECT_TRUE(Contains(message, "sequence folder")) << message;
  }
  // A link to a folder outside, named like a channel's folder.
  std::filesystem::create_directory_symlink(outside / "depth", seq / "linked");
  WriteFile(seq / "sequence", "channels.depth=linked/%08d.png\n");
  const std::string message = DataErrorOf([&] { ReadVotSequence(seq); });
  EXPECT_TRUE(Contains(message, "sequence:1: \"linked/00000001.png\" lands outside"))
      << message;
  // A first colour frame that is a symlink out of the folder.
  std::filesystem::remove(seq / "sequence");
  std::filesystem::remove(seq / "color" / "00000001.jpg");
  std::filesystem::create_symlink(outside / "color" / "00000001.jpg",
                                  seq / "color" / "00000001.jpg");
  const std::string first = DataErrorOf([&] { ReadVotSequence(seq); });
  EXPECT_TRUE(Contains(first, "00000001.jpg: lies outside the sequence folder"))
      << first;
}

TEST(VotFormatTest, PercentSignsInPatternsAreEscaped) {
  TempDir dir;
  WriteFrames(dir.path(), 1, 2, "c%%/%03d.png", "depth/%08d.png");
  WriteFile(dir / "sequence", "channels.color=c%%/%03d.png\n");
  const SequenceInfo info = ReadVotSequence(dir.path());
  ASSERT_EQ(info.Length(), 2);
  EXPECT_EQ(info.frames[1].color, dir / "c%/002.png");
}

TEST(VotFormatTest, GroundTruthPolygonsNaNAndErrors) {
  TempDir dir;
  // A rotated square: its bounds.
  WriteFile(dir / "g.txt",
            "30,10,50,30,30,50,10,30\nNaN,NaN,NaN,NaN\n  4 , 5 , 6 , 7 \n");
  const auto gt = ReadVotGroundTruth(dir / "g.txt");
  ASSERT_EQ(gt.size(), 3u);
  EXPECT_EQ(gt[0], MaybeBox(Box{10, 10, 40, 40}));
  EXPECT_FALSE(gt[1].has_value());
  EXPECT_EQ(gt[2], MaybeBox(Box{4, 5, 6, 7}));

  WriteFile(dir / "g.txt", "1,2,3,4\n1,2,3,4,5\n");
  std::string message = DataErrorOf([&] { ReadVotGroundTruth(dir / "g.txt"); });
  EXPECT_TRUE(Contains(message, "g.txt:2: expected x,y,w,h or a polygon")) << message;
  WriteFile(dir / "g.txt", "1,2,3\n");
  message = DataErrorOf([&] { ReadVotGroundTruth(dir / "g.txt"); });
  EXPECT_TRUE(Contains(message, "g.txt:1: expected at least 4 fields")) << message;
  WriteFile(dir / "g.txt", "1,2,3,4\n1,2,abc,4\n");
  message = DataErrorOf([&] { ReadVotGroundTruth(dir / "g.txt"); });
  EXPECT_TRUE(Contains(message, "g.txt:2: w is not a number")) << message;
  WriteFile(dir / "g.txt", "1,2,3,4\nm10,20,5,5,1010\n");
  message = DataErrorOf([&] { ReadVotGroundTruth(dir / "g.txt"); });
  EXPECT_TRUE(Contains(message, "g.txt:2: segmentation masks")) << message;
  WriteFile(dir / "g.txt", "1,2,3,4,5,nan,7,8\n");
  message = DataErrorOf([&] { ReadVotGroundTruth(dir / "g.txt"); });
  EXPECT_TRUE(Contains(message, "g.txt:1: a polygon is either all NaN")) << message;
  // A polygon of one point has no area; a box of negative width neither.
  WriteFile(dir / "g.txt", "1,2,3,4\n5,5,5,5,5,5\n");
  message = DataErrorOf([&] { ReadVotGroundTruth(dir / "g.txt"); });
  EXPECT_TRUE(Contains(message, "g.txt:2: a box needs a positive width and height")) << message;
  WriteFile(dir / "g.txt", "1,2,-3,4\n");
  message = DataErrorOf([&] { ReadVotGroundTruth(dir / "g.txt"); });
  EXPECT_TRUE(Contains(message, "g.txt:1: a box needs a positive width and height")) << message;
  // All zeros: the target is absent (long-term sets).
  WriteFile(dir / "g.txt", "1,2,3,4\n0,0,0,0\n0,0,0,0\n");
  const auto absent = ReadVotGroundTruth(dir / "g.txt");
  ASSERT_EQ(absent.size(), 3u);
  EXPECT_TRUE(absent[0].has_value());
  EXPECT_FALSE(absent[1] || absent[2]);
}

TEST(VotFormatTest, WriteGroundTruthRoundTrips) {
  TempDir dir;
  const std::vector<MaybeBox> boxes = {
      Box{1, 2, 3, 4}, std::nullopt, Box{0.5, 1.25, 10, 20}};
  WriteVotGroundTruth(dir / "groundtruth.txt", boxes);
  EXPECT_EQ(ReadFile(dir / "groundtruth.txt"),
            "1,2,3,4\nnan,nan,nan,nan\n0.5,1.25,10,20\n");
  EXPECT_EQ(ReadVotGroundTruth(dir / "groundtruth.txt"), boxes);
}

TEST(VotFormatTest, TagsAreZeroOrOne) {
  TempDir dir;
  WriteFile(dir / "t.tag", "0\n1\n1\n");
  EXPECT_EQ(ReadVotTag(dir / "t.tag"), (std::vector<bool>{false, true, true}));
  WriteFile(dir / "t.tag", "0\n2\n");
  std::string message = DataErrorOf([&] { ReadVotTag(dir / "t.tag"); });
  EXPECT_TRUE(Contains(message, "t.tag:2: a tag is 0 or 1, not 2")) << message;
  WriteFile(dir / "t.tag", "0\nyes\n");
  message = DataErrorOf([&] { ReadVotTag(dir / "t.tag"); });
  EXPECT_TRUE(Contains(message, "t.tag:2: tag is not a number")) << message;
  WriteFile(dir / "t.tag", "");
  EXPECT_TRUE(ReadVotTag(dir / "t.tag").empty());
}

TEST(VotFormatTest, BadTagFileInASequenceNamesIt) {
  TempDir dir;
  WriteFrames(dir.path(), 1, 2);
  WriteFile(dir / "camera-motion.tag", "0\n0 1\n");
  const std::string message = DataErrorOf([&] { ReadVotSequence(dir.path()); });
  EXPECT_TRUE(Contains(message, "camera-motion.tag:2:")) << message;
}

}  // namespace
}  // namespace rgbd::tracking
