#include "tracking/eval/evaluation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

#include "tracking/core/logging.h"

namespace rgbd::tracking {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool HasTrackerBox(FrameCase c) {
  return c == FrameCase::kBoth || c == FrameCase::kTrackerOnly;
}
bool HasTruthBox(FrameCase c) {
  return c == FrameCase::kBoth || c == FrameCase::kTruthOnly;
}

// The number of thresholds k / 100 at which `overlap` succeeds: the curve is
// non-increasing, so the successes are a prefix of k = 0, 1, ...
int SuccessfulThresholds(double overlap, SuccessComparison comparison) {
  int k = 0;
  while (k < kNumSuccessThresholds && IsSuccess(overlap, SuccessThreshold(k), comparison))
    ++k;
  return k;
}

}  // namespace

double SuccessThreshold(int k) { return k / 100.0; }

const char* ToString(SuccessComparison comparison) {
  switch (comparison) {
    case SuccessComparison::kAtLeast:
      return "at-least";
    case SuccessComparison::kGreater:
      return "greater";
  }
  return "unknown";
}

std::optional<SuccessComparison> ParseSuccessComparison(const std::string& text) {
  if (text == "at-least" || text == ">=") return SuccessComparison::kAtLeast;
  if (text == "greater" || text == ">") return SuccessComparison::kGreater;
  return std::nullopt;
}

bool EvaluationOptions::Check() const { return threshold >= 0.0 && threshold <= 1.0; }

bool IsSuccess(double overlap, double threshold, SuccessComparison comparison) {
  return comparison == SuccessComparison::kAtLeast ? overlap >= threshold
                                                   : overlap > threshold;
}

FrameCase ClassifyFrame(const MaybeBox& tracker, const MaybeBox& truth) {
  if (tracker && truth) return FrameCase::kBoth;
  if (tracker) return FrameCase::kTrackerOnly;
  if (truth) return FrameCase::kTruthOnly;
  return FrameCase::kNeither;
}

const char* ToString(FailureType type) {
  switch (type) {
    case FailureType::kTypeI:
      return "I";
    case FailureType::kTypeII:
      return "II";
    case FailureType::kTypeIII:
      return "III";
    case FailureType::kNone:
      break;
  }
  return "none";
}

FailureType ClassifyFailure(FrameCase frame_case,
                            double overlap,
                            const EvaluationOptions& options) {
  switch (frame_case) {
    case FrameCase::kBoth:
      return IsSuccess(overlap, options.threshold, options.comparison) ? FailureType::kNone
                                                                        : FailureType::kTypeI;
    case FrameCase::kTrackerOnly:
      return FailureType::kTypeII;
    case FrameCase::kTruthOnly:
      return FailureType::kTypeIII;
    case FrameCase::kNeither:
      break;
  }
  return FailureType::kNone;
}

double FrameOverlap(const MaybeBox& tracker, const MaybeBox& truth) {
  switch (ClassifyFrame(tracker, truth)) {
    case FrameCase::kBoth:
      return Iou(*tracker, *truth);
    case FrameCase::kNeither:
      return 1.0;
    case FrameCase::kTrackerOnly:
    case FrameCase::kTruthOnly:
      break;
  }
  return -1.0;
}

void FrameScores::Append(const TrackResult& result, const MaybeBox& truth) {
  const FrameCase c = ClassifyFrame(result.box, truth);
  cases.push_back(c);
  overlaps.push_back(FrameOverlap(result.box, truth));
  center_errors.push_back(c == FrameCase::kBoth ? CenterDistance(*result.box, *truth)
                                                : kNaN);
  confidences.push_back(result.box ? result.confidence : kNaN);
}

FrameScores ScoreFrames(const std::vector<TrackResult>& results,
                        const std::vector<MaybeBox>& truth,
                        const std::string& results_name) {
  const std::size_t n = std::min(results.size(), truth.size());
  if (results.size() != truth.size()) {
    LogWarning(results_name + ": " + std::to_string(results.size()) +
               " result lines for " + std::to_string(truth.size()) +
               " ground-truth frames; comparing the first " + std::to_string(n));
  }
  FrameScores scores;
  scores.cases.reserve(n);
  scores.overlaps.reserve(n);
  scores.center_errors.reserve(n);
  scores.confidences.reserve(n);
  for (std::size_t i = 0; i < n; ++i) scores.Append(results[i], truth[i]);
  return scores;
}

