#include "tracking/io/ptb_format.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/test_support.h"
#include "tests/tracking/io/io_fixtures.h"
#include "tracking/core/logging.h"
#include "tracking/io/depth_codec.h"
#include "tracking/io/frame_loader.h"

namespace rgbd::tracking {
namespace {

using nlohmann::json;
using ::rgbd::test::ReadFile;
using ::rgbd::test::TempDir;
using ::rgbd::test::WriteFile;
using testing::DataErrorOf;
using testing::SmallPtbCamera;
using testing::TestColor;
using testing::TestDepth;
using testing::WriteTestPtbSequence;

int CountNone(const std::vector<MaybeBox>& boxes) {
  int none = 0;
  for (const MaybeBox& box : boxes) none += box ? 0 : 1;
  return none;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---- the real PTB files ------------------------------------------------------

TEST(PtbFormatTest, RealBearFrontGroundTruth) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const auto gt = ReadPtbGroundTruth(data / "ptb/bear_front/bear_front.txt");
  ASSERT_EQ(gt.size(), 281u);  // of the sequence's 295 frames
  ASSERT_TRUE(gt[0].has_value());
  EXPECT_EQ(*gt[0], (Box{178, 162, 121, 156}));
  ASSERT_TRUE(gt[280].has_value());
  EXPECT_EQ(*gt[280], (Box{134, 221, 107, 145}));
  EXPECT_EQ(CountNone(gt), 46);
}

TEST(PtbFormatTest, RealNewExOcc4GroundTruthHasThreeOccludedFrames) {
  RGBD_REQUIRE_SHARED_DATA(data);
  const auto gt = ReadPtbGroundTruth(data / "ptb/new_ex_occ4/new_ex_occ4.txt");
  ASSERT_EQ(gt.size(), 51u);
  EXPECT_EQ(CountNone(gt), 3);
  // Lines 29-31 are "NaN,NaN,NaN,NaN,28".
  EXPECT_TRUE(gt[27].has_value());
  EXPECT_FALSE(gt[28].has_value());
  EXPECT_FALSE(gt[29].has_value());
  EXPECT_FALSE(gt[30].has_value());
  EXPECT_TRUE(gt[31].has_value());
  EXPECT_EQ(*gt[50], (Box{574, 257, 55, 219}));
}

TEST(PtbFormatTest, WritingRealGroundTruthBackGivesTheSameBytes) {
  // Checks the k column rule against PTB's own files: k is the frame on
  // visible rows and the last visible frame on NaN rows.
  RGBD_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  for (const char* name : {"bear_front/bear_front.txt", "new_ex_occ4/new_ex_occ4.txt"}) {
    const std::filesystem::path original = data / "ptb" / name;
    WritePtbGroundTruth(dir / "gt.txt", ReadPtbGroundTruth(original));
    EXPECT_EQ(ReadFile(dir / "gt.txt"), ReadFile(original)) << name;
  }
}

TEST(PtbFormatTest, RealInitMayDifferFromTheFirstGroundTruthBox) {
  RGBD_REQUIRE_SHARED_DATA(data);
  EXPECT_EQ(ReadPtbInit(data / "ptb/bear_front/init.txt"), (Box{186, 176, 104, 144}));
  EXPECT_EQ(ReadPtbInit(data / "ptb/new_ex_occ4/init.txt"), (Box{116, 215, 78, 250}));
}

// A copy of the real new_ex_occ4 folder with generated 640x480 images named
// from its frames.json.
class RealFramesJsonTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto data = ::rgbd::test::SharedDataDir();
    if (!data) GTEST_SKIP() << "../shared/data is not present";
    source_ = *data / "ptb/new_ex_occ4";
    seq_ = dir_ / "new_ex_occ4";
    std::filesystem::create_directories(seq_ / "rgb");
    std::filesystem::create_directories(seq_ / "depth");
    for (const char* name : {"frames.json", "init.txt", "new_ex_occ4.txt"}) {
      std::filesystem::copy_file(source_ / name, seq_ / name);
    }
    doc_ = json::parse(ReadFile(seq_ / "frames.json"));
  }

