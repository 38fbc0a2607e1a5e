// How long a viewer waits for a frame while it scrubs a 640x480 PTB
// sequence: straight from disk, through the cache without prefetch, and
// through the cache with prefetch while the viewer spends 10 ms on each frame
// (drawing, a tracker). Only the wait in Frame() is timed; compare the rows as
// ratios (the machines are noisy). Also the synthetic renderer: a full frame
// against the ground-truth-only pass. And the decoders of one frame's files:
// png_decoder.h / jpeg_decoder.h against cv::imdecode on the same bytes.
// And the check that a TUM list's names stay in the sequence folder: one
// FolderResolver for the list against ResolveInFolder a name.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "tracking/core/text_io.h"
#include "tracking/io/frame_loader.h"
#include "tracking/io/jpeg_decoder.h"
#include "tracking/io/png_decoder.h"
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

// Frame 0's files: 0 the colour PNG, 1 the 16-bit depth PNG, 2 the colour
// image as a JPEG (quality 95, OpenCV's default).
const std::vector<uchar>& FrameBytes(int which) {
  static const std::vector<std::vector<uchar>> files = [] {
    const SequenceInfo info = ReadSequenceInfo(BenchSequence());
    const auto read = [](const std::filesystem::path& file) {
      std::ifstream in(file, std::ios::binary);
      return std::vector<uchar>((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
    };
    std::vector<uchar> jpeg;
    cv::imencode(".jpg", cv::imread(info.frames[0].color.string()), jpeg);
    return std::vector<std::vector<uchar>>{read(info.frames[0].color),
                                           read(info.frames[0].depth), jpeg};
  }();
  return files[static_cast<std::size_t>(which)];
}

int FlagsOf(int which) { return which == 1 ? cv::IMREAD_UNCHANGED : cv::IMREAD_COLOR; }

void BM_DecodeOurs(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const std::vector<uchar>& bytes = FrameBytes(which);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        which == 2 ? DecodeJpeg(bytes.data(), bytes.size(), FlagsOf(which), "f", kMaxImagePixels)
                   : DecodePng(bytes.data(), bytes.size(), FlagsOf(which), "f", kMaxImagePixels));
  }
}
BENCHMARK(BM_DecodeOurs)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_DecodeImdecode(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const std::vector<uchar>& bytes = FrameBytes(which);
  for (auto _ : state) benchmark::DoNotOptimize(cv::imdecode(bytes, FlagsOf(which)));
}
BENCHMARK(BM_DecodeImdecode)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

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

// The names of a 2,000-frame TUM list (rgb/<timestamp>.png), files on disk.
const std::vector<std::string>& ListNames() {
  static const std::vector<std::string> names = [] {
    const auto dir = std::filesystem::temp_directory_path() / "rgbdtrack_bench_tum" / "rgb";
    std::filesystem::create_directories(dir);
    std::vector<std::string> out;
    for (int i = 0; i < 2000; ++i) {
      const std::string name = "rgb/" + std::to_string(1305031102 + i) + ".175304.png";
      std::ofstream(dir.parent_path() / name) << "x";
      out.push_back(name);
    }
    return out;
  }();
  return names;
}

void BM_ResolveListEachName(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "rgbdtrack_bench_tum";
  for (auto _ : state) {
    for (const std::string& name : ListNames()) {
      benchmark::DoNotOptimize(ResolveInFolder(dir, name, dir / "rgb.txt", 1));
    }
  }
}
BENCHMARK(BM_ResolveListEachName)->Unit(benchmark::kMillisecond);

void BM_ResolveListFolderResolver(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "rgbdtrack_bench_tum";
  for (auto _ : state) {
    FolderResolver resolver(dir);
    for (const std::string& name : ListNames()) {
      benchmark::DoNotOptimize(resolver.Resolve(name, dir / "rgb.txt", 1));
    }
  }
}
BENCHMARK(BM_ResolveListFolderResolver)->Unit(benchmark::kMillisecond);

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
