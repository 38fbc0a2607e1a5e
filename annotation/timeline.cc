#include "annotation/timeline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rgbd::annotation {

const char* ToString(TimelineState state) {
  switch (state) {
    case TimelineState::kUnreviewed:
      return "not annotated";
    case TimelineState::kProposed:
      return "proposed";
    case TimelineState::kInterpolated:
      return "interpolated";
    case TimelineState::kConfirmed:
      return "confirmed";
    case TimelineState::kPartlyOccluded:
      return "partly occluded";
    case TimelineState::kOccluded:
      return "fully occluded";
    case TimelineState::kAbsent:
      return "out of view";
  }
  return "?";
}

std::vector<TimelineState> AllTimelineStates() {
  return {TimelineState::kConfirmed,
          TimelineState::kPartlyOccluded,
          TimelineState::kOccluded,
          TimelineState::kAbsent,
          TimelineState::kProposed,
          TimelineState::kInterpolated,
          TimelineState::kUnreviewed};
}

TimelineState TimelineStateOf(const FrameAnnotation& frame) {
  switch (frame.provenance) {
    case Provenance::kNone:
      return TimelineState::kUnreviewed;
    case Provenance::kUnreviewedProposal:
      return TimelineState::kProposed;
    case Provenance::kInterpolated:
      return TimelineState::kInterpolated;
    case Provenance::kManual:
    case Provenance::kAcceptedProposal:
      break;
  }
  switch (frame.visibility) {
    case Visibility::kVisible:
      return TimelineState::kConfirmed;
    case Visibility::kPartlyOccluded:
      return TimelineState::kPartlyOccluded;
    case Visibility::kFullyOccluded:
      return TimelineState::kOccluded;
    case Visibility::kOutOfView:
      return TimelineState::kAbsent;
  }
  return TimelineState::kUnreviewed;
}

int Importance(TimelineState state) {
  switch (state) {
    case TimelineState::kProposed:
      return 6;
    case TimelineState::kUnreviewed:
      return 5;
    case TimelineState::kInterpolated:
      return 4;
    case TimelineState::kPartlyOccluded:
      return 3;
    case TimelineState::kConfirmed:
      return 2;
    case TimelineState::kOccluded:
      return 1;
    case TimelineState::kAbsent:
      return 0;
  }
  return 0;
}

TimelineFrame TimelineFrameOf(const FrameAnnotation& frame) {
  return {TimelineStateOf(frame), frame.keyframe, frame.confidence};
}

std::vector<TimelineFrame> TimelineFrames(const AnnotationTrack& track) {
  std::vector<TimelineFrame> frames;
  frames.reserve(track.Frames().size());
  for (const FrameAnnotation& frame : track.Frames()) frames.push_back(TimelineFrameOf(frame));
  return frames;
}

std::vector<TimelineColumn> SummarizeTimeline(const std::vector<TimelineFrame>& frames,
                                              const std::set<int>& flagged,
                                              int columns) {
  if (columns < 1) {
    throw std::invalid_argument("SummarizeTimeline: " + std::to_string(columns) + " columns");
  }
  const auto n = static_cast<std::int64_t>(frames.size());
  const int count = static_cast<int>(std::min<std::int64_t>(n, columns));
  std::vector<TimelineColumn> result(static_cast<size_t>(count));
  for (int c = 0; c < count; ++c) {
    TimelineColumn& column = result[static_cast<size_t>(c)];
    column.first = static_cast<int>(c * n / count);
    column.last = static_cast<int>((c + 1) * n / count) - 1;
    column.state = frames[static_cast<size_t>(column.first)].state;
    for (int i = column.first; i <= column.last; ++i) {
      const TimelineFrame& frame = frames[static_cast<size_t>(i)];
      if (Importance(frame.state) > Importance(column.state)) column.state = frame.state;
      column.keyframe = column.keyframe || frame.keyframe;
      if (!std::isnan(frame.confidence) &&
          (std::isnan(column.confidence) || frame.confidence < column.confidence)) {
        column.confidence = frame.confidence;
      }
    }
    const auto flag = flagged.lower_bound(column.first);
    column.flagged = flag != flagged.end() && *flag <= column.last;
  }
  return result;
}

std::optional<int> NextFlagged(const std::set<int>& flagged, int from) {
  const auto it = flagged.upper_bound(from);
  if (it == flagged.end()) return std::nullopt;
  return *it;
}

std::optional<int> PrevFlagged(const std::set<int>& flagged, int from) {
  auto it = flagged.lower_bound(from);
  if (it == flagged.begin()) return std::nullopt;
  return *--it;
}

std::optional<std::pair<int, int>> KeyframesAround(const AnnotationTrack& track, int frame) {
  const std::vector<FrameAnnotation>& frames = track.Frames();
  const int n = track.Length();
  if (frame < 0 || frame >= n) return std::nullopt;
  const auto find = [&frames, n](int from, int step) -> std::optional<int> {
    for (int k = from + step; k >= 0 && k < n; k += step) {
      if (frames[static_cast<size_t>(k)].keyframe) return k;
    }
    return std::nullopt;
  };
  const std::optional<int> prev = find(frame, -1);
  const std::optional<int> next = find(frame, 1);
  if (frames[static_cast<size_t>(frame)].keyframe) {
    if (next) return std::make_pair(frame, *next);
    if (prev) return std::make_pair(*prev, frame);
    return std::nullopt;
  }
  if (prev && next) return std::make_pair(*prev, *next);
  return std::nullopt;
}

}  // namespace rgbd::annotation
