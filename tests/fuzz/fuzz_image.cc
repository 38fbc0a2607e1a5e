// A frame's image file: the header checks written for this project (PNG
// signature, IHDR, IEND; JPEG markers up to the frame header; the declared
// size) before OpenCV's decoder sees the bytes.
#include <opencv2/imgcodecs.hpp>

#include "tests/fuzz/fuzz_support.h"
#include "tracking/io/frame_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace rgbd;
  const std::filesystem::path file = fuzz::FreshFolder("image") / "frame.png";
  fuzz::WriteFile(file, std::string(reinterpret_cast<const char*>(data), size));
  fuzz::Expect([&] { tracking::ReadImageFile(file, cv::IMREAD_UNCHANGED); });
  return 0;
}
