#include "tracking/io/sequence.h"

#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_support.h"
#include "tests/tracking/io/io_fixtures.h"
#include "tracking/core/text_io.h"

namespace rgbd::tracking {
namespace {

using ::rgbd::test::TempDir;
using ::rgbd::test::WriteFile;
using testing::DataErrorOf;
using testing::WriteTestPtbSequence;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SequenceTest, OpensAPtbSequenceAndReadsItsFrames) {
  TempDir dir;
  const auto written = WriteTestPtbSequence(dir / "toy", 5);
  const std::unique_ptr<Sequence> seq = Sequence::Open(dir / "toy");
  EXPECT_EQ(seq->Length(), 5);
  EXPECT_EQ(seq->Name(), "toy");
  EXPECT_EQ(seq->Camera(), testing::SmallPtbCamera());
  EXPECT_EQ(seq->Info().format, SequenceFormat::kPtb);
  for (int i : {0, 4, 2, 3}) {
    const auto frame = seq->Frame(i);
    EXPECT_EQ(frame->index, i);
    EXPECT_EQ(cv::norm(frame->color, written[i].color, cv::NORM_INF), 0.0) << i;
    EXPECT_EQ(cv::norm(frame->depth, written[i].depth, cv::NORM_INF), 0.0) << i;
  }
  EXPECT_THROW(seq->Frame(5), std::out_of_range);
  EXPECT_THROW(seq->Frame(-1), std::out_of_range);
}

TEST(SequenceTest, UsesTheCacheOptions) {
  TempDir dir;
  WriteTestPtbSequence(dir / "toy", 3);
  FrameCacheOptions options;
  options.prefetch = false;
  const auto seq = Sequence::Open(dir / "toy", options);
  seq->Frame(1);
  seq->Frame(1);
  EXPECT_EQ(seq->Cache().stats().misses, 1);
  EXPECT_EQ(seq->Cache().stats().hits, 1);
  EXPECT_EQ(seq->Cache().FramesCached(), 1);
}

TEST(SequenceTest, TenThousandFramesOpenWithoutReadingAnImage) {
  // frames.json only: opening reads metadata, the first frame fails only
  // when asked for, naming its file.
  TempDir dir;
  const std::filesystem::path seq_dir = dir / "long";
  std::filesystem::create_directories(seq_dir);
  nlohmann::json doc;
  doc["K"] = {{575.8157496, 0, 320}, {0, 575.8157496, 240}, {0, 0, 1}};
  doc["length"] = 10000;
  std::vector<int64_t> times, ids;
  for (int i = 0; i < 10000; ++i) {
    times.push_back(int64_t{33367} * i);
    ids.push_back(i + 1);
  }
  doc["imageTimestamp"] = doc["depthTimestamp"] = times;
  doc["imageFrameID"] = doc["depthFrameID"] = ids;
  WriteFile(seq_dir / "frames.json", doc.dump());
  const auto seq = Sequence::Open(seq_dir);
  EXPECT_EQ(seq->Length(), 10000);
  EXPECT_EQ(seq->Cache().FramesCached(), 0);
  const std::string message = DataErrorOf([&] { seq->Frame(9999); });
  EXPECT_TRUE(Contains(message, "r-333636633-10000.png: image file not found"))
      << message;
}

TEST(SequenceTest, BadFramesAreDataErrorsFromFrame) {
  TempDir dir;
  WriteTestPtbSequence(dir / "toy", 3);
  const auto seq = Sequence::Open(dir / "toy");
  std::filesystem::remove(seq->Info().frames[1].color);
  const std::string message = DataErrorOf([&] { seq->Frame(1); });
  EXPECT_TRUE(Contains(message, seq->Info().frames[1].color.filename().string()))
      << message;
  EXPECT_EQ(seq->Frame(2)->index, 2) << "other frames still load";
}

TEST(SequenceTest, OpenOfAFolderThatIsNoSequenceThrows) {
  TempDir dir;
  const std::string message = DataErrorOf([&] { Sequence::Open(dir.path()); });
  EXPECT_TRUE(Contains(message, "not an RGBD sequence")) << message;
}

TEST(SequenceTest, OpensTheTumSample) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const auto seq = Sequence::Open(data / "tum-sample");
  EXPECT_EQ(seq->Name(), "tum-sample");
  ASSERT_EQ(seq->Length(), 17);
  const auto frame = seq->Frame(16);
  EXPECT_EQ(frame->color.size(), cv::Size(640, 480));
  EXPECT_EQ(frame->depth.type(), CV_16UC1);
}

TEST(SequenceTest, ConstructedFromInfo) {
  TempDir dir;
  WriteTestPtbSequence(dir / "toy", 2);
  SequenceInfo info = ReadSequenceInfo(dir / "toy");
  info.name = "renamed";
  Sequence seq(std::move(info));
  EXPECT_EQ(seq.Name(), "renamed");
  EXPECT_EQ(seq.Frame(1)->index, 1);
}

}  // namespace
}  // namespace rgbd::tracking