  // Writes the images of frame i under the names its arrays give.
  void WriteImages(const json& doc, int i) {
    const std::string color =
        "r-" + std::to_string(doc["imageTimestamp"][i].get<int64_t>()) + "-" +
        std::to_string(doc["imageFrameID"][i].get<int>()) + ".png";
    const std::string depth =
        "d-" + std::to_string(doc["depthTimestamp"][i].get<int64_t>()) + "-" +
        std::to_string(doc["depthFrameID"][i].get<int>()) + ".png";
    const std::vector<int> fast = {cv::IMWRITE_PNG_COMPRESSION, 1};
    ASSERT_TRUE(
        cv::imwrite((seq_ / "rgb" / color).string(), TestColor(640, 480, i), fast));
    ASSERT_TRUE(
        cv::imwrite((seq_ / "depth" / depth).string(),
                    EncodeDepth(TestDepth(640, 480, i), DepthEncoding::kPtbRotated),
                    fast));
  }

  TempDir dir_;
  std::filesystem::path source_;
  std::filesystem::path seq_;
  json doc_;
};

TEST_F(RealFramesJsonTest, FramesAreNamedFromTheArrays) {
  for (int i : {0, 23, 50}) WriteImages(doc_, i);
  // A stray extra frame, as PTB folders have: it is not frame 51.
  WriteFile(seq_ / "rgb" / "r-2567036-52.png", "stray");

  const SequenceInfo info = ReadPtbSequence(seq_);
  EXPECT_EQ(info.name, "new_ex_occ4");
  EXPECT_EQ(info.format, SequenceFormat::kPtb);
  EXPECT_EQ(info.depth_encoding, DepthEncoding::kPtbRotated);
  ASSERT_EQ(info.Length(), 51);
  EXPECT_EQ(info.frames[23].color, seq_ / "rgb" / "r-1166835-24.png");
  EXPECT_EQ(info.frames[23].depth, seq_ / "depth" / "d-1134555-24.png");
  EXPECT_EQ(info.frames[23].color_timestamp_us, 1166835);
  EXPECT_EQ(info.frames[23].depth_timestamp_us, 1134555);
  EXPECT_EQ(info.frames[50].color, seq_ / "rgb" / "r-2533698-51.png");
  EXPECT_DOUBLE_EQ(info.camera.fx, 575.8157496);
  EXPECT_DOUBLE_EQ(info.camera.fy, 575.8157496);
  EXPECT_DOUBLE_EQ(info.camera.cx, 320.0);
  EXPECT_DOUBLE_EQ(info.camera.cy, 240.0);
  EXPECT_EQ(info.camera.width, 640);
  EXPECT_EQ(info.camera.height, 480);
  ASSERT_TRUE(info.init_box.has_value());
  EXPECT_EQ(*info.init_box, (Box{116, 215, 78, 250}));
  EXPECT_EQ(info.ground_truth.size(), 51u);

  for (int i : {0, 23, 50}) {
    const RgbdFrame frame = LoadFrame(info, i);
    EXPECT_EQ(cv::norm(frame.color, TestColor(640, 480, i), cv::NORM_INF), 0.0) << i;
    EXPECT_EQ(cv::norm(frame.depth, TestDepth(640, 480, i), cv::NORM_INF), 0.0) << i;
  }
  // Frame 1's images were not generated: an error naming the file.
  const std::string message = DataErrorOf([&] { LoadFrame(info, 1); });
  EXPECT_TRUE(Contains(message, "r-33338-2.png")) << message;
}

