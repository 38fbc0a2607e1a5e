#include "tracking/io/png_decoder.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/test_support.h"
#include "tracking/core/data_error.h"

namespace rgbd::tracking {
namespace {

using Bytes = std::vector<unsigned char>;

struct PngSpec {
  int color_type;
  int bit_depth;
  bool interlaced = false;
  bool transparency = false;  // a tRNS chunk
  int orientation = 0;        // an eXIf chunk with this orientation when > 0
  bool text = false;          // tEXt and zTXt chunks
};

std::string Describe(const PngSpec& spec) {
  return "colour type " + std::to_string(spec.color_type) + ", " +
         std::to_string(spec.bit_depth) + " bits" + (spec.interlaced ? ", interlaced" : "") +
         (spec.transparency ? ", tRNS" : "") +
         (spec.orientation ? ", eXIf " + std::to_string(spec.orientation) : "") +
         (spec.text ? ", text" : "");
}

void Append(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<Bytes*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}

int Channels(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
    case PNG_COLOR_TYPE_RGB: return 3;
    case PNG_COLOR_TYPE_RGB_ALPHA: return 4;
    default: return 1;  // grey, palette
  }
}

// A 37x23 PNG of pseudo-random samples written by libpng itself, so that
// every colour type, bit depth and chunk the decoder may meet is covered.
Bytes WritePng(const PngSpec& spec, uint64_t seed = 1) {
  constexpr int kWidth = 37;
  constexpr int kHeight = 23;
  Bytes out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(png, &out, Append, nullptr);
  png_set_IHDR(png, info, kWidth, kHeight, spec.bit_depth, spec.color_type,
               spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  cv::RNG rng(seed);
  const int levels = 1 << spec.bit_depth;
  std::vector<png_color> palette;
  if (spec.color_type == PNG_COLOR_TYPE_PALETTE) {
    for (int i = 0; i < levels; ++i) {
      palette.push_back({static_cast<png_byte>(rng.uniform(0, 256)),
                         static_cast<png_byte>(rng.uniform(0, 256)),
                         static_cast<png_byte>(rng.uniform(0, 256))});
    }
    png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  }
  std::vector<png_byte> alphas(static_cast<std::size_t>(std::min(levels, 256)), 0);
  png_color_16 trans_colour{};
  if (spec.transparency) {
    for (auto& a : alphas) a = static_cast<png_byte>(rng.uniform(0, 256));
    trans_colour.red = trans_colour.green = trans_colour.blue = trans_colour.gray =
        static_cast<png_uint_16>(levels / 3);
    png_set_tRNS(png, info, alphas.data(), static_cast<int>(alphas.size()), &trans_colour);
  }
  Bytes exif;
  if (spec.orientation > 0) {
    // A big-endian TIFF header with one IFD entry: Orientation (0x0112), SHORT.
    exif = {'M', 'M', 0, 42, 0, 0, 0, 8, 0, 1, 0x01, 0x12, 0, 3, 0, 0, 0, 1,
            0, static_cast<unsigned char>(spec.orientation), 0, 0, 0, 0, 0, 0};
    png_set_eXIf_1(png, info, static_cast<png_uint_32>(exif.size()), exif.data());
  }
  png_text texts[2] = {};
  std::string comment(5000, 'z');
  if (spec.text) {
    texts[0].compression = PNG_TEXT_COMPRESSION_NONE;
    texts[0].key = const_cast<char*>("Title");
    texts[0].text = const_cast<char*>("a frame");
    texts[1].compression = PNG_TEXT_COMPRESSION_zTXt;
    texts[1].key = const_cast<char*>("Comment");
    texts[1].text = comment.data();
    png_set_text(png, info, texts, 2);
  }
  png_write_info(png, info);
  const int samples = kWidth * Channels(spec.color_type);
  const int bytes_per_row = (samples * spec.bit_depth + 7) / 8;
  std::vector<png_byte> image(static_cast<std::size_t>(bytes_per_row * kHeight));
  for (auto& b : image) b = static_cast<png_byte>(rng.uniform(0, 256));
  if (spec.color_type == PNG_COLOR_TYPE_PALETTE && spec.bit_depth == 8) {
    // keep palette indices within the palette
    for (auto& b : image) b = static_cast<png_byte>(b % palette.size());
  }
  std::vector<png_bytep> rows(kHeight);
  for (int y = 0; y < kHeight; ++y) rows[static_cast<std::size_t>(y)] = &image[static_cast<std::size_t>(y * bytes_per_row)];
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::vector<PngSpec> AllKinds() {
  std::vector<PngSpec> specs;
  for (bool interlaced : {false, true}) {
    for (int depth : {1, 2, 4, 8, 16}) {
      specs.push_back({PNG_COLOR_TYPE_GRAY, depth, interlaced});
      specs.push_back({PNG_COLOR_TYPE_GRAY, depth, interlaced, true});
      if (depth <= 8) {
        specs.push_back({PNG_COLOR_TYPE_PALETTE, depth, interlaced});
        specs.push_back({PNG_COLOR_TYPE_PALETTE, depth, interlaced, true});
      }
      if (depth >= 8) {
        specs.push_back({PNG_COLOR_TYPE_RGB, depth, interlaced});
        specs.push_back({PNG_COLOR_TYPE_RGB, depth, interlaced, true});
        specs.push_back({PNG_COLOR_TYPE_GRAY_ALPHA, depth, interlaced});
        specs.push_back({PNG_COLOR_TYPE_RGB_ALPHA, depth, interlaced});
      }
    }
  }
  specs.push_back({PNG_COLOR_TYPE_RGB, 8, false, false, 0, true});
  specs.push_back({PNG_COLOR_TYPE_GRAY, 16, false, false, 0, true});
  for (int orientation = 1; orientation <= 8; ++orientation) {
    specs.push_back({PNG_COLOR_TYPE_RGB, 8, false, false, orientation});
  }
  return specs;
}

bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() &&
         cv::countNonZero(cv::Mat(a != b).reshape(1)) == 0;
}

constexpr int kFlags[] = {cv::IMREAD_COLOR, cv::IMREAD_UNCHANGED};

TEST(PngDecoderTest, GivesCvImdecodesPixelsForEveryKindOfPng) {
  int compared = 0;
  for (const PngSpec& spec : AllKinds()) {
    const Bytes png = WritePng(spec);
    for (int flags : kFlags) {
      const cv::Mat expected = cv::imdecode(png, flags);
      ASSERT_FALSE(expected.empty()) << Describe(spec);
      const cv::Mat decoded = DecodePng(png.data(), png.size(), flags, "f.png", 1 << 20);
      EXPECT_TRUE(SameImage(decoded, expected))
          << Describe(spec) << ", flags " << flags << ": type " << decoded.type() << " vs "
          << expected.type() << ", " << decoded.size() << " vs " << expected.size();
      ++compared;
    }
  }
  EXPECT_EQ(compared, 2 * static_cast<int>(AllKinds().size()));
}

// The real frames of ../shared/data (a Kinect sequence's 8-bit colour and
// 16-bit depth, the TUM sample), as the frame loader reads them.
TEST(PngDecoderTest, GivesCvImdecodesPixelsForTheSharedFrames) {
  RGBD_REQUIRE_SHARED_DATA(shared);
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(shared)) {
    if (entry.path().extension() == ".png") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  int compared = 0;
  for (std::size_t i = 0; i < files.size(); i += 8) {  // every eighth: 2 s, not 19
    const std::filesystem::path& file = files[i];
    std::ifstream in(file, std::ios::binary);
    const Bytes png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (int flags : kFlags) {
      const cv::Mat decoded =
          DecodePng(png.data(), png.size(), flags, file.string(), 1 << 22);
      EXPECT_TRUE(SameImage(decoded, cv::imdecode(png, flags))) << file;
      ++compared;
    }
  }
  EXPECT_GT(compared, 60);
}

// Chunk i of `png`: its offset and length.
std::vector<std::pair<std::size_t, uint32_t>> Chunks(const Bytes& png) {
  std::vector<std::pair<std::size_t, uint32_t>> chunks;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const uint32_t length = (uint32_t{png[at]} << 24) | (uint32_t{png[at + 1]} << 16) |
                            (uint32_t{png[at + 2]} << 8) | png[at + 3];
    chunks.emplace_back(at, length);
    at += length + 12;
  }
  return chunks;
}

void FixCrc(Bytes& png, std::size_t at, uint32_t length) {
  const uLong crc = crc32(0, png.data() + at + 4, length + 4);
  for (int i = 0; i < 4; ++i) {
    png[at + 8 + length + static_cast<std::size_t>(i)] =
        static_cast<unsigned char>(crc >> (24 - 8 * i));
  }
}

// Damaged files, with their CRCs mended so that the damage reaches the
// inflater and the filters: whenever the decoder returns an image it is
// cv::imdecode's, and whenever it refuses it names the file and writes
// nothing on stderr (libpng would print "libpng error: ...").
TEST(PngDecoderTest, DamagedFilesAreRefusedQuietlyOrDecodedAsOpenCvDoes) {
  cv::RNG rng(20261217);
  int decoded = 0;
  int refused = 0;
  for (const PngSpec& spec : {PngSpec{PNG_COLOR_TYPE_RGB, 8}, PngSpec{PNG_COLOR_TYPE_GRAY, 16},
                              PngSpec{PNG_COLOR_TYPE_PALETTE, 4, true, true},
                              PngSpec{PNG_COLOR_TYPE_RGB_ALPHA, 8, false, false, 0, true}}) {
    const Bytes original = WritePng(spec, 7);
    const auto chunks = Chunks(original);
    for (int trial = 0; trial < 150; ++trial) {
      Bytes png = original;
      const auto [at, length] = chunks[static_cast<std::size_t>(rng.uniform(0, static_cast<int>(chunks.size())))];
      if (length == 0) continue;
      for (int k = rng.uniform(1, 4); k > 0; --k) {
        png[at + 8 + static_cast<std::size_t>(rng.uniform(0, static_cast<int>(length)))] ^=
            static_cast<unsigned char>(rng.uniform(1, 256));
      }
      FixCrc(png, at, length);
      for (int flags : kFlags) {
        testing::internal::CaptureStderr();
        cv::Mat ours;
        std::string error;
        try {
          ours = DecodePng(png.data(), png.size(), flags, "damaged.png", 1 << 20);
        } catch (const DataError& e) {
          error = e.what();
        }
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << Describe(spec);
        if (!error.empty()) {
          EXPECT_EQ(error.rfind("damaged.png: ", 0), 0u) << error;
          ++refused;
          continue;
        }
        testing::internal::CaptureStderr();
        const cv::Mat expected = cv::imdecode(png, flags);
        testing::internal::GetCapturedStderr();
        EXPECT_TRUE(SameImage(ours, expected)) << Describe(spec) << ", trial " << trial;
        ++decoded;
      }
    }
  }
  // Both outcomes are exercised: damage to pixels' filter bytes and samples
  // decodes, damage to the deflate stream mostly does not.
  EXPECT_GT(decoded, 50);
  EXPECT_GT(refused, 50);
}

std::string StructureProblem(const Bytes& png) {
  return PngStructureProblem(png.data(), png.size());
}

TEST(PngDecoderTest, StructureCheckNamesWhatIsWrong) {
  const Bytes png = WritePng({PNG_COLOR_TYPE_RGB, 8, false, false, 0, true});
  EXPECT_EQ(StructureProblem(png), "");
  Bytes trailing = png;
  trailing.insert(trailing.end(), {1, 2, 3});
  EXPECT_EQ(StructureProblem(trailing), "");

  const Bytes cut(png.begin(), png.end() - 5);
  EXPECT_NE(StructureProblem(cut).find("truncated PNG"), std::string::npos);
  EXPECT_NE(StructureProblem(cut).find("IEND"), std::string::npos);

  // A text chunk declaring 990 MB in a small file, as a fuzzer found: libpng
  // would allocate the 990 MB before reading.
  Bytes huge = png;
  const auto chunks = Chunks(png);
  const std::size_t text_at = chunks[1].first;
  ASSERT_EQ(std::string(png.begin() + static_cast<long>(text_at) + 4,
                        png.begin() + static_cast<long>(text_at) + 8),
            "tEXt");
  const uint32_t declared = 989855781;
  for (int i = 0; i < 4; ++i) {
    huge[text_at + static_cast<std::size_t>(i)] =
        static_cast<unsigned char>(declared >> (24 - 8 * i));
  }
  const std::string problem = StructureProblem(huge);
  EXPECT_NE(problem.find("chunk tEXt at byte " + std::to_string(text_at) + " declares " +
                         std::to_string(declared) + " bytes"),
            std::string::npos)
      << problem;
  EXPECT_THROW(DecodePng(huge.data(), huge.size(), cv::IMREAD_COLOR, "h.png", 1 << 20), DataError);

  Bytes bad_type = png;
  bad_type[text_at + 5] = '1';
  EXPECT_NE(StructureProblem(bad_type).find("not four letters"), std::string::npos);

  Bytes no_ihdr = png;
  no_ihdr[12] = 'X';
  EXPECT_NE(StructureProblem(no_ihdr).find("the first chunk is XHDR, not IHDR"),
            std::string::npos)
      << StructureProblem(no_ihdr);

  Bytes not_png = png;
  not_png[1] = 'Q';
  EXPECT_EQ(StructureProblem(not_png), "not a PNG file: no PNG signature");
}

TEST(PngDecoderTest, RefusesFlagsItDoesNotImplement) {
  const Bytes png = WritePng({PNG_COLOR_TYPE_GRAY, 8});
  EXPECT_THROW(DecodePng(png.data(), png.size(), cv::IMREAD_GRAYSCALE, "g.png", 1 << 20),
               std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
