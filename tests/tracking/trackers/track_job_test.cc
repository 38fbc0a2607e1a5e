// Running trackers over written synthetic sequences: one sequence, a
// dataset batch in parallel, cancelling, and bad input.
#include "tracking/trackers/track_job.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "tests/test_support.h"
#include "tests/tracking/synth/synth_fixtures.h"
#include "tracking/core/data_error.h"
#include "tracking/io/dataset.h"
#include "tracking/io/ptb_format.h"
#include "tracking/io/sequence_info.h"
#include "tracking/synth/synth_scene.h"

namespace rgbd::tracking {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 8;

// Two short 320x240 sequences "walk" and "walk2" (different seeds) in a
// dataset folder with a manifest, written once for the whole suite.
class TrackJobTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("rgbdtrack_track_job");
    dataset_ = dir_->path() / "dataset";
    ASSERT_TRUE(testing::WriteTinyDataset(dataset_, {{"walk", 1}, {"walk2", 2}}, 320, 240,
                                          kFrames, /*textured_target=*/true));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  static fs::path Sequence1() { return dataset_ / "walk"; }

  static test::TempDir* dir_;
  static fs::path dataset_;
  test::TempDir out_{"rgbdtrack_track_out"};
};

test::TempDir* TrackJobTest::dir_ = nullptr;
fs::path TrackJobTest::dataset_;

TEST_F(TrackJobTest, KcfOverOneSequence) {
  TrackJobOptions options;
  options.tracker = "KCF";
  options.sequence_dir = Sequence1();
  options.results_file = out_ / "sub" / "walk.txt";
  ASSERT_TRUE(options.Check());
  std::vector<double> fractions;
  const std::optional<TrackRun> run = TrackJob(options).Run([&](double f) {
    fractions.push_back(f);
    return true;
  });
  ASSERT_TRUE(run);
  EXPECT_EQ(run->tracker, "kcf");
  EXPECT_EQ(run->sequence, "walk");
  ASSERT_EQ(static_cast<int>(run->results.size()), kFrames);
  const Box init = ReadPtbInit(Sequence1() / "init.txt");
  ASSERT_TRUE(run->results[0].box);
  EXPECT_EQ(*run->results[0].box, init);
  EXPECT_EQ(run->results[0].confidence, 1.0);
  // Timing covers the Update calls only: one per frame after the first.
  EXPECT_EQ(run->timing.updates, kFrames - 1);
  EXPECT_GT(run->timing.update_seconds, 0.0);
  EXPECT_GT(run->timing.Fps(), 0.0);
  // Progress after every frame, ending at 1.
  ASSERT_EQ(static_cast<int>(fractions.size()), kFrames);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  for (size_t i = 1; i < fractions.size(); ++i) EXPECT_GT(fractions[i], fractions[i - 1]);

  // The file reads back: same boxes (to the writer's precision) and the
  // confidence column.
  const std::vector<TrackResult> back = ReadPtbResults(options.results_file);
  ASSERT_EQ(back.size(), run->results.size());
  for (size_t i = 0; i < back.size(); ++i) {
    ASSERT_EQ(back[i].box.has_value(), run->results[i].box.has_value()) << i;
    EXPECT_EQ(back[i].confidence, run->results[i].confidence) << i;
    if (!back[i].box) continue;
    EXPECT_NEAR(back[i].box->x, run->results[i].box->x, 1e-6) << i;
    EXPECT_NEAR(back[i].box->w, run->results[i].box->w, 1e-6) << i;
  }
  // KCF keeps the walker on these few frames: the last box still overlaps
  // the ground truth (the measured IoU is about 0.6 or more).
  const SequenceInfo info = ReadPtbSequence(Sequence1());
  ASSERT_TRUE(run->results.back().box);
  ASSERT_TRUE(info.ground_truth.back());
  EXPECT_GT(Iou(*run->results.back().box, *info.ground_truth.back()), 0.3);
}

TEST_F(TrackJobTest, CancelStopsWithoutWriting) {
  TrackJobOptions options;
  options.tracker = "mosse";
  options.sequence_dir = Sequence1();
  options.results_file = out_ / "cancelled.txt";
  int calls = 0;
  const std::optional<TrackRun> run = TrackJob(options).Run([&](double) {
    return ++calls < 3;
  });
  EXPECT_FALSE(run);
  EXPECT_EQ(calls, 3);
  EXPECT_FALSE(fs::exists(options.results_file));
}

TEST_F(TrackJobTest, BadInput) {
  TrackJobOptions options;
  options.tracker = "nosuch";
  options.sequence_dir = Sequence1();
  EXPECT_THROW(TrackJob(options).Run(), std::invalid_argument);
  options.tracker = "kcf";
  options.sequence_dir = out_ / "missing";
  EXPECT_THROW(TrackJob(options).Run(), DataError);
  options.sequence_dir.clear();
  EXPECT_FALSE(options.Check());
  EXPECT_THROW(TrackJob(options).Run(), std::invalid_argument);
}