TEST_F(RealFramesJsonTest, RepeatedDepthIdsShareOneDepthImage) {
  // new_ex_occ4's own depth IDs happen to be 1..51; PTB sequences that drop
  // depth frames pair one depth image with two colour frames. Frame 5 here
  // reuses the depth image of frame 4.
  json doc = doc_;
  doc["depthFrameID"][5] = doc["depthFrameID"][4];
  doc["depthTimestamp"][5] = doc["depthTimestamp"][4];
  WriteFile(seq_ / "frames.json", doc.dump());
  // Both frames name one depth file; frame 5's write is what both read.
  for (int i : {4, 5}) WriteImages(doc, i);
  const SequenceInfo info = ReadPtbSequence(seq_);
  EXPECT_EQ(info.frames[5].depth, info.frames[4].depth);
  EXPECT_EQ(info.frames[5].depth, seq_ / "depth" / "d-200216-5.png");
  EXPECT_EQ(info.frames[5].color, seq_ / "rgb" / "r-233367-6.png");
  EXPECT_EQ(info.frames[5].depth_timestamp_us, 200216);
  const RgbdFrame f4 = LoadFrame(info, 4);
  const RgbdFrame f5 = LoadFrame(info, 5);
  EXPECT_EQ(cv::norm(f4.depth, f5.depth, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(f4.color, f5.color, cv::NORM_INF), 0.0);
}

// ---- the writer --------------------------------------------------------------

TEST(PtbSequenceWriterTest, ReReadingGivesIdenticalColourAndDepth) {
  TempDir dir;
  const std::filesystem::path seq = dir / "toy";
  const auto frames = WriteTestPtbSequence(seq, 6);
  const SequenceInfo info = ReadPtbSequence(seq);
  ASSERT_EQ(info.Length(), 6);
  EXPECT_EQ(info.name, "toy");
  EXPECT_EQ(info.camera, SmallPtbCamera());
  for (int i = 0; i < 6; ++i) {
    const RgbdFrame frame = LoadFrame(info, i);
    EXPECT_EQ(cv::norm(frame.color, frames[i].color, cv::NORM_INF), 0.0) << i;
    EXPECT_EQ(cv::norm(frame.depth, frames[i].depth, cv::NORM_INF), 0.0) << i;
    EXPECT_EQ(frame.color_timestamp_us, frames[i].color_timestamp_us);
    EXPECT_EQ(frame.depth_timestamp_us, frames[i].depth_timestamp_us);
  }
}

TEST(PtbSequenceWriterTest, DepthIsStoredRotatedLeftByThreeBits) {
  TempDir dir;
  const auto frames = WriteTestPtbSequence(dir / "toy", 1);
  const SequenceInfo info = ReadPtbSequence(dir / "toy");
  const cv::Mat raw = cv::imread(info.frames[0].depth.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(raw.type(), CV_16UC1);
  for (const auto& [r, c] : {std::pair{0, 1}, std::pair{10, 20}, std::pair{47, 63}}) {
    const uint16_t mm = frames[0].depth.at<uint16_t>(r, c);
    EXPECT_EQ(raw.at<uint16_t>(r, c), static_cast<uint16_t>((mm << 3) | (mm >> 13)));
  }
}

TEST(PtbSequenceWriterTest, FramesJsonHasPtbsKeysAndFieldOfView) {
  TempDir dir;
  WriteTestPtbSequence(dir / "toy", 4);
  const json doc = json::parse(ReadFile(dir / "toy" / "frames.json"));
  EXPECT_EQ(doc["length"], 4);
  EXPECT_EQ(doc["format"], "OpenNI");
  EXPECT_EQ(doc["path"], std::filesystem::absolute(dir / "toy").string());
  EXPECT_DOUBLE_EQ(doc["K"][0][0].get<double>(), 57.58157496);
  EXPECT_DOUBLE_EQ(doc["K"][0][2].get<double>(), 32.0);
  EXPECT_DOUBLE_EQ(doc["K"][1][2].get<double>(), 24.0);
  EXPECT_DOUBLE_EQ(doc["K"][2][2].get<double>(), 1.0);
  // PTB's camera geometry at a tenth of the size: PTB's own fov values.
  EXPECT_NEAR(doc["fov"][0].get<double>(), 1.014468671, 1e-9);
  EXPECT_NEAR(doc["fov"][1].get<double>(), 0.7898094345, 1e-9);
  EXPECT_EQ(doc["imageFrameID"], json({1, 2, 3, 4}));
  EXPECT_EQ(doc["depthFrameID"], json({1, 2, 2, 3}));  // frame 2 reuses depth 2
  EXPECT_EQ(doc["imageTimestamp"], json({0, 33367, 66734, 100101}));
  EXPECT_EQ(doc["depthTimestamp"], json({32, 33399, 33399, 100133}));
  EXPECT_EQ(doc["width"], 64);
  EXPECT_EQ(doc["height"], 48);
  // The reused depth image is written once.
  int depth_files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "toy" / "depth")) {
    (void)entry;
    ++depth_files;
  }
  EXPECT_EQ(depth_files, 3);
}

