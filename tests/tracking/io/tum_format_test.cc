#include "tracking/io/tum_format.h"

#include <cstdio>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/test_support.h"
#include "tests/tracking/io/io_fixtures.h"
#include "tracking/core/logging.h"
#include "tracking/io/frame_loader.h"

namespace rgbd::tracking {
namespace {

using ::rgbd::test::TempDir;
using ::rgbd::test::WriteFile;
using testing::DataErrorOf;

constexpr int64_t kFirstUs = 1628069033660061;  // the sample's first frame

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A copy of the sample's lists and image folders (7 MB). Not links to the
// folders: a list may not lead outside its sequence folder, symlinks
// included.
void LinkSample(const std::filesystem::path& sample, const std::filesystem::path& dir) {
  std::filesystem::copy(sample / "rgb", dir / "rgb", std::filesystem::copy_options::recursive);
  std::filesystem::copy(
      sample / "depth", dir / "depth", std::filesystem::copy_options::recursive);
  std::filesystem::copy_file(sample / "rgb.txt", dir / "rgb.txt");
  std::filesystem::copy_file(sample / "depth.txt", dir / "depth.txt");
}

TEST(TumFormatTest, ReadsTheListsWithExactMicroseconds) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const auto rgb = ReadTumList(data / "tum-sample/rgb.txt");
  const auto depth = ReadTumList(data / "tum-sample/depth.txt");
  ASSERT_EQ(rgb.size(), 999u);
  ASSERT_EQ(depth.size(), 999u);
  EXPECT_EQ(rgb[0].timestamp_us, kFirstUs);
  EXPECT_EQ(rgb[0].file, "rgb/1628069033.660061.png");
  EXPECT_EQ(rgb[14].timestamp_us, 1628069034423709);
  EXPECT_EQ(depth[14].timestamp_us, 1628069034390328);
}

TEST(TumFormatTest, NearestPairingReproducesTheSamplesAssociations) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const auto pairs = AssociateTum(ReadTumList(data / "tum-sample/rgb.txt"),
                                  ReadTumList(data / "tum-sample/depth.txt"),
                                  0.02);
  const auto associations = ReadTumAssociations(data / "tum-sample/associations.txt");
  ASSERT_EQ(pairs.size(), 997u);  // two colour frames have no depth within 20 ms
  ASSERT_EQ(associations.size(), 997u);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    ASSERT_EQ(pairs[i].color.file, associations[i].color.file) << i;
    ASSERT_EQ(pairs[i].depth.file, associations[i].depth.file) << i;
    ASSERT_EQ(pairs[i].depth.timestamp_us, associations[i].depth.timestamp_us) << i;
  }
}

TEST(TumFormatTest, LargerMaximumDifferencePairsTheFramesWithoutADepthTwin) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const auto pairs = AssociateTum(ReadTumList(data / "tum-sample/rgb.txt"),
                                  ReadTumList(data / "tum-sample/depth.txt"),
                                  0.04);
  ASSERT_EQ(pairs.size(), 999u);
  // Colour 34.423709 lies between depth 34.390328 (33,381 us before) and
  // 34.457092 (33,383 us after, and taken by its exact colour twin).
  const auto& pair = pairs[14];
  EXPECT_EQ(pair.color.timestamp_us, 1628069034423709);
  EXPECT_EQ(pair.depth.timestamp_us, 1628069034390328);
  EXPECT_EQ(pair.depth.file, "depth/1628069034.390328.png");
  EXPECT_EQ(pairs[15].color.timestamp_us, pairs[15].depth.timestamp_us);
}

TEST(TumFormatTest, EachDepthFrameIsUsedOnceClosestFirst) {
  // Colour at 0 and 10 ms, depth at 6 ms: the 10 ms frame is closer and wins;
  // the other colour frame takes the 30 ms depth frame only if allowed.
  const std::vector<TumEntry> color = {{0, "c0"}, {10000, "c1"}};
  const std::vector<TumEntry> depth = {{6000, "d0"}, {30000, "d1"}};
  auto pairs = AssociateTum(color, depth, 0.02);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].color.file, "c1");
  EXPECT_EQ(pairs[0].depth.file, "d0");
  pairs = AssociateTum(color, depth, 0.031);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].color.file, "c0");
  EXPECT_EQ(pairs[0].depth.file, "d1");
  EXPECT_THROW(AssociateTum(color, depth, 0.0), std::invalid_argument);
}

