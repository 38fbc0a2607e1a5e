#include "tracking/io/sequence_info.h"

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/test_support.h"
#include "tests/tracking/io/io_fixtures.h"

namespace rgbd::tracking {
namespace {

using ::rgbd::test::TempDir;
using ::rgbd::test::WriteFile;
using testing::DataErrorOf;
using testing::WriteTestPtbSequence;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void WriteVotFrame(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "color");
  std::filesystem::create_directories(dir / "depth");
  ASSERT_TRUE(
      cv::imwrite((dir / "color/00000001.jpg").string(), testing::TestColor(32, 24, 1)));
  ASSERT_TRUE(
      cv::imwrite((dir / "depth/00000001.png").string(), testing::TestDepth(32, 24, 1)));
}

TEST(SequenceInfoTest, FormatNames) {
  EXPECT_STREQ(ToString(SequenceFormat::kPtb), "ptb");
  EXPECT_STREQ(ToString(SequenceFormat::kTum), "tum");
  EXPECT_STREQ(ToString(SequenceFormat::kVot), "vot");
}

TEST(SequenceInfoTest, NameIsTheFolderName) {
  TempDir dir;
  std::filesystem::create_directories(dir / "bear_front");
  EXPECT_EQ(SequenceNameOf(dir / "bear_front"), "bear_front");
  EXPECT_EQ(SequenceNameOf(dir.path() / "bear_front" / ""), "bear_front");
  EXPECT_EQ(SequenceNameOf(dir / "bear_front" / "."), "bear_front");
  EXPECT_EQ(SequenceNameOf(dir / "not_yet_there"), "not_yet_there");
  // A link keeps the name it was given.
  std::filesystem::create_directory_symlink(dir / "bear_front", dir / "bear");
  EXPECT_EQ(SequenceNameOf(dir / "bear"), "bear");
}

TEST(SequenceInfoTest, FramesJsonMeansPtb) {
  TempDir dir;
  WriteTestPtbSequence(dir / "toy", 2);
  const SequenceInfo info = ReadSequenceInfo(dir / "toy");
  EXPECT_EQ(info.format, SequenceFormat::kPtb);
  EXPECT_EQ(info.Length(), 2);
  EXPECT_EQ(info.name, "toy");
}

TEST(SequenceInfoTest, TumListsMeanTum) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const SequenceInfo info = ReadSequenceInfo(data / "tum-sample");
  EXPECT_EQ(info.format, SequenceFormat::kTum);
  EXPECT_EQ(info.Length(), 17);
}

TEST(SequenceInfoTest, SequenceFileOrVotFoldersMeanVot) {
  TempDir dir;
  WriteVotFrame(dir / "a");
  WriteFile(dir / "a" / "sequence", "channels.color=color/%08d.jpg\n");
  EXPECT_EQ(ReadSequenceInfo(dir / "a").format, SequenceFormat::kVot);
  WriteVotFrame(dir / "b");
  WriteFile(dir / "b" / "groundtruth.txt", "1,2,3,4\n");
  const SequenceInfo info = ReadSequenceInfo(dir / "b");
  EXPECT_EQ(info.format, SequenceFormat::kVot);
  EXPECT_EQ(info.ground_truth.size(), 1u);
}

// init.txt gives the init box in every format: a TUM recording has no
// ground truth, and in a VOT folder it wins over the first ground-truth box.
TEST(SequenceInfoTest, InitTxtGivesTheInitBoxInEveryFormat) {
  RGBD_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::filesystem::path tum = dir / "tum";
  std::filesystem::copy(data / "tum-sample", tum, std::filesystem::copy_options::recursive);
  EXPECT_FALSE(ReadSequenceInfo(tum).init_box);
  WriteFile(tum / "init.txt", "250,150,120,140\n");
  const SequenceInfo info = ReadSequenceInfo(tum);
  ASSERT_TRUE(info.init_box);
  EXPECT_EQ(*info.init_box, (Box{250, 150, 120, 140}));
  WriteFile(tum / "init.txt", "250,150,0,140\n");
  EXPECT_TRUE(Contains(DataErrorOf([&] { ReadSequenceInfo(tum); }),
                       "init.txt:1: a box needs a positive width and height, not 0 x 140"));

  WriteVotFrame(dir / "vot");
  WriteFile(dir / "vot" / "groundtruth.txt", "1,2,3,4\n");
  EXPECT_EQ(*ReadSequenceInfo(dir / "vot").init_box, (Box{1, 2, 3, 4}));
  WriteFile(dir / "vot" / "init.txt", "5,6,7,8");
  EXPECT_EQ(*ReadSequenceInfo(dir / "vot").init_box, (Box{5, 6, 7, 8}));
}

