#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::tracking {

// The evaluation protocol of the Princeton Tracking Benchmark (paper section
// 4.3, DESIGN.md section 4): per-frame overlap r_i, success rate against an
// overlap threshold r_t, the success curve and its area, the Type I/II/III
// decomposition of the failures, the category table with ranks, the error
// reduction between two trackers, and for comparison with CDTB/DepthTrack the
// VOT long-term precision, recall and F-score.

// A success curve samples r_t = k / 100 for k = 0 .. 100.
inline constexpr int kNumSuccessThresholds = 101;

// Threshold k of a success curve, computed as k / 100.0: summing 0.01 k times
// drifts (0.01 added 50 times is not 0.5), which would move frames whose
// overlap equals a threshold to the wrong side.
double SuccessThreshold(int k);

// How u_i compares r_i with r_t. The two differ only when r_i == r_t.
enum class SuccessComparison {
  kAtLeast,  // u_i = (r_i >= r_t): the official PTB evaluator (the default)
  kGreater,  // u_i = (r_i > r_t): as the paper's equation writes it
};

// "at-least" / "greater": stable words for files and the command line.
const char* ToString(SuccessComparison comparison);
std::optional<SuccessComparison> ParseSuccessComparison(const std::string& text);

struct EvaluationOptions {
  // r_t of the success rate, the type errors and the category table (the
  // paper's Table 1 uses 0.5).
  double threshold = 0.5;
  // >= (official evaluator) or > (paper's equation 2).
  SuccessComparison comparison = SuccessComparison::kAtLeast;

  // threshold in [0, 1].
  bool Check() const;
};

bool IsSuccess(double overlap, double threshold, SuccessComparison comparison);

// Which boxes exist in a frame.
enum class FrameCase : uint8_t {
  kBoth,         // tracker box and ground-truth box: r_i = IoU
  kNeither,      // neither: the tracker correctly reports "no target"; r_i = 1
  kTrackerOnly,  // a box where the target is absent: Type II; r_i = -1
  kTruthOnly,    // no box where the target is visible: Type III; r_i = -1
};

FrameCase ClassifyFrame(const MaybeBox& tracker, const MaybeBox& truth);

// Which failure a frame is at a threshold (DESIGN.md section 4): Type I =
// both boxes and u_i = 0; Type II = a tracker box but no ground truth; Type
// III = ground truth but no tracker box. CountSuccesses counts these, and
// the failure inspector shows them frame by frame.
enum class FailureType : uint8_t {
  kNone,      // a success (or a frame where neither box exists and u_i = 1)
  kTypeI,     // both boxes, overlap below r_t
  kTypeII,    // FrameCase::kTrackerOnly
  kTypeIII,   // FrameCase::kTruthOnly
};

// "none", "I", "II", "III".
const char* ToString(FailureType type);

// The failure type of a frame of case `frame_case` and overlap r_i
// `overlap` at the options' threshold. With kGreater at r_t = 1 a frame
// without either box fails without being any of the three types: kNone.
FailureType ClassifyFailure(FrameCase frame_case,
                            double overlap,
                            const EvaluationOptions& options);

// r_i of the paper's equation 1: IoU (areas w * h, no +1) when both boxes
// exist, 1 when neither does, -1 otherwise. As -1 < 0, a frame with only one
// box fails at every threshold, r_t = 0 included.
double FrameOverlap(const MaybeBox& tracker, const MaybeBox& truth);

// The per-frame scores of one tracker on one sequence (parallel arrays, one
// entry a frame), as the plots need them.
struct FrameScores {
  std::vector<FrameCase> cases;
  // r_i: IoU, 1 or -1.
  std::vector<double> overlaps;
  // Centre position error in pixels; NaN unless both boxes exist (the CPE is
  // undefined otherwise).
  std::vector<double> center_errors;
  // The tracker's confidence; NaN on frames without a tracker box.
  std::vector<double> confidences;

  int Size() const { return static_cast<int>(cases.size()); }
  void Append(const TrackResult& result, const MaybeBox& truth);
};

// Scores frames 0 .. min(results, truth) - 1. When the lengths differ the
// extra frames are ignored, as the official evaluator does, with a warning
// naming `results_name` (the results file).
FrameScores ScoreFrames(const std::vector<TrackResult>& results,
                        const std::vector<MaybeBox>& truth,
                        const std::string& results_name = "results");

// R = (1/N) sum u_i over `overlaps`; NaN when there are none.
double SuccessRate(const std::vector<double>& overlaps,
                   double threshold,
                   SuccessComparison comparison = SuccessComparison::kAtLeast);

// R at r_t = k / 100, k = 0 .. 100. Non-increasing in r_t.
std::vector<double> SuccessCurve(
    const std::vector<double>& overlaps,
    SuccessComparison comparison = SuccessComparison::kAtLeast);

