#pragma once

#include <string>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/core/progress.h"
#include "tracking/io/sequence.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::annotation {

// Annotation effort, measured (`rgbdtrack effort`): the annotator's
// propose-and-correct loop replayed against existing ground truth through an
// AnnotationSession, as the GUI runs it. The person draws the first box; at
// each later frame the tracker proposes (an unreviewed proposal in the
// session); the proposal is accepted when it agrees with the ground truth
// (overlap at least accept_iou, or both say "no box"); otherwise the person
// corrects the frame (one correction: the true box, or "fully occluded"),
// and the tracker is told (Tracker::Correct, as the GUI does). A tracker
// that gives up on "fully occluded", or refuses a box (a sliver at the
// border), proposes nothing until the next drawn box.
struct EffortOptions {
  double accept_iou = 0.7;

  bool Check() const { return accept_iou > 0.0 && accept_iou <= 1.0; }
};

struct EffortResult {
  std::string sequence;
  int frames = 0;       // annotated frames, the first box included
  int corrections = 0;  // the first box is not counted
  int accepted = 0;

  // Corrections per 100 annotated frames; 0 for an empty sequence.
  double PerHundredFrames() const { return frames > 0 ? 100.0 * corrections / frames : 0.0; }
};

// Replays the loop over the frames of `sequence` that `truth` covers. Throws
// tracking::DataError when the first frame has no ground-truth box or a
// frame cannot be read, std::invalid_argument for bad options. `progress`
// may cancel (returns false): the result then covers the frames done.
EffortResult SimulateAnnotation(tracking::Tracker& tracker,
                                tracking::Sequence& sequence,
                                const std::vector<tracking::MaybeBox>& truth,
                                const EffortOptions& options = {},
                                const tracking::ProgressCallback& progress = {});

// Pooled over sequences: 100 * sum(corrections) / sum(frames).
double CorrectionsPerHundredFrames(const std::vector<EffortResult>& results);

}  // namespace rgbd::annotation
