#include "tracking/io/frame_loader.h"

#include <cstdint>
#include <stdexcept>
#include <string>

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/test_support.h"
#include "tracking/core/data_error.h"
#include "tracking/io/depth_codec.h"

namespace rgbd::tracking {
namespace {

using ::rgbd::test::ReadFile;
using ::rgbd::test::TempDir;
using ::rgbd::test::WriteFile;

constexpr int kWidth = 64;
constexpr int kHeight = 48;

// A colour image that is different at every pixel, so that a wrong row or
// channel order cannot go unnoticed.
cv::Mat TestColor(int seed) {
  cv::Mat color(kHeight, kWidth, CV_8UC3);
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      color.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<uchar>(r * 5 + seed),
                                            static_cast<uchar>(c * 3),
                                            static_cast<uchar>(r ^ c));
    }
  }
  return color;
}

// Millimetres over the whole 16-bit range, with holes (0).
cv::Mat TestDepth(int seed) {
  cv::Mat depth(kHeight, kWidth, CV_16UC1);
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      depth.at<uint16_t>(r, c) =
          (r + c) % 7 == 0 ? 0 : static_cast<uint16_t>((r * kWidth + c) * 21 + seed);
    }
  }
  return depth;
}

class FrameLoaderTest : public ::testing::Test {
 protected:
  // One frame: c.png and d.png holding `depth_mm` in `encoding`.
  SequenceInfo Write(DepthEncoding encoding, const cv::Mat& depth_mm) {
    SequenceInfo info;
    info.dir = dir_.path();
    info.depth_encoding = encoding;
    info.camera.width = kWidth;
    info.camera.height = kHeight;
    FrameFiles files;
    files.color = dir_ / "c.png";
    files.depth = dir_ / "d.png";
    files.color_timestamp_us = 33338;
    files.depth_timestamp_us = 33370;
    info.frames.push_back(files);
    EXPECT_TRUE(cv::imwrite(files.color.string(), TestColor(1)));
    EXPECT_TRUE(cv::imwrite(files.depth.string(), EncodeDepth(depth_mm, encoding)));
    return info;
  }

  // LoadFrame's DataError message.
  static std::string ErrorOf(const SequenceInfo& info) {
    try {
      LoadFrame(info, 0);
    } catch (const DataError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no DataError";
    return "";
  }

  TempDir dir_;
};

TEST_F(FrameLoaderTest, LoadsColourAndDepthExactly) {
  const cv::Mat depth = TestDepth(3);
  for (DepthEncoding encoding :
       {DepthEncoding::kPtbRotated, DepthEncoding::kMillimetres}) {
    const SequenceInfo info = Write(encoding, depth);
    const RgbdFrame frame = LoadFrame(info, 0);
    ASSERT_EQ(frame.color.type(), CV_8UC3);
    ASSERT_EQ(frame.depth.type(), CV_16UC1);
    EXPECT_EQ(cv::norm(frame.color, TestColor(1), cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(frame.depth, depth, cv::NORM_INF), 0.0);
    EXPECT_EQ(frame.index, 0);
    EXPECT_EQ(frame.color_timestamp_us, 33338);
    EXPECT_EQ(frame.depth_timestamp_us, 33370);
    EXPECT_EQ(frame.camera, info.camera);
  }
}

TEST_F(FrameLoaderTest, DecodesPtbRotatedDepth) {
  // Written by hand rather than through EncodeDepth: 1000 mm is stored as 8000.
  SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  cv::Mat raw(kHeight, kWidth, CV_16UC1, cv::Scalar(8000));
  raw.at<uint16_t>(5, 6) = 0x0001;
  ASSERT_TRUE(cv::imwrite(info.frames[0].depth.string(), raw));
  const RgbdFrame frame = LoadFrame(info, 0);
  EXPECT_EQ(frame.depth.at<uint16_t>(0, 0), 1000);
  EXPECT_EQ(frame.depth.at<uint16_t>(5, 6), 0x2000);
}

TEST_F(FrameLoaderTest, DecodesTumDepthToRoundedMillimetres) {
  SequenceInfo info = Write(DepthEncoding::kTum, TestDepth(0));
  cv::Mat raw(kHeight, kWidth, CV_16UC1, cv::Scalar(5000));
  raw.at<uint16_t>(1, 2) = 12348;  // 2469.6 mm
  ASSERT_TRUE(cv::imwrite(info.frames[0].depth.string(), raw));
  const RgbdFrame frame = LoadFrame(info, 0);
  EXPECT_EQ(frame.depth.at<uint16_t>(0, 0), 1000);
  EXPECT_EQ(frame.depth.at<uint16_t>(1, 2), 2470);
}

TEST_F(FrameLoaderTest, BadIndexIsOutOfRange) {
  const SequenceInfo info = Write(DepthEncoding::kMillimetres, TestDepth(0));
  EXPECT_THROW(LoadFrame(info, 1), std::out_of_range);
  EXPECT_THROW(LoadFrame(info, -1), std::out_of_range);
}

TEST_F(FrameLoaderTest, MissingImageNamesTheFile) {
  const SequenceInfo info = Write(DepthEncoding::kMillimetres, TestDepth(0));
  std::filesystem::remove(info.frames[0].depth);
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("d.png"), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
}

TEST_F(FrameLoaderTest, PngCutInHalfIsAnErrorNotAPartialImage) {
  for (const char* name : {"c.png", "d.png"}) {
    const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
    const std::filesystem::path file = dir_ / name;
    const std::string bytes = ReadFile(file);
    WriteFile(file, bytes.substr(0, bytes.size() / 2));
    const std::string message = ErrorOf(info);
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_NE(message.find("truncated PNG"), std::string::npos) << message;
  }
}

TEST_F(FrameLoaderTest, PngMissingOnlyItsLastBytesIsAnError) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  const std::string bytes = ReadFile(info.frames[0].color);
  WriteFile(info.frames[0].color, bytes.substr(0, bytes.size() - 1));
  EXPECT_NE(ErrorOf(info).find("truncated PNG"), std::string::npos);
}

TEST_F(FrameLoaderTest, CorruptPngDataIsAnError) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  std::string bytes = ReadFile(info.frames[0].color);
  for (std::size_t i = bytes.size() / 3; i < bytes.size() / 2; ++i) bytes[i] = '\x5A';
  WriteFile(info.frames[0].color, bytes);
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("c.png"), std::string::npos) << message;
}

