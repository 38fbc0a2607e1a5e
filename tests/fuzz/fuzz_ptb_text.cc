// One text file read as PTB ground truth, init.txt and a results file.
#include "tests/fuzz/fuzz_support.h"
#include "tracking/io/ptb_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace rgbd;
  const std::filesystem::path file = fuzz::FreshFolder("text") / "seq.txt";
  fuzz::WriteFile(file, std::string(reinterpret_cast<const char*>(data), size));
  fuzz::Expect([&] { tracking::ReadPtbGroundTruth(file); });
  fuzz::Expect([&] { tracking::ReadPtbInit(file); });
  fuzz::Expect([&] { tracking::ReadPtbResults(file); });
  return 0;
}
