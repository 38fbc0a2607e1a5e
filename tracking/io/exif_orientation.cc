#include "tracking/io/exif_orientation.h"

#include <cstdint>

namespace rgbd::tracking {

int ExifOrientation(const unsigned char* exif, std::size_t size) {
  // TIFF: "II" or "MM", 42, the offset of the first IFD; an IFD is a count
  // and 12-byte entries: tag, type, count, value.
  if (exif == nullptr || size < 8) return 1;
  const bool big = exif[0] == 'M' && exif[1] == 'M';
  if (!big && !(exif[0] == 'I' && exif[1] == 'I')) return 1;
  const auto u16 = [&](std::size_t at) -> unsigned {
    return big ? (unsigned{exif[at]} << 8) | exif[at + 1]
               : (unsigned{exif[at + 1]} << 8) | exif[at];
  };
  const auto u32 = [&](std::size_t at) -> uint32_t {
    return big ? (uint32_t{u16(at)} << 16) | u16(at + 2)
               : (uint32_t{u16(at + 2)} << 16) | u16(at);
  };
  if (u16(2) != 42) return 1;
  const uint32_t ifd = u32(4);
  if (ifd > size || size - ifd < 2) return 1;
  const unsigned entries = u16(ifd);
  for (unsigned i = 0; i < entries; ++i) {
    const std::size_t at = std::size_t{ifd} + 2 + 12 * std::size_t{i};
    if (at + 12 > size) return 1;
    if (u16(at) == 0x0112) {
      const unsigned value = u16(at + 8);
      return u16(at + 2) == 3 && value >= 1 && value <= 8 ? static_cast<int>(value) : 1;
    }
  }
  return 1;
}

void ApplyExifOrientation(cv::Mat& image, int orientation) {
  if (orientation >= 5 && orientation <= 8) cv::transpose(image, image);
  switch (orientation) {
    case 2: case 6: cv::flip(image, image, 1); break;
    case 3: case 7: cv::flip(image, image, -1); break;
    case 4: case 8: cv::flip(image, image, 0); break;
    default: break;
  }
}

}  // namespace rgbd::tracking