TEST_F(TrackJobTest, NoInitBoxIsADataError) {
  // A copy of the sequence without init.txt whose ground truth starts with
  // an empty frame.
  const fs::path copy = out_ / "walk";
  fs::copy(Sequence1(), copy, fs::copy_options::recursive);
  fs::remove(copy / "init.txt");
  std::vector<MaybeBox> truth = ReadPtbGroundTruth(copy / "walk.txt");
  truth[0].reset();
  WritePtbGroundTruth(copy / "walk.txt", truth);
  TrackJobOptions options;
  options.tracker = "kcf";
  options.sequence_dir = copy;
  try {
    TrackJob(options).Run();
    FAIL() << "no exception";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("no init box"), std::string::npos) << e.what();
  }
}

// --init-frame and --init: frames before the start get no box, the start
// frame the given box, and the run from there is the run of a sequence that
// begins there (the tracker sees the same frames from the same box).
TEST_F(TrackJobTest, StartsOnAGivenFrameFromAGivenBox) {
  const std::vector<MaybeBox> truth = ReadPtbGroundTruth(Sequence1() / "walk.txt");
  ASSERT_TRUE(truth[3].has_value());
  const Box box = *truth[3];
  TrackJobOptions options;
  options.tracker = "kcf";
  options.sequence_dir = Sequence1();
  options.start.frame = 3;
  options.start.box = box;
  const std::optional<TrackRun> run = TrackJob(options).Run();
  ASSERT_TRUE(run);
  ASSERT_EQ(run->results.size(), static_cast<std::size_t>(kFrames));
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(run->results[static_cast<std::size_t>(i)].box) << i;
    EXPECT_EQ(run->results[static_cast<std::size_t>(i)].confidence, 0.0);
  }
  ASSERT_TRUE(run->results[3].box);
  EXPECT_EQ(*run->results[3].box, box);
  EXPECT_EQ(run->timing.updates, kFrames - 4);
  // Without a box the start frame's ground truth is taken.
  options.start.box.reset();
  const std::optional<TrackRun> from_truth = TrackJob(options).Run();
  ASSERT_TRUE(from_truth);
  for (int i = 3; i < kFrames; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ASSERT_EQ(from_truth->results[k].box.has_value(), run->results[k].box.has_value()) << i;
    if (run->results[k].box) {
      EXPECT_EQ(*from_truth->results[k].box, *run->results[k].box) << i;
    }
  }
  // The tracker really follows from there: a box on the target 4 frames on.
  ASSERT_TRUE(run->results[7].box && truth[7]);
  EXPECT_GT(Iou(*run->results[7].box, *truth[7]), 0.5);
}

