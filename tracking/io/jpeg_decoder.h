#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace rgbd::tracking {

// JPEG decoding for the frames of users' sequences, with libjpeg(-turbo)
// directly instead of through cv::imdecode. The pixels are the ones
// cv::imdecode gives (OpenCV 4.6's JPEG decoder: the same output colour
// spaces, the Exif orientation for colour reads), but:
//  - damaged data is refused, not decoded: libjpeg reports "Corrupt JPEG
//    data: premature end of data segment" or "bad Huffman code" as a
//    warning on stderr and fills the rest of the image in grey, which
//    OpenCV returns as a good frame; here those warnings are a DataError
//    naming the file, and so are extraneous bytes before a marker (left
//    over when a damaged scan ends early). Warnings that leave the pixels
//    right (an unknown JFIF revision or Adobe transform, a bad ICC marker,
//    SOS parameters of a progressive file in a sequential one) are dropped,
//    as the ones refused are, from stderr;
//  - a progressive file may not have more than kMaxJpegScans scans (each
//    scan of a hostile file can make the decoder walk the whole image);
//  - only the Exif block is kept of the markers.
// Four-component (CMYK) files, which no RGBD camera writes, are left to
// cv::imdecode.
constexpr int kMaxJpegScans = 256;

// `flags` is cv::IMREAD_COLOR (8-bit BGR, grey expanded, turned as the Exif
// orientation says) or cv::IMREAD_UNCHANGED (1 or 3 channels as in the
// file); anything else throws std::invalid_argument. Throws DataError naming
// `file` for bytes that do not decode cleanly or an image of more than
// `max_pixels`.
cv::Mat DecodeJpeg(const unsigned char* data,
                   std::size_t size,
                   int flags,
                   const std::string& file,
                   int64_t max_pixels);

}  // namespace rgbd::tracking