double SuccessRate(const std::vector<double>& overlaps,
                   double threshold,
                   SuccessComparison comparison) {
  if (overlaps.empty()) return kNaN;
  const auto successes = std::count_if(overlaps.begin(), overlaps.end(), [&](double r) {
    return IsSuccess(r, threshold, comparison);
  });
  return static_cast<double>(successes) / static_cast<double>(overlaps.size());
}

std::vector<double> SuccessCurve(const std::vector<double>& overlaps,
                                 SuccessComparison comparison) {
  std::vector<double> curve(kNumSuccessThresholds);
  for (int k = 0; k < kNumSuccessThresholds; ++k) {
    curve[k] = SuccessRate(overlaps, SuccessThreshold(k), comparison);
  }
  return curve;
}

double Auc(const std::vector<double>& curve) {
  if (curve.empty()) return kNaN;
  double sum = 0.0;
  for (double value : curve) sum += value;
  return sum / static_cast<double>(curve.size());
}

double MeanCenterError(const FrameScores& scores) {
  double sum = 0.0;
  int n = 0;
  for (double e : scores.center_errors) {
    if (std::isfinite(e)) {
      sum += e;
      ++n;
    }
  }
  return n > 0 ? sum / n : kNaN;
}

SuccessCounts& SuccessCounts::operator+=(const SuccessCounts& other) {
  frames += other.frames;
  for (int k = 0; k < kNumSuccessThresholds; ++k) curve[k] += other.curve[k];
  successes += other.successes;
  type1 += other.type1;
  type2 += other.type2;
  type3 += other.type3;
  return *this;
}

double SuccessCounts::Success() const {
  return frames > 0 ? static_cast<double>(successes) / static_cast<double>(frames) : kNaN;
}

std::vector<double> SuccessCounts::SuccessCurve() const {
  std::vector<double> out(kNumSuccessThresholds, kNaN);
  if (frames == 0) return out;
  for (int k = 0; k < kNumSuccessThresholds; ++k) {
    out[k] = static_cast<double>(curve[k]) / static_cast<double>(frames);
  }
  return out;
}

double SuccessCounts::Auc() const {
  // The mean of the 101 rates, as one division of integers: exact to the last
  // bit, and the same however the frames were pooled.
  if (frames == 0) return kNaN;
  int64_t sum = 0;
  for (int64_t c : curve) sum += c;
  return static_cast<double>(sum) / (static_cast<double>(frames) * kNumSuccessThresholds);
}

TypeErrors SuccessCounts::Errors() const {
  if (frames == 0) return {kNaN, kNaN, kNaN};
  const auto n = static_cast<double>(frames);
  return {type1 / n, type2 / n, type3 / n};
}

SuccessCounts CountSuccesses(const FrameScores& scores,
                             const EvaluationOptions& options) {
  SuccessCounts counts;
  counts.frames = scores.Size();
  for (int i = 0; i < scores.Size(); ++i) {
    const double r = scores.overlaps[i];
    const int passed = SuccessfulThresholds(r, options.comparison);
    for (int k = 0; k < passed; ++k) ++counts.curve[k];
    if (IsSuccess(r, options.threshold, options.comparison)) ++counts.successes;
    switch (ClassifyFailure(scores.cases[i], r, options)) {
      case FailureType::kTypeI:
        ++counts.type1;
        break;
      case FailureType::kTypeII:
        ++counts.type2;
        break;
      case FailureType::kTypeIII:
        ++counts.type3;
        break;
      case FailureType::kNone:
        break;
    }
  }
  return counts;
}

std::vector<int> RankDescending(const std::vector<double>& values) {
  std::vector<int> ranks(values.size(), 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i])) continue;
    int better = 0;
    for (double other : values) {
      if (!std::isnan(other) && other > values[i]) ++better;
    }
    ranks[i] = better + 1;
  }
  return ranks;
}