TEST_F(TrackJobTest, BadStartsAreRefusedWithTheReason) {
  const SequenceInfo info = ReadSequenceInfo(Sequence1());
  const auto message = [&](const TrackStart& start) -> std::string {
    try {
      StartBox(info, start);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message({kFrames, std::nullopt}),
            "start frame 8 is not in the sequence (frames 0 to 7)");
  EXPECT_EQ(message({-1, std::nullopt}), "start frame -1 is not in the sequence (frames 0 to 7)");
  EXPECT_EQ(message({0, Box{400, 10, 20, 20}}),
            "start box 400,10,20,20 does not overlap the 320x240 image");
  EXPECT_EQ(message({0, Box{-30, 10, 20, 20}}),
            "start box -30,10,20,20 does not overlap the 320x240 image");
  EXPECT_EQ(message({0, Box{-10, 10, 20, 20}}), "");  // partly in the image
  EXPECT_EQ(StartBox(info, {}), InitBox(info));

  // A frame without ground truth and no box given.
  const fs::path copy = out_ / "walk";
  fs::copy(Sequence1(), copy, fs::copy_options::recursive);
  std::vector<MaybeBox> truth = ReadPtbGroundTruth(copy / "walk.txt");
  truth[5].reset();
  WritePtbGroundTruth(copy / "walk.txt", truth);
  const std::string no_truth = [&] {
    try {
      StartBox(ReadSequenceInfo(copy), {5, std::nullopt});
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(no_truth.find("no ground-truth box on frame 5 to start from; give the box"),
            std::string::npos)
      << no_truth;
}

TEST_F(TrackJobTest, BatchWritesEveryTrackerAndSequence) {
  TrackBatchOptions options;
  options.dataset_dir = dataset_;
  options.trackers = {"KCF", "mosse"};
  options.results_dir = out_ / "results";
  options.num_threads = 2;
  ASSERT_TRUE(options.Check());
  double last = 0.0;
  const std::optional<TrackBatchReport> report = TrackBatchJob(options).Run([&](double f) {
    EXPECT_GE(f, last);  // on the calling thread, so no race on `last`
    last = f;
    return true;
  });
  ASSERT_TRUE(report);
  EXPECT_DOUBLE_EQ(last, 1.0);
  EXPECT_EQ(report->trackers, (std::vector<std::string>{"kcf", "mosse"}));
  EXPECT_EQ(report->sequences, (std::vector<std::string>{"walk", "walk2"}));
  ASSERT_EQ(report->timings.size(), 2u);
  for (const TrackTiming& timing : report->timings) {
    EXPECT_EQ(timing.updates, 2 * (kFrames - 1));
    EXPECT_GT(timing.Fps(), 0.0);
  }
  EXPECT_EQ(report->overall.updates, 4 * (kFrames - 1));
  EXPECT_GT(report->overall.Fps(), 0.0);
  for (const std::string tracker : {"kcf", "mosse"}) {
    for (const std::string sequence : {"walk", "walk2"}) {
      const fs::path file = ResultsFile(options.results_dir, tracker, sequence);
      ASSERT_TRUE(fs::exists(file)) << file;
      const std::vector<TrackResult> results = ReadTrackerResults(file);
      ASSERT_EQ(static_cast<int>(results.size()), kFrames) << file;
      EXPECT_EQ(*results[0].box, ReadPtbInit(dataset_ / sequence / "init.txt")) << file;
    }
  }
  // The results folder is what `rgbdtrack eval` reads.
  EXPECT_EQ(ListTrackers(options.results_dir), (std::vector<std::string>{"kcf", "mosse"}));
}

TEST_F(TrackJobTest, BatchSameResultsAsOneSequence) {
  // Threads do not change the results: the batch file equals a single run.
  TrackBatchOptions options;
  options.dataset_dir = dataset_;
  options.trackers = {"medianflow"};
  options.results_dir = out_ / "results";
  options.num_threads = 2;
  ASSERT_TRUE(TrackBatchJob(options).Run());
  TrackJobOptions single;
  single.tracker = "medianflow";
  single.sequence_dir = Sequence1();
  single.results_file = out_ / "single.txt";
  ASSERT_TRUE(TrackJob(single).Run());
  EXPECT_EQ(test::ReadFile(single.results_file),
            test::ReadFile(ResultsFile(options.results_dir, "medianflow", "walk")));
}

// --trace: the baseline's state after Init and every Update, one row a
// frame under a header; the same file from the batch; the results do not
// change; a tracker without a state writes no trace.
TEST_F(TrackJobTest, TraceRecordsTheBaselinesStateEveryFrame) {
  TrackJobOptions plain;
  plain.tracker = "rgbdocc";
  plain.sequence_dir = Sequence1();
  plain.results_file = out_ / "plain.txt";
  ASSERT_TRUE(TrackJob(plain).Run());
  TrackJobOptions traced = plain;
  traced.results_file = out_ / "traced.txt";
  traced.trace_file = out_ / "traces" / "walk.tsv";
  const std::optional<TrackRun> run = TrackJob(traced).Run();
  ASSERT_TRUE(run);
  EXPECT_EQ(test::ReadFile(plain.results_file), test::ReadFile(traced.results_file));
  ASSERT_EQ(static_cast<int>(run->trace.size()), kFrames);
  ASSERT_FALSE(run->trace_names.empty());
  EXPECT_EQ(run->trace_names.front(), "outcome");
  for (int i = 0; i < kFrames; ++i) {
    EXPECT_EQ(run->trace[i].first, i);
    EXPECT_EQ(run->trace[i].second.size(), run->trace_names.size()) << i;
  }
  EXPECT_EQ(run->trace[0].second.front(), "started");

  const std::string text = test::ReadFile(traced.trace_file);
  std::vector<std::string> lines;
  for (std::string::size_type at = 0, end; at < text.size(); at = end + 1) {
    end = text.find('\n', at);
    ASSERT_NE(end, std::string::npos) << "the last line has no newline";
    lines.push_back(text.substr(at, end - at));
  }
  ASSERT_EQ(static_cast<int>(lines.size()), kFrames + 1);
  EXPECT_EQ(lines[0].rfind("frame\toutcome\toccluded\t", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("0\tstarted\t0\t", 0), 0u) << lines[1];
  // A frame's row: its number, then every field. The walker is in plain
  // sight: every frame after the first is tracked, outside the occlusion
  // state.
  for (int i = 1; i < kFrames; ++i) {
    EXPECT_EQ(lines[i + 1].rfind(std::to_string(i) + "\ttracked\t0\t", 0), 0u) << lines[i + 1];
    EXPECT_EQ(std::count(lines[i + 1].begin(), lines[i + 1].end(), '\t'),
              static_cast<long>(run->trace_names.size()));
  }

  TrackBatchOptions batch;
  batch.dataset_dir = dataset_;
  batch.trackers = {"rgbdocc", "kcf"};
  batch.results_dir = out_ / "results";
  batch.trace_dir = out_ / "batch_traces";
  batch.num_threads = 2;
  ASSERT_TRUE(TrackBatchJob(batch).Run());
  EXPECT_EQ(test::ReadFile(batch.trace_dir / "rgbdocc" / "walk.tsv"), text);
  EXPECT_TRUE(fs::exists(batch.trace_dir / "rgbdocc" / "walk2.tsv"));
  EXPECT_FALSE(fs::exists(batch.trace_dir / "kcf"));
  EXPECT_EQ(test::ReadFile(ResultsFile(batch.results_dir, "rgbdocc", "walk")),
            test::ReadFile(plain.results_file));
}

// A shard tracks its own sequences only (k mod N): shard 2/2 of
// {walk, walk2} is walk2, with the same results as the whole run.
TEST_F(TrackJobTest, ShardTracksItsOwnSequences) {
  TrackBatchOptions whole;
  whole.dataset_dir = dataset_;
  whole.trackers = {"kcf"};
  whole.results_dir = out_ / "whole";
  ASSERT_TRUE(TrackBatchJob(whole).Run());
  TrackBatchOptions second = whole;
  second.results_dir = out_ / "second";
  second.shard = *ParseShard("2/2");
  const std::optional<TrackBatchReport> report = TrackBatchJob(second).Run();
  ASSERT_TRUE(report);
  EXPECT_EQ(report->sequences, (std::vector<std::string>{"walk2"}));
  EXPECT_EQ(report->overall.updates, kFrames - 1);
  EXPECT_FALSE(fs::exists(ResultsFile(second.results_dir, "kcf", "walk")));
  EXPECT_EQ(test::ReadFile(ResultsFile(second.results_dir, "kcf", "walk2")),
            test::ReadFile(ResultsFile(whole.results_dir, "kcf", "walk2")));
  second.shard = Shard{2, 2};
  EXPECT_FALSE(second.Check());
}

TEST_F(TrackJobTest, ResultsDoNotDependOnWhatTheThreadDrewBefore) {
  // MIL samples its windows with OpenCV's per-thread cv::theRNG(): in a
  // batch, a worker that tracked other sequences first has moved it, so
  // the same sequence gave other boxes than alone (4 of 18 suite
  // sequences). Every run starts from a fresh thread's state.
  TrackJobOptions options;
  options.tracker = "mil";
  options.sequence_dir = Sequence1();
  options.results_file = out_ / "first.txt";
  ASSERT_TRUE(TrackJob(options).Run());
  for (int i = 0; i < 1000; ++i) cv::theRNG().next();
  std::srand(12345);
  options.results_file = out_ / "second.txt";
  ASSERT_TRUE(TrackJob(options).Run());
  EXPECT_EQ(test::ReadFile(out_ / "first.txt"), test::ReadFile(out_ / "second.txt"));
}

TEST_F(TrackJobTest, BatchProgressThatThrowsStopsTheWorkers) {
  // An exception of the callback reaches the caller after the workers have
  // joined (no std::terminate from a joinable thread).
  TrackBatchOptions options;
  options.dataset_dir = dataset_;
  options.trackers = {"mosse"};
  options.results_dir = out_ / "results";
  options.num_threads = 2;
  EXPECT_THROW(TrackBatchJob(options).Run([](double) -> bool {
    throw std::runtime_error("from the callback");
  }),
               std::runtime_error);
}

TEST_F(TrackJobTest, BatchCancelAndBadTrackers) {
  TrackBatchOptions options;
  options.dataset_dir = dataset_;
  options.trackers = {"kcf"};
  options.results_dir = out_ / "results";
  options.num_threads = 1;
  int calls = 0;
  EXPECT_FALSE(TrackBatchJob(options).Run([&](double) { return ++calls < 2; }));
  EXPECT_EQ(calls, 2);
  // Stopped in the first sequence: the second was never written.
  EXPECT_FALSE(fs::exists(ResultsFile(options.results_dir, "kcf", "walk2")));

  options.trackers = {"kcf", "nosuch"};
  EXPECT_THROW(TrackBatchJob(options).Run(), std::invalid_argument);
  options.trackers = {"kcf", "KCF"};
  EXPECT_THROW(TrackBatchJob(options).Run(), std::invalid_argument);
  options.trackers.clear();
  EXPECT_THROW(TrackBatchJob(options).Run(), std::invalid_argument);
  options.trackers = {"kcf"};
  options.dataset_dir = out_ / "missing";
  EXPECT_THROW(TrackBatchJob(options).Run(), DataError);
}

}  // namespace
}  // namespace rgbd::tracking
