// rgbdtrack track: one tracker over one sequence, or several trackers over a
// dataset (DESIGN.md section 8). The last line of stdout is "fps: <number>",
// which users' scripts read.
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/command.h"
#include "app/progress_bar.h"
#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/text_io.h"
#include "tracking/trackers/baseline_params.h"
#include "tracking/trackers/track_job.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::app {
namespace {

struct TrackOptions {
  std::vector<std::string> trackers;
  std::string sequence;
  std::string dataset;
  std::string out;
  std::string params;
  std::string trace;  // a FILE (--sequence) or TRACEDIR (--dataset); empty: none
  std::string shard;  // "i/N" (--dataset); empty: every sequence
  int threads = 1;
  bool follow_links = false;  // --dataset
  std::string init;     // "x,y,w,h"; empty: the sequence's
  int init_frame = 0;
};

// --init's "x,y,w,h" (commas or spaces), as init.txt holds it.
tracking::Box ParseInitOption(const std::string& text) {
  std::string fields = text;
  for (char& c : fields) {
    if (c == ' ') c = ',';
  }
  std::vector<std::string> parts;
  for (const std::string& part : tracking::SplitFields(fields, ',')) {
    if (!part.empty()) parts.push_back(part);
  }
  if (parts.size() != 4) {
    throw CLI::ValidationError("--init", "expected x,y,w,h (four numbers), got \"" + text + "\"");
  }
  double v[4];
  static const char* const kNames[] = {"x", "y", "w", "h"};
  for (int i = 0; i < 4; ++i) {
    try {
      v[i] = tracking::ParseNumber(parts[static_cast<std::size_t>(i)], "--init", 0, kNames[i]);
    } catch (const tracking::DataError& e) {
      throw CLI::ValidationError("--init", e.message());
    }
  }
  const tracking::Box box{v[0], v[1], v[2], v[3]};
  if (!box.IsValid()) {
    throw CLI::ValidationError("--init", "the box needs a positive width and height: \"" +
                                             text + "\"");
  }
  return box;
}

// With --params: the named baseline variants with the file's values (each
// variant's defaults overridden by the file), checked before any frame is
// read; without: empty (CreateTracker).
tracking::TrackerFactory TrackerFactoryFor(const TrackOptions& options) {
  if (options.params.empty()) return {};
  const tracking::BaselineParameterFile file =
      tracking::ReadBaselineParameterFile(options.params);
  std::map<std::string, tracking::BaselineOptions> variants;
  for (const std::string& name : options.trackers) {
    const std::string key = tracking::ToLower(name);
    if (!tracking::IsBaselineVariant(key)) {
      throw std::invalid_argument("--params sets the baseline's values; \"" + name +
                                  "\" is not a baseline variant (rgb, rgbd, rgbocc, rgbdocc)");
    }
    if (key != file.tracker) {
      tracking::LogWarning(options.params + ": the values were chosen for " + file.tracker +
                           " and are applied to " + key);
    }
    try {
      variants[key] =
          tracking::ApplyBaselineParameters(tracking::BaselineVariant(key), file.parameters);
    } catch (const std::invalid_argument& e) {
      throw tracking::DataError(options.params, e.what());
    }
  }
  return [variants](const std::string& name) {
    return tracking::CreateTunedBaselineTracker(name, variants.at(tracking::ToLower(name)));
  };
}

std::string FormatFps(double fps) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(2) << fps;
  return text.str();
}

// Checked while parsing, so that a bad combination is one usage message.
void Validate(const TrackOptions& options) {
  if (options.sequence.empty() == options.dataset.empty()) {
    throw CLI::ValidationError("--sequence/--dataset", "give exactly one of them");
  }
  if (!options.sequence.empty() && options.trackers.size() != 1) {
    throw CLI::ValidationError(
        "--tracker", "--sequence takes one tracker; use --dataset for several");
  }
  if (!options.dataset.empty() && (!options.init.empty() || options.init_frame != 0)) {
    throw CLI::ValidationError("--init/--init-frame",
                               "start one sequence (--sequence); a dataset's sequences "
                               "start from their own init.txt");
  }
  if (!options.init.empty()) ParseInitOption(options.init);
  if (!options.shard.empty()) {
    if (options.dataset.empty()) {
      throw CLI::ValidationError("--shard", "shards a dataset (--dataset)");
    }
    if (!tracking::ParseShard(options.shard)) {
      throw CLI::ValidationError(
          "--shard", "expected i/N with 1 <= i <= N, e.g. 2/4, not \"" + options.shard + "\"");
    }
  }
}

