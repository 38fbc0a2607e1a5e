// Frames per second of every registered tracker on the same 640x480
// synthetic clip (the demo scene, rendered in memory, so that no disk time
// is counted), timing Update() only, as `rgbdtrack track` does; and on the
// real Kinect frames of ../shared/data/real (read into memory first) when
// that folder is there (RGBD_REAL_SEQUENCE names another sequence folder).
// Compare the rows as ratios (the machines are noisy); the
// items_per_second column is the fps on one thread.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tracking/io/sequence.h"
#include "tracking/synth/synth_suite.h"
#include "tracking/trackers/track_job.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::tracking {
namespace {

constexpr int kFrames = 150;  // the whole demo: walking, hidden, found again

struct Clip {
  std::vector<RgbdFrame> frames;
  Box init;
};

const Clip& BenchClip() {
  static const Clip clip = [] {
    SynthSpec spec = DemoSpec();
    spec.num_frames = kFrames;
    const SynthScene scene(spec);
    Clip out;
    for (int i = 0; i < scene.NumFrames(); ++i) {
      SynthFrame frame = scene.Render(i, /*with_buffers=*/false);
      if (i == 0) out.init = *frame.truth.box;
      out.frames.push_back(std::move(frame.rgbd));
    }
    return out;
  }();
  return clip;
}

// The real sequence's folder, empty when it is not there.
std::filesystem::path RealSequenceDir() {
  if (const char* dir = std::getenv("RGBD_REAL_SEQUENCE")) return dir;
  const std::filesystem::path shared =
      std::filesystem::path(RGBD_SOURCE_DIR) / ".." / "shared" / "data" / "real" / "tum_fr1_rpy_carton";
  return std::filesystem::is_directory(shared) ? shared : std::filesystem::path();
}

const Clip& RealClip() {
  static const Clip clip = [] {
    const std::unique_ptr<Sequence> sequence = Sequence::Open(RealSequenceDir());
    Clip out;
    out.init = InitBox(sequence->Info());
    for (int i = 0; i < sequence->Length(); ++i) out.frames.push_back(*sequence->Frame(i));
    return out;
  }();
  return clip;
}

void RunUpdates(benchmark::State& state, const std::string& name, const Clip& clip) {
  std::unique_ptr<Tracker> tracker = CreateTracker(name);
  tracker->Init(clip.frames[0], clip.init);
  size_t i = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker->Update(clip.frames[i]));
    if (++i == clip.frames.size()) {
      // Start again from the first frame, untimed like in a run.
      state.PauseTiming();
      tracker->Init(clip.frames[0], clip.init);
      i = 1;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_TrackerUpdate(benchmark::State& state, const std::string& name) {
  RunUpdates(state, name, BenchClip());
}

void BM_TrackerUpdateReal(benchmark::State& state, const std::string& name) {
  RunUpdates(state, name, RealClip());
}

// One row per name of the registry, so that new trackers appear by
// themselves.
const bool kRegistered = [] {
  // One core, as rgbdtrack runs trackers (OpenCV's own threads off).
  cv::setNumThreads(1);
  for (const std::string& name : TrackerNames()) {
    benchmark::RegisterBenchmark(("BM_TrackerUpdate/" + name).c_str(), BM_TrackerUpdate, name)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
  }
  if (!RealSequenceDir().empty()) {
    for (const std::string& name : TrackerNames()) {
      benchmark::RegisterBenchmark(("BM_TrackerUpdateReal/" + name).c_str(), BM_TrackerUpdateReal, name)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(1.0);
    }
  }
  return true;
}();

}  // namespace
}  // namespace rgbd::tracking

BENCHMARK_MAIN();
