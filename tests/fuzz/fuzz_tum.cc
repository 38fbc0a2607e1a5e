// A TUM RGB-D folder: rgb.txt, depth.txt and associations.txt.
#include "tests/fuzz/fuzz_support.h"
#include "tracking/io/tum_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace rgbd;
  const std::vector<std::string> parts = fuzz::SplitParts(data, size, 3);
  // Two frames on disk, for lists that name them (as the seeds do); written
  // once, the lists every time.
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = fuzz::FreshFolder("tum");
    fuzz::WriteTinyImages(d / "rgb" / "1.png", d / "depth" / "1.png");
    fuzz::WriteTinyImages(d / "rgb" / "2.png", d / "depth" / "2.png");
    return d;
  }();
  const char* names[] = {"rgb.txt", "depth.txt", "associations.txt"};
  for (const char* name : names) std::filesystem::remove(dir / name);
  for (std::size_t i = 0; i < parts.size(); ++i) fuzz::WriteFile(dir / names[i], parts[i]);
  fuzz::Expect([&] { tracking::ReadTumSequence(dir); });
  fuzz::Expect([&] { tracking::ReadTumList(dir / "rgb.txt"); });
  if (parts.size() == 3) {
    fuzz::Expect([&] { tracking::ReadTumAssociations(dir / "associations.txt"); });
  }
  return 0;
}
