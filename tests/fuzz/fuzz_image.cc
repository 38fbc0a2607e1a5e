// A frame's image file: the header checks written for this project (PNG
// chunk structure; JPEG markers up to the frame header; the declared size),
// then the decoders of png_decoder.h and jpeg_decoder.h (libpng and libjpeg
// with their errors and warnings caught and their allocations bounded), read
// as colour frames and as depth frames are.
#include <opencv2/imgcodecs.hpp>

#include "tests/fuzz/fuzz_support.h"
#include "tracking/io/frame_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace rgbd;
  const std::filesystem::path file = fuzz::FreshFolder("image") / "frame.png";
  fuzz::WriteFile(file, std::string(reinterpret_cast<const char*>(data), size));
  fuzz::Expect([&] { tracking::ReadImageFile(file, cv::IMREAD_UNCHANGED); });
  fuzz::Expect([&] { tracking::ReadImageFile(file, cv::IMREAD_COLOR); });
  return 0;
}
