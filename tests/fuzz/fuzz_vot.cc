// A VOT-RGBD folder: the `sequence` file, groundtruth.txt and a tag file.
#include "tests/fuzz/fuzz_support.h"
#include "tracking/io/vot_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace rgbd;
  const std::vector<std::string> parts = fuzz::SplitParts(data, size, 3);
  const std::filesystem::path dir = fuzz::FreshFolder("vot");
  const char* names[] = {"sequence", "groundtruth.txt", "occlusion.tag"};
  // Three frames on disk in the default layout.
  for (const char* n : {"00000001", "00000002", "00000003"}) {
    fuzz::WriteTinyImages(dir / "color" / (std::string(n) + ".jpg"),
                          dir / "depth" / (std::string(n) + ".png"));
  }
  for (std::size_t i = 0; i < parts.size(); ++i) fuzz::WriteFile(dir / names[i], parts[i]);
  fuzz::Expect([&] { tracking::ReadVotSequence(dir); });
  fuzz::Expect([&] { tracking::ReadVotGroundTruth(dir / "groundtruth.txt"); });
  if (parts.size() == 3) fuzz::Expect([&] { tracking::ReadVotTag(dir / "occlusion.tag"); });
  return 0;
}
