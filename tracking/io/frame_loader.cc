#include "tracking/io/frame_loader.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "tracking/core/data_error.h"
#include "tracking/core/text_io.h"
#include "tracking/io/depth_codec.h"
#include "tracking/io/jpeg_decoder.h"
#include "tracking/io/png_decoder.h"

namespace rgbd::tracking {
namespace {

using Bytes = std::vector<uchar>;

bool StartsWith(const Bytes& bytes, const uchar* prefix, std::size_t n) {
  return bytes.size() >= n && std::equal(prefix, prefix + n, bytes.begin());
}

bool IsPng(const Bytes& bytes) { return HasPngSignature(bytes.data(), bytes.size()); }

bool EndsWith(const Bytes& bytes, std::size_t size, const uchar* suffix, std::size_t n) {
  return size >= n && std::equal(suffix, suffix + n, bytes.begin() + (size - n));
}

// Why the bytes are cut short or, for a PNG, their chunks malformed; "" when
// they are sound. The decoders would fill the missing rows of a truncated
// file in and succeed.
std::string StructureProblem(const Bytes& bytes) {
  if (IsPng(bytes)) return PngStructureProblem(bytes.data(), bytes.size());
  const uchar jpeg_start[] = {0xFF, 0xD8};
  if (StartsWith(bytes, jpeg_start, 2)) {
    // Some writers pad JPEG files with zeros after the end marker.
    std::size_t size = bytes.size();
    while (size > 2 && bytes[size - 1] == 0) --size;
    const uchar jpeg_end[] = {0xFF, 0xD9};
    if (!EndsWith(bytes, size, jpeg_end, 2)) {
      return "truncated JPEG: the file ends before its end-of-image marker";
    }
  }
  return "";
}

Bytes ReadBytes(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) {
    throw DataError(file.string(), "image file not found");
  }
  // Checked before the open: opening a FIFO blocks until a writer comes.
  if (std::filesystem::is_directory(status)) {
    throw DataError(file.string(), "is a folder, not an image file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw DataError(file.string(),
                    "is not a regular file (a FIFO, socket or device); frames must be "
                    "image files");
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size > kMaxImageFileBytes) {
    throw DataError(file.string(),
                    "image file larger than " +
                        std::to_string(kMaxImageFileBytes >> 20) + " MB; refused");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DataError(file.string(), "cannot open image");
  // One byte more than the cap tells a file that grew since the check.
  Bytes bytes(static_cast<std::size_t>(size) + 1);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (in.bad()) throw DataError(file.string(), "cannot read image");
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (bytes.size() > size) {
    throw DataError(file.string(), "image file changed while it was read");
  }
  return bytes;
}

uint32_t BigEndian(const Bytes& bytes, std::size_t at, int n) {
  uint32_t value = 0;
  for (int i = 0; i < n; ++i) value = (value << 8) | bytes[at + static_cast<std::size_t>(i)];
  return value;
}

// The size a PNG's IHDR or a JPEG's SOF declares, read before decoding;
// empty when the bytes are neither or the header is malformed.
std::optional<cv::Size> DeclaredSize(const Bytes& bytes) {
  if (IsPng(bytes)) {
    // IHDR is always the first chunk: length 13, "IHDR", width, height, ...
    const uchar ihdr[] = {'I', 'H', 'D', 'R'};
    if (bytes.size() < 33 || BigEndian(bytes, 8, 4) != 13 ||
        !std::equal(ihdr, ihdr + 4, bytes.begin() + 12)) {
      return std::nullopt;
    }
    const uint32_t width = BigEndian(bytes, 16, 4);
    const uint32_t height = BigEndian(bytes, 20, 4);
    if (width > 1u << 30 || height > 1u << 30) return std::nullopt;
    return cv::Size(static_cast<int>(width), static_cast<int>(height));
  }
  if (bytes.size() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) return std::nullopt;
  // JPEG: marker segments FF xx [length(2) ...] up to the frame header.
  std::size_t at = 2;
  while (at + 4 <= bytes.size()) {
    if (bytes[at] != 0xFF) return std::nullopt;
    const uchar marker = bytes[at + 1];
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length
      at += 2;
      continue;
    }
    const std::size_t length = BigEndian(bytes, at + 2, 2);
    const bool frame_header = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 &&
                              marker != 0xC8 && marker != 0xCC;
    if (frame_header) {
      // length(2) precision(1) height(2) width(2)
      if (at + 9 > bytes.size()) return std::nullopt;
      return cv::Size(static_cast<int>(BigEndian(bytes, at + 7, 2)),
                      static_cast<int>(BigEndian(bytes, at + 5, 2)));
    }
    if (marker == 0xDA || length < 2) return std::nullopt;  // scan before any frame
    at += 2 + length;
  }
  return std::nullopt;
}

std::string SizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::string SizeText(const cv::Mat& image) { return SizeText(image.cols, image.rows); }

void CheckDepth(const cv::Mat& raw, const std::filesystem::path& file) {
  if (raw.type() == CV_16UC1) return;
  const int bits = raw.depth() == CV_8U ? 8 : raw.depth() == CV_16U ? 16 : 32;
  // OpenCV reads grey with alpha as four channels.
  const int channels = raw.channels();
  const std::string kind = channels == 1   ? "grey"
                           : channels == 3 ? "colour"
                           : channels == 4 ? "colour or grey with alpha (4 channels)"
                                           : std::to_string(channels) + " channels";
  throw DataError(file.string(),
                  "depth image is " + std::to_string(bits) + "-bit " + kind +
                      "; depth must be a 16-bit single-channel (grey) PNG");
}

std::string DepthSizeProblem(const cv::Size& depth,
                             const cv::Mat& color,
                             const FrameFiles& files) {
  return "depth image is " + SizeText(depth.width, depth.height) +
         " but the colour image " + files.color.filename().string() + " is " +
         SizeText(color);
}

std::string CameraSizeProblem(const cv::Size& color, const Intrinsics& camera) {
  return "image is " + SizeText(color.width, color.height) +
         " but the sequence's camera is " + SizeText(camera.width, camera.height);
}

void CheckSizes(const cv::Mat& color,
                const cv::Mat& depth,
                const FrameFiles& files,
                const Intrinsics& camera) {
  if (color.size() != depth.size()) {
    throw DataError(files.depth.string(), DepthSizeProblem(depth.size(), color, files));
  }
  if (color.cols != camera.width || color.rows != camera.height) {
    throw DataError(files.color.string(), CameraSizeProblem(color.size(), camera));
  }
}

// ReadImageFile with `check_size` called on the declared size before the
// decode, to refuse an image of the wrong size without decoding it.
cv::Mat ReadImage(const std::filesystem::path& file,
                  int flags,
                  const std::function<void(const cv::Size&)>& check_size) {
  const Bytes bytes = ReadBytes(file);
  if (bytes.empty()) throw DataError(file.string(), "empty image file");
  if (const std::string problem = StructureProblem(bytes); !problem.empty()) {
    throw DataError(file.string(), problem);
  }
  // Only PNG and JPEG are frames; OpenCV's other decoders are not reached by
  // a file that merely claims an image extension.
  const std::optional<cv::Size> size = DeclaredSize(bytes);
  if (!size) {
    throw DataError(file.string(),
                    "cannot decode image: not a PNG or JPEG file, or its header is "
                    "malformed");
  }
  if (size->width <= 0 || size->height <= 0) {
    throw DataError(file.string(), "image header declares " +
                                       SizeText(size->width, size->height) +
                                       ", an image without pixels; refused");
  }
  if (int64_t{size->width} * size->height > kMaxImagePixels) {
    throw DataError(file.string(),
                    "image header declares " + SizeText(size->width, size->height) +
                        ", more than the " + std::to_string(kMaxImagePixels >> 20) +
                        " megapixels read; refused without decoding");
  }
  if (check_size) check_size(*size);
  if (flags == cv::IMREAD_COLOR || flags == cv::IMREAD_UNCHANGED) {
    if (IsPng(bytes)) {
      return DecodePng(bytes.data(), bytes.size(), flags, file.string(), kMaxImagePixels);
    }
    return DecodeJpeg(bytes.data(), bytes.size(), flags, file.string(), kMaxImagePixels);
  }
  cv::Mat image;
  try {
    image = cv::imdecode(bytes, flags);
  } catch (const cv::Exception& e) {
    throw DataError(file.string(), std::string("cannot decode image: ") + e.what());
  }
  if (image.empty()) throw DataError(file.string(), "cannot decode image");
  return image;
}

// A JPEG's EXIF orientation may turn the decoded image; the exact size is
// checked again after decoding.
bool SameSizeMaybeTurned(const cv::Size& declared, int width, int height) {
  return (declared.width == width && declared.height == height) ||
         (declared.width == height && declared.height == width);
}

}  // namespace