TEST(TumFormatTest, AssociationsDepthFirstAreDetectedByContent) {
  RGBD_REQUIRE_SHARED_DATA(data);
  // The sample's associations.txt lists depth first.
  const auto pairs = ReadTumAssociations(data / "tum-sample/associations.txt");
  EXPECT_EQ(pairs[0].color.file, "rgb/1628069033.660061.png");
  EXPECT_EQ(pairs[0].depth.file, "depth/1628069033.660061.png");
  // The same with the columns swapped reads the same.
  TempDir dir;
  std::string swapped;
  const auto seconds = [](int64_t us) {
    char text[32];
    std::snprintf(text, sizeof(text), "%lld.%06lld", static_cast<long long>(us / 1000000),
                  static_cast<long long>(us % 1000000));
    return std::string(text);
  };
  for (const auto& pair : pairs) {
    swapped += seconds(pair.color.timestamp_us) + " " + pair.color.file + " " +
               seconds(pair.depth.timestamp_us) + " " + pair.depth.file + "\n";
  }
  WriteFile(dir / "associations.txt", swapped);
  const auto again = ReadTumAssociations(dir / "associations.txt");
  ASSERT_EQ(again.size(), pairs.size());
  EXPECT_EQ(again[5].color.file, pairs[5].color.file);
  EXPECT_EQ(again[5].depth.file, pairs[5].depth.file);
}

TEST(TumFormatTest, AssociationsWithUninformativeNamesAreToldByBitDepth) {
  TempDir dir;
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  ASSERT_TRUE(
      cv::imwrite((dir / "a/1.png").string(), cv::Mat(4, 4, CV_16UC1, cv::Scalar(5000))));
  ASSERT_TRUE(cv::imwrite((dir / "b/1.png").string(),
                          cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3))));
  WriteFile(dir / "associations.txt", "1.0 a/1.png 1.0 b/1.png\n");
  const auto pairs = ReadTumAssociations(dir / "associations.txt");
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].depth.file, "a/1.png");
  EXPECT_EQ(pairs[0].color.file, "b/1.png");
  // Two colour images: no way to tell.
  ASSERT_TRUE(
      cv::imwrite((dir / "a/1.png").string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(1))));
  const std::string message =
      DataErrorOf([&] { ReadTumAssociations(dir / "associations.txt"); });
  EXPECT_TRUE(Contains(message, "associations.txt:1: cannot tell the depth column"))
      << message;
}

TEST(TumFormatTest, ReadsTheSampleFramesThatAreOnDisk) {
  RGBD_REQUIRE_SHARED_DATA(data);
  std::vector<std::string> warnings;
  const int sink = AddLogSink([&](LogLevel level, const std::string& message) {
    if (level == LogLevel::kWarning) warnings.push_back(message);
  });
  const SequenceInfo info = ReadTumSequence(data / "tum-sample");
  RemoveLogSink(sink);
  // associations.txt pairs 997 frames; 17 of them have both images here.
  ASSERT_EQ(info.Length(), 17);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(Contains(warnings[0], "980 of 997")) << warnings[0];
  EXPECT_EQ(info.name, "tum-sample");
  EXPECT_EQ(info.format, SequenceFormat::kTum);
  EXPECT_EQ(info.depth_encoding, DepthEncoding::kTum);
  EXPECT_DOUBLE_EQ(info.camera.fx, 517.3);
  EXPECT_DOUBLE_EQ(info.camera.fy, 516.5);
  EXPECT_DOUBLE_EQ(info.camera.cx, 318.6);
  EXPECT_DOUBLE_EQ(info.camera.cy, 255.3);
  EXPECT_EQ(info.camera.width, 640);
  EXPECT_EQ(info.camera.height, 480);
  EXPECT_EQ(info.frames[0].color_timestamp_us, 0);
  // The recording's clock, for camera trajectories stamped on it.
  EXPECT_EQ(info.clock_origin_us, kFirstUs);
  // Frame 14 is 34.457092 s: 34.423709 has no depth twin in the lists.
  EXPECT_EQ(info.frames[14].color, data / "tum-sample/rgb/1628069034.457092.png");
  EXPECT_EQ(info.frames[14].color_timestamp_us, 1628069034457092 - kFirstUs);
  EXPECT_EQ(info.frames[14].depth_timestamp_us, 797031);
  EXPECT_TRUE(info.ground_truth.empty());
}

