// Per-frame failures and their spans, on a hand-made ten-frame sequence.
#include "tracking/eval/failure_spans.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rgbd::tracking {
namespace {

const Box kTruth{0, 0, 10, 10};

// Ground truth: the 10x10 box, absent on frames 6 and 7.
std::vector<MaybeBox> Truth() {
  std::vector<MaybeBox> truth(10, kTruth);
  truth[6] = std::nullopt;
  truth[7] = std::nullopt;
  return truth;
}

// f0 exact; f1 shifted 5 px (IoU 50 / 150 = 1/3); f2 shifted (5, 5) (IoU
// 25 / 175 = 1/7); f3 no box; f4 exact; f5 twice as tall (IoU 100 / 200 =
// 0.5 exactly); f6 a box where the target is absent; f7 correctly none;
// f8, f9 no box.
std::vector<TrackResult> Results() {
  std::vector<TrackResult> r(10);
  r[0].box = kTruth;
  r[1].box = Box{5, 0, 10, 10};
  r[2].box = Box{5, 5, 10, 10};
  r[4].box = kTruth;
  r[5].box = Box{0, 0, 10, 20};
  r[6].box = Box{3, 3, 10, 10};
  return r;
}

TEST(FailureSpansTest, ClassifiesEachFrameAsTheEvaluationDoes) {
  const FailureAnalysis a = AnalyseFailures(Results(), Truth());
  ASSERT_EQ(a.Size(), 10);
  EXPECT_EQ(a.scores.overlaps[0], 1.0);
  EXPECT_DOUBLE_EQ(a.scores.overlaps[1], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.scores.overlaps[2], 1.0 / 7.0);
  EXPECT_EQ(a.scores.overlaps[3], -1.0);
  EXPECT_EQ(a.scores.overlaps[5], 0.5);
  EXPECT_EQ(a.scores.overlaps[7], 1.0);  // neither box
  EXPECT_EQ(a.scores.center_errors[0], 0.0);
  EXPECT_DOUBLE_EQ(a.scores.center_errors[1], 5.0);
  EXPECT_DOUBLE_EQ(a.scores.center_errors[2], std::sqrt(50.0));
  EXPECT_DOUBLE_EQ(a.scores.center_errors[5], 5.0);
  EXPECT_TRUE(std::isnan(a.scores.center_errors[3]));
  EXPECT_TRUE(std::isnan(a.scores.center_errors[6]));
  EXPECT_TRUE(std::isnan(a.scores.center_errors[7]));

  const std::vector<FailureType> expected = {
      FailureType::kNone,    FailureType::kTypeI,  FailureType::kTypeI, FailureType::kTypeIII,
      FailureType::kNone,    FailureType::kNone,   FailureType::kTypeII, FailureType::kNone,
      FailureType::kTypeIII, FailureType::kTypeIII};
  EXPECT_EQ(a.failures, expected);
  const std::vector<FailureSpan> spans = {{1, 2, FailureType::kTypeI},
                                          {3, 3, FailureType::kTypeIII},
                                          {6, 6, FailureType::kTypeII},
                                          {8, 9, FailureType::kTypeIII}};
  EXPECT_EQ(a.spans, spans);
  EXPECT_EQ(a.CountFrames(), 6);
  EXPECT_EQ(a.CountFrames(FailureType::kTypeI), 2);
  EXPECT_EQ(a.CountFrames(FailureType::kTypeII), 1);
  EXPECT_EQ(a.CountFrames(FailureType::kTypeIII), 3);
  EXPECT_EQ(a.FailureAt(8), FailureType::kTypeIII);
  EXPECT_EQ(a.FailureAt(10), FailureType::kNone);
  EXPECT_EQ(a.FailureAt(-1), FailureType::kNone);

  // The same counts as the evaluator's type errors.
  const SuccessCounts counts = CountSuccesses(a.scores, a.options);
  EXPECT_EQ(counts.type1, 2);
  EXPECT_EQ(counts.type2, 1);
  EXPECT_EQ(counts.type3, 3);
  EXPECT_EQ(counts.successes, 4);
}

TEST(FailureSpansTest, FollowsTheThresholdAndComparisonOptions) {
  EvaluationOptions greater;
  greater.comparison = SuccessComparison::kGreater;
  // IoU 0.5 on frame 5 fails with r_i > 0.5, and splits nothing else.
  const FailureAnalysis g = AnalyseFailures(Results(), Truth(), greater);
  const std::vector<FailureSpan> g_spans = {{1, 2, FailureType::kTypeI},
                                            {3, 3, FailureType::kTypeIII},
                                            {5, 5, FailureType::kTypeI},
                                            {6, 6, FailureType::kTypeII},
                                            {8, 9, FailureType::kTypeIII}};
  EXPECT_EQ(g.spans, g_spans);

  EvaluationOptions low;
  low.threshold = 0.3;  // 1/3 passes, 1/7 does not
  const FailureAnalysis l = AnalyseFailures(Results(), Truth(), low);
  ASSERT_FALSE(l.spans.empty());
  EXPECT_EQ(l.spans.front(), (FailureSpan{2, 2, FailureType::kTypeI}));
  EXPECT_EQ(l.CountFrames(FailureType::kTypeI), 1);

  EvaluationOptions bad;
  bad.threshold = 1.5;
  EXPECT_THROW(AnalyseFailures(Results(), Truth(), bad), std::invalid_argument);
}

TEST(FailureSpansTest, ScoresOnlyTheFramesBothFilesHave) {
  std::vector<TrackResult> longer = Results();
  longer.resize(13);
  const FailureAnalysis a = AnalyseFailures(longer, Truth());
  EXPECT_EQ(a.Size(), 10);
  EXPECT_EQ(a.spans.back(), (FailureSpan{8, 9, FailureType::kTypeIII}));
  std::vector<TrackResult> three = Results();
  three.resize(3);
  const FailureAnalysis shorter = AnalyseFailures(three, Truth());
  EXPECT_EQ(shorter.Size(), 3);
  ASSERT_EQ(shorter.spans.size(), 1u);
  EXPECT_EQ(shorter.spans[0], (FailureSpan{1, 2, FailureType::kTypeI}));
}

TEST(FailureSpansTest, SpansAreMaximalRunsOfOneType) {
  using F = FailureType;
  EXPECT_TRUE(FailureSpans({}).empty());
  EXPECT_TRUE(FailureSpans({F::kNone, F::kNone}).empty());
  const std::vector<FailureSpan> spans = {
      {0, 1, F::kTypeII}, {2, 2, F::kTypeI}, {4, 6, F::kTypeIII}};
  EXPECT_EQ(FailureSpans({F::kTypeII, F::kTypeII, F::kTypeI, F::kNone, F::kTypeIII,
                          F::kTypeIII, F::kTypeIII}),
            spans);
}

TEST(FailureSpansTest, NextFailureJumpsBetweenSpanStarts) {
  const std::vector<FailureSpan> spans = AnalyseFailures(Results(), Truth()).spans;
  const auto next = [&](int from, FailureType type) {
    const auto s = NextFailure(spans, from, type, SearchDirection::kForward);
    return s ? s->first : -100;
  };
  const auto previous = [&](int from, FailureType type) {
    const auto s = NextFailure(spans, from, type, SearchDirection::kBackward);
    return s ? s->first : -100;
  };
  EXPECT_EQ(next(0, FailureType::kNone), 1);
  EXPECT_EQ(next(1, FailureType::kNone), 3);  // from a span's start to the next span
  EXPECT_EQ(next(2, FailureType::kNone), 3);
  EXPECT_EQ(next(3, FailureType::kNone), 6);
  EXPECT_EQ(next(-1, FailureType::kTypeI), 1);
  EXPECT_EQ(next(1, FailureType::kTypeI), -100);
  EXPECT_EQ(next(0, FailureType::kTypeII), 6);
  EXPECT_EQ(next(3, FailureType::kTypeIII), 8);
  EXPECT_EQ(next(8, FailureType::kNone), -100);
  EXPECT_EQ(previous(9, FailureType::kNone), 8);  // inside a span: to its start
  EXPECT_EQ(previous(8, FailureType::kNone), 6);
  EXPECT_EQ(previous(8, FailureType::kTypeI), 1);
  EXPECT_EQ(previous(8, FailureType::kTypeIII), 3);
  EXPECT_EQ(previous(1, FailureType::kNone), -100);
  EXPECT_EQ(NextFailure({}, 0, FailureType::kNone, SearchDirection::kForward), std::nullopt);
}

TEST(FailureSpansTest, TypeNamesAreStable) {
  EXPECT_STREQ(ToString(FailureType::kTypeI), "I");
  EXPECT_STREQ(ToString(FailureType::kTypeII), "II");
  EXPECT_STREQ(ToString(FailureType::kTypeIII), "III");
  EXPECT_STREQ(ToString(FailureType::kNone), "none");
}

}  // namespace
}  // namespace rgbd::tracking
