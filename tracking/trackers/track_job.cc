#include "tracking/trackers/track_job.h"

#include <chrono>
#include <set>
#include <stdexcept>
#include <utility>

#include <opencv2/core.hpp>

#include "tracking/core/data_error.h"
#include "tracking/core/parallel_for.h"
#include "tracking/core/text_io.h"
#include "tracking/core/thread_rand.h"
#include "tracking/io/dataset.h"

namespace rgbd::tracking {
namespace {

std::unique_ptr<Tracker> Create(const TrackerFactory& factory, const std::string& name) {
  return factory ? factory(name) : CreateTracker(name);
}

}  // namespace

double TrackTiming::Fps() const {
  return update_seconds > 0.0 ? updates / update_seconds : 0.0;
}

TrackTiming& TrackTiming::operator+=(const TrackTiming& other) {
  updates += other.updates;
  update_seconds += other.update_seconds;
  return *this;
}

Box InitBox(const SequenceInfo& info) {
  if (info.init_box && info.init_box->IsValid()) return *info.init_box;
  if (!info.ground_truth.empty() && info.ground_truth.front() &&
      info.ground_truth.front()->IsValid()) {
    return *info.ground_truth.front();
  }
  throw DataError(info.dir.string(),
                  "no init box: the sequence has no init.txt and no ground-truth box "
                  "in its first frame");
}

Box StartBox(const SequenceInfo& info, const TrackStart& start) {
  if (start.frame < 0 || start.frame >= info.Length()) {
    throw std::invalid_argument("start frame " + std::to_string(start.frame) +
                                " is not in the sequence (frames 0 to " +
                                std::to_string(info.Length() - 1) + ")");
  }
  if (!start.box) {
    if (start.frame == 0) return InitBox(info);
    const auto index = static_cast<std::size_t>(start.frame);
    if (index < info.ground_truth.size() && info.ground_truth[index] &&
        info.ground_truth[index]->IsValid()) {
      return *info.ground_truth[index];
    }
    throw DataError(info.dir.string(), "no ground-truth box on frame " +
                                           std::to_string(start.frame) +
                                           " to start from; give the box (track --init)");
  }
  const Box& box = *start.box;
  const int width = info.camera.width;
  const int height = info.camera.height;
  if (!box.IsValid() || box.x >= width || box.y >= height || box.x + box.w <= 0 ||
      box.y + box.h <= 0) {
    throw std::invalid_argument("start box " + ToString(MaybeBox(box)) +
                                " does not overlap the " + std::to_string(width) + "x" +
                                std::to_string(height) + " image");
  }
  return box;
}

void ResetRunRandomness() {
  SeedThreadRand(1);
  cv::theRNG() = cv::RNG();
}

std::optional<TrackRun> RunTracker(Tracker& tracker,
                                   Sequence& sequence,
                                   const ProgressCallback& progress,
                                   const TrackStart& start,
                                   bool record_trace) {
  TrackRun run;
  run.tracker = tracker.Name();
  run.sequence = sequence.Name();
  const int length = sequence.Length();
  if (length == 0) return run;
  const Box init = StartBox(sequence.Info(), start);
  ResetRunRandomness();
  tracker.Init(*sequence.Frame(start.frame), init);
  const auto keep_trace = [&](int frame) {
    if (!record_trace) return;
    std::vector<Tracker::TraceField> fields = tracker.Trace();
    if (fields.empty()) return;
    if (run.trace_names.empty()) {
      for (const Tracker::TraceField& f : fields) run.trace_names.push_back(f.name);
    }
    std::vector<std::string> values;
    values.reserve(fields.size());
    for (Tracker::TraceField& f : fields) values.push_back(std::move(f.value));
    run.trace.emplace_back(frame, std::move(values));
  };
  keep_trace(start.frame);
  run.results.reserve(length);
  run.results.assign(static_cast<std::size_t>(start.frame), TrackResult{std::nullopt, 0.0});
  run.results.push_back({init, 1.0});
  if (progress && !progress(static_cast<double>(start.frame + 1) / length)) return std::nullopt;
  for (int i = start.frame + 1; i < length; ++i) {
    const std::shared_ptr<const RgbdFrame> frame = sequence.Frame(i);
    const auto began = std::chrono::steady_clock::now();
    run.results.push_back(tracker.Update(*frame));
    const auto ended = std::chrono::steady_clock::now();
    run.timing.updates += 1;
    run.timing.update_seconds += std::chrono::duration<double>(ended - began).count();
    keep_trace(i);
    if (progress && !progress(static_cast<double>(i + 1) / length)) return std::nullopt;
  }
  return run;
}

void WriteTrace(const std::filesystem::path& file, const TrackRun& run) {
  if (run.trace_names.empty()) return;
  std::string text = "frame";
  for (const std::string& name : run.trace_names) text += '\t' + name;
  text += '\n';
  for (const auto& [frame, values] : run.trace) {
    text += std::to_string(frame);
    for (const std::string& v : values) text += '\t' + v;
    text += '\n';
  }
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  WriteFileAtomically(file, text);
}

// ---- TrackJob ----------------------------------------------------------------

bool TrackJobOptions::Check() const { return !tracker.empty() && !sequence_dir.empty(); }

TrackJob::TrackJob(TrackJobOptions options) : options_(std::move(options)) {}

std::optional<TrackRun> TrackJob::Run(const ProgressCallback& progress) const {
  if (!options_.Check()) throw std::invalid_argument("TrackJob: invalid options");
  // The tracker first: a misspelt name is reported before any file is read.
  std::unique_ptr<Tracker> tracker = Create(options_.create_tracker, options_.tracker);
  std::unique_ptr<Sequence> sequence = Sequence::Open(options_.sequence_dir);
  std::optional<TrackRun> run = RunTracker(*tracker, *sequence, progress, options_.start,
                                           !options_.trace_file.empty());
  if (run && !options_.results_file.empty()) {
    if (options_.results_file.has_parent_path()) {
      std::filesystem::create_directories(options_.results_file.parent_path());
    }
    WritePtbResults(options_.results_file, run->results, /*write_confidence=*/true);
  }
  if (run && !options_.trace_file.empty()) WriteTrace(options_.trace_file, *run);
  return run;
}

// ---- TrackBatchJob -----------------------------------------------------------

bool TrackBatchOptions::Check() const {
  return !dataset_dir.empty() && !results_dir.empty() && !trackers.empty() &&
         dataset.Check() && num_threads >= 0 && shard.Check();
}

TrackBatchJob::TrackBatchJob(TrackBatchOptions options) : options_(std::move(options)) {}

std::optional<TrackBatchReport> TrackBatchJob::Run(const ProgressCallback& progress) const {
  if (!options_.Check()) throw std::invalid_argument("TrackBatchJob: invalid options");
  TrackBatchReport report;
  std::set<std::string> seen;
  for (const std::string& name : options_.trackers) {
    // Creating one checks the name (and gives its canonical spelling).
    const std::string canonical = Create(options_.create_tracker, name)->Name();
    if (!seen.insert(canonical).second) {
      throw std::invalid_argument("tracker \"" + canonical + "\" is given twice");
    }
    report.trackers.push_back(canonical);
  }
  Dataset dataset = ReadDataset(options_.dataset_dir, options_.dataset);
  if (options_.shard.count > 1) {
    std::vector<DatasetSequence> kept;
    for (std::size_t i = 0; i < dataset.sequences.size(); ++i) {
      if (options_.shard.Contains(static_cast<int>(i))) kept.push_back(dataset.sequences[i]);
    }
    dataset.sequences = std::move(kept);
  }
  const int n = static_cast<int>(dataset.sequences.size());
  for (const DatasetSequence& s : dataset.sequences) report.sequences.push_back(s.name);
  const int num_trackers = static_cast<int>(report.trackers.size());
  // [sequence][tracker], summed in a fixed order at the end.
  std::vector<std::vector<TrackTiming>> timings(n, std::vector<TrackTiming>(num_trackers));
  const bool finished = ParallelFor(
      n,
      options_.num_threads,
      [&](int s, const ItemProgress& sequence_progress) {
        const DatasetSequence& entry = dataset.sequences[s];
        // Each worker its own Sequence: its cache and prefetcher serve only it.
        std::unique_ptr<Sequence> sequence = Sequence::Open(entry.dir);
        for (int t = 0; t < num_trackers; ++t) {
          // Also tells whether the job was cancelled before the next tracker.
          if (!sequence_progress(static_cast<double>(t) / num_trackers)) return false;
          std::unique_ptr<Tracker> tracker = Create(options_.create_tracker, report.trackers[t]);
          const std::optional<TrackRun> run =
              RunTracker(
                  *tracker, *sequence,
                  [&](double done) { return sequence_progress((t + done) / num_trackers); },
                  TrackStart{}, !options_.trace_dir.empty());
          if (!run) return false;
          const std::filesystem::path file =
              ResultsFile(options_.results_dir, report.trackers[t], entry.name);
          std::filesystem::create_directories(file.parent_path());
          WritePtbResults(file, run->results, /*write_confidence=*/true);
          if (!options_.trace_dir.empty()) {
            std::filesystem::path trace =
                ResultsFile(options_.trace_dir, report.trackers[t], entry.name);
            WriteTrace(trace.replace_extension(".tsv"), *run);
          }
          timings[s][t] = run->timing;
        }
        return true;
      },
      progress);
  if (!finished) return std::nullopt;

  report.timings.assign(num_trackers, TrackTiming{});
  for (int s = 0; s < n; ++s) {
    for (int t = 0; t < num_trackers; ++t) {
      report.timings[t] += timings[s][t];
      report.overall += timings[s][t];
    }
  }
  return report;
}

}  // namespace rgbd::tracking
