#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tracking/core/progress.h"
#include "tracking/core/shard.h"
#include "tracking/io/dataset.h"
#include "tracking/io/ptb_format.h"
#include "tracking/io/sequence.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::tracking {

// Running trackers over sequences (`rgbdtrack track`): one tracker over one
// sequence, or several trackers over every sequence of a dataset, in
// parallel, writing PTB results files RESDIR/<tracker>/<seq>.txt with the
// confidence as 6th column.

// Speed of a run. Only Update() calls are timed (steady_clock), not frame
// loading nor Init, so that the figure is the tracker's and not the disk's.
struct TrackTiming {
  int updates = 0;
  double update_seconds = 0.0;

  // updates / update_seconds; 0 when nothing was timed.
  double Fps() const;
  TrackTiming& operator+=(const TrackTiming& other);
};

struct TrackRun {
  std::string tracker;
  std::string sequence;
  // One per frame; frame 0 is the init box with confidence 1.
  std::vector<TrackResult> results;
  TrackTiming timing;
  // With a trace recorded (and a tracker that has one, Tracker::Trace):
  // the field names, and for each frame from the start frame on its
  // number and values.
  std::vector<std::string> trace_names;
  std::vector<std::pair<int, std::vector<std::string>>> trace;
};

// The trace of `run` as a tab-separated table: a header "frame" and the
// field names, then a row per frame. Throws DataError naming the file when
// it cannot be written. Nothing is written for a run without a trace.
void WriteTrace(const std::filesystem::path& file, const TrackRun& run);

// The box a tracker starts from: init.txt, else the first ground-truth row
// (ReadPtbSequence already falls back to it). Throws DataError naming the
// sequence folder when there is none.
Box InitBox(const SequenceInfo& info);

// Where a run starts (`track --init-frame N --init x,y,w,h`): a recording
// without ground truth or init.txt (a TUM one, say), or a target that comes
// into view later.
struct TrackStart {
  // The frame the tracker is initialised on; the frames before it get no
  // box, with confidence 0.
  int frame = 0;
  // The box there; none: InitBox on frame 0, the ground-truth box of
  // `frame` otherwise.
  std::optional<Box> box;
};

// The box of `start` for `info`. Throws std::invalid_argument when the frame
// is not in the sequence or the box does not overlap the image, DataError
// when no box is given and the sequence has none for that frame.
Box StartBox(const SequenceInfo& info, const TrackStart& start);

// OpenCV's legacy trackers draw from rand(), MIL from cv::theRNG(), both
// one state per thread: RunTracker (and any loop that runs trackers as it
// does) resets both before Init, so that a run's boxes do not depend on what
// the worker tracked before.
void ResetRunRandomness();

// Runs `tracker` over `sequence` from `start` (by default its init box on
// frame 0). `progress` is called after each frame with the fraction done;
// returning false cancels and RunTracker returns none. Throws DataError for
// an unreadable frame or a missing init box, std::invalid_argument for a bad
// start (StartBox) or when the tracker refuses the box.
// With `record_trace`, the run keeps the tracker's Trace() after Init and
// after every Update.
std::optional<TrackRun> RunTracker(Tracker& tracker,
                                   Sequence& sequence,
                                   const ProgressCallback& progress = {},
                                   const TrackStart& start = {},
                                   bool record_trace = false);

// Makes the tracker of a name (a tuned baseline, say); an empty factory
// means CreateTracker. Its Name() names the results.
using TrackerFactory = std::function<std::unique_ptr<Tracker>(const std::string& name)>;

struct TrackJobOptions {
  // A name of TrackerNames(), any case.
  std::string tracker;
  // A sequence folder (PTB, or another format Sequence::Open reads).
  std::filesystem::path sequence_dir;
  // The PTB results file; empty: not written.
  std::filesystem::path results_file;
  // The tracker's per-frame trace (WriteTrace); empty: none recorded.
  std::filesystem::path trace_file;
  // Empty: CreateTracker.
  TrackerFactory create_tracker;
  // Frame 0 and the sequence's init box unless set.
  TrackStart start;

  // Non-empty tracker and sequence_dir.
  bool Check() const;
};

// One tracker over one sequence.
class TrackJob {
 public:
  explicit TrackJob(TrackJobOptions options);

  // Throws std::invalid_argument for failed Check() or an unknown tracker,
  // DataError for a bad sequence; none when cancelled (no file written).
  std::optional<TrackRun> Run(const ProgressCallback& progress = {}) const;

 private:
  TrackJobOptions options_;
};

struct TrackBatchOptions {
  // DIR/<seq>/ and a manifest (see ReadDataset).
  std::filesystem::path dataset_dir;
  // How the dataset is read (follow_links; the categories are not used).
  DatasetOptions dataset;
  // Names of TrackerNames(), any case; results go under their lower-case
  // name.
  std::vector<std::string> trackers;
  // RESDIR: RESDIR/<tracker>/<seq>.txt.
  std::filesystem::path results_dir;
  // Non-empty: each run's trace (WriteTrace) as TRACEDIR/<tracker>/<seq>.tsv.
  std::filesystem::path trace_dir;
  // Only the sequences of this shard (all by default): N processes or
  // machines, each with its own shard, write the results of the whole
  // dataset into one RESDIR between them.
  Shard shard;
  // Sequences run in parallel, each thread with its own tracker instances
  // and its own Sequence (frames are not shared between threads); 0: one
  // per core.
  int num_threads = 1;
  // Empty: CreateTracker. Called on the workers, once per tracker and
  // sequence, so it must be safe to call from several threads at once.
  TrackerFactory create_tracker;

  // Non-empty folders and trackers, num_threads >= 0, a valid shard.
  bool Check() const;
};

struct TrackBatchReport {
  // Lower-case tracker names, in the order given.
  std::vector<std::string> trackers;
  // Aligned with `trackers`: the timing summed over the sequences.
  std::vector<TrackTiming> timings;
  // Over every tracker and sequence: the overall fps.
  TrackTiming overall;
  // Names of the sequences tracked (those of the shard), in dataset order.
  std::vector<std::string> sequences;
};

// Several trackers over every sequence of a dataset.
class TrackBatchJob {
 public:
  explicit TrackBatchJob(TrackBatchOptions options);

  // `progress` is called on the calling thread (never on a worker) with the
  // fraction of frames done over all sequences and trackers; returning false
  // stops the workers after their current frame and Run returns none (files
  // already written stay). Throws std::invalid_argument for failed Check(),
  // an unknown or repeated tracker; DataError for a bad dataset or
  // sequence (the first error of any worker stops the others).
  std::optional<TrackBatchReport> Run(const ProgressCallback& progress = {}) const;

 private:
  TrackBatchOptions options_;
};

}  // namespace rgbd::tracking