TEST(PtbSequenceWriterTest, WritesGroundTruthInitAndCategories) {
  TempDir dir;
  const Intrinsics camera = SmallPtbCamera();
  PtbSequenceWriter writer(dir / "cube", camera);
  for (int i = 0; i < 3; ++i)
    writer.Append(testing::TestFrame(camera, i, int64_t{1000} * i));
  writer.SetGroundTruth({Box{1, 2, 10, 12}, std::nullopt, Box{3, 4, 10, 12}});
  writer.SetCategories({"rigid", "small", "occlusion"});
  writer.Finish();
  EXPECT_EQ(ReadFile(dir / "cube" / "cube.txt"),
            "1,2,10,12,1\nNaN,NaN,NaN,NaN,1\n3,4,10,12,3\n");
  EXPECT_EQ(ReadFile(dir / "cube" / "init.txt"), "1,2,10,12\n");
  const SequenceInfo info = ReadPtbSequence(dir / "cube");
  EXPECT_EQ(info.categories, (std::vector<std::string>{"rigid", "small", "occlusion"}));
  ASSERT_EQ(info.ground_truth.size(), 3u);
  EXPECT_FALSE(info.ground_truth[1].has_value());
  EXPECT_EQ(info.init_box, MaybeBox(Box{1, 2, 10, 12}));
}

TEST(PtbSequenceWriterTest, ExplicitInitBoxWins) {
  TempDir dir;
  const Intrinsics camera = SmallPtbCamera();
  PtbSequenceWriter writer(dir / "s", camera);
  writer.Append(testing::TestFrame(camera, 0, 0));
  writer.SetGroundTruth({Box{1, 2, 10, 12}});
  writer.SetInitBox(Box{2, 3, 9, 11});
  writer.Finish();
  EXPECT_EQ(ReadPtbInit(dir / "s" / "init.txt"), (Box{2, 3, 9, 11}));
}

TEST(PtbSequenceWriterTest, MisuseIsRefused) {
  TempDir dir;
  const Intrinsics camera = SmallPtbCamera();
  PtbSequenceWriter writer(dir / "s", camera);
  EXPECT_THROW(writer.AppendReusingDepth(TestColor(64, 48, 0), 0), std::logic_error);
  RgbdFrame wrong = testing::TestFrame(camera, 0, 0);
  wrong.depth = cv::Mat(48, 64, CV_8UC1, cv::Scalar(1));
  EXPECT_THROW(writer.Append(wrong), std::invalid_argument);
  wrong = testing::TestFrame(camera, 0, 0);
  wrong.color = TestColor(32, 24, 0);
  EXPECT_THROW(writer.Append(wrong), std::invalid_argument);
  writer.Append(testing::TestFrame(camera, 0, 0));
  writer.SetGroundTruth({Box{1, 1, 1, 1}, Box{1, 1, 1, 1}});
  EXPECT_THROW(writer.Finish(), std::logic_error) << "more boxes than frames";
}

TEST(PtbSequenceWriterTest, UnwritableFolderIsADataError) {
  TempDir dir;
  WriteFile(dir / "file", "x");
  const std::string message =
      DataErrorOf([&] { PtbSequenceWriter(dir / "file" / "seq", SmallPtbCamera()); });
  EXPECT_TRUE(Contains(message, "seq")) << message;
}

// ---- reading a sequence ------------------------------------------------------

TEST(PtbFormatTest, InitFallsBackToTheFirstGroundTruthBox) {
  TempDir dir;
  WriteTestPtbSequence(dir / "s", 2);
  WritePtbGroundTruth(dir / "s" / "s.txt", {Box{5, 6, 7, 8}, std::nullopt});
  EXPECT_EQ(ReadPtbSequence(dir / "s").init_box, MaybeBox(Box{5, 6, 7, 8}));
}

