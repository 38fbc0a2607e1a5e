#include "tracking/io/jpeg_decoder.h"

#include <cstdio>
#include <cstdint>
#include <string>
#include <vector>

#include <jpeglib.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tracking/core/data_error.h"

namespace rgbd::tracking {
namespace {

using Bytes = std::vector<unsigned char>;

struct JpegSpec {
  int components = 3;       // 1 grey, 3 colour, 4 CMYK
  int h_sampling = 2;       // of the first component: 2x2 is 4:2:0, 1x1 4:4:4
  bool progressive = false;
  int restart_rows = 0;
  int orientation = 0;      // an Exif APP1 with this orientation when > 0
};

std::string Describe(const JpegSpec& s) {
  return std::to_string(s.components) + " components, sampling " +
         std::to_string(s.h_sampling) + (s.progressive ? ", progressive" : "") +
         (s.restart_rows ? ", restarts" : "") +
         (s.orientation ? ", orientation " + std::to_string(s.orientation) : "");
}

// A 45x29 JPEG of a smooth pattern with noise, written by libjpeg.
Bytes WriteJpeg(const JpegSpec& spec, uint64_t seed = 3) {
  constexpr int kWidth = 45;
  constexpr int kHeight = 29;
  jpeg_compress_struct info{};
  jpeg_error_mgr errors{};
  info.err = jpeg_std_error(&errors);
  jpeg_create_compress(&info);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = kWidth;
  info.image_height = kHeight;
  info.input_components = spec.components;
  info.in_color_space = spec.components == 1 ? JCS_GRAYSCALE
                        : spec.components == 3 ? JCS_RGB
                                               : JCS_CMYK;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, 85, TRUE);
  if (spec.components == 3) {
    info.comp_info[0].h_samp_factor = spec.h_sampling;
    info.comp_info[0].v_samp_factor = spec.h_sampling;
  }
  if (spec.progressive) jpeg_simple_progression(&info);
  info.restart_in_rows = spec.restart_rows;
  jpeg_start_compress(&info, TRUE);
  if (spec.orientation > 0) {
    const unsigned char exif[] = {'E', 'x', 'i', 'f', 0, 0, 'I', 'I', 42, 0, 8, 0, 0, 0,
                                  1, 0, 0x12, 0x01, 3, 0, 1, 0, 0, 0,
                                  static_cast<unsigned char>(spec.orientation), 0, 0, 0,
                                  0, 0, 0, 0};
    jpeg_write_marker(&info, JPEG_APP0 + 1, exif, sizeof exif);
  }
  cv::RNG rng(seed);
  std::vector<unsigned char> row(static_cast<std::size_t>(kWidth * spec.components));
  while (info.next_scanline < info.image_height) {
    for (int x = 0; x < kWidth; ++x) {
      for (int c = 0; c < spec.components; ++c) {
        const int value = (x * 5 + static_cast<int>(info.next_scanline) * 3 + c * 60) % 256;
        row[static_cast<std::size_t>(x * spec.components + c)] =
            cv::saturate_cast<unsigned char>(value + rng.uniform(-20, 20));
      }
    }
    JSAMPROW pointer = row.data();
    jpeg_write_scanlines(&info, &pointer, 1);
  }
  jpeg_finish_compress(&info);
  Bytes out(buffer, buffer + size);
  jpeg_destroy_compress(&info);
  std::free(buffer);
  return out;
}

// The file without its DHT segments, as Motion-JPEG frames are written.
Bytes WithoutHuffmanTables(const Bytes& jpeg) {
  Bytes out(jpeg.begin(), jpeg.begin() + 2);
  std::size_t at = 2;
  while (at + 4 <= jpeg.size() && jpeg[at] == 0xFF && jpeg[at + 1] != 0xDA) {
    const std::size_t length = (std::size_t{jpeg[at + 2]} << 8) | jpeg[at + 3];
    if (jpeg[at + 1] != 0xC4) out.insert(out.end(), jpeg.begin() + static_cast<long>(at),
                                         jpeg.begin() + static_cast<long>(at + 2 + length));
    at += 2 + length;
  }
  out.insert(out.end(), jpeg.begin() + static_cast<long>(at), jpeg.end());
  return out;
}

bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() &&
         cv::countNonZero(cv::Mat(a != b).reshape(1)) == 0;
}

