// rgbdtrack effort: the annotator's propose-and-correct loop replayed
// against existing ground truth (DESIGN.md section 8). The last line of
// stdout is "corrections per 100 frames: <number>".
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "annotation/effort.h"
#include "app/command.h"
#include "app/progress_bar.h"
#include "tracking/io/dataset.h"
#include "tracking/io/sequence.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::app {
namespace {

struct EffortCommandOptions {
  std::string tracker;
  std::string dataset;
  double accept = 0.7;
};

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

int RunEffort(const EffortCommandOptions& options) {
  // Fails early, before any sequence is read, for an unknown name.
  tracking::CreateTracker(options.tracker);
  const tracking::Dataset dataset = tracking::ReadDataset(options.dataset);
  annotation::EffortOptions effort;
  effort.accept_iou = options.accept;
  std::vector<annotation::EffortResult> results;
  ProgressBar bar("effort " + options.tracker);
  const double n = static_cast<double>(dataset.sequences.size());
  for (size_t i = 0; i < dataset.sequences.size(); ++i) {
    const tracking::DatasetSequence& entry = dataset.sequences[i];
    std::unique_ptr<tracking::Sequence> sequence = tracking::Sequence::Open(entry.dir);
    std::unique_ptr<tracking::Tracker> tracker = tracking::CreateTracker(options.tracker);
    results.push_back(annotation::SimulateAnnotation(
        *tracker, *sequence, tracking::ReadGroundTruth(entry.dir), effort, [&](double f) {
          bar.Update((static_cast<double>(i) + f) / n);
          return true;
        }));
  }
  bar.Finish();
  std::printf("%-36s %7s %12s %10s\n", "sequence", "frames", "corrections", "per 100");
  for (const annotation::EffortResult& r : results) {
    std::printf("%-36s %7d %12d %10.1f\n", r.sequence.c_str(), r.frames, r.corrections,
                r.PerHundredFrames());
  }
  std::cout << "tracker " << tracking::CreateTracker(options.tracker)->Name() << ", accept at overlap >= "
            << Format("%.2f", options.accept) << "\n";
  std::cout << "corrections per 100 frames: "
            << Format("%.2f", annotation::CorrectionsPerHundredFrames(results)) << "\n";
  return 0;
}

}  // namespace

void RegisterEffortCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<EffortCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "effort",
      "Measure annotation effort: replay the annotator's propose-and-correct loop against "
      "existing ground truth and count the corrections");
  cmd->add_option("--tracker", options->tracker, "Tracker proposing the boxes (see track)")
      ->required();
  cmd->add_option("--dataset", options->dataset,
                  "Dataset folder: DIR/<seq>/ with ground truth and DIR/manifest.json")
      ->required();
  cmd->add_option("--accept", options->accept,
                  "A proposal is accepted when its overlap with the ground truth is at least this")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  cmd->callback([options, &action] { action = [options] { return RunEffort(*options); }; });
}

}  // namespace rgbd::app
