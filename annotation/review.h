#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "annotation/annotation_track.h"
#include "tracking/core/progress.h"

namespace rgbd::annotation {

// The review of a ground truth (issue 6): checks that flag frames for a
// person to look at again. They find likely mistakes, not certain ones, so a
// flag is resolved (the frame was fixed) or dismissed (it was right) by the
// reviewer, and the list is saved with the annotation (annotation_io.h).

enum class FlagKind {
  kOverlapJump,        // the box overlaps the previous frame's box little
  kSizeSpike,          // width, height or aspect far from the neighbours'
  kMissingDepth,       // most pixels of the box have no depth
  kDepthDisagreement,  // the box's depth mode is far from the neighbours'
  kInconsistent,       // the sequence's tags say visible and there is no box, or the reverse
  // From a projection from camera poses (projection_review.h); added after
  // the others, so files written before them still load.
  kProjectionDepth,  // the projected object is not where the frame's depth is
  kFastCamera,       // the camera moved or turned fast since the previous frame
};
inline constexpr int kFlagKindCount = 7;

enum class FlagStatus {
  kOpen,       // not looked at yet
  kResolved,   // the reviewer fixed the frame
  kDismissed,  // the reviewer says the frame is right
};

// "overlap jump", ... for the user; ToToken gives the file's words
// ("overlap_jump", "size_spike", "missing_depth", "depth_disagreement",
// "inconsistent", "projection_depth", "fast_camera"; "open", "resolved",
// "dismissed").
const char* ToString(FlagKind kind);
const char* ToString(FlagStatus status);
const char* ToToken(FlagKind kind);
const char* ToToken(FlagStatus status);
std::optional<FlagKind> ParseFlagKind(const std::string& token);
std::optional<FlagStatus> ParseFlagStatus(const std::string& token);

struct ReviewFlag {
  int frame = 0;
  FlagKind kind = FlagKind::kOverlapJump;
  std::string message;  // what the check measured, one line
  FlagStatus status = FlagStatus::kOpen;

  bool operator==(const ReviewFlag& o) const {
    return frame == o.frame && kind == o.kind && message == o.message && status == o.status;
  }
  bool operator!=(const ReviewFlag& o) const { return !(*this == o); }
};

struct ReviewOptions {
  // Two neighbouring frames with boxes whose IoU is below this: an overlap
  // jump at the later one.
  double min_neighbour_iou = 0.5;
  // The neighbours a box is compared with: the frames with a box within
  // this many frames on either side.
  int window = 3;
  // Fewer neighbours than this (at a track's ends, around occlusions): the
  // size and depth checks say nothing.
  int min_neighbours = 2;
  // Width, height or aspect (w / h) more than this factor above or below
  // the neighbours' median: a size or aspect spike.
  double max_size_factor = 1.5;
  // Fewer of the box's pixels with depth (non-zero) than this fraction:
  // missing depth.
  double min_valid_depth = 0.3;
  // The box's depth mode (FitTargetDepth mean) differs from the median of
  // the neighbours' modes by more than depth_sigmas of its deviation and by
  // more than depth_relative of that median (both, so that neither a tight
  // fit on a near target nor a far target's noise flags): a disagreement.
  double depth_sigmas = 3.0;
  double depth_relative = 0.15;

  bool Check() const;
};

// Depth of frame i as CV_16UC1 millimetres (0 = missing); an empty Mat when
// the frame has none. Called from the thread RunReview runs on.
using DepthSource = std::function<cv::Mat(int frame)>;

struct ReviewInput {
  const AnnotationTrack* track = nullptr;
  // Empty for sequences without depth: the depth checks are skipped.
  DepthSource depth;
  // What the sequence's own per-frame tags say about the target (VOT and
  // CDTB tag files), none where they say nothing; may be shorter than the
  // track. See VisibilityFromTags.
  std::vector<std::optional<Visibility>> tagged;
};

// The visibility VOT/CDTB tags give each of `length` frames:
// "full-occlusion" -> fully occluded, "out-of-frame" (or "out-of-view") ->
// out of view, "partial-occlusion" -> partly occluded; none without a tag.
std::vector<std::optional<Visibility>> VisibilityFromTags(
    const std::map<std::string, std::vector<bool>>& tags, int length);

// Runs every check over the annotated frames of `input.track` and returns
// the flags in frame order (at most one flag of a kind per frame), all
// open. The depth of the frames with a box is read once each. `progress`
// (may be empty) is called as frames are checked; none when it cancels.
// Throws std::invalid_argument for bad options or a null track.
std::optional<std::vector<ReviewFlag>> RunReview(const ReviewInput& input,
                                                 const ReviewOptions& options,
                                                 const tracking::ProgressCallback& progress = {});

// The flags of a new run with the statuses of `previous` kept where the
// same frame has a flag of the same kind; flags of `previous` that no longer
// apply are dropped.
std::vector<ReviewFlag> MergeReview(std::vector<ReviewFlag> fresh,
                                    const std::vector<ReviewFlag>& previous);

// The kinds RunReview checks, and those of a projection's review
// (projection_review.h).
std::set<FlagKind> ReviewCheckKinds();
std::set<FlagKind> ProjectionFlagKinds();

// MergeReview for a run of checks that give only the flags of `kinds`: the
// flags of `previous` of other kinds are kept as they are (a projection's
// flags survive a run of RunReview, and the reverse). In frame order, then
// kind.
std::vector<ReviewFlag> MergeReviewOfKinds(std::vector<ReviewFlag> fresh,
                                           const std::vector<ReviewFlag>& previous,
                                           const std::set<FlagKind>& kinds);

// The frames with an open flag (for the timeline).
std::set<int> OpenFlagFrames(const std::vector<ReviewFlag>& flags);
int CountOpen(const std::vector<ReviewFlag>& flags);

}  // namespace rgbd::annotation
