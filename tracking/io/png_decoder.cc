#include "tracking/io/png_decoder.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tracking/core/data_error.h"
#include "tracking/io/exif_orientation.h"

namespace rgbd::tracking {
namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr uint32_t kMaxChunkLength = 0x7FFFFFFFu;  // the PNG specification's
// Caps on what libpng keeps of ancillary chunks; with all of them but tRNS
// skipped these are a second line only.
constexpr png_alloc_size_t kMaxAncillaryChunkBytes = 1u << 20;
constexpr png_uint_32 kMaxCachedChunks = 64;

uint32_t BigEndian32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

bool IsLetter(unsigned char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

std::string ChunkName(const unsigned char* type) {
  std::string name;
  for (int i = 0; i < 4; ++i) {
    const unsigned char c = type[i];
    if (IsLetter(c)) {
      name += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      name += hex;
    }
  }
  return name;
}

// What libpng's callbacks see: the bytes, the read position and the first
// error message. Plain data only, as libpng leaves through longjmp.
struct Source {
  const unsigned char* data;
  std::size_t size;
  std::size_t at;
  char error[200];
};

void OnError(png_structp png, png_const_charp message) {
  auto* source = static_cast<Source*>(png_get_error_ptr(png));
  if (source->error[0] == '\0') {
    std::snprintf(source->error, sizeof source->error, "%s", message ? message : "");
  }
  png_longjmp(png, 1);
}

// Warnings (a bad CRC in a skipped chunk, an unknown sRGB profile) do not
// change the pixels and are not worth a line on the user's terminal.
void OnWarning(png_structp, png_const_charp) {}

void OnRead(png_structp png, png_bytep out, png_size_t n) {
  auto* source = static_cast<Source*>(png_get_io_ptr(png));
  if (n > source->size - source->at) {
    png_error(png, "the file ends inside a chunk");
  }
  std::memcpy(out, source->data + source->at, n);
  source->at += n;
}

// The two stages that may longjmp back here hold no object with a
// destructor (a longjmp across one is undefined behaviour): the image and
// its row pointers are made between them.
bool ReadInfo(png_structp png, png_infop info) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  return true;
}

// OpenCV 4.6's PngDecoder::readData, transformation by transformation, for
// an output of `channels` channels (1, 3 or 4) of 8 or 16 bits.
bool ReadPixels(png_structp png,
                png_infop info,
                png_bytepp rows,
                int channels,
                bool eight_bit,
                png_size_t row_bytes) {
  if (setjmp(png_jmpbuf(png))) return false;
  const int bit_depth = png_get_bit_depth(png, info);
  const int color_type = png_get_color_type(png, info);
  const bool color = channels > 1;
  if (eight_bit && bit_depth == 16) {
    png_set_strip_16(png);
  } else {
    png_set_swap(png);  // PNG's 16-bit samples are big-endian; x86 is not
  }
  if (channels < 4) {
    png_set_strip_alpha(png);
  } else {
    png_set_tRNS_to_alpha(png);
  }
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((color_type & PNG_COLOR_MASK_COLOR) == 0 && bit_depth < 8) {
    png_set_expand_gray_1_2_4_to_8(png);
  }
  if ((color_type & PNG_COLOR_MASK_COLOR) != 0 && color) {
    png_set_bgr(png);
  } else if (color) {
    png_set_gray_to_rgb(png);
  } else {
    png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) > row_bytes) {
    png_error(png, "rows wider than the image's type");
  }
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

// The type cv::imdecode(IMREAD_UNCHANGED) gives (OpenCV 4.6's readHeader).
int UnchangedType(png_structp png, png_infop info) {
  const int bit_depth = png_get_bit_depth(png, info);
  int channels = 1;
  switch (png_get_color_type(png, info)) {
    case PNG_COLOR_TYPE_RGB:
    case PNG_COLOR_TYPE_PALETTE: {
      png_bytep trans = nullptr;
      int num_trans = 0;
      png_color_16p values = nullptr;
      png_get_tRNS(png, info, &trans, &num_trans, &values);
      channels = num_trans > 0 ? 4 : 3;
      break;
    }
    case PNG_COLOR_TYPE_GRAY_ALPHA:
    case PNG_COLOR_TYPE_RGB_ALPHA:
      channels = 4;
      break;
    default:
      channels = 1;
  }
  return CV_MAKETYPE(bit_depth == 16 ? CV_16U : CV_8U, channels);
}

class ReadStruct {
 public:
  explicit ReadStruct(Source* source)
      : png_(png_create_read_struct(PNG_LIBPNG_VER_STRING, source, OnError, OnWarning)),
        info_(png_ ? png_create_info_struct(png_) : nullptr) {}
  ~ReadStruct() {
    if (png_) png_destroy_read_struct(&png_, info_ ? &info_ : nullptr, nullptr);
  }
  ReadStruct(const ReadStruct&) = delete;
  ReadStruct& operator=(const ReadStruct&) = delete;

  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_;
  png_infop info_;
};

[[noreturn]] void Fail(const std::string& file, const Source& source) {
  throw DataError(file, std::string("cannot decode PNG: ") +
                            (source.error[0] ? source.error : "libpng failed"));
}

}  // namespace

