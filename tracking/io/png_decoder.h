#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace rgbd::tracking {

// PNG decoding for the frames of users' sequences, with libpng directly
// instead of through cv::imdecode. The pixels are the ones cv::imdecode gives
// (OpenCV 4.6's PNG decoder: the same libpng transformations in the same
// order), but:
//  - libpng's errors and warnings ("libpng error: IDAT: invalid distance
//    code") become a DataError naming the file instead of lines on stderr;
//  - what a hostile file can make libpng allocate is bounded: every
//    ancillary chunk but tRNS and eXIf is skipped unread (none changes the
//    pixels OpenCV returns: it applies no gamma, background or bit shift),
//    and chunk sizes and counts are capped;
//  - the chunk structure is checked first (PngStructureProblem), so a chunk
//    declaring more bytes than the file holds is refused before libpng
//    allocates for it.

// `flags` is cv::IMREAD_COLOR (8-bit BGR, alpha dropped, 16 bits cut to 8,
// grey expanded) or cv::IMREAD_UNCHANGED (the file's channels: 1, 3 or 4 in
// BGR(A) order, 8 or 16 bits); anything else throws std::invalid_argument.
// As cv::imdecode, IMREAD_COLOR turns the image as an eXIf chunk's
// orientation says. Throws DataError naming `file` for bytes that are not a
// well-formed PNG or an image of more than `max_pixels`.
cv::Mat DecodePng(const unsigned char* data,
                  std::size_t size,
                  int flags,
                  const std::string& file,
                  int64_t max_pixels);

// Whether `data` starts with the PNG signature.
bool HasPngSignature(const unsigned char* data, std::size_t size);

// Why `data` is not a structurally sound PNG, or "" when it is: the
// signature, IHDR as the first chunk, each chunk's length within the file
// and the PNG limit of 2^31 - 1, chunk types of four letters, and an IEND
// chunk (bytes after it are tolerated, as decoders ignore them). A file cut
// short gets a message containing "truncated PNG". Does not check CRCs or
// decode anything.
std::string PngStructureProblem(const unsigned char* data, std::size_t size);

}  // namespace rgbd::tracking
