// A camera trajectory: a TUM trajectory file and a 4x4 pose matrix file
// (ScanNet's pose/<n>.txt), then interpolation over the poses read.
#include "tests/fuzz/fuzz_support.h"
#include "tracking/io/poses.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace rgbd;
  const std::vector<std::string> parts = fuzz::SplitParts(data, size, 2);
  const std::filesystem::path dir = fuzz::FreshFolder("poses");
  if (!parts.empty()) fuzz::WriteFile(dir / "poses.txt", parts[0]);
  if (parts.size() > 1) {
    std::filesystem::create_directories(dir / "pose");
    fuzz::WriteFile(dir / "pose" / "0.txt", parts[1]);
  }
  fuzz::Expect([&] {
    const tracking::CameraTrajectory t = tracking::ReadTumTrajectory(dir / "poses.txt");
    const int64_t first = t.timed.front().timestamp_us;
    const int64_t last = t.timed.back().timestamp_us;
    for (int64_t time : {first, last, first + (last - first) / 3, first - 1, last + 1}) {
      tracking::InterpolatePose(t.timed, time);
    }
  });
  fuzz::Expect([&] { tracking::ReadPoseMatrix(dir / "pose" / "0.txt"); });
  fuzz::Expect([&] { tracking::ReadPerFramePoses(dir / "pose", 3); });
  return 0;
}