int RunSequence(const TrackOptions& options) {
  tracking::TrackJobOptions job;
  job.tracker = options.trackers.front();
  job.sequence_dir = options.sequence;
  job.results_file = options.out;
  job.trace_file = options.trace;
  job.create_tracker = TrackerFactoryFor(options);
  job.start.frame = options.init_frame;
  if (!options.init.empty()) job.start.box = ParseInitOption(options.init);
  ProgressBar bar("track " + job.tracker);
  const std::optional<tracking::TrackRun> run =
      tracking::TrackJob(job).Run([&bar](double fraction) {
        bar.Update(fraction);
        return true;
      });
  bar.Finish();
  std::cout << "wrote " << options.out << " (" << run->results.size() << " frames, "
            << run->tracker << " on " << run->sequence << ")\n";
  std::cout << "fps: " << FormatFps(run->timing.Fps()) << "\n";
  return 0;
}

int RunDataset(const TrackOptions& options) {
  tracking::TrackBatchOptions job;
  job.dataset_dir = options.dataset;
  job.trackers = options.trackers;
  job.results_dir = options.out;
  job.trace_dir = options.trace;
  job.dataset.follow_links = options.follow_links;
  if (!options.shard.empty()) job.shard = *tracking::ParseShard(options.shard);
  job.num_threads = options.threads;
  job.create_tracker = TrackerFactoryFor(options);
  ProgressBar bar("track");
  const std::optional<tracking::TrackBatchReport> report =
      tracking::TrackBatchJob(job).Run([&bar](double fraction) {
        bar.Update(fraction);
        return true;
      });
  bar.Finish();
  std::cout << report->sequences.size() << " sequences, results in " << options.out
            << "\n";
  std::cout << std::left << std::setw(12) << "tracker" << std::right << std::setw(10)
            << "frames" << std::setw(12) << "seconds" << std::setw(12) << "fps"
            << "\n";
  for (size_t t = 0; t < report->trackers.size(); ++t) {
    const tracking::TrackTiming& timing = report->timings[t];
    std::cout << std::left << std::setw(12) << report->trackers[t] << std::right
              << std::setw(10) << timing.updates << std::setw(12) << std::fixed
              << std::setprecision(3) << timing.update_seconds << std::setw(12)
              << FormatFps(timing.Fps()) << "\n";
  }
  std::cout << "fps: " << FormatFps(report->overall.Fps()) << "\n";
  return 0;
}

}  // namespace

void RegisterTrackCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<TrackOptions>();
  std::string names;
  for (const std::string& name : tracking::TrackerNames()) {
    names += names.empty() ? "" : ", ";
    names += name;
  }
  CLI::App* sub = app.add_subcommand(
      "track", "Run trackers over a sequence or a dataset and write PTB results files");
  sub->add_option("--tracker",
                  options->trackers,
                  "Tracker name (case-insensitive); with --dataset, several "
                  "comma-separated. Known: " +
                      names)
      ->required()
      ->delimiter(',');
  sub->add_option("--sequence", options->sequence,
                  "A sequence folder (PTB, TUM RGB-D or VOT-RGBD)");
  sub->add_option("--dataset",
                  options->dataset,
                  "A dataset folder: DIR/<seq>/ and DIR/manifest.json (or manifest.csv)");
  sub->add_option("--out",
                  options->out,
                  "With --sequence: the results FILE; with --dataset: RESDIR, "
                  "written as RESDIR/<tracker>/<seq>.txt")
      ->required();
  sub->add_option("--params",
                  options->params,
                  "A parameter file ({\"tracker\": ..., \"parameters\": {...}}, as "
                  "`rgbdtrack tune` writes it): its values override the defaults of the "
                  "baseline variants given (only baseline variants)")
      ->check(CLI::ExistingFile);
  sub->add_option("--trace",
                  options->trace,
                  "Write the tracker's state after every frame as a tab-separated table "
                  "(the baseline: why each frame has its box or none, O_i, c_d, c_t, the "
                  "depth models): with --sequence a FILE, with --dataset TRACEDIR, written "
                  "as TRACEDIR/<tracker>/<seq>.tsv. Trackers without a state write none");
  sub->add_option("--shard",
                  options->shard,
                  "With --dataset: track only shard i of N (1-based: 1/4 .. 4/4; sequence k "
                  "of the manifest is in shard k mod N + 1), into the same RESDIR as the "
                  "other shards: for N processes or machines, e.g. a Slurm array job");
  sub->add_option("--threads",
                  options->threads,
                  "With --dataset: sequences tracked in parallel (0: one per core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  AddFollowLinksFlag(sub, &options->follow_links, "With --dataset: ");
  sub->add_option("--init",
                  options->init,
                  "With --sequence: the box to start from, x,y,w,h in pixels (default: "
                  "the sequence's init.txt, else its first ground-truth box)");
  sub->add_option("--init-frame",
                  options->init_frame,
                  "With --sequence: the frame to start on (0-based); earlier frames get "
                  "no box. Without --init, that frame's ground-truth box")
      ->check(CLI::NonNegativeNumber);
  sub->callback([&action, options] {
    Validate(*options);
    action = [options] {
      return options->sequence.empty() ? RunDataset(*options) : RunSequence(*options);
    };
  });
}

}  // namespace rgbd::app