// The hostile input audit: init.txt, the ground truth or frames.json as a
// symlink out of the folder was read, and its first line (root:x:0:0:...)
// quoted in the error. Such a link is refused before anything is read.
TEST(SequenceInfoTest, MetadataLinkedFromOutsideIsRefusedUnread) {
  TempDir dir;
  WriteFile(dir / "secret.txt", "root:x:0:0:root:/root:/bin/bash\n");
  for (const std::string name : {"init.txt", "toy.txt", "frames.json", "attributes.json"}) {
    const std::filesystem::path seq = dir / ("toy_" + std::to_string(name.size()));
    WriteTestPtbSequence(seq / "toy", 2);
    std::filesystem::remove(seq / "toy" / name);
    std::filesystem::create_symlink(dir / "secret.txt", seq / "toy" / name);
    const std::string message = DataErrorOf([&] { ReadSequenceInfo(seq / "toy"); });
    EXPECT_TRUE(Contains(message, name + ": lies outside the sequence folder")) << message;
    EXPECT_FALSE(Contains(message, "root:x")) << message;
  }
  // A link inside the folder is fine.
  WriteTestPtbSequence(dir / "inside", 2);
  std::filesystem::remove(dir / "inside" / "init.txt");
  WriteFile(dir / "inside" / "init_real.txt", "1,2,3,4\n");
  std::filesystem::create_symlink("init_real.txt", dir / "inside" / "init.txt");
  EXPECT_EQ(*ReadSequenceInfo(dir / "inside").init_box, (Box{1, 2, 3, 4}));
}

// A FIFO or a folder where a format's file belongs is refused by name (a
// FIFO frames.json was "file not found"; a FIFO associations.txt was passed
// over for rgb.txt and depth.txt).
TEST(SequenceInfoTest, AFormatsFileThatIsNotAFileIsRefusedByName) {
  TempDir dir;
  WriteTestPtbSequence(dir / "ptb", 2);
  std::filesystem::remove(dir / "ptb" / "frames.json");
  ASSERT_EQ(::mkfifo((dir / "ptb" / "frames.json").c_str(), 0600), 0);
  std::string message = DataErrorOf([&] { ReadSequenceInfo(dir / "ptb"); });
  EXPECT_TRUE(Contains(message, "ptb/frames.json: is a FIFO (named pipe), not a regular file; "
                                "refused")) << message;
  std::filesystem::create_directories(dir / "tum" / "associations.txt");
  WriteFile(dir / "tum" / "rgb.txt", "1.0 rgb/1.png\n");
  WriteFile(dir / "tum" / "depth.txt", "1.0 depth/1.png\n");
  message = DataErrorOf([&] { ReadSequenceInfo(dir / "tum"); });
  EXPECT_TRUE(Contains(message, "tum/associations.txt: is a folder, not a file; refused"))
      << message;
}

TEST(SequenceInfoTest, PtbGroundTruthWithoutFramesJsonNamesTheMissingFile) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const std::string message =
      DataErrorOf([&] { ReadSequenceInfo(data / "ptb/bear_front"); });
  EXPECT_TRUE(Contains(message, "bear_front/frames.json: file not found")) << message;
}

TEST(SequenceInfoTest, OtherFoldersAreRefusedByName) {
  TempDir dir;
  std::filesystem::create_directories(dir / "empty");
  std::string message = DataErrorOf([&] { ReadSequenceInfo(dir / "empty"); });
  EXPECT_TRUE(Contains(message, "empty: not an RGBD sequence")) << message;
  message = DataErrorOf([&] { ReadSequenceInfo(dir / "absent"); });
  EXPECT_TRUE(Contains(message, "absent: no such folder")) << message;
  // rgb.txt alone is not TUM.
  std::filesystem::create_directories(dir / "half");
  WriteFile(dir / "half" / "rgb.txt", "1.0 rgb/1.png\n");
  message = DataErrorOf([&] { ReadSequenceInfo(dir / "half"); });
  EXPECT_TRUE(Contains(message, "half: not an RGBD sequence")) << message;
}

TEST(SequenceInfoTest, MalformedFilesPropagateTheirMessage) {
  TempDir dir;
  WriteTestPtbSequence(dir / "toy", 2);
  WriteFile(dir / "toy" / "frames.json", "{");
  const std::string message = DataErrorOf([&] { ReadSequenceInfo(dir / "toy"); });
  EXPECT_TRUE(Contains(message, "toy/frames.json:")) << message;
}

}  // namespace
}  // namespace rgbd::tracking
