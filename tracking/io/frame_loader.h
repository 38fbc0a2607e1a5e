#pragma once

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
// colour image for VOT). Throws std::out_of_range for a bad index.
RgbdFrame LoadFrame(const SequenceInfo& info, int index);

// Reads an image file with cv::imdecode `flags` (cv::IMREAD_*), refusing
// what would give a silently wrong image: a missing or empty file, a PNG that
// ends before its IEND chunk or a JPEG that ends before its EOI marker (the
// decoders fill the missing rows of such truncated files in and succeed), or
// bytes that do not decode. Throws DataError naming the file.
cv::Mat ReadImageFile(const std::filesystem::path& file, int flags);

}  // namespace rgbd::tracking
