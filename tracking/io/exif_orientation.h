#pragma once

#include <cstddef>

#include <opencv2/core.hpp>

namespace rgbd::tracking {

// The orientation (1 to 8, TIFF's tag 0x0112) an Exif block gives, starting
// at its TIFF header ("II" or "MM"); 1 when it gives none or is malformed.
// Reads only within [exif, exif + size).
int ExifOrientation(const unsigned char* exif, std::size_t size);

// Turns `image` upright as cv::imdecode does for an orientation (OpenCV's
// ApplyExifOrientation): 2-4 flip, 5-8 transpose and flip; 1 and anything
// else leave it.
void ApplyExifOrientation(cv::Mat& image, int orientation);

}  // namespace rgbd::tracking
