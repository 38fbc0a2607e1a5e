// The metrics of the PTB protocol (paper section 4.3, DESIGN.md section 4),
// each rule on hand-computed numbers, and the paper's own Table 1.
#include "tests/warning_capture.h"
#include "tracking/eval/evaluation.h"

#include <cmath>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tracking/core/logging.h"
#include "tracking/io/dataset.h"

namespace rgbd::tracking {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using test::WarningCapture;

TrackResult Result(const MaybeBox& box, double confidence = 1.0) {
  return {box, confidence};
}

// Two 30x10 boxes 10 px apart: intersection 20x10 = 200, union 400, IoU 0.5
// exactly; centres (15, 5) and (25, 5), 10 px apart.
const Box kA{0, 0, 30, 10};
const Box kHalfOfA{10, 0, 30, 10};
// 10x10 boxes offset by (5, 5): intersection 25, union 175, IoU 1/7.
const Box kB{0, 0, 10, 10};
const Box kSeventhOfB{5, 5, 10, 10};

TEST(EvaluationTest, OverlapHasThreeCases) {
  EXPECT_EQ(FrameOverlap(kA, kHalfOfA), 0.5);
  EXPECT_DOUBLE_EQ(FrameOverlap(kB, kSeventhOfB), 1.0 / 7.0);
  EXPECT_EQ(FrameOverlap(kA, kA), 1.0);
  // No +1 on areas: 1x1 boxes side by side do not overlap.
  EXPECT_EQ(FrameOverlap(Box{0, 0, 1, 1}, Box{1, 0, 1, 1}), 0.0);
  // Neither box: the tracker is right that the target is absent.
  EXPECT_EQ(FrameOverlap(std::nullopt, std::nullopt), 1.0);
  // One box only, either way round.
  EXPECT_EQ(FrameOverlap(kA, std::nullopt), -1.0);
  EXPECT_EQ(FrameOverlap(std::nullopt, kA), -1.0);

  EXPECT_EQ(ClassifyFrame(kA, kA), FrameCase::kBoth);
  EXPECT_EQ(ClassifyFrame(std::nullopt, std::nullopt), FrameCase::kNeither);
  EXPECT_EQ(ClassifyFrame(kA, std::nullopt), FrameCase::kTrackerOnly);
  EXPECT_EQ(ClassifyFrame(std::nullopt, kA), FrameCase::kTruthOnly);
}

TEST(EvaluationTest, OneBoxOnlyFailsEvenAtThresholdZero) {
  for (auto comparison : {SuccessComparison::kAtLeast, SuccessComparison::kGreater}) {
    EXPECT_FALSE(IsSuccess(FrameOverlap(kA, std::nullopt), 0.0, comparison));
    EXPECT_FALSE(IsSuccess(FrameOverlap(std::nullopt, kA), 0.0, comparison));
    EXPECT_EQ(SuccessRate({-1.0, -1.0}, 0.0, comparison), 0.0);
  }
  // Disjoint boxes (IoU 0) pass r_t = 0 with >=, not with >.
  const double disjoint = FrameOverlap(Box{0, 0, 5, 5}, Box{50, 50, 5, 5});
  EXPECT_EQ(disjoint, 0.0);
  EXPECT_TRUE(IsSuccess(disjoint, 0.0, SuccessComparison::kAtLeast));
  EXPECT_FALSE(IsSuccess(disjoint, 0.0, SuccessComparison::kGreater));
}

TEST(EvaluationTest, EqualityAtTheThresholdDependsOnTheComparison) {
  const double r = FrameOverlap(kA, kHalfOfA);  // 0.5 exactly
  EXPECT_TRUE(IsSuccess(r, 0.5, SuccessComparison::kAtLeast));
  EXPECT_FALSE(IsSuccess(r, 0.5, SuccessComparison::kGreater));
  // {0.5, 0.5, 0.2, 1}: >= passes 3 of 4 at 0.5, > only the 1.
  const std::vector<double> overlaps = {0.5, 0.5, 0.2, 1.0};
  EXPECT_EQ(SuccessRate(overlaps, 0.5, SuccessComparison::kAtLeast), 0.75);
  EXPECT_EQ(SuccessRate(overlaps, 0.5, SuccessComparison::kGreater), 0.25);
  EXPECT_TRUE(std::isnan(SuccessRate({}, 0.5)));

  EXPECT_EQ(ParseSuccessComparison("at-least"), SuccessComparison::kAtLeast);
  EXPECT_EQ(ParseSuccessComparison(">"), SuccessComparison::kGreater);
  EXPECT_FALSE(ParseSuccessComparison("gt").has_value());
  EXPECT_STREQ(ToString(SuccessComparison::kGreater), "greater");
}

TEST(EvaluationTest, ThresholdsAreExactHundredths) {
  EXPECT_EQ(SuccessThreshold(0), 0.0);
  EXPECT_EQ(SuccessThreshold(50), 0.5);
  EXPECT_EQ(SuccessThreshold(57), 0.57);
  EXPECT_EQ(SuccessThreshold(100), 1.0);
  // Why not a running sum: 0.01 added 6 times is 0.060000000000000005, so a
  // frame with IoU 0.06 would fail "its" threshold.
  double sum = 0.0;
  for (int k = 0; k < 6; ++k) sum += 0.01;
  EXPECT_NE(sum, 0.06);
  EXPECT_EQ(SuccessThreshold(6), 0.06);
  // With the exact thresholds, an overlap of k/100 passes threshold k.
  for (int k = 0; k <= 100; ++k) {
    const std::vector<double> curve = SuccessCurve({k / 100.0});
    EXPECT_EQ(curve[k], 1.0) << k;
    if (k < 100) {
      EXPECT_EQ(curve[k + 1], 0.0) << k;
    }
  }
}

TEST(EvaluationTest, SuccessCurveIsMonotoneAndHandComputed) {
  // One frame at r = 0.25: >= passes k = 0..25 (26 thresholds), > passes
  // k = 0..24 (25 thresholds).
  const std::vector<double> at_least = SuccessCurve({0.25}, SuccessComparison::kAtLeast);
  ASSERT_EQ(at_least.size(), 101u);
  EXPECT_EQ(at_least[25], 1.0);
  EXPECT_EQ(at_least[26], 0.0);
  EXPECT_DOUBLE_EQ(Auc(at_least), 26.0 / 101.0);
  EXPECT_DOUBLE_EQ(Auc(SuccessCurve({0.25}, SuccessComparison::kGreater)), 25.0 / 101.0);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> overlaps;
  for (int i = 0; i < 500; ++i) {
    const double u = uniform(rng);
    overlaps.push_back(u < 0.1 ? -1.0 : (u < 0.15 ? 1.0 : uniform(rng)));
  }
  for (auto comparison : {SuccessComparison::kAtLeast, SuccessComparison::kGreater}) {
    const std::vector<double> curve = SuccessCurve(overlaps, comparison);
    for (int k = 1; k <= 100; ++k) EXPECT_LE(curve[k], curve[k - 1]) << k;
    EXPECT_LT(curve[0], 1.0);  // the -1 frames fail at r_t = 0 too
  }
}

TEST(EvaluationTest, PerfectTrackerHasAucOne) {
  // Boxes that match, and frames where both agree the target is absent.
  const std::vector<double> perfect = {1.0, 1.0, 1.0, 1.0};
  EXPECT_EQ(Auc(SuccessCurve(perfect, SuccessComparison::kAtLeast)), 1.0);
  // The paper's ">" fails everything at r_t = 1.
  EXPECT_DOUBLE_EQ(Auc(SuccessCurve(perfect, SuccessComparison::kGreater)),
                   100.0 / 101.0);
}

// Six frames, one of each kind (the IoU 0.5 frame sits on the threshold).
FrameScores SixFrames() {
  const std::vector<TrackResult> results = {Result(kHalfOfA),
                                            Result(kSeventhOfB),
                                            Result(kA),
                                            Result(std::nullopt),
                                            Result(std::nullopt),
                                            Result(kB)};
  const std::vector<MaybeBox> truth = {kA, kB, std::nullopt, kA, std::nullopt, kB};
  return ScoreFrames(results, truth);
}

TEST(EvaluationTest, TypeErrorsAreHandComputed) {
  const FrameScores scores = SixFrames();
  ASSERT_EQ(scores.Size(), 6);
  EXPECT_EQ(scores.overlaps, (std::vector<double>{0.5, 1.0 / 7.0, -1.0, -1.0, 1.0, 1.0}));
  EXPECT_EQ(scores.center_errors[0], 10.0);
  EXPECT_DOUBLE_EQ(scores.center_errors[1], std::hypot(5.0, 5.0));
  EXPECT_TRUE(std::isnan(scores.center_errors[2]));
  EXPECT_TRUE(std::isnan(scores.center_errors[3]));
  EXPECT_EQ(scores.center_errors[5], 0.0);
  EXPECT_DOUBLE_EQ(MeanCenterError(scores), (10.0 + std::hypot(5.0, 5.0) + 0.0) / 3.0);
  EXPECT_EQ(scores.confidences[2], 1.0);
  EXPECT_TRUE(std::isnan(scores.confidences[3]));

  // >= 0.5: successes are frames 0, 4, 5; Type I frame 1, II frame 2, III frame 3.
  SuccessCounts counts = CountSuccesses(scores, {0.5, SuccessComparison::kAtLeast});
  EXPECT_EQ(counts.frames, 6);
  EXPECT_EQ(counts.successes, 3);
  EXPECT_EQ(counts.type1, 1);
  EXPECT_EQ(counts.type2, 1);
  EXPECT_EQ(counts.type3, 1);
  EXPECT_EQ(counts.Success(), 0.5);
  const TypeErrors errors = counts.Errors();
  EXPECT_DOUBLE_EQ(errors.type1, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(errors.type2, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(errors.type3, 1.0 / 6.0);
  // > 0.5: the frame at 0.5 becomes a Type I failure.
  counts = CountSuccesses(scores, {0.5, SuccessComparison::kGreater});
  EXPECT_EQ(counts.successes, 2);
  EXPECT_EQ(counts.type1, 2);
  // The counted curve agrees with SuccessCurve of the overlaps.
  EXPECT_EQ(CountSuccesses(scores, {}).SuccessCurve(), SuccessCurve(scores.overlaps));
}

TEST(EvaluationTest, FailuresAreExactlyTheThreeTypes) {
  // 1 - R = I + II + III, on counts (exact) and on rates, at every threshold.
  const FrameScores scores = SixFrames();
  for (auto comparison : {SuccessComparison::kAtLeast, SuccessComparison::kGreater}) {
    for (int k = 0; k <= 100; ++k) {
      const SuccessCounts c = CountSuccesses(scores, {SuccessThreshold(k), comparison});
      const int64_t failures = c.frames - c.successes;
      if (comparison == SuccessComparison::kGreater && k == 100) {
        // r_i = 1 > 1 fails the frame where both agree on "absent", which is
        // no type of error: the documented exception.
        EXPECT_EQ(failures, c.type1 + c.type2 + c.type3 + 1);
        continue;
      }
      EXPECT_EQ(failures, c.type1 + c.type2 + c.type3) << k;
      EXPECT_NEAR(1.0 - c.Success(), c.Errors().Total(), 1e-15) << k;
    }
  }
}

TEST(EvaluationTest, LengthsAreCutToTheShorterWithAWarning) {
  const std::vector<MaybeBox> truth = {kA, kA, std::nullopt, kA, kA, kA};
  const std::vector<TrackResult> results = {
      Result(kA), Result(kA), Result(std::nullopt), Result(std::nullopt)};
  {
    WarningCapture capture;
    const FrameScores scores = ScoreFrames(results, truth, "res/tld/seq.txt");
    EXPECT_EQ(scores.Size(), 4);
    // Frames 0..3: success, success, both absent, Type III.
    EXPECT_EQ(SuccessRate(scores.overlaps, 0.5), 0.75);
    const auto warnings = capture.Warnings();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("res/tld/seq.txt"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("4 result lines for 6 ground-truth frames"),
              std::string::npos);
  }
  {
    // Longer results: the extra lines are ignored.
    WarningCapture capture;
    std::vector<TrackResult> longer(8, Result(kA));
    EXPECT_EQ(ScoreFrames(longer, truth, "long.txt").Size(), 6);
    EXPECT_EQ(capture.Warnings().size(), 1u);
  }
  {
    WarningCapture capture;
    EXPECT_EQ(ScoreFrames(std::vector<TrackResult>(6), truth).Size(), 6);
    EXPECT_TRUE(capture.Warnings().empty());
  }
}

TEST(EvaluationTest, PooledCountsEqualTheCountsOfTheJoinedFrames) {
  const FrameScores a = SixFrames();
  FrameScores b;
  b.Append(Result(kA), kHalfOfA);
  b.Append(Result(std::nullopt), kB);
  FrameScores joined = a;
  for (int i = 0; i < b.Size(); ++i) {
    joined.cases.push_back(b.cases[i]);
    joined.overlaps.push_back(b.overlaps[i]);
    joined.center_errors.push_back(b.center_errors[i]);
    joined.confidences.push_back(b.confidences[i]);
  }
  const EvaluationOptions options;
  SuccessCounts pooled = CountSuccesses(a, options);
  pooled += CountSuccesses(b, options);
  const SuccessCounts direct = CountSuccesses(joined, options);
  EXPECT_EQ(pooled.frames, 8);
  EXPECT_EQ(pooled.curve, direct.curve);
  EXPECT_EQ(pooled.successes, direct.successes);
  EXPECT_EQ(pooled.type3, 2);
  // 4 successes of 8 frames (not the mean of 3/6 and 1/2 by accident: the
  // frames are pooled).
  EXPECT_EQ(pooled.Success(), 0.5);
  EXPECT_TRUE(std::isnan(SuccessCounts().Success()));
  EXPECT_TRUE(std::isnan(SuccessCounts().Auc()));
}

TEST(EvaluationTest, RanksShareTheBestRankOnTies) {
  EXPECT_EQ(RankDescending({0.9, 0.8, 0.8, 0.1}), (std::vector<int>{1, 2, 2, 4}));
  EXPECT_EQ(RankDescending({0.5, 0.7, 0.7, 0.7}), (std::vector<int>{4, 1, 1, 1}));
  EXPECT_EQ(RankDescending({0.3, kNaN, 0.4}), (std::vector<int>{2, 0, 1}));
  EXPECT_DOUBLE_EQ(AverageRank({1, 2, 0, 4}), 7.0 / 3.0);
  EXPECT_TRUE(std::isnan(AverageRank({0, 0})));
}

// The paper's Table 1 ("Evaluation results: successful rate % and
// corresponding ranking (in parentheses) under different categorizations"),
// Song & Xiao, "Tracking Revisited using RGBD Camera", section 4.4, as
// printed: columns human animal rigid large small slow fast occ no-occ
// passive active.
struct Table1Row {
  const char* tracker;
  double printed_avg_rank;
  std::vector<double> success;
  std::vector<int> ranks;
};

const std::vector<Table1Row>& Table1() {
  static const std::vector<Table1Row> rows = {
      {"RGBDOcc",
       1.00,
       {82.0, 60.2, 81.9, 82.9, 74.3, 77.5, 77.3, 76.1, 79.5, 81.5, 75.7},
       {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}},
      {"RGBD",
       2.36,
       {66.0, 58.3, 68.2, 69.5, 62.2, 64.9, 65.8, 61.1, 73.1, 67.7, 63.7},
       {2, 2, 3, 2, 2, 2, 2, 3, 2, 3, 2}},
      {"RGBOcc",
       2.63,
       {65.3, 49.2, 73.4, 64.9, 62.0, 64.8, 63.1, 61.5, 66.5, 75.4, 58.1},
       {3, 3, 2, 3, 3, 3, 3, 2, 3, 2, 3}},
      {"RGB",
       4.00,
       {54.7, 48.4, 56.8, 55.4, 53.5, 55.5, 53.2, 50.7, 60.9, 62.0, 51.0},
       {4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4}},
      {"TLD",
       6.09,
       {28.2, 30.7, 43.7, 32.4, 38.5, 44.8, 29.5, 34.3, 39.3, 47.5, 31.8},
       {7, 8, 5, 7, 5, 6, 5, 5, 7, 5, 7}},
      {"CT",
       6.27,
       {33.0, 43.6, 33.4, 41.3, 33.5, 47.3, 27.5, 23.8, 59.2, 38.9, 35.3},
       {6, 5, 8, 5, 7, 5, 8, 8, 5, 7, 5}},
      {"MIL",
       6.54,
       {34.3, 34.8, 34.2, 39.6, 32.9, 40.4, 29.5, 27.7, 48.1, 38.8, 34.0},
       {5, 6, 7, 6, 8, 8, 5, 7, 6, 8, 6}},
      {"SemiB",
       6.90,
       {26.1, 31.7, 38.8, 27.6, 35.0, 44.8, 29.0, 31.8, 34.1, 46.3, 26.7},
       {8, 7, 6, 8, 6, 6, 7, 6, 8, 6, 8}},
  };
  return rows;
}

TEST(EvaluationTest, Table1RanksFollowFromItsSuccessRates) {
  // Every printed rank column is the competition ranking of its printed
  // rates, ties included (slow: TLD and SemiB both 44.8, both 6th, MIL 8th;
  // fast: TLD and MIL both 29.5, both 5th).
  const auto& rows = Table1();
  for (int c = 0; c < 11; ++c) {
    std::vector<double> column;
    for (const auto& row : rows) column.push_back(row.success[c]);
    const std::vector<int> ranks = RankDescending(column);
    for (std::size_t t = 0; t < rows.size(); ++t) {
      EXPECT_EQ(ranks[t], rows[t].ranks[c]) << rows[t].tracker << " column " << c;
    }
  }
}

TEST(EvaluationTest, Table1AverageRanksAndTheTwoThatDisagree) {
  // The paper truncates the average to two decimals (MIL 72/11 = 6.5454...
  // prints 6.54, SemiB 76/11 = 6.909... prints 6.90). Recomputed from the
  // rank columns, all averages but two match; RGBD's columns give
  // 25/11 = 2.27 (printed 2.36 = 26/11) and RGBOcc's 30/11 = 2.72 (printed
  // 2.63 = 29/11): one rank moved from RGBOcc to RGBD, their sum still 55.
  CategoryTable table;
  table.categories = TableCategories();
  table.sequences.assign(11, 1);
  std::vector<std::string> disagree;
  for (const auto& row : Table1()) {
    const double avg = AverageRank(row.ranks);
    const double truncated = std::floor(avg * 100.0 + 1e-9) / 100.0;
    if (std::fabs(truncated - row.printed_avg_rank) > 1e-9)
      disagree.push_back(row.tracker);
    table.trackers.push_back(row.tracker);
    std::vector<double> success;
    for (double v : row.success) success.push_back(v / 100.0);
    table.success.push_back(success);
  }
  EXPECT_EQ(disagree, (std::vector<std::string>{"RGBD", "RGBOcc"}));
  EXPECT_DOUBLE_EQ(AverageRank(Table1()[1].ranks), 25.0 / 11.0);
  EXPECT_DOUBLE_EQ(AverageRank(Table1()[2].ranks), 30.0 / 11.0);
  EXPECT_DOUBLE_EQ(AverageRank(Table1()[6].ranks), 72.0 / 11.0);

  // RankTable from the printed rates gives the same ranks and averages.
  RankTable(&table);
  for (std::size_t t = 0; t < Table1().size(); ++t) {
    EXPECT_EQ(table.ranks[t], Table1()[t].ranks) << Table1()[t].tracker;
    EXPECT_DOUBLE_EQ(table.avg_ranks[t], AverageRank(Table1()[t].ranks));
  }
  EXPECT_EQ(table.avg_ranks[0], 1.0);
  EXPECT_EQ(table.avg_ranks[3], 4.0);
}

TEST(EvaluationTest, ColumnsWithoutSequencesAreNotRanked) {
  CategoryTable table;
  table.trackers = {"a", "b"};
  table.categories = {"human", "animal", "rigid"};
  table.sequences = {2, 0, 1};
  table.success = {{0.8, kNaN, 0.2}, {0.6, kNaN, 0.4}};
  RankTable(&table);
  EXPECT_EQ(table.ranks[0], (std::vector<int>{1, 0, 2}));
  EXPECT_EQ(table.ranks[1], (std::vector<int>{2, 0, 1}));
  EXPECT_EQ(table.avg_ranks[0], 1.5);
  EXPECT_EQ(table.avg_ranks[1], 1.5);
}

TEST(EvaluationTest, ErrorReductionIsRelativeToTheOthersError) {
  // A succeeds on 70 % of the frames, B on 60 %: errors 0.3 and 0.4, so A
  // removes a quarter of B's errors.
  EXPECT_NEAR(ErrorReduction(0.7, 0.6), 0.25, 1e-12);
  // Table 1's occlusion column: RGBDOcc 76.1 % over RGBD 61.1 %:
  // (0.389 - 0.239) / 0.389 = 38.56 %.
  EXPECT_NEAR(ErrorReduction(0.761, 0.611), 0.15 / 0.389, 1e-12);
  // Worse than B: negative.
  EXPECT_NEAR(ErrorReduction(0.5, 0.6), -0.25, 1e-12);
  EXPECT_TRUE(std::isnan(ErrorReduction(0.9, 1.0)));
}

// Sequence 1 of the long-term example: IoU 0.5 at confidence 0.9, a box where
// the target is absent at 0.8, IoU 1 at 0.6, and a visible target without a
// box; 3 visible frames.
FrameScores LongTermSequence1() {
  FrameScores s;
  s.Append(Result(kHalfOfA, 0.9), kA);
  s.Append(Result(kA, 0.8), std::nullopt);
  s.Append(Result(kA, 0.6), kA);
  s.Append(Result(std::nullopt, 0.95), kA);  // no box: its confidence is ignored
  return s;
}

TEST(EvaluationTest, LongTermPrecisionRecallOfOneSequence) {
  const FrameScores s = LongTermSequence1();
  const LongTermScores scores = EvaluateLongTerm({&s});
  ASSERT_EQ(scores.curve.size(), 3u);
  // tau 0.9: {0.5}: P 0.5, R 0.5/3, F 2 P R / (P + R) = 0.25.
  EXPECT_EQ(scores.curve[0].threshold, 0.9);
  EXPECT_DOUBLE_EQ(scores.curve[0].precision, 0.5);
  EXPECT_DOUBLE_EQ(scores.curve[0].recall, 0.5 / 3.0);
  EXPECT_DOUBLE_EQ(scores.curve[0].f_score, 0.25);
  // tau 0.8: {0.5, 0 (no target)}: P 0.25, R 0.5/3, F 0.2.
  EXPECT_DOUBLE_EQ(scores.curve[1].precision, 0.25);
  EXPECT_DOUBLE_EQ(scores.curve[1].f_score, 0.2);
  // tau 0.6: {0.5, 0, 1}: P 0.5, R 0.5, F 0.5: the best.
  EXPECT_DOUBLE_EQ(scores.curve[2].precision, 0.5);
  EXPECT_DOUBLE_EQ(scores.curve[2].recall, 0.5);
  EXPECT_EQ(scores.threshold, 0.6);
  EXPECT_DOUBLE_EQ(scores.f_score, 0.5);
  EXPECT_DOUBLE_EQ(scores.precision, 0.5);
  EXPECT_DOUBLE_EQ(scores.recall, 0.5);
}

TEST(EvaluationTest, LongTermCurvesAreAveragedOverSequences) {
  const FrameScores s1 = LongTermSequence1();
  FrameScores s2;
  s2.Append(Result(kA, 0.7), kA);
  const LongTermScores scores = EvaluateLongTerm({&s1, &s2});
  ASSERT_EQ(scores.curve.size(), 4u);
  // tau 0.9: s2 has no prediction (P 1, R 0): P (0.5 + 1) / 2, R (1/6) / 2.
  EXPECT_DOUBLE_EQ(scores.curve[0].precision, 0.75);
  EXPECT_DOUBLE_EQ(scores.curve[0].recall, 1.0 / 12.0);
  EXPECT_DOUBLE_EQ(scores.curve[0].f_score, 0.15);
  // tau 0.7: P (0.25 + 1) / 2, R (1/6 + 1) / 2.
  EXPECT_DOUBLE_EQ(scores.curve[2].precision, 0.625);
  EXPECT_DOUBLE_EQ(scores.curve[2].recall, 7.0 / 12.0);
  // tau 0.6: P = R = (0.5 + 1) / 2 = F.
  EXPECT_EQ(scores.threshold, 0.6);
  EXPECT_DOUBLE_EQ(scores.f_score, 0.75);

  // A tracker that never gives a box has no long-term score.
  FrameScores none;
  none.Append(Result(std::nullopt), kA);
  const LongTermScores empty = EvaluateLongTerm({&none});
  EXPECT_TRUE(empty.curve.empty());
  EXPECT_TRUE(std::isnan(empty.f_score));
}

TEST(EvaluationTest, OptionsCheck) {
  EXPECT_TRUE(EvaluationOptions().Check());
  EXPECT_EQ(EvaluationOptions().threshold, 0.5);
  EXPECT_EQ(EvaluationOptions().comparison, SuccessComparison::kAtLeast);
  EXPECT_FALSE((EvaluationOptions{1.5, SuccessComparison::kAtLeast}.Check()));
  EXPECT_FALSE((EvaluationOptions{-0.1, SuccessComparison::kAtLeast}.Check()));
}

}  // namespace
}  // namespace rgbd::tracking