// Area under a success curve, defined as the mean of its 101 samples (as
// OTB computes its AUC): 1 for a tracker that succeeds on every frame at
// every threshold. With kGreater the last sample (r_t = 1) is 0 for every
// tracker, so a perfect tracker gets 100/101.
double Auc(const std::vector<double>& curve);

// Failures at a threshold, as fractions of the frames: I = both boxes exist
// and u_i = 0; II = tracker box, no ground truth; III = ground truth, no
// tracker box. 1 - R = I + II + III holds for every r_t with kAtLeast, and for
// r_t < 1 with kGreater (at r_t = 1, kGreater fails the frames where neither
// box exists, which are none of the three types).
struct TypeErrors {
  double type1 = 0.0;
  double type2 = 0.0;
  double type3 = 0.0;
  double Total() const { return type1 + type2 + type3; }
};

// Mean of the finite centre errors; NaN when there are none.
double MeanCenterError(const FrameScores& scores);

// Integer counts of successes and failures, so that pooling frames over
// sequences, categories and shards is exact (R = (1/N) sum u_i over the pooled
// frames, as Table 1 pools them).
struct SuccessCounts {
  // N.
  int64_t frames = 0;
  // Successes at r_t = k / 100.
  std::array<int64_t, kNumSuccessThresholds> curve{};
  // Successes at the options' threshold.
  int64_t successes = 0;
  // Type I, II, III failures at the options' threshold.
  int64_t type1 = 0;
  int64_t type2 = 0;
  int64_t type3 = 0;

  SuccessCounts& operator+=(const SuccessCounts& other);

  // NaN (and a curve of NaN) when frames == 0.
  double Success() const;
  std::vector<double> SuccessCurve() const;
  double Auc() const;
  TypeErrors Errors() const;
};

SuccessCounts CountSuccesses(const FrameScores& scores, const EvaluationOptions& options);

// Standard competition ranking ("1224") of `values`, larger is better: tied
// values share the best rank and the next rank skips. NaN values are not
// ranked and get rank 0.
std::vector<int> RankDescending(const std::vector<double>& values);

// Mean of the non-zero ranks; NaN when all are 0.
double AverageRank(const std::vector<int>& ranks);

// The paper's Table 1: success at r_t per tracker (row) and category
// (column), the rank of each tracker in each column, and the average rank
// over the columns that have sequences.
struct CategoryTable {
  std::vector<std::string> trackers;
  std::vector<std::string> categories;
  // Per column: the number of sequences in the category.
  std::vector<int> sequences;
  // [tracker][category]; NaN when the category has no sequences.
  std::vector<std::vector<double>> success;
  // [tracker][category]; 0 when not ranked.
  std::vector<std::vector<int>> ranks;
  // Per tracker; NaN when no column is ranked.
  std::vector<double> avg_ranks;
};

// Fills table->ranks and table->avg_ranks from table->success. A column
// without sequences (sequences[c] == 0, or every value NaN) is not ranked and
// does not count in the average.
void RankTable(CategoryTable* table);

// Error reduction of tracker A over tracker B, as the paper states it:
// (e_B - e_A) / e_B with e = 1 - R. NaN when e_B == 0 (B makes no error).
double ErrorReduction(double success_a, double success_b);

// VOT long-term measures (CDTB, DepthTrack). A prediction at confidence
// threshold tau is a tracker box whose confidence is >= tau. For one sequence:
// precision(tau) = mean of Omega over the frames with a prediction, where
// Omega is the IoU with the ground truth and 0 where the ground truth is
// absent (CDTB's definition); recall(tau) = sum of those Omega / number of
// frames with a visible target. Frames without a tracker box never count as
// predictions, whatever confidence the file gives them. As the VOT toolkit
// does, precision is 1 and recall 0 when a sequence has no prediction at tau,
// and the curves are averaged over the sequences (sequences without a visible
// target are left out of the recall average); F = 2PR / (P + R) is maximised
// over tau. Unlike the toolkit, which samples 100 quantiles of the
// confidences, tau runs over every distinct confidence, so the maximum is
// exact.
struct PrecisionRecallPoint {
  double threshold = 0.0;
  double precision = 0.0;
  double recall = 0.0;
  double f_score = 0.0;
};

struct LongTermScores {
  // At the tau that maximises F; NaN when no sequence has a prediction.
  double precision = 0.0;
  double recall = 0.0;
  double f_score = 0.0;
  double threshold = 0.0;
  // One point per distinct confidence, tau decreasing.
  std::vector<PrecisionRecallPoint> curve;
};

LongTermScores EvaluateLongTerm(const std::vector<const FrameScores*>& sequences);

}  // namespace rgbd::tracking