cv::Mat LoadDepth(const SequenceInfo& info, int index) {
  if (index < 0 || index >= info.Length()) {
    throw std::out_of_range("LoadDepth: frame " + std::to_string(index) + " of " +
                            std::to_string(info.Length()));
  }
  const FrameFiles& files = info.frames[static_cast<std::size_t>(index)];
  if (!info.dir.empty()) RequireInSequence(files.depth, info.dir);
  const Intrinsics& camera = info.camera;
  const cv::Mat raw = ReadImage(files.depth, cv::IMREAD_UNCHANGED, [&](const cv::Size& size) {
    if (size.width != camera.width || size.height != camera.height) {
      throw DataError(files.depth.string(), CameraSizeProblem(size, camera));
    }
  });
  CheckDepth(raw, files.depth);
  if (raw.cols != camera.width || raw.rows != camera.height) {
    throw DataError(files.depth.string(), CameraSizeProblem(raw.size(), camera));
  }
  return DecodeDepth(raw, info.depth_encoding);
}

cv::Mat ReadImageFile(const std::filesystem::path& file, int flags) {
  return ReadImage(file, flags, nullptr);
}

void RequireInSequence(const std::filesystem::path& file,
                       const std::filesystem::path& dir) {
  if (!IsInsideFolder(file, dir)) {
    // A symlink loop does not resolve at all: say so, not "outside".
    const std::string problem = NotAFileProblem(file);
    if (problem.find("symlink") != std::string::npos) {
      throw DataError(file.string(), problem + "; refused");
    }
    throw DataError(file.string(),
                    "lies outside the sequence folder " + dir.string() +
                        " once symlinks are resolved; refused");
  }
}

