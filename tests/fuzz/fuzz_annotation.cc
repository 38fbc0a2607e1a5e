// An annotation file (.rgbdann) and its crash journal, read as the annotator
// opens and recovers them.
#include "annotation/annotation_io.h"
#include "annotation/journal.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace rgbd;
  const std::vector<std::string> parts = fuzz::SplitParts(data, size, 2);
  const std::filesystem::path file = fuzz::FreshFolder("annotation") / "seq.rgbdann";
  fuzz::WriteFile(file, parts[0]);
  if (parts.size() == 2) {
    fuzz::WriteFile(annotation::Journal::PathFor(file), parts[1]);
  }
  fuzz::Expect([&] { annotation::ReadAnnotationFile(file); });
  fuzz::Expect([&] { annotation::Recover(file); });
  return 0;
}
