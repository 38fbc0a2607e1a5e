// Frames per second of every registered tracker on the same 640x480
// synthetic clip (the demo scene, rendered in memory, so that no disk time
// is counted), timing Update() only, as `rgbdtrack track` does; and on the
// real Kinect frames of ../shared/data/real (read into memory first) when
// that folder is there (RGBD_REAL_SEQUENCE names another sequence folder).
// Compare the rows as ratios (the machines are noisy); the
// items_per_second column is the fps on one thread.
//
// BM_TrackerStages/<variant>/<clip> profiles the baseline's Update stage by
// stage (tracking/core/stage_profile.h): one counter per stage in ms per
// frame, exclusive of the stages nested in it, "other" for the time in no
// stage, and "<stage>%" for the largest stages' shares of the Update time.
// Run `tracker_bench --benchmark_filter=Stages` for the profile alone.
#include <benchmark/benchmark.h>

extern "C" {
#include <vl/hog.h>
}

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "tracking/core/stage_profile.h"
#include "tracking/io/sequence.h"
#include "tracking/synth/synth_suite.h"
#include "tracking/trackers/hog_features.h"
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

// Update() on every frame of the clip, again and again. With `profile`,
// each Update runs with it installed and its time is added to *update_ns.
void RunUpdates(benchmark::State& state,
                const std::string& name,
                const Clip& clip,
                StageProfile* profile = nullptr,
                int64_t* update_ns = nullptr) {
  std::unique_ptr<Tracker> tracker = CreateTracker(name);
  tracker->Init(clip.frames[0], clip.init);
  size_t i = 1;
  for (auto _ : state) {
    if (profile) {
      const auto start = std::chrono::steady_clock::now();
      {
        const StageProfile::Installed installed(profile);
        benchmark::DoNotOptimize(tracker->Update(clip.frames[i]));
      }
      *update_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::steady_clock::now() - start)
                        .count();
    } else {
      benchmark::DoNotOptimize(tracker->Update(clip.frames[i]));
    }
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

// The stage profile of the clip's updates; the counters are per frame.
void BM_TrackerStages(benchmark::State& state, const std::string& name, bool real) {
  StageProfile profile;
  int64_t update_ns = 0;
  RunUpdates(state, name, real ? RealClip() : BenchClip(), &profile, &update_ns);
  const auto per_frame = [](double ns) {
    return benchmark::Counter(ns * 1e-6, benchmark::Counter::kAvgIterations);
  };
  for (int s = 0; s < StageProfile::kNumStages; ++s) {
    const Stage stage = static_cast<Stage>(s);
    std::string key(StageName(stage));
    std::replace(key.begin(), key.end(), ' ', '_');
    state.counters[key + "_ms"] = per_frame(static_cast<double>(profile.Nanoseconds(stage)));
    state.counters[key + "_calls"] =
        benchmark::Counter(static_cast<double>(profile.Calls(stage)), benchmark::Counter::kAvgIterations);
    if (update_ns > 0) {
      state.counters[key + "%"] =
          100.0 * static_cast<double>(profile.Nanoseconds(stage)) / static_cast<double>(update_ns);
    }
  }
  state.counters["other_ms"] =
      per_frame(static_cast<double>(update_ns - profile.TotalNanoseconds()));
  state.counters["update_ms"] = per_frame(static_cast<double>(update_ns));
}

// The HOG cells of one polar gradient field (Sobel of a 176 x 176 crop of
// the demo's first frame) the size of a search region on the real carton
// (22 x 22 cells of 8 px, the padded map of a 10 x 10 template's region): ours (HogFromPolarField) against VLFeat's
// vl_hog_put_polar_field + vl_hog_extract, which it equals bit for bit.
struct PolarField {
  cv::Mat modulus;
  cv::Mat angle;
};

const PolarField& BenchField() {
  static const PolarField field = [] {
    const Clip& clip = BenchClip();
    cv::Mat grey;
    cv::cvtColor(clip.frames[0].color(cv::Rect(200, 150, 176, 176)), grey, cv::COLOR_BGR2GRAY);
    cv::Mat gx, gy;
    grey.convertTo(grey, CV_32F, 1.0 / 255.0);
    cv::Sobel(grey, gx, CV_32F, 1, 0);
    cv::Sobel(grey, gy, CV_32F, 0, 1);
    PolarField f;
    cv::cartToPolar(gx, gy, f.modulus, f.angle, false);
    return f;
  }();
  return field;
}

void BM_HogCells(benchmark::State& state) {
  const PolarField& f = BenchField();
  HogFeatures out;
  out.cells_x = f.modulus.cols / 8;
  out.cells_y = f.modulus.rows / 8;
  out.dims = kHogCellDims;
  out.data.assign(static_cast<size_t>(out.cells_x) * out.cells_y * out.dims, 0.0f);
  for (auto _ : state) {
    HogFromPolarField(f.modulus, f.angle, 8, 0, &out);
    benchmark::DoNotOptimize(out.data.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HogCells)->Unit(benchmark::kMicrosecond);

void BM_HogCellsVlFeat(benchmark::State& state) {
  const PolarField& f = BenchField();
  std::vector<float> out(static_cast<size_t>(f.modulus.cols / 8) * (f.modulus.rows / 8) *
                         kHogCellDims);
  for (auto _ : state) {
    VlHog* hog = vl_hog_new(VlHogVariantUoctti, 9, VL_FALSE);
    vl_hog_put_polar_field(hog, f.modulus.ptr<float>(), f.angle.ptr<float>(), VL_TRUE,
                           static_cast<vl_size>(f.modulus.cols),
                           static_cast<vl_size>(f.modulus.rows), 8);
    vl_hog_extract(hog, out.data());
    vl_hog_delete(hog);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HogCellsVlFeat)->Unit(benchmark::kMicrosecond);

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
  // The stage profile of the full baseline (the other variants drop stages).
  for (const bool real : {false, true}) {
    if (real && RealSequenceDir().empty()) continue;
    const std::string clip = real ? "real" : "synthetic";
    benchmark::RegisterBenchmark(
        ("BM_TrackerStages/rgbdocc/" + clip).c_str(), BM_TrackerStages, "rgbdocc", real)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(2.0);
  }
  return true;
}();

}  // namespace
}  // namespace rgbd::tracking

BENCHMARK_MAIN();