RgbdFrame LoadFrame(const SequenceInfo& info, int index) {
  if (index < 0 || index >= info.Length()) {
    throw std::out_of_range("LoadFrame: frame " + std::to_string(index) + " of " +
                            std::to_string(info.Length()));
  }
  const FrameFiles& files = info.frames[static_cast<std::size_t>(index)];
  RgbdFrame frame;
  frame.index = index;
  frame.camera = info.camera;
  frame.color_timestamp_us = files.color_timestamp_us;
  frame.depth_timestamp_us = files.depth_timestamp_us;
  if (!info.dir.empty()) {
    RequireInSequence(files.color, info.dir);
    RequireInSequence(files.depth, info.dir);
  }
  const Intrinsics& camera = info.camera;
  frame.color = ReadImage(files.color, cv::IMREAD_COLOR, [&](const cv::Size& size) {
    if (!SameSizeMaybeTurned(size, camera.width, camera.height)) {
      throw DataError(files.color.string(), CameraSizeProblem(size, camera));
    }
  });
  const cv::Mat raw = ReadImage(files.depth, cv::IMREAD_UNCHANGED, [&](const cv::Size& size) {
    if (!SameSizeMaybeTurned(size, frame.color.cols, frame.color.rows)) {
      throw DataError(files.depth.string(), DepthSizeProblem(size, frame.color, files));
    }
  });
  CheckDepth(raw, files.depth);
  CheckSizes(frame.color, raw, files, info.camera);
  frame.depth = DecodeDepth(raw, info.depth_encoding);
  return frame;
}

}  // namespace rgbd::tracking