bool HasPngSignature(const unsigned char* data, std::size_t size) {
  return size >= sizeof kSignature && std::memcmp(data, kSignature, sizeof kSignature) == 0;
}

std::string PngStructureProblem(const unsigned char* data, std::size_t size) {
  if (!HasPngSignature(data, size)) {
    return "not a PNG file: no PNG signature";
  }
  std::size_t at = sizeof kSignature;
  bool first = true;
  while (true) {
    if (size - at < 8) {
      return "truncated PNG: the file ends before its IEND chunk";
    }
    const uint32_t length = BigEndian32(data + at);
    const unsigned char* type = data + at + 4;
    if (!IsLetter(type[0]) || !IsLetter(type[1]) || !IsLetter(type[2]) || !IsLetter(type[3])) {
      return "malformed PNG: the chunk at byte " + std::to_string(at) + " has type '" +
             ChunkName(type) + "', not four letters";
    }
    const std::string name = ChunkName(type);
    if (first && name != "IHDR") {
      return "malformed PNG: the first chunk is " + name + ", not IHDR";
    }
    first = false;
    if (length > kMaxChunkLength) {
      return "malformed PNG: chunk " + name + " at byte " + std::to_string(at) +
             " declares " + std::to_string(length) + " bytes, more than PNG allows";
    }
    if (uint64_t{length} + 12 > size - at) {
      return "truncated PNG: chunk " + name + " at byte " + std::to_string(at) +
             " declares " + std::to_string(length) + " bytes but the file has " +
             std::to_string(size - at - 8) + " left; it ends before its IEND chunk";
    }
    at += std::size_t{length} + 12;
    if (name == "IEND") return "";
  }
}

cv::Mat DecodePng(const unsigned char* data,
                  std::size_t size,
                  int flags,
                  const std::string& file,
                  int64_t max_pixels) {
  if (flags != cv::IMREAD_COLOR && flags != cv::IMREAD_UNCHANGED) {
    throw std::invalid_argument("DecodePng: flags must be IMREAD_COLOR or IMREAD_UNCHANGED");
  }
  if (const std::string problem = PngStructureProblem(data, size); !problem.empty()) {
    throw DataError(file, problem);
  }
  Source source{data, size, 0, {}};
  ReadStruct read(&source);
  if (!read.png() || !read.info()) throw DataError(file, "cannot decode PNG: out of memory");
  png_structp png = read.png();
  png_set_read_fn(png, &source, OnRead);
  // Skips every chunk but IHDR, PLTE, tRNS, IDAT and IEND, and eXIf.
  png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, nullptr, -1);
  const png_byte exif_chunk[] = {'e', 'X', 'I', 'f', '\0'};
  png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_AS_DEFAULT, exif_chunk, 1);
  png_set_user_limits(png, 1u << 30, 1u << 30);  // the caller bounds the product
  png_set_chunk_cache_max(png, kMaxCachedChunks);
  png_set_chunk_malloc_max(png, kMaxAncillaryChunkBytes);

  if (!ReadInfo(png, read.info())) Fail(file, source);
  const png_uint_32 width = png_get_image_width(png, read.info());
  const png_uint_32 height = png_get_image_height(png, read.info());
  if (int64_t{width} * height > max_pixels) {
    throw DataError(file, "PNG declares " + std::to_string(width) + "x" +
                              std::to_string(height) + ", more than the " +
                              std::to_string(max_pixels) + " pixels read; refused");
  }
  int orientation = 1;
  png_bytep exif = nullptr;
  png_uint_32 exif_size = 0;
  if (flags == cv::IMREAD_COLOR && png_get_eXIf_1(png, read.info(), &exif_size, &exif) != 0 &&
      exif != nullptr) {
    orientation = ExifOrientation(exif, exif_size);
  }
  const int type = flags == cv::IMREAD_COLOR ? CV_8UC3 : UnchangedType(png, read.info());
  cv::Mat image(static_cast<int>(height), static_cast<int>(width), type);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y) rows[static_cast<std::size_t>(y)] = image.ptr(y);
  if (!ReadPixels(png, read.info(), rows.data(), image.channels(), image.depth() == CV_8U,
                  image.cols * image.elemSize())) {
    Fail(file, source);
  }
  ApplyExifOrientation(image, orientation);
  return image;
}

}  // namespace rgbd::tracking
