#include "tracking/io/frame_loader.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "tracking/core/data_error.h"
#include "tracking/io/depth_codec.h"

namespace rgbd::tracking {
namespace {

using Bytes = std::vector<uchar>;

constexpr std::array<uchar, 8> kPngSignature = {
    0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
// The whole IEND chunk: zero length, type, CRC. It is always the last chunk.
constexpr std::array<uchar, 12> kPngEnd = {
    0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};

bool StartsWith(const Bytes& bytes, const uchar* prefix, std::size_t n) {
  return bytes.size() >= n && std::equal(prefix, prefix + n, bytes.begin());
}

// Trailing bytes after IEND are tolerated (decoders ignore them); a file cut
// short cannot hold these 12 bytes with their CRC except by vanishing chance.
bool HasPngEnd(const Bytes& bytes) {
  const std::size_t tail = std::min<std::size_t>(bytes.size(), 4096);
  const auto begin = bytes.end() - static_cast<std::ptrdiff_t>(tail);
  return std::search(begin, bytes.end(), kPngEnd.begin(), kPngEnd.end()) != bytes.end();
}

bool EndsWith(const Bytes& bytes, std::size_t size, const uchar* suffix, std::size_t n) {
  return size >= n && std::equal(suffix, suffix + n, bytes.begin() + (size - n));
}

// Why the bytes are cut short, or "" when they are complete.
std::string TruncationProblem(const Bytes& bytes) {
  if (StartsWith(bytes, kPngSignature.data(), kPngSignature.size())) {
    if (!HasPngEnd(bytes)) {
      return "truncated PNG: the file ends before its IEND chunk";
    }
    return "";
  }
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
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::error_code ec;
    const bool exists = std::filesystem::exists(file, ec);
    throw DataError(file.string(), exists ? "cannot open image" : "image file not found");
  }
  Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw DataError(file.string(), "cannot read image");
  return bytes;
}

std::string SizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::string SizeText(const cv::Mat& image) { return SizeText(image.cols, image.rows); }

void CheckDepth(const cv::Mat& raw, const std::filesystem::path& file) {
  if (raw.type() == CV_16UC1) return;
  const int bits = raw.depth() == CV_8U ? 8 : raw.depth() == CV_16U ? 16 : 32;
  throw DataError(file.string(),
                  "depth image is " + std::to_string(bits) + "-bit with " +
                      std::to_string(raw.channels()) +
                      " channel(s); depth must be a 16-bit single-channel PNG");
}

void CheckSizes(const cv::Mat& color,
                const cv::Mat& depth,
                const FrameFiles& files,
                const Intrinsics& camera) {
  if (color.size() != depth.size()) {
    throw DataError(files.depth.string(),
                    "depth image is " + SizeText(depth) + " but the colour image " +
                        files.color.filename().string() + " is " + SizeText(color));
  }
  if (color.cols != camera.width || color.rows != camera.height) {
    throw DataError(files.color.string(),
                    "image is " + SizeText(color) + " but the sequence's camera is " +
                        SizeText(camera.width, camera.height));
  }
}

}  // namespace

cv::Mat ReadImageFile(const std::filesystem::path& file, int flags) {
  const Bytes bytes = ReadBytes(file);
  if (bytes.empty()) throw DataError(file.string(), "empty image file");
  if (const std::string problem = TruncationProblem(bytes); !problem.empty()) {
    throw DataError(file.string(), problem);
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
  frame.color = ReadImageFile(files.color, cv::IMREAD_COLOR);
  const cv::Mat raw = ReadImageFile(files.depth, cv::IMREAD_UNCHANGED);
  CheckDepth(raw, files.depth);
  CheckSizes(frame.color, raw, files, info.camera);
  frame.depth = DecodeDepth(raw, info.depth_encoding);
  return frame;
}

}  // namespace rgbd::tracking
