#include "tracking/eval/failure_spans.h"

#include <algorithm>
#include <stdexcept>

namespace rgbd::tracking {

FailureType FailureAnalysis::FailureAt(int frame) const {
  if (frame < 0 || frame >= static_cast<int>(failures.size())) return FailureType::kNone;
  return failures[frame];
}

int FailureAnalysis::CountFrames(FailureType type) const {
  return static_cast<int>(std::count_if(failures.begin(), failures.end(), [type](FailureType f) {
    return f != FailureType::kNone && (type == FailureType::kNone || f == type);
  }));
}

FailureAnalysis AnalyseFailures(const std::vector<TrackResult>& results,
                                const std::vector<MaybeBox>& truth,
                                const EvaluationOptions& options,
                                const std::string& results_name) {
  if (!options.Check()) {
    throw std::invalid_argument("AnalyseFailures: the threshold must be in [0, 1]");
  }
  FailureAnalysis analysis;
  analysis.options = options;
  analysis.scores = ScoreFrames(results, truth, results_name);
  analysis.failures.reserve(analysis.scores.Size());
  for (int i = 0; i < analysis.scores.Size(); ++i) {
    analysis.failures.push_back(
        ClassifyFailure(analysis.scores.cases[i], analysis.scores.overlaps[i], options));
  }
  analysis.spans = FailureSpans(analysis.failures);
  return analysis;
}

std::vector<FailureSpan> FailureSpans(const std::vector<FailureType>& failures) {
  std::vector<FailureSpan> spans;
  const int n = static_cast<int>(failures.size());
  for (int i = 0; i < n;) {
    if (failures[i] == FailureType::kNone) {
      ++i;
      continue;
    }
    int last = i;
    while (last + 1 < n && failures[last + 1] == failures[i]) ++last;
    spans.push_back({i, last, failures[i]});
    i = last + 1;
  }
  return spans;
}

std::optional<FailureSpan> NextFailure(const std::vector<FailureSpan>& spans,
                                       int from_frame,
                                       FailureType type,
                                       SearchDirection direction) {
  const auto matches = [type](const FailureSpan& s) {
    return type == FailureType::kNone || s.type == type;
  };
  if (direction == SearchDirection::kForward) {
    for (const FailureSpan& s : spans) {
      if (s.first > from_frame && matches(s)) return s;
    }
  } else {
    for (auto it = spans.rbegin(); it != spans.rend(); ++it) {
      if (it->first < from_frame && matches(*it)) return *it;
    }
  }
  return std::nullopt;
}

}  // namespace rgbd::tracking
