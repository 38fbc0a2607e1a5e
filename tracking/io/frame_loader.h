#pragma once

#include <cstdint>
#include <filesystem>

#include <opencv2/core.hpp>

#include "tracking/core/rgbd_frame.h"
#include "tracking/io/sequence_info.h"

namespace rgbd::tracking {

// Reads and decodes frame `index` of `info` from disk. Throws DataError naming
// the file when an image is missing, truncated or unreadable, when the depth is
// not 16-bit single-channel, or when colour and depth sizes disagree with each
// other or with the sequence's intrinsics (the readers set the intrinsics'
// size: frames.json / 640x480 for PTB, the calibration for TUM, the first
// colour image for VOT), checked on the image headers before decoding, or
// when a file lies outside info.dir (RequireInSequence; not checked when
// info.dir is empty). Throws std::out_of_range for a bad index.
RgbdFrame LoadFrame(const SequenceInfo& info, int index);

// Only the depth of frame `index` (CV_16UC1 millimetres), for what reads no
// colour (the depth-consistency check of a camera trajectory): the depth
// checks of LoadFrame, and its size must be the intrinsics'. Throws
// DataError naming the file and std::out_of_range for a bad index.
cv::Mat LoadDepth(const SequenceInfo& info, int index);

// The largest image file and image that are read: a frame of the datasets
// is well under 1 MB and 1280x720; the caps keep a hostile frame (a symlink
// to /dev/zero, a small PNG declaring 20000x20000) from taking gigabytes.
constexpr std::uintmax_t kMaxImageFileBytes = 64u << 20;
constexpr int64_t kMaxImagePixels = int64_t{1} << 25;

// Reads an image file as cv::imdecode would with `flags` (cv::IMREAD_*; read
// with IMREAD_COLOR or IMREAD_UNCHANGED, as frames are, a PNG is decoded by
// png_decoder.h and a JPEG by jpeg_decoder.h: the same pixels, errors as
// DataError, nothing on stderr, bounded allocations), refusing what would
// give a silently wrong image: a missing or empty file, a PNG that ends
// before its IEND chunk or whose chunks overrun the file, a JPEG that ends
// before its EOI marker or whose data is damaged (the decoders fill the
// missing or undecodable rows in and succeed), or bytes that do not decode. Also refuses, before reading or decoding, what
// is not a regular file under kMaxImageFileBytes (a FIFO would hang, a device
// be read forever), anything but PNG and JPEG, and a header declaring more
// than kMaxImagePixels. Throws DataError naming the file.
cv::Mat ReadImageFile(const std::filesystem::path& file, int flags);

// Throws DataError naming `file` when, once ".." and symlinks are resolved,
// it lies outside the sequence folder `dir`: a sequence from the internet
// must not make the tool read elsewhere.
void RequireInSequence(const std::filesystem::path& file,
                       const std::filesystem::path& dir);

}  // namespace rgbd::tracking