double AverageRank(const std::vector<int>& ranks) {
  int sum = 0;
  int n = 0;
  for (int rank : ranks) {
    if (rank > 0) {
      sum += rank;
      ++n;
    }
  }
  return n > 0 ? static_cast<double>(sum) / n : kNaN;
}

void RankTable(CategoryTable* table) {
  const std::size_t rows = table->trackers.size();
  const std::size_t columns = table->categories.size();
  table->ranks.assign(rows, std::vector<int>(columns, 0));
  for (std::size_t c = 0; c < columns; ++c) {
    if (c < table->sequences.size() && table->sequences[c] == 0) continue;
    std::vector<double> column(rows);
    for (std::size_t t = 0; t < rows; ++t) column[t] = table->success[t][c];
    const std::vector<int> ranks = RankDescending(column);
    for (std::size_t t = 0; t < rows; ++t) table->ranks[t][c] = ranks[t];
  }
  table->avg_ranks.resize(rows);
  for (std::size_t t = 0; t < rows; ++t)
    table->avg_ranks[t] = AverageRank(table->ranks[t]);
}

double ErrorReduction(double success_a, double success_b) {
  const double error_a = 1.0 - success_a;
  const double error_b = 1.0 - success_b;
  if (error_b == 0.0) return kNaN;
  return (error_b - error_a) / error_b;
}

LongTermScores EvaluateLongTerm(const std::vector<const FrameScores*>& sequences) {
  // Per sequence: the predictions' (confidence, Omega), by confidence
  // decreasing, so that the predictions at tau are a prefix.
  struct SequencePredictions {
    std::vector<std::pair<double, double>> predictions;
    int visible = 0;
  };
  std::vector<SequencePredictions> per_sequence;
  std::vector<double> thresholds;
  for (const FrameScores* scores : sequences) {
    SequencePredictions seq;
    for (int i = 0; i < scores->Size(); ++i) {
      const FrameCase c = scores->cases[i];
      if (HasTruthBox(c)) ++seq.visible;
      const double confidence = scores->confidences[i];
      // A box without a usable confidence passes no threshold.
      if (!HasTrackerBox(c) || std::isnan(confidence)) continue;
      const double omega = c == FrameCase::kBoth ? scores->overlaps[i] : 0.0;
      seq.predictions.emplace_back(confidence, omega);
      thresholds.push_back(confidence);
    }
    std::sort(seq.predictions.begin(),
              seq.predictions.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
    per_sequence.push_back(std::move(seq));
  }
  std::sort(thresholds.begin(), thresholds.end(), std::greater<>());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());

  LongTermScores scores;
  scores.precision = scores.recall = scores.f_score = scores.threshold = kNaN;
  std::vector<std::size_t> taken(per_sequence.size(), 0);
  std::vector<double> omega_sums(per_sequence.size(), 0.0);
  for (double tau : thresholds) {
    double precision_sum = 0.0;
    double recall_sum = 0.0;
    int recall_sequences = 0;
    for (std::size_t s = 0; s < per_sequence.size(); ++s) {
      const SequencePredictions& seq = per_sequence[s];
      while (taken[s] < seq.predictions.size() &&
             seq.predictions[taken[s]].first >= tau) {
        omega_sums[s] += seq.predictions[taken[s]].second;
        ++taken[s];
      }
      precision_sum += taken[s] > 0 ? omega_sums[s] / static_cast<double>(taken[s]) : 1.0;
      if (seq.visible > 0) {
        recall_sum += omega_sums[s] / seq.visible;
        ++recall_sequences;
      }
    }
    PrecisionRecallPoint point;
    point.threshold = tau;
    point.precision = precision_sum / static_cast<double>(per_sequence.size());
    point.recall = recall_sequences > 0 ? recall_sum / recall_sequences : kNaN;
    const double pr = point.precision + point.recall;
    point.f_score = pr > 0.0 ? 2.0 * point.precision * point.recall / pr : 0.0;
    // The first (highest) tau wins ties, as in the VOT toolkit.
    if (scores.curve.empty() || point.f_score > scores.f_score) {
      scores.precision = point.precision;
      scores.recall = point.recall;
      scores.f_score = point.f_score;
      scores.threshold = tau;
    }
    scores.curve.push_back(point);
  }
  return scores;
}

}  // namespace rgbd::tracking
