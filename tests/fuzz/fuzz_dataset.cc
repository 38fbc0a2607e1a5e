// A dataset folder's manifest.json (or list.txt) and one sequence's
// attributes.json, read as `track --dataset` and `eval` read them.
#include "tests/fuzz/fuzz_support.h"
#include "tracking/io/dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace rgbd;
  const std::vector<std::string> parts = fuzz::SplitParts(data, size, 2);
  const std::filesystem::path dir = fuzz::FreshFolder("dataset");
  // The seeds' sequences "a" and "b" are folders (without frames).
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  const std::string list = parts.size() == 2 ? "list.txt" : "manifest.json";
  fuzz::WriteFile(dir / list, parts[0]);
  if (parts.size() == 2) {
    fuzz::WriteFile(dir / "a" / "attributes.json", parts[1]);
  }
  fuzz::Expect([&] { tracking::ReadDataset(dir); });
  if (parts.size() == 1) fuzz::Expect([&] { tracking::ReadManifest(dir / list); });
  return 0;
}