TEST(PtbFormatTest, GroundTruthShorterThanTheSequenceIsKept) {
  TempDir dir;
  WriteTestPtbSequence(dir / "s", 4);
  WriteFile(dir / "s" / "s.txt", "1,2,3,4,1\n");
  const SequenceInfo info = ReadPtbSequence(dir / "s");
  EXPECT_EQ(info.Length(), 4);
  EXPECT_EQ(info.ground_truth.size(), 1u);
}

TEST(PtbFormatTest, GroundTruthLongerThanTheSequenceIsCutWithAWarning) {
  TempDir dir;
  WriteTestPtbSequence(dir / "s", 2);
  WriteFile(dir / "s" / "s.txt", "1,2,3,4,1\n1,2,3,4,2\n1,2,3,4,3\n");
  std::vector<std::string> warnings;
  const int sink = AddLogSink([&](LogLevel level, const std::string& message) {
    if (level == LogLevel::kWarning) warnings.push_back(message);
  });
  const SequenceInfo info = ReadPtbSequence(dir / "s");
  RemoveLogSink(sink);
  EXPECT_EQ(info.ground_truth.size(), 2u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(Contains(warnings[0], "s.txt")) << warnings[0];
}

TEST(PtbFormatTest, InitWithoutNewlineAndWithSpaces) {
  TempDir dir;
  WriteFile(dir / "init.txt", "186, 176 ,104,144");
  EXPECT_EQ(ReadPtbInit(dir / "init.txt"), (Box{186, 176, 104, 144}));
  WritePtbInit(dir / "out.txt", Box{1.5, 2, 3, 4});
  EXPECT_EQ(ReadFile(dir / "out.txt"), "1.5,2,3,4\n");
}

TEST(PtbFormatTest, GroundTruthAcceptsCrlfAndFourColumns) {
  TempDir dir;
  WriteFile(dir / "g.txt", "1,2,3,4\r\nNaN,NaN,NaN,NaN\r\n");
  const auto gt = ReadPtbGroundTruth(dir / "g.txt");
  ASSERT_EQ(gt.size(), 2u);
  EXPECT_EQ(gt[0], MaybeBox(Box{1, 2, 3, 4}));
  EXPECT_FALSE(gt[1].has_value());
}

TEST(PtbFormatTest, WriteGroundTruthKColumnBeforeAnyVisibleFrameIsZero) {
  TempDir dir;
  WritePtbGroundTruth(dir / "g.txt",
                      {std::nullopt, Box{1, 2, 3, 4}, std::nullopt, std::nullopt});
  EXPECT_EQ(ReadFile(dir / "g.txt"),
            "NaN,NaN,NaN,NaN,0\n1,2,3,4,2\nNaN,NaN,NaN,NaN,2\nNaN,NaN,NaN,NaN,2\n");
  EXPECT_THROW(WritePtbGroundTruth(dir / "g.txt", {Box{std::nan(""), 0, 1, 1}}),
               std::invalid_argument);
}

// ---- results -----------------------------------------------------------------

TEST(PtbResultsTest, RoundTripWithConfidence) {
  TempDir dir;
  const std::vector<TrackResult> results = {
      {Box{10, 20, 30, 40}, 0.75}, {std::nullopt, 0.125}, {Box{0.5, 1, 2, 3}, 1.0}};
  WritePtbResults(dir / "r.txt", results);
  EXPECT_EQ(ReadFile(dir / "r.txt"),
            "10,20,40,60,0,0.75\nNaN,NaN,NaN,NaN,1,0.125\n0.5,1,2.5,4,0,1\n");
  const auto read = ReadPtbResults(dir / "r.txt");
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(read[0].box, results[0].box);
  EXPECT_DOUBLE_EQ(read[0].confidence, 0.75);
  EXPECT_FALSE(read[1].box.has_value());
  EXPECT_DOUBLE_EQ(read[1].confidence, 0.125);
  EXPECT_EQ(read[2].box, results[2].box);
}

TEST(PtbResultsTest, WithoutConfidenceFiveColumns) {
  TempDir dir;
  WritePtbResults(dir / "r.txt", {{Box{1, 2, 3, 4}, 0.5}, {std::nullopt, 0.5}}, false);
  EXPECT_EQ(ReadFile(dir / "r.txt"), "1,2,4,6,0\nNaN,NaN,NaN,NaN,1\n");
  const auto read = ReadPtbResults(dir / "r.txt");
  EXPECT_DOUBLE_EQ(read[0].confidence, 1.0) << "the default when none is given";
}

TEST(PtbResultsTest, FlagOneMeansNoTargetAndFourColumnsAreAccepted) {
  TempDir dir;
  WriteFile(dir / "r.txt", "1,2,11,22\n1,2,11,22,1\nNaN,NaN,NaN,NaN\n");
  const auto read = ReadPtbResults(dir / "r.txt");
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(read[0].box, MaybeBox(Box{1, 2, 10, 20}));
  EXPECT_FALSE(read[1].box.has_value());
  EXPECT_FALSE(read[2].box.has_value());
}

// ---- bad input: every message names the file (and line) ----------------------

class PtbBadInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    seq_ = dir_ / "s";
    WriteTestPtbSequence(seq_, 3);
    doc_ = json::parse(ReadFile(seq_ / "frames.json"));
  }
  std::string ErrorWithFramesText(const std::string& text) {
    WriteFile(seq_ / "frames.json", text);
    return DataErrorOf([&] { ReadPtbSequence(seq_); });
  }
  std::string ErrorWithFramesJson(const json& doc) {
    return ErrorWithFramesText(doc.dump(1));
  }

  TempDir dir_;
  std::filesystem::path seq_;
  json doc_;
};

