// rgbdtrack synth: synthetic RGBD sequences with exact ground truth.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "app/command.h"
#include "app/progress_bar.h"
#include "tracking/synth/synth_random.h"
#include "tracking/synth/synth_suite.h"

namespace rgbd::app {
namespace {

struct SynthOptions {
  std::string out;
  uint64_t seed = 1;
  bool suite = false;
  bool demo = false;
  bool list = false;
  int random = 0;  // > 0: that many sequences of the randomized family
  std::string split;  // "tune" or "test": that split of the family
  int frames = 0;  // 0: the spec's own length
  int threads = 0;  // 0: all cores
};

int RunSynth(const SynthOptions& options) {
  if (options.list) {
    for (const tracking::SynthSpec& spec : tracking::BuiltInSuite()) {
      std::cout << spec.name << "\t" << spec.num_frames << " frames\t";
      const auto categories = spec.Categories();
      for (size_t i = 0; i < categories.size(); ++i) {
        std::cout << (i ? "," : "") << categories[i];
      }
      std::cout << "\n";
    }
    return 0;
  }
  if (options.out.empty()) throw CLI::RequiredError("--out");
  const std::filesystem::path out = options.out;

  ProgressBar bar("synth");
  const auto progress = [&bar](double fraction) {
    bar.Update(fraction);
    return true;
  };
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!options.split.empty() || options.random > 0) {
    uint64_t first = options.seed;
    int count = options.random;
    if (!options.split.empty()) {
      const auto split = tracking::FindSynthSplit(options.split);
      if (!split) throw CLI::ValidationError("--split", "must be tune or test");
      first = split->first_seed;
      count = split->count;
    }
    tracking::WriteSynthFamily(first, count, out, threads, progress, options.frames);
    bar.Finish(out.string());
    std::cout << "wrote " << count << " randomized sequences (seeds " << first << "-"
              << first + static_cast<uint64_t>(count) - 1
              << "), manifest.json and factors.json to " << out.string() << "\n";
    return 0;
  }
  if (options.suite) {
    tracking::WriteSuite(out, threads, progress, options.frames);
    bar.Finish(out.string());
    std::cout << "wrote the built-in suite (" << tracking::BuiltInSuite().size()
              << " sequences) and manifest.json to " << out.string() << "\n";
    return 0;
  }
  tracking::SynthSpec spec =
      options.demo ? tracking::DemoSpec() : tracking::FamilySpec(options.seed);
  if (options.frames > 0) spec.num_frames = options.frames;
  tracking::WriteSynthSequence(spec, out, progress);
  bar.Finish(out.string());
  std::cout << "wrote " << spec.name << " (" << spec.num_frames << " frames) to "
            << out.string() << "\n";
  return 0;
}

}  // namespace

void RegisterSynthCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<SynthOptions>();
  CLI::App* sub = app.add_subcommand(
      "synth", "Render synthetic RGBD sequences with exact ground truth in PTB format");
  sub->add_option("--out", options->out, "Output folder (the sequence, or the suite's root)");
  sub->add_option("--seed", options->seed, "Seed of a randomized scene (same seed, same frames); with --random, the first seed")
      ->capture_default_str();
  sub->add_flag("--suite", options->suite,
                "Write the built-in suite: DIR/<seq>/ for every sequence + DIR/manifest.json");
  sub->add_option("--random", options->random,
                  "Write N sequences of the randomized family, seeds --seed .. --seed + N - 1, "
                  "+ DIR/manifest.json and DIR/factors.json")
      ->check(CLI::PositiveNumber);
  sub->add_option("--split", options->split,
                  "Write a fixed split of the randomized family: tune (seeds 1-100) or test "
                  "(1001-1100)");
  sub->add_flag("--demo", options->demo, "Write the annotator's demo sequence");
  sub->add_flag("--list", options->list, "List the built-in suite's sequences and categories");
  sub->add_option("--frames", options->frames, "Override the number of frames")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--threads", options->threads, "Sequences rendered in parallel (--suite, --random, --split)")
      ->check(CLI::NonNegativeNumber);
  sub->callback([&action, options] { action = [options] { return RunSynth(*options); }; });
}

}  // namespace rgbd::app