TEST_F(FrameLoaderTest, EmptyAndNonImageFilesAreErrors) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  WriteFile(info.frames[0].color, "");
  EXPECT_NE(ErrorOf(info).find("c.png: empty image file"), std::string::npos);
  WriteFile(info.frames[0].color, "this is not an image");
  EXPECT_NE(ErrorOf(info).find("c.png: cannot decode image"), std::string::npos);
}

TEST_F(FrameLoaderTest, EightBitDepthIsRefused) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  cv::Mat eight(kHeight, kWidth, CV_8UC1, cv::Scalar(100));
  ASSERT_TRUE(cv::imwrite(info.frames[0].depth.string(), eight));
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("d.png"), std::string::npos) << message;
  EXPECT_NE(message.find("8-bit"), std::string::npos) << message;
}

TEST_F(FrameLoaderTest, ColourAndDepthOfDifferentSizesAreRefused) {
  const SequenceInfo info = Write(DepthEncoding::kMillimetres, TestDepth(0));
  ASSERT_TRUE(cv::imwrite(info.frames[0].depth.string(),
                          cv::Mat(24, 32, CV_16UC1, cv::Scalar(1))));
  const std::string message = ErrorOf(info);
  EXPECT_NE(
      message.find("d.png: depth image is 32x24 but the colour image c.png is 64x48"),
      std::string::npos)
      << message;
}

TEST_F(FrameLoaderTest, ImagesOfAnotherSizeThanTheCameraAreRefused) {
  SequenceInfo info = Write(DepthEncoding::kMillimetres, TestDepth(0));
  info.camera.width = 640;
  info.camera.height = 480;
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("c.png: image is 64x48 but the sequence's camera is 640x480"),
            std::string::npos)
      << message;
}

TEST_F(FrameLoaderTest, ReadsJpegAndRefusesATruncatedOne) {
  const cv::Mat color = TestColor(0);
  const std::filesystem::path file = dir_ / "c.jpg";
  ASSERT_TRUE(cv::imwrite(file.string(), color));
  const cv::Mat read = ReadImageFile(file, cv::IMREAD_COLOR);
  EXPECT_EQ(read.size(), color.size());
  const std::string bytes = ReadFile(file);
  WriteFile(file, bytes.substr(0, bytes.size() * 2 / 3));
  try {
    ReadImageFile(file, cv::IMREAD_COLOR);
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("c.jpg: truncated JPEG"), std::string::npos)
        << e.what();
  }
}

TEST_F(FrameLoaderTest, TrailingBytesAfterIendAreAccepted) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  WriteFile(info.frames[0].color, ReadFile(info.frames[0].color) + "trailer");
  EXPECT_EQ(cv::norm(LoadFrame(info, 0).color, TestColor(1), cv::NORM_INF), 0.0);
}

// ---- hostile frames (issue 15) ---------------------------------------------

uint32_t Crc32(const std::string& bytes) {
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char byte : bytes) {
    crc ^= byte;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string BigEndian32(uint32_t value) {
  return {static_cast<char>(value >> 24),
          static_cast<char>(value >> 16),
          static_cast<char>(value >> 8),
          static_cast<char>(value)};
}

std::string PngChunk(const std::string& type, const std::string& data) {
  return BigEndian32(static_cast<uint32_t>(data.size())) + type + data +
         BigEndian32(Crc32(type + data));
}

// A well-formed PNG of 45 bytes, signature, IHDR and IEND, that declares a
// `width` x `height` 8-bit RGB image: decoders allocate it all first.
std::string PngDeclaring(uint32_t width, uint32_t height) {
  const std::string ihdr =
      BigEndian32(width) + BigEndian32(height) + std::string("\x08\x02\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + PngChunk("IHDR", ihdr) +
         PngChunk("IEND", "");
}

TEST_F(FrameLoaderTest, AHugeDeclaredImageIsRefusedWithoutDecoding) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  WriteFile(info.frames[0].color, PngDeclaring(20000, 20000));
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("c.png: image header declares 20000x20000"), std::string::npos)
      << message;
  try {
    ReadImageFile(info.frames[0].color, cv::IMREAD_UNCHANGED);
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("declares 20000x20000"), std::string::npos)
        << e.what();
  }
}