TEST_F(PtbBadInputTest, InvalidJsonNamesTheFileAndLine) {
  const std::string message =
      ErrorWithFramesText("{\n  \"length\": 3,\n  \"K\": [1, 2,\n");
  EXPECT_TRUE(Contains(message, "frames.json:4:")) << message;
  EXPECT_TRUE(Contains(message, "invalid JSON")) << message;
  const std::string broken = ErrorWithFramesText("{\n \"length\": 3 \"K\": 1}\n");
  EXPECT_TRUE(Contains(broken, "frames.json:2:")) << broken;
}

TEST_F(PtbBadInputTest, MissingKeys) {
  for (const char* key : {"length",
                          "K",
                          "imageTimestamp",
                          "imageFrameID",
                          "depthTimestamp",
                          "depthFrameID"}) {
    json doc = doc_;
    doc.erase(key);
    const std::string message = ErrorWithFramesJson(doc);
    EXPECT_TRUE(
        Contains(message, "frames.json: missing key \"" + std::string(key) + "\""))
        << message;
  }
}

TEST_F(PtbBadInputTest, ArraysThatDisagreeWithLength) {
  json doc = doc_;
  doc["depthFrameID"].push_back(4);
  std::string message = ErrorWithFramesJson(doc);
  EXPECT_TRUE(
      Contains(message, "frames.json: depthFrameID has 4 entries but length is 3"))
      << message;
  doc = doc_;
  doc["length"] = 2;
  message = ErrorWithFramesJson(doc);
  EXPECT_TRUE(Contains(message, "frames.json:")) << message;
  EXPECT_TRUE(Contains(message, "but length is 2")) << message;
  // A length past the frame limit is refused before the arrays are read.
  doc = doc_;
  doc["length"] = kMaxSequenceFrames + 1;
  message = ErrorWithFramesJson(doc);
  EXPECT_TRUE(Contains(message, "frames.json: length 200001 is more than the 200000 frames"))
      << message;
}

