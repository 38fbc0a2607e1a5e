#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/core/progress.h"
#include "tracking/io/poses.h"
#include "tracking/io/sequence.h"
#include "tracking/io/sequence_info.h"
#include "tracking/project/project_job.h"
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
  int frames = 0;       // annotated frames, the drawn boxes included
  int corrections = 0;  // frames corrected after a proposal
  int accepted = 0;
  // Boxes drawn before anything was proposed: the first box (the tracker's
  // start), or the projection's reference boxes.
  int drawn = 1;

  // Boxes a person entered beyond the first: corrections + drawn - 1.
  int Work() const { return corrections + std::max(0, drawn - 1); }
  // Work() per 100 annotated frames; 0 for an empty sequence.
  double PerHundredFrames() const { return frames > 0 ? 100.0 * Work() / frames : 0.0; }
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

// Pooled over sequences: 100 * sum(Work()) / sum(frames).
double CorrectionsPerHundredFrames(const std::vector<EffortResult>& results);

// The same measure for the projection from camera poses (issue 18): the
// person draws the box on `reference_boxes` frames (ChooseReferenceFrames),
// the projection (tracking::RunProjectJob) proposes every other frame at
// once, as Annotate > Project from Camera Poses writes it
// (AnnotationSession::ApplyTrack); then each proposed frame is accepted when
// it agrees with the ground truth (as above) and corrected otherwise. The
// drawn boxes beyond the first count as work, as a correction does.
struct ProjectionEffortOptions {
  EffortOptions effort;
  // 1-3 drawn boxes.
  int reference_boxes = 3;
  tracking::ProjectJobOptions project;

  bool Check() const {
    return effort.Check() && reference_boxes >= 1 && reference_boxes <= 3 && project.Check();
  }
};

// The frames a person would draw `count` boxes on: spread over the target's
// appearance and where it is seen best. The frames where `truth` has a box
// are cut into `count` equal runs (in frame order), and the frame of the
// largest box of each is chosen (the earliest of equal ones); fewer when
// fewer frames have a box.
std::vector<int> ChooseReferenceFrames(const std::vector<tracking::MaybeBox>& truth, int count);

// Replays the projection over `info`'s frames that `truth` covers, with
// `trajectory`'s poses. Throws tracking::DataError when `truth` has no box,
// or as RunProjectJob does; std::invalid_argument for bad options. None
// when `progress` cancels.
std::optional<EffortResult> SimulateProjectionAnnotation(
    const tracking::SequenceInfo& info,
    const tracking::CameraTrajectory& trajectory,
    const std::vector<tracking::MaybeBox>& truth,
    const ProjectionEffortOptions& options = {},
    const tracking::ProgressCallback& progress = {});

}  // namespace rgbd::annotation
