// rgbdtrack effort: the annotator's propose-and-correct loop replayed
// against existing ground truth (DESIGN.md section 8), and with --project
// the projection from camera poses beside it. The last line of stdout is
// "corrections per 100 frames: <number>" (the projection's with --project).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "annotation/effort.h"
#include "app/command.h"
#include "app/progress_bar.h"
#include "tracking/core/text_io.h"
#include "tracking/io/dataset.h"
#include "tracking/io/poses.h"
#include "tracking/io/sequence.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::app {
namespace {

struct EffortCommandOptions {
  std::string tracker;
  std::string dataset;
  double accept = 0.7;
  // The camera poses' name inside each sequence folder; empty: no
  // projection.
  std::string project;
  int drawn = 3;
  int threads = 0;
  bool follow_links = false;
};

int RunEffort(const EffortCommandOptions& options) {
  // Fails early, before any sequence is read, for an unknown name.
  tracking::CreateTracker(options.tracker);
  tracking::DatasetOptions dataset_options;
  dataset_options.follow_links = options.follow_links;
  const tracking::Dataset dataset =
      tracking::ReadDataset(options.dataset, dataset_options);
  annotation::EffortOptions effort;
  effort.accept_iou = options.accept;
  annotation::ProjectionEffortOptions projection;
  projection.effort = effort;
  projection.reference_boxes = options.drawn;
  projection.project.threads = options.threads;
  const bool project = !options.project.empty();
  std::vector<annotation::EffortResult> results;
  std::vector<annotation::EffortResult> projected;
  ProgressBar bar("effort " + options.tracker);
  const double n = static_cast<double>(dataset.sequences.size());
  for (size_t i = 0; i < dataset.sequences.size(); ++i) {
    const tracking::DatasetSequence& entry = dataset.sequences[i];
    std::unique_ptr<tracking::Sequence> sequence = tracking::Sequence::Open(entry.dir);
    std::unique_ptr<tracking::Tracker> tracker = tracking::CreateTracker(options.tracker);
    const std::vector<tracking::MaybeBox> truth = tracking::ReadGroundTruth(entry.dir);
    // With a projection, the tracker's replay is the first half of the work.
    const double share = project ? 0.5 : 1.0;
    results.push_back(annotation::SimulateAnnotation(
        *tracker, *sequence, truth, effort, [&](double f) {
          bar.Update((static_cast<double>(i) + share * f) / n);
          return true;
        }));
    if (!project) continue;
    const tracking::SequenceInfo& info = sequence->Info();
    const tracking::CameraTrajectory trajectory =
        tracking::ReadTrajectory(entry.dir / options.project, info.Length());
    projected.push_back(*annotation::SimulateProjectionAnnotation(
        info, trajectory, truth, projection, [&](double f) {
          bar.Update((static_cast<double>(i) + 0.5 + 0.5 * f) / n);
          return true;
        }));
  }
  bar.Finish();
  if (!project) {
    std::printf("%-36s %7s %12s %10s\n", "sequence", "frames", "corrections", "per 100");
    for (const annotation::EffortResult& r : results) {
      std::printf("%-36s %7d %12d %10.1f\n", r.sequence.c_str(), r.frames, r.corrections,
                  r.PerHundredFrames());
    }
  } else {
    std::printf("%-28s %7s | %8s %8s | %6s %12s %8s\n", "sequence", "frames", "tracker",
                "per 100", "drawn", "corrections", "per 100");
    for (size_t i = 0; i < results.size(); ++i) {
      const annotation::EffortResult& t = results[i];
      const annotation::EffortResult& p = projected[i];
      std::printf("%-28s %7d | %8d %8.1f | %6d %12d %8.2f\n", t.sequence.c_str(), t.frames,
                  t.corrections, t.PerHundredFrames(), p.drawn, p.corrections,
                  p.PerHundredFrames());
    }
  }
  std::cout << "tracker " << tracking::CreateTracker(options.tracker)->Name()
            << ", accept at overlap >= "
            << tracking::FormatDoubles("%.2f", options.accept) << "\n";
  if (project) {
    std::cout << "tracker proposing: corrections per 100 frames: "
              << tracking::FormatDoubles("%.2f",
                                         annotation::CorrectionsPerHundredFrames(results))
              << "\n";
    std::cout << "projection from camera poses (" << options.project << ", " << options.drawn
              << " drawn box" << (options.drawn == 1 ? "" : "es")
              << "; the drawn boxes beyond the first count as corrections):\n";
    results = projected;
  }
  std::cout << "corrections per 100 frames: "
            << tracking::FormatDoubles("%.2f",
                                       annotation::CorrectionsPerHundredFrames(results))
            << "\n";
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
  AddFollowLinksFlag(cmd, &options->follow_links);
  cmd->add_option("--accept", options->accept,
                  "A proposal is accepted when its overlap with the ground truth is at least this")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  cmd->add_option("--project", options->project,
                  "Also replay the projection from camera poses (annotate's Project from Camera "
                  "Poses): the camera poses' file or folder inside each sequence folder, e.g. "
                  "poses.txt. Boxes are drawn on --drawn frames spread over the target's "
                  "appearance (the largest ground-truth box in each third of the frames that "
                  "have one), the projection proposes all others, and its corrections are counted beside "
                  "the tracker's; the drawn boxes beyond the first count as corrections");
  cmd->add_option("--drawn", options->drawn, "Boxes drawn for --project")
      ->check(CLI::Range(1, 3))
      ->capture_default_str();
  cmd->add_option("--threads", options->threads,
                  "Worker threads of the projection (0: one per core)")
      ->check(CLI::Range(0, 256));
  cmd->callback([options, &action] { action = [options] { return RunEffort(*options); }; });
}

}  // namespace rgbd::app