constexpr int kFlags[] = {cv::IMREAD_COLOR, cv::IMREAD_UNCHANGED};

std::vector<JpegSpec> AllKinds() {
  std::vector<JpegSpec> specs;
  for (bool progressive : {false, true}) {
    specs.push_back({1, 1, progressive});
    specs.push_back({3, 2, progressive});
    specs.push_back({3, 1, progressive});
    specs.push_back({3, 2, progressive, 1});
    specs.push_back({4, 1, progressive});
  }
  for (int orientation = 1; orientation <= 8; ++orientation) {
    specs.push_back({3, 2, false, 0, orientation});
  }
  specs.push_back({1, 1, false, 0, 6});
  return specs;
}

TEST(JpegDecoderTest, GivesCvImdecodesPixelsForEveryKindOfJpeg) {
  int compared = 0;
  for (const JpegSpec& spec : AllKinds()) {
    std::vector<Bytes> files = {WriteJpeg(spec)};
    // Motion-JPEG frames are sequential; a progressive file needs its tables.
    if (!spec.progressive) files.push_back(WithoutHuffmanTables(files[0]));
    for (const Bytes& jpeg : files) {
      for (int flags : kFlags) {
        const cv::Mat expected = cv::imdecode(jpeg, flags);
        ASSERT_FALSE(expected.empty()) << Describe(spec);
        const cv::Mat decoded = DecodeJpeg(jpeg.data(), jpeg.size(), flags, "f.jpg", 1 << 20);
        EXPECT_TRUE(SameImage(decoded, expected))
            << Describe(spec) << ", flags " << flags << ", " << jpeg.size() << " bytes: type "
            << decoded.type() << " vs " << expected.type() << ", " << decoded.size() << " vs "
            << expected.size();
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 2 * static_cast<int>(AllKinds().size()) + 2 * 14);
}

// Damaged entropy-coded data: libjpeg warns on stderr and fills the rest in
// grey, which cv::imdecode returns as a good image. The decoder refuses it,
// quietly, or returns exactly what imdecode returns when the damage left the
// file decodable without a warning.
TEST(JpegDecoderTest, DamagedDataIsRefusedQuietlyNotFilledIn) {
  cv::RNG rng(20261217);
  int refused = 0;
  int decoded = 0;
  int filled_in_by_opencv = 0;
  for (const JpegSpec& spec : {JpegSpec{3, 2}, JpegSpec{1, 1}, JpegSpec{3, 1, true}}) {
    const Bytes original = WriteJpeg(spec, 11);
    // The entropy-coded data runs from after the first SOS header to EOI.
    std::size_t scan = 2;
    while (!(original[scan] == 0xFF && original[scan + 1] == 0xDA)) {
      scan += 2 + ((std::size_t{original[scan + 2]} << 8) | original[scan + 3]);
    }
    scan += 2 + ((std::size_t{original[scan + 2]} << 8) | original[scan + 3]);
    for (int trial = 0; trial < 100; ++trial) {
      Bytes jpeg = original;
      const int at = rng.uniform(static_cast<int>(scan), static_cast<int>(jpeg.size()) - 2);
      jpeg[static_cast<std::size_t>(at)] ^= static_cast<unsigned char>(rng.uniform(1, 256));
      for (int flags : kFlags) {
        testing::internal::CaptureStderr();
        std::string error;
        cv::Mat ours;
        try {
          ours = DecodeJpeg(jpeg.data(), jpeg.size(), flags, "damaged.jpg", 1 << 20);
        } catch (const DataError& e) {
          error = e.what();
        }
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
        testing::internal::CaptureStderr();
        const cv::Mat theirs = cv::imdecode(jpeg, flags);
        const std::string their_warnings = testing::internal::GetCapturedStderr();
        if (error.empty()) {
          EXPECT_TRUE(SameImage(ours, theirs)) << Describe(spec) << ", trial " << trial;
          ++decoded;
        } else {
          EXPECT_EQ(error.rfind("damaged.jpg: cannot decode JPEG: ", 0), 0u) << error;
          ++refused;
          if (!theirs.empty()) ++filled_in_by_opencv;
        }
      }
    }
  }
  // About half of the one-byte changes only change coefficients and decode
  // (306 of 600 when written); nearly all refusals are files OpenCV returns
  // as images (266 of 294).
  EXPECT_GT(refused, 200);
  EXPECT_GT(decoded, 200);
  EXPECT_GT(filled_in_by_opencv, 200);
}

TEST(JpegDecoderTest, TruncatedFileIsRefused) {
  const Bytes jpeg = WriteJpeg({3, 2});
  const Bytes cut(jpeg.begin(), jpeg.begin() + static_cast<long>(jpeg.size() * 2 / 3));
  testing::internal::CaptureStderr();
  try {
    DecodeJpeg(cut.data(), cut.size(), cv::IMREAD_COLOR, "cut.jpg", 1 << 20);
    ADD_FAILURE() << "a truncated JPEG decoded";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("Premature end of JPEG file"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

// A valid progressive grey file of 379 scans: DC, then every AC coefficient
// on its own, first at 1/32 precision and refined bit by bit.
Bytes ManyScanJpeg(std::vector<jpeg_scan_info>& scans) {
  jpeg_compress_struct info{};
  jpeg_error_mgr errors{};
  info.err = jpeg_std_error(&errors);
  jpeg_create_compress(&info);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = 16;
  info.image_height = 16;
  info.input_components = 1;
  info.in_color_space = JCS_GRAYSCALE;
  jpeg_set_defaults(&info);
  scans.push_back({1, {0}, 0, 0, 0, 0});
  for (int k = 1; k <= 63; ++k) {
    scans.push_back({1, {0}, k, k, 0, 5});
    for (int al = 4; al >= 0; --al) scans.push_back({1, {0}, k, k, al + 1, al});
  }
  info.scan_info = scans.data();
  info.num_scans = static_cast<int>(scans.size());
  jpeg_start_compress(&info, TRUE);
  std::vector<unsigned char> row(16);
  while (info.next_scanline < info.image_height) {
    for (int x = 0; x < 16; ++x) row[static_cast<std::size_t>(x)] = static_cast<unsigned char>(x * 16);
    JSAMPROW pointer = row.data();
    jpeg_write_scanlines(&info, &pointer, 1);
  }
  jpeg_finish_compress(&info);
  Bytes out(buffer, buffer + size);
  jpeg_destroy_compress(&info);
  std::free(buffer);
  return out;
}

TEST(JpegDecoderTest, RefusesAProgressiveFileOfTooManyScans) {
  std::vector<jpeg_scan_info> scans;
  const Bytes jpeg = ManyScanJpeg(scans);
  ASSERT_GT(static_cast<int>(scans.size()), kMaxJpegScans);
  ASSERT_FALSE(cv::imdecode(jpeg, cv::IMREAD_UNCHANGED).empty());  // valid
  try {
    DecodeJpeg(jpeg.data(), jpeg.size(), cv::IMREAD_UNCHANGED, "scans.jpg", 1 << 20);
    ADD_FAILURE() << "decoded " << scans.size() << " scans";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 256 scans"), std::string::npos) << e.what();
  }
}

TEST(JpegDecoderTest, RefusesAnImageLargerThanTheCap) {
  const Bytes jpeg = WriteJpeg({3, 2});
  try {
    DecodeJpeg(jpeg.data(), jpeg.size(), cv::IMREAD_COLOR, "big.jpg", 1000);
    ADD_FAILURE() << "decoded past the cap";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("declares 45x29, more than the 1000 pixels"),
              std::string::npos)
        << e.what();
  }
}

TEST(JpegDecoderTest, RefusesFlagsItDoesNotImplement) {
  const Bytes jpeg = WriteJpeg({1, 1});
  EXPECT_THROW(DecodeJpeg(jpeg.data(), jpeg.size(), cv::IMREAD_GRAYSCALE, "g.jpg", 1 << 20),
               std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
