#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/eval/evaluation.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::tracking {

// Where a tracker fails on one sequence, frame by frame, for the failure
// inspector: the per-frame scores of the evaluation (ScoreFrames), the
// failure type of each frame (ClassifyFailure, so the same Type I/II/III as
// CountSuccesses and `rgbdtrack eval`), and the maximal runs of frames that
// fail with the same type.

// Frames first .. last (inclusive, 0-based) all fail with `type`.
struct FailureSpan {
  int first = 0;
  int last = 0;
  FailureType type = FailureType::kNone;

  int Length() const { return last - first + 1; }
  bool operator==(const FailureSpan& other) const {
    return first == other.first && last == other.last && type == other.type;
  }
};

struct FailureAnalysis {
  // Frames 0 .. min(results, truth) - 1: cases, overlaps r_i, centre errors
  // (NaN unless both boxes exist) and confidences.
  FrameScores scores;
  // One per scored frame; kNone where the frame succeeds.
  std::vector<FailureType> failures;
  // Maximal runs of one failure type, in frame order; two spans of
  // different types may touch.
  std::vector<FailureSpan> spans;
  // The options the failures were classified with.
  EvaluationOptions options;

  int Size() const { return scores.Size(); }
  // Failure type of `frame`; kNone outside the scored frames.
  FailureType FailureAt(int frame) const;
  // Number of frames failing with `type` (kNone: every failure).
  int CountFrames(FailureType type = FailureType::kNone) const;
};

// Scores `results` against `truth` and classifies each frame at the options'
// threshold. Throws std::invalid_argument when options.Check() fails. Length
// mismatches are handled (and warned about, naming `results_name`) as
// ScoreFrames does.
FailureAnalysis AnalyseFailures(const std::vector<TrackResult>& results,
                                const std::vector<MaybeBox>& truth,
                                const EvaluationOptions& options = {},
                                const std::string& results_name = "results");

// Maximal runs of equal non-kNone entries of `failures`.
std::vector<FailureSpan> FailureSpans(const std::vector<FailureType>& failures);

enum class SearchDirection { kForward, kBackward };

// The failure to jump to from `from_frame`: forward, the first span of type
// `type` (kNone: of any type) that starts after `from_frame`; backward, the
// last one that starts before it (so from inside a span, backward goes to
// that span's start). None when there is no such span.
std::optional<FailureSpan> NextFailure(const std::vector<FailureSpan>& spans,
                                       int from_frame,
                                       FailureType type,
                                       SearchDirection direction);

}  // namespace rgbd::tracking
