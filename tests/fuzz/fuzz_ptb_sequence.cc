// A PTB sequence folder: frames.json, init.txt, the ground truth <seq>.txt and
// attributes.json, read as `rgbdtrack info` and the annotator read them.
#include "tests/fuzz/fuzz_support.h"
#include "tracking/io/ptb_format.h"
#include "tracking/io/sequence_info.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace rgbd;
  const std::vector<std::string> parts = fuzz::SplitParts(data, size, 4);
  const std::filesystem::path dir = fuzz::FreshFolder("seq");
  const char* names[] = {"frames.json", "init.txt", "seq.txt", "attributes.json"};
  for (std::size_t i = 0; i < parts.size(); ++i) fuzz::WriteFile(dir / names[i], parts[i]);
  fuzz::Expect([&] { tracking::ReadPtbSequence(dir); });
  return 0;
}