TEST(TumFormatTest, DepthIsInMillimetresRoundedFromFiveThousandUnitsPerMetre) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const SequenceInfo info = ReadTumSequence(data / "tum-sample");
  const RgbdFrame frame = LoadFrame(info, 0);
  const cv::Mat raw = cv::imread(
      (data / "tum-sample/depth/1628069033.660061.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(raw.type(), CV_16UC1);
  const uint16_t centre = raw.at<uint16_t>(240, 320);
  ASSERT_GT(centre, 0);
  EXPECT_EQ(frame.depth.at<uint16_t>(240, 320), std::lround(centre / 5.0));
  EXPECT_EQ(frame.depth.at<uint16_t>(240, 320), 2533);  // 12664 units
  int off = 0;
  for (int r = 0; r < raw.rows; ++r) {
    for (int c = 0; c < raw.cols; ++c) {
      const int expected = static_cast<int>(std::lround(raw.at<uint16_t>(r, c) / 5.0));
      off += frame.depth.at<uint16_t>(r, c) != expected ? 1 : 0;
    }
  }
  EXPECT_EQ(off, 0);
  const cv::Mat color =
      cv::imread((data / "tum-sample/rgb/1628069033.660061.png").string());
  EXPECT_EQ(cv::norm(frame.color, color, cv::NORM_INF), 0.0);
}

TEST(TumFormatTest, WithoutAssociationsFramesArePairedByTime) {
  RGBD_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  LinkSample(data / "tum-sample", dir.path());
  EXPECT_EQ(ReadTumSequence(dir.path()).Length(), 17);
  // At 40 ms the colour frame 34.423709 gets depth 34.390328: both on disk.
  const SequenceInfo info = ReadTumSequence(dir.path(), 0.04);
  ASSERT_EQ(info.Length(), 18);
  EXPECT_EQ(info.frames[14].color.filename(), "1628069034.423709.png");
  EXPECT_EQ(info.frames[14].depth.filename(), "1628069034.390328.png");
  EXPECT_EQ(info.frames[14].color_timestamp_us - info.frames[14].depth_timestamp_us,
            33381);
}

TEST(TumFormatTest, CameraFileOverridesFreiburg1) {
  RGBD_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  LinkSample(data / "tum-sample", dir.path());
  WriteFile(dir / "camera.txt", "# fx fy cx cy\n525.0 525.0 319.5 239.5\n");
  const Intrinsics camera = ReadTumSequence(dir.path()).camera;
  EXPECT_DOUBLE_EQ(camera.fx, 525.0);
  EXPECT_DOUBLE_EQ(camera.cy, 239.5);
  EXPECT_EQ(camera.width, 640);
  WriteFile(dir / "camera.txt", "525.0 525.0 319.5\n");
  const std::string message = DataErrorOf([&] { ReadTumSequence(dir.path()); });
  EXPECT_TRUE(Contains(message, "camera.txt:1: expected 4 to 6 fields, found 3"))
      << message;
}

TEST(TumFormatTest, BadListLinesNameFileAndLine) {
  TempDir dir;
  WriteFile(dir / "rgb.txt", "# timestamp filename\n1.0 rgb/1.png\n2.0\n");
  std::string message = DataErrorOf([&] { ReadTumList(dir / "rgb.txt"); });
  EXPECT_TRUE(Contains(message, "rgb.txt:3: expected \"timestamp filename\"")) << message;
  WriteFile(dir / "rgb.txt", "1.0 rgb/1.png\nabc rgb/2.png\n");
  message = DataErrorOf([&] { ReadTumList(dir / "rgb.txt"); });
  EXPECT_TRUE(Contains(message, "rgb.txt:2: timestamp is not a number")) << message;
  WriteFile(dir / "associations.txt", "1.0 depth/1.png 1.0\n");
  message = DataErrorOf([&] { ReadTumAssociations(dir / "associations.txt"); });
  EXPECT_TRUE(Contains(message, "associations.txt:1:")) << message;
  // Found by fuzzing: a timestamp without its dot (or 1e300) overflowed the
  // microseconds, undefined behaviour that paired frames at random.
  for (const char* stamp : {"1305031102175304", "1e300", "-1e12"}) {
    WriteFile(dir / "rgb.txt", "1.0 rgb/1.png\n" + std::string(stamp) + " rgb/2.png\n");
    message = DataErrorOf([&] { ReadTumList(dir / "rgb.txt"); });
    EXPECT_TRUE(Contains(message, "rgb.txt:2: timestamp \"" + std::string(stamp) +
                                      "\" is not a time in seconds"))
        << message;
  }
}

// Sequences come from the internet: /etc/passwd was opened from a list.
TEST(TumFormatTest, ListEntriesOutsideTheSequenceFolderAreRefused) {
  TempDir outside;
  const cv::Mat color = testing::TestColor(64, 48, 1);
  const cv::Mat depth = testing::TestDepth(64, 48, 1);
  ASSERT_TRUE(cv::imwrite((outside / "decoy.png").string(), color));
  ASSERT_TRUE(cv::imwrite((outside / "decoy_depth.png").string(), depth));
  TempDir dir;
  const std::filesystem::path seq = dir / "seq";
  std::filesystem::create_directories(seq / "rgb");
  ASSERT_TRUE(cv::imwrite((seq / "rgb" / "1.png").string(), color));
  ASSERT_TRUE(cv::imwrite((seq / "depth.png").string(), depth));
  const std::string decoy = (outside / "decoy.png").string();
  const std::string relative =
      "../../" + outside.path().filename().string() + "/decoy.png";
  for (const std::string& name : {decoy, relative, std::string("rgb/../../x.png")}) {
    WriteFile(seq / "rgb.txt", "# colour\n1.0 rgb/1.png\n2.0 " + name + "\n");
    WriteFile(seq / "depth.txt", "1.0 depth.png\n2.0 depth.png\n");
    const std::string message = DataErrorOf([&] { ReadTumSequence(seq); });
    EXPECT_TRUE(Contains(message, "rgb.txt:3: \"" + name + "\"")) << message;
  }
  // A symlink in the folder to a file outside it.
  std::filesystem::create_symlink(outside / "decoy.png", seq / "rgb" / "2.png");
  WriteFile(seq / "rgb.txt", "1.0 rgb/1.png\n2.0 rgb/2.png\n");
  std::string message = DataErrorOf([&] { ReadTumSequence(seq); });
  EXPECT_TRUE(Contains(message, "rgb.txt:2: \"rgb/2.png\" lands outside")) << message;

  std::filesystem::remove(seq / "rgb.txt");
  std::filesystem::remove(seq / "depth.txt");
  WriteFile(seq / "associations.txt",
            "1.0 rgb/1.png 1.0 depth.png\n2.0 rgb/1.png 2.0 " +
                (outside / "decoy_depth.png").string() + "\n");
  message = DataErrorOf([&] { ReadTumSequence(seq); });
  EXPECT_TRUE(Contains(message, "associations.txt:2:")) << message;
  EXPECT_TRUE(Contains(message, "is not a path inside the sequence folder")) << message;
}

// A list of more frames than a sequence may have is refused at the first
// line past the limit, before any image is looked for (a million lines took
// 1 GB and two minutes).
TEST(TumFormatTest, ListsOfMoreFramesThanTheLimitAreRefused) {
  TempDir dir;
  std::string list;
  for (int i = 0; i <= kMaxSequenceFrames; ++i) list += std::to_string(i) + ".0 rgb/1.png\n";
  WriteFile(dir / "rgb.txt", "# colour\n" + list);
  WriteFile(dir / "depth.txt", "1.0 depth/1.png\n");
  std::string message = DataErrorOf([&] { ReadTumSequence(dir.path()); });
  EXPECT_TRUE(Contains(message, "rgb.txt:" + std::to_string(kMaxSequenceFrames + 2) +
                                    ": more than 200000 frames")) << message;
  std::filesystem::remove(dir / "rgb.txt");
  std::filesystem::remove(dir / "depth.txt");
  std::string pairs;
  for (int i = 0; i <= kMaxSequenceFrames; ++i) {
    pairs += std::to_string(i) + ".0 rgb/1.png " + std::to_string(i) + ".0 depth/1.png\n";
  }
  WriteFile(dir / "associations.txt", pairs);
  message = DataErrorOf([&] { ReadTumSequence(dir.path()); });
  EXPECT_TRUE(Contains(message, "associations.txt:" + std::to_string(kMaxSequenceFrames + 1) +
                                    ": more than 200000 frames")) << message;
  // At the limit the list is read (and its frames looked for).
  pairs.erase(pairs.rfind('\n', pairs.size() - 2) + 1);
  WriteFile(dir / "associations.txt", pairs);
  message = DataErrorOf([&] { ReadTumSequence(dir.path()); });
  EXPECT_TRUE(Contains(message, "none of the 200000 listed frames")) << message;
}

TEST(TumFormatTest, ListsWithoutImagesAreAnError) {
  TempDir dir;
  WriteFile(dir / "rgb.txt", "1.0 rgb/1.png\n");
  WriteFile(dir / "depth.txt", "1.0 depth/1.png\n");
  const std::string message = DataErrorOf([&] { ReadTumSequence(dir.path()); });
  EXPECT_TRUE(Contains(message, "rgb.txt: none of the 1 listed frames")) << message;
}

TEST(TumFormatTest, TimestampsWithFewerOrMoreDigits) {
  TempDir dir;
  WriteFile(dir / "rgb.txt", "12.5 a\n12.0000015 b\n12 c\n1.2e1 d\n");
  const auto list = ReadTumList(dir / "rgb.txt");
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[0].timestamp_us, 12500000);
  EXPECT_EQ(list[1].timestamp_us, 12000002);  // rounded to the microsecond
  EXPECT_EQ(list[2].timestamp_us, 12000000);
  EXPECT_EQ(list[3].timestamp_us, 12000000);
}

}  // namespace
}  // namespace rgbd::tracking