// A header of 0x0 was "more than the 32 megapixels read".
TEST_F(FrameLoaderTest, AnImageWithoutPixelsIsSaidToBeOne) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  WriteFile(info.frames[0].color, PngDeclaring(0, 0));
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("c.png: image header declares 0x0, an image without pixels"),
            std::string::npos)
      << message;
}

// A symlink loop was "outside the sequence folder".
TEST_F(FrameLoaderTest, AFrameThatIsASymlinkLoopIsSaidToBeOne) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  std::filesystem::remove(info.frames[0].color);
  std::filesystem::create_symlink(info.frames[0].color, info.frames[0].color);
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("c.png: is a symlink loop"), std::string::npos) << message;
}

// Grey with alpha, 16-bit, is read as four channels, as BGRA is; the
// message says what such a file may be.
TEST_F(FrameLoaderTest, ADepthImageWithAlphaIsNamedForWhatItIs) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  cv::Mat bgra;
  const cv::Mat grey(kHeight, kWidth, CV_16UC1, cv::Scalar(1000));
  const cv::Mat alpha(kHeight, kWidth, CV_16UC1, cv::Scalar(65535));
  const cv::Mat planes[] = {grey, grey, grey, alpha};
  cv::merge(planes, 4, bgra);
  ASSERT_TRUE(cv::imwrite(info.frames[0].depth.string(), bgra));
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("d.png: depth image is 16-bit colour or grey with alpha (4 channels)"),
            std::string::npos)
      << message;
}

TEST_F(FrameLoaderTest, AHeaderOfAnotherSizeIsRefusedBeforeDecoding) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  const std::string good_color = ReadFile(info.frames[0].color);
  WriteFile(info.frames[0].color, PngDeclaring(4000, 3000));
  std::string message = ErrorOf(info);
  EXPECT_NE(message.find("c.png: image is 4000x3000 but the sequence's camera is 64x48"),
            std::string::npos)
      << message;
  WriteFile(info.frames[0].color, good_color);
  WriteFile(info.frames[0].depth, PngDeclaring(4000, 3000));
  message = ErrorOf(info);
  EXPECT_NE(
      message.find("d.png: depth image is 4000x3000 but the colour image c.png is 64x48"),
      std::string::npos)
      << message;
}

TEST_F(FrameLoaderTest, AFifoFrameIsRefusedWithoutHanging) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  std::filesystem::remove(info.frames[0].color);
  ASSERT_EQ(::mkfifo(info.frames[0].color.c_str(), 0600), 0);
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("c.png: is not a regular file"), std::string::npos) << message;
}

TEST_F(FrameLoaderTest, AFolderFrameIsNamed) {
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  std::filesystem::remove(info.frames[0].depth);
  std::filesystem::create_directory(info.frames[0].depth);
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("d.png: is a folder, not an image file"), std::string::npos)
      << message;
}

TEST_F(FrameLoaderTest, DevicesAndHugeFilesAreNotRead) {
  // Inside the folder, so that only the file checks can refuse it.
  const std::filesystem::path zero = dir_ / "zero.png";
  std::filesystem::create_symlink("/dev/zero", zero);
  try {
    ReadImageFile(zero, cv::IMREAD_UNCHANGED);
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("zero.png: is not a regular file"),
              std::string::npos)
        << e.what();
  }
  // Sparse: no 65 MB written.
  const std::filesystem::path big = dir_ / "big.png";
  WriteFile(big, PngDeclaring(64, 48));
  std::filesystem::resize_file(big, kMaxImageFileBytes + 1);
  try {
    ReadImageFile(big, cv::IMREAD_UNCHANGED);
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("big.png: image file larger than 64 MB"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(FrameLoaderTest, FramesThatAreSymlinksOutOfTheFolderAreRefused) {
  TempDir outside;
  ASSERT_TRUE(cv::imwrite((outside / "decoy.png").string(), TestColor(2)));
  const SequenceInfo info = Write(DepthEncoding::kPtbRotated, TestDepth(0));
  std::filesystem::remove(info.frames[0].color);
  std::filesystem::create_symlink(outside / "decoy.png", info.frames[0].color);
  const std::string message = ErrorOf(info);
  EXPECT_NE(message.find("c.png: lies outside the sequence folder"), std::string::npos)
      << message;
  // A link that stays inside is followed.
  std::filesystem::remove(info.frames[0].color);
  ASSERT_TRUE(cv::imwrite((dir_ / "real.png").string(), TestColor(1)));
  std::filesystem::create_symlink(dir_ / "real.png", info.frames[0].color);
  EXPECT_EQ(cv::norm(LoadFrame(info, 0).color, TestColor(1), cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace rgbd::tracking