TEST_F(PtbBadInputTest, WrongTypes) {
  json doc = doc_;
  doc["imageTimestamp"][1] = "33338";
  EXPECT_TRUE(Contains(ErrorWithFramesJson(doc),
                       "frames.json: imageTimestamp[1] must be an integer"));
  doc = doc_;
  doc["imageFrameID"][0] = 1.5;
  EXPECT_TRUE(Contains(ErrorWithFramesJson(doc),
                       "frames.json: imageFrameID[0] must be an integer"));
  doc = doc_;
  doc["K"] = json::array({json::array({1, 0, 2}), json::array({0, 1, 2})});
  EXPECT_TRUE(Contains(ErrorWithFramesJson(doc), "frames.json: K must be a 3x3"));
  doc = doc_;
  doc["K"][0][0] = 0;
  EXPECT_TRUE(
      Contains(ErrorWithFramesJson(doc), "frames.json: K must have positive focal"));
  doc = doc_;
  doc["K"][0][0] = 1e300;  // was accepted
  EXPECT_TRUE(Contains(ErrorWithFramesJson(doc),
                       "frames.json: K's focal lengths and centre must be at most 100000"));
  doc = doc_;
  doc["length"] = "3";
  EXPECT_TRUE(
      Contains(ErrorWithFramesJson(doc), "frames.json: length must be an integer"));
  EXPECT_TRUE(Contains(ErrorWithFramesJson(json::array({1, 2})),
                       "frames.json: expected a JSON object"));
}

// The message once printed value.dump(), which recursed through a 100,000-deep
// array until the stack overflowed.
TEST_F(PtbBadInputTest, DeeplyNestedValuesAreRefusedWithoutACrash) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  std::string text = doc_.dump(1);
  const std::string length = "\"length\": 3";
  ASSERT_NE(text.find(length), std::string::npos);
  text.replace(text.find(length), length.size(), "\"length\": " + deep);
  std::string message = ErrorWithFramesText(text);
  EXPECT_TRUE(Contains(message, "frames.json:")) << message.substr(0, 300);
  EXPECT_TRUE(Contains(message, "nested deeper than")) << message.substr(0, 300);

  // Below the depth limit the value is described, not dumped.
  json doc = doc_;
  doc["imageFrameID"][1] = json::parse(std::string(20, '[') + std::string(20, ']'));
  message = ErrorWithFramesJson(doc);
  EXPECT_TRUE(Contains(message,
                       "frames.json: imageFrameID[1] must be an integer, not an array "
                       "of 1 entry"))
      << message;
  doc = doc_;
  doc["length"] = std::string(100000, 'x');
  message = ErrorWithFramesJson(doc);
  EXPECT_TRUE(Contains(message, "length must be an integer")) << message.substr(0, 300);
  EXPECT_LT(message.size(), 300u);
}

TEST_F(PtbBadInputTest, GroundTruthLineWithWrongFieldCount) {
  WriteFile(seq_ / "s.txt", "1,2,3,4,1\n1,2,3,4,2\n1,2,3\n");
  const std::string message = DataErrorOf([&] { ReadPtbSequence(seq_); });
  EXPECT_TRUE(Contains(message, "s.txt:3: expected 4 to 5 fields, found 3")) << message;
}

TEST_F(PtbBadInputTest, GroundTruthFieldThatIsNotANumber) {
  WriteFile(seq_ / "s.txt", "1,2,3,4,1\n1,2,three,4,2\n");
  const std::string message = DataErrorOf([&] { ReadPtbSequence(seq_); });
  EXPECT_TRUE(Contains(message, "s.txt:2: w is not a number: \"three\"")) << message;
}

TEST_F(PtbBadInputTest, GroundTruthWithPartlyNaNBox) {
  WriteFile(seq_ / "s.txt", "1,2,3,4,1\nNaN,2,3,4,2\n");
  const std::string message = DataErrorOf([&] { ReadPtbSequence(seq_); });
  EXPECT_TRUE(Contains(message, "s.txt:2:")) << message;
}

TEST_F(PtbBadInputTest, GroundTruthWithAnEmptyLineInside) {
  WriteFile(seq_ / "s.txt", "1,2,3,4,1\n\n1,2,3,4,3\n");
  const std::string message = DataErrorOf([&] { ReadPtbSequence(seq_); });
  EXPECT_TRUE(Contains(message, "s.txt:2: empty line")) << message;
}

