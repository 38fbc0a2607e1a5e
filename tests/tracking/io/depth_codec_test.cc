#include "tracking/io/depth_codec.h"

#include <cstdint>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace rgbd::tracking {
namespace {

// The decode that circulates as `bitor(bitshift(d, -3), bitshift(d, 3-16))`:
// in 16-bit unsigned arithmetic bitshift(d, 3-16) is d >> 13, a right shift,
// where the rotation needs d << 13.
uint16_t WrongPtbDecode(uint16_t raw) {
  return static_cast<uint16_t>((raw >> 3) | (raw >> 13));
}

// Every 16-bit value, as a 256x256 image.
cv::Mat AllValues() {
  cv::Mat image(256, 256, CV_16UC1);
  for (int v = 0; v < 65536; ++v)
    image.at<uint16_t>(v / 256, v % 256) = static_cast<uint16_t>(v);
  return image;
}

TEST(DepthCodecTest, PtbRotationRoundTripsAllValues) {
  for (int v = 0; v < 65536; ++v) {
    const auto mm = static_cast<uint16_t>(v);
    ASSERT_EQ(DecodePtbDepth(EncodePtbDepth(mm)), mm) << v;
    ASSERT_EQ(EncodePtbDepth(DecodePtbDepth(mm)), mm) << v;
  }
}

TEST(DepthCodecTest, PtbDecodeOfKnownRawValues) {
  EXPECT_EQ(DecodePtbDepth(0), 0);         // missing stays missing
  EXPECT_EQ(DecodePtbDepth(8000), 1000);   // 1 m: 1000 << 3
  EXPECT_EQ(DecodePtbDepth(24000), 3000);  // 3 m
  EXPECT_EQ(DecodePtbDepth(8184), 1023);
  EXPECT_EQ(DecodePtbDepth(8192), 1024);
  EXPECT_EQ(DecodePtbDepth(0x0001), 0x2000);  // the low 3 bits hold the high ones
  EXPECT_EQ(DecodePtbDepth(0x0007), 0xE000);
  EXPECT_EQ(DecodePtbDepth(0xFFFF), 0xFFFF);
  EXPECT_EQ(EncodePtbDepth(1000), 8000);
  EXPECT_EQ(EncodePtbDepth(0xE000), 0x0007);
}

TEST(DepthCodecTest, CirculatingBitshiftDecodeIsWrongAbove1023Millimetres) {
  int first_wrong = -1;
  int wrong = 0;
  for (int mm = 0; mm < 8192; ++mm) {  // the Kinect range: 13 bits
    const uint16_t raw = EncodePtbDepth(static_cast<uint16_t>(mm));
    ASSERT_EQ(DecodePtbDepth(raw), mm);
    if (WrongPtbDecode(raw) != mm) {
      if (first_wrong < 0) first_wrong = mm;
      ++wrong;
    }
  }
  EXPECT_EQ(first_wrong, 1024);
  EXPECT_EQ(WrongPtbDecode(EncodePtbDepth(1024)), 1025);
  EXPECT_EQ(WrongPtbDecode(EncodePtbDepth(2000)), 2001);  // 2000 | (2000 >> 10)
  EXPECT_EQ(WrongPtbDecode(EncodePtbDepth(4096)), 4100);
  // 1023 mm and below are decoded right, which is why the bug goes unseen on
  // near targets; 4736 of the 7168 values from 1024 to 8191 mm are off.
  EXPECT_EQ(wrong, 4736);
}

TEST(DepthCodecTest, ImageDecodeMatchesScalarDecodeForAllValues) {
  const cv::Mat raw = AllValues();
  const cv::Mat mm = DecodeDepth(raw, DepthEncoding::kPtbRotated);
  ASSERT_EQ(mm.type(), CV_16UC1);
  ASSERT_EQ(mm.size(), raw.size());
  for (int v = 0; v < 65536; ++v) {
    ASSERT_EQ(mm.at<uint16_t>(v / 256, v % 256),
              DecodePtbDepth(static_cast<uint16_t>(v)));
  }
  const cv::Mat back = EncodeDepth(mm, DepthEncoding::kPtbRotated);
  EXPECT_EQ(cv::norm(back, raw, cv::NORM_INF), 0.0);
}

TEST(DepthCodecTest, MillimetresAreCopiedUnchanged) {
  const cv::Mat raw = AllValues();
  const cv::Mat mm = DecodeDepth(raw, DepthEncoding::kMillimetres);
  EXPECT_EQ(cv::norm(mm, raw, cv::NORM_INF), 0.0);
  EXPECT_NE(mm.data, raw.data) << "the result must not alias the input";
  EXPECT_EQ(cv::norm(EncodeDepth(mm, DepthEncoding::kMillimetres), raw, cv::NORM_INF),
            0.0);
}

TEST(DepthCodecTest, TumIsFiveUnitsPerMillimetreRounded) {
  cv::Mat raw = (cv::Mat_<uint16_t>(1, 8) << 0, 2, 3, 5, 7, 8, 5000, 65535);
  const cv::Mat mm = DecodeDepth(raw, DepthEncoding::kTum);
  // 0.4 -> 0, 0.6 -> 1, 1.4 -> 1, 1.6 -> 2, 5000 units = 1 m, 13107 mm max.
  const cv::Mat expected = (cv::Mat_<uint16_t>(1, 8) << 0, 0, 1, 1, 1, 2, 1000, 13107);
  EXPECT_EQ(cv::norm(mm, expected, cv::NORM_INF), 0.0) << mm;
}

TEST(DepthCodecTest, TumRoundTripsUpTo13107MillimetresAndSaturatesAbove) {
  cv::Mat mm(1, 13108, CV_16UC1);
  for (int v = 0; v <= 13107; ++v) mm.at<uint16_t>(0, v) = static_cast<uint16_t>(v);
  const cv::Mat raw = EncodeDepth(mm, DepthEncoding::kTum);
  EXPECT_EQ(raw.at<uint16_t>(0, 1000), 5000);
  EXPECT_EQ(cv::norm(DecodeDepth(raw, DepthEncoding::kTum), mm, cv::NORM_INF), 0.0);
  const cv::Mat far = (cv::Mat_<uint16_t>(1, 1) << 20000);
  EXPECT_EQ(EncodeDepth(far, DepthEncoding::kTum).at<uint16_t>(0, 0), 65535);
}

TEST(DepthCodecTest, NonSixteenBitInputIsAnInvalidArgument) {
  const cv::Mat eight(4, 4, CV_8UC1, cv::Scalar(1));
  EXPECT_THROW(DecodeDepth(eight, DepthEncoding::kPtbRotated), std::invalid_argument);
  EXPECT_THROW(EncodeDepth(cv::Mat(4, 4, CV_16UC3), DepthEncoding::kTum),
               std::invalid_argument);
}

TEST(DepthCodecTest, DecodesRegionsOfInterest) {
  const cv::Mat raw = AllValues();
  const cv::Mat roi = raw(cv::Rect(10, 20, 30, 40));  // not continuous
  const cv::Mat mm = DecodeDepth(roi, DepthEncoding::kPtbRotated);
  EXPECT_EQ(mm.at<uint16_t>(5, 7), DecodePtbDepth(raw.at<uint16_t>(25, 17)));
}

}  // namespace
}  // namespace rgbd::tracking
