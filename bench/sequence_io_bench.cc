// How long a viewer waits for a frame while it scrubs a 640x480 PTB
// sequence: straight from disk, through the cache without prefetch, and
// through the cache with prefetch while the viewer spends 10 ms on each frame
// (drawing, a tracker). Only the wait in Frame() is timed; compare the rows as
// ratios (the machines are noisy). Also the synthetic renderer: a full frame
// against the ground-truth-only pass.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "tracking/io/frame_loader.h"
#include "tracking/io/sequence.h"
#include "tracking/synth/synth_scene.h"
#include "tracking/synth/synth_suite.h"

namespace rgbd::tracking {
namespace {

constexpr int kFrames = 48;

const std::filesystem::path& BenchSequence() {
  static const std::filesystem::path dir = [] {
    const auto path = std::filesystem::temp_directory_path() / "rgbdtrack_bench_sequence";
    if (!std::filesystem::exists(path / "frames.json")) {
      SynthSpec spec = DemoSpec();
      spec.num_frames = kFrames;
      WriteSynthSequence(spec, path);
    }
    return path;
  }();
  return dir;
}

void BM_LoadFrameFromDisk(benchmark::State& state) {
  const SequenceInfo info = ReadSequenceInfo(BenchSequence());
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(LoadFrame(info, i));
    i = (i + 1) % info.Length();
  }
}
BENCHMARK(BM_LoadFrameFromDisk)->Unit(benchmark::kMillisecond);

// Scrubs forward with 10 ms of viewer work per frame; times only Frame().
void ScrubWithWork(benchmark::State& state, bool prefetch) {
  FrameCacheOptions options;
  options.prefetch = prefetch;
  for (auto _ : state) {
    state.PauseTiming();
    auto sequence = Sequence::Open(BenchSequence(), options);
    state.ResumeTiming();
    for (int i = 0; i < sequence->Length(); ++i) {
      benchmark::DoNotOptimize(sequence->Frame(i));
      state.PauseTiming();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
}
void BM_ScrubNoPrefetch(benchmark::State& state) { ScrubWithWork(state, false); }
void BM_ScrubPrefetch(benchmark::State& state) { ScrubWithWork(state, true); }
BENCHMARK(BM_ScrubNoPrefetch)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ScrubPrefetch)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_SynthRenderFrame(benchmark::State& state) {
  const SynthScene scene(DemoSpec());
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene.Render(i, /*with_buffers=*/false));
    i = (i + 1) % scene.NumFrames();
  }
}
BENCHMARK(BM_SynthRenderFrame)->Unit(benchmark::kMillisecond);

void BM_SynthRenderTruthOnly(benchmark::State& state) {
  const SynthScene scene(DemoSpec());
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene.RenderTruth(i));
    i = (i + 1) % scene.NumFrames();
  }
}
BENCHMARK(BM_SynthRenderTruthOnly)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rgbd::tracking

BENCHMARK_MAIN();
