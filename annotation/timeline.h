#pragma once

#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "annotation/annotation_track.h"

namespace rgbd::annotation {

// What the timeline shows for one frame: whether a person has reviewed it
// and what they said about the target.
enum class TimelineState {
  kUnreviewed,      // not annotated yet
  kProposed,        // a tracker's proposal nobody has reviewed (box or "lost")
  kInterpolated,    // interpolated between keyframes, not reviewed
  kConfirmed,       // confirmed box, target visible
  kPartlyOccluded,  // confirmed box around the visible part
  kOccluded,        // confirmed: fully occluded, no box
  kAbsent,          // confirmed: out of view, no box
};
inline constexpr int kTimelineStateCount = 7;

// "not annotated", "proposed", ..., for legends and tooltips.
const char* ToString(TimelineState state);
// All states, in legend order.
std::vector<TimelineState> AllTimelineStates();

TimelineState TimelineStateOf(const FrameAnnotation& frame);

// The rank used when one pixel column holds several frames; higher wins.
// Frames that still need a person's look come first (proposed, not
// annotated, interpolated), then confirmed frames with a box (a partial
// occlusion over a plain visible frame), then those without (fully occluded
// over out of view): a short reappearance of the target in a long absence,
// or a single unreviewed frame among confirmed ones, stays visible.
int Importance(TimelineState state);

// What the timeline keeps of one frame.
struct TimelineFrame {
  TimelineState state = TimelineState::kUnreviewed;
  bool keyframe = false;
  // The tracker's confidence (proposals, and accepted ones that kept it);
  // kNoConfidence when there is none.
  double confidence = kNoConfidence;
};

TimelineFrame TimelineFrameOf(const FrameAnnotation& frame);
std::vector<TimelineFrame> TimelineFrames(const AnnotationTrack& track);

// A run of consecutive frames drawn as one column.
struct TimelineColumn {
  int first = 0;  // frames [first, last]
  int last = 0;
  TimelineState state = TimelineState::kUnreviewed;  // the most Important() one
  bool keyframe = false;                             // any of them is a keyframe
  bool flagged = false;                              // any of them is flagged
  // The lowest confidence among them (a dip must not be averaged away);
  // kNoConfidence when none has one.
  double confidence = kNoConfidence;
};

// Summarises `frames` in at most `columns` columns (columns >= 1): one
// column per frame when there are no more frames than columns, else exactly
// `columns` columns, column c holding frames [c n / columns, (c + 1) n /
// columns). `flagged` holds frame indices (those outside the track are
// ignored). Throws std::invalid_argument for columns < 1.
std::vector<TimelineColumn> SummarizeTimeline(const std::vector<TimelineFrame>& frames,
                                              const std::set<int>& flagged,
                                              int columns);

// The nearest flagged frame after / before `from` (`from` itself excluded).
std::optional<int> NextFlagged(const std::set<int>& flagged, int from);
std::optional<int> PrevFlagged(const std::set<int>& flagged, int from);

// The two keyframes to interpolate between for the person at `frame`: the
// keyframes before and after it; when `frame` is a keyframe itself, it and
// the next one (or, at the last keyframe, the previous one and it). None
// when there are not two such keyframes.
std::optional<std::pair<int, int>> KeyframesAround(const AnnotationTrack& track, int frame);

}  // namespace rgbd::annotation