TEST_F(PtbBadInputTest, BadInitFiles) {
  WriteFile(seq_ / "init.txt", "1,2,3\n");
  std::string message = DataErrorOf([&] { ReadPtbSequence(seq_); });
  EXPECT_TRUE(Contains(message, "init.txt:1: expected 4 fields, found 3")) << message;
  WriteFile(seq_ / "init.txt", "NaN,NaN,NaN,NaN\n");
  message = DataErrorOf([&] { ReadPtbSequence(seq_); });
  EXPECT_TRUE(Contains(message, "init.txt:1: the initial box must have a positive size"))
      << message;
  WriteFile(seq_ / "init.txt", "\n");
  message = DataErrorOf([&] { ReadPtbSequence(seq_); });
  EXPECT_TRUE(Contains(message, "init.txt: empty file")) << message;
}

TEST_F(PtbBadInputTest, BadAttributes) {
  WriteFile(seq_ / "attributes.json", "{\"categories\": [\"rigid\", 3]}");
  std::string message = DataErrorOf([&] { ReadPtbSequence(seq_); });
  EXPECT_TRUE(
      Contains(message, "attributes.json: categories must be an array of strings"))
      << message;
  WriteFile(seq_ / "attributes.json", "{\"categories\": [\n");
  message = DataErrorOf([&] { ReadPtbSequence(seq_); });
  EXPECT_TRUE(Contains(message, "attributes.json:2: invalid JSON")) << message;
}

TEST_F(PtbBadInputTest, MissingFramesJson) {
  std::filesystem::remove(seq_ / "frames.json");
  const std::string message = DataErrorOf([&] { ReadPtbSequence(seq_); });
  EXPECT_TRUE(Contains(message, "frames.json: file not found")) << message;
}

TEST(PtbResultsTest, BadResultLines) {
  TempDir dir;
  WriteFile(dir / "r.txt", "1,2,3,4,0\n1,2,3,4,2\n");
  std::string message = DataErrorOf([&] { ReadPtbResults(dir / "r.txt"); });
  EXPECT_TRUE(Contains(message, "r.txt:2: flag must be 0 or 1, not 2")) << message;
  WriteFile(dir / "r.txt", "1,2,3,4,0,0.5,9\n");
  message = DataErrorOf([&] { ReadPtbResults(dir / "r.txt"); });
  EXPECT_TRUE(Contains(message, "r.txt:1: expected 4 to 6 fields, found 7")) << message;
  WriteFile(dir / "r.txt", "1,2,3,4\n1,2,x2,4\n");
  message = DataErrorOf([&] { ReadPtbResults(dir / "r.txt"); });
  EXPECT_TRUE(Contains(message, "r.txt:2: x2 is not a number")) << message;
  // x2 left of x1: refused, not an area below zero in the metrics.
  WriteFile(dir / "r.txt", "1,2,3,4\n50,2,30,40,0\n");
  message = DataErrorOf([&] { ReadPtbResults(dir / "r.txt"); });
  EXPECT_TRUE(Contains(message, "r.txt:2: a box needs a positive width and height, not -20 x 38"))
      << message;
  WriteFile(dir / "r.txt", "1,2,3,4\n1,2,3,1e300\n");
  message = DataErrorOf([&] { ReadPtbResults(dir / "r.txt"); });
  EXPECT_TRUE(Contains(message, "r.txt:2: a box coordinate of")) << message;
}

// A row flagged "no target" is not read further; all zeros (some trackers'
// "no box") is no box, with one warning naming the file and first line.
TEST(PtbResultsTest, FlaggedAndAllZeroRowsAreNoBox) {
  TempDir dir;
  WriteFile(dir / "r.txt", "1,2,11,22\n0,0,0,0\n5,5,-3,0,1\n0,0,0,0,0,0.2\n");
  std::vector<std::string> warnings;
  const int id = AddLogSink([&](LogLevel level, const std::string& message) {
    if (level == LogLevel::kWarning) warnings.push_back(message);
  });
  const auto read = ReadPtbResults(dir / "r.txt");
  RemoveLogSink(id);
  ASSERT_EQ(read.size(), 4u);
  EXPECT_EQ(read[0].box, MaybeBox(Box{1, 2, 10, 20}));
  EXPECT_FALSE(read[1].box || read[2].box || read[3].box);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(Contains(warnings[0], "r.txt:2: an all-zero box is read as no box")) << warnings[0];
}

}  // namespace
}  // namespace rgbd::tracking
