#include "annotation/effort.h"

#include <stdexcept>

#include "annotation/annotation_session.h"
#include "annotation/projection_track.h"
#include "tracking/core/data_error.h"

namespace rgbd::annotation {
namespace {

using tracking::MaybeBox;

bool Agrees(const MaybeBox& proposal, const MaybeBox& truth, double accept_iou) {
  if (!proposal || !truth) return !proposal && !truth;
  return tracking::Iou(*proposal, *truth) >= accept_iou;
}

// What the person enters when correcting a frame: the true box, or "fully
// occluded".
FrameAnnotation Correction(const MaybeBox& truth) {
  FrameAnnotation a;
  a.box = truth;
  a.visibility = truth ? Visibility::kVisible : Visibility::kFullyOccluded;
  a.provenance = Provenance::kManual;
  return a;
}

}  // namespace

EffortResult SimulateAnnotation(tracking::Tracker& tracker,
                                tracking::Sequence& sequence,
                                const std::vector<MaybeBox>& truth,
                                const EffortOptions& options,
                                const tracking::ProgressCallback& progress) {
  if (!options.Check()) throw std::invalid_argument("SimulateAnnotation: accept_iou not in (0, 1]");
  const int length = std::min(sequence.Length(), static_cast<int>(truth.size()));
  EffortResult result;
  result.sequence = sequence.Name();
  if (length == 0) return result;
  if (!truth[0]) {
    throw tracking::DataError(sequence.Info().dir.string(), 0,
                              "the ground truth has no box on the first frame to start from");
  }
  AnnotationSession session{AnnotationTrack(length)};
  session.SetFrame(0, Correction(truth[0]));
  tracker.Init(*sequence.Frame(0), *truth[0]);
  result.frames = 1;
  bool tracking = true;  // false while the tracker refuses the last drawn box
  for (int i = 1; i < length; ++i) {
    const std::shared_ptr<const tracking::RgbdFrame> frame = sequence.Frame(i);
    session.ApplyProposals(
        i, {tracking ? tracker.Update(*frame) : tracking::TrackResult{std::nullopt, 0.0}});
    ++result.frames;
    if (Agrees(session.At(i).box, truth[i], options.accept_iou)) {
      session.AcceptProposals(i, i);
      ++result.accepted;
    } else {
      ++result.corrections;
      session.SetFrame(i, Correction(truth[i]));
      // The tracker learns of the correction as in the GUI. A sliver of a
      // target (a few pixels at the image border) can be too small for a
      // tracker: it proposes nothing until the next drawn box; so does a
      // tracker that gives up when told the target is not visible.
      if (tracking || truth[i]) {
        try {
          tracking = tracking ? tracker.Correct(*frame, truth[i])
                              : (tracker.Init(*frame, *truth[i]), true);
        } catch (const std::invalid_argument&) {
          tracking = false;
        }
      }
    }
    if (progress && !progress(static_cast<double>(i + 1) / length)) break;
  }
  return result;
}

double CorrectionsPerHundredFrames(const std::vector<EffortResult>& results) {
  long frames = 0, corrections = 0;
  for (const EffortResult& r : results) {
    frames += r.frames;
    corrections += r.Work();
  }
  return frames > 0 ? 100.0 * static_cast<double>(corrections) / static_cast<double>(frames) : 0.0;
}

std::vector<int> ChooseReferenceFrames(const std::vector<MaybeBox>& truth, int count) {
  std::vector<int> with_box;
  for (int i = 0; i < static_cast<int>(truth.size()); ++i) {
    if (truth[static_cast<std::size_t>(i)]) with_box.push_back(i);
  }
  std::vector<int> frames;
  if (with_box.empty() || count <= 0) return frames;
  const int n = static_cast<int>(with_box.size());
  const int k = std::min(count, n);
  for (int j = 0; j < k; ++j) {
    // Part j of k of the frames with a box; its largest box (the earliest
    // of equal ones).
    const int first = static_cast<int>(static_cast<long long>(j) * n / k);
    const int last = static_cast<int>(static_cast<long long>(j + 1) * n / k);
    int best = with_box[static_cast<std::size_t>(first)];
    for (int m = first + 1; m < last; ++m) {
      const int f = with_box[static_cast<std::size_t>(m)];
      if (truth[static_cast<std::size_t>(f)]->Area() >
          truth[static_cast<std::size_t>(best)]->Area()) {
        best = f;
      }
    }
    frames.push_back(best);
  }
  return frames;
}

std::optional<EffortResult> SimulateProjectionAnnotation(
    const tracking::SequenceInfo& info,
    const tracking::CameraTrajectory& trajectory,
    const std::vector<MaybeBox>& truth,
    const ProjectionEffortOptions& options,
    const tracking::ProgressCallback& progress) {
  if (!options.Check()) throw std::invalid_argument("SimulateProjectionAnnotation: invalid options");
  const int length = std::min(info.Length(), static_cast<int>(truth.size()));
  EffortResult result;
  result.sequence = info.name;
  result.drawn = 0;
  if (length == 0) return result;
  const std::vector<MaybeBox> covered(truth.begin(), truth.begin() + length);
  const std::vector<int> frames = ChooseReferenceFrames(covered, options.reference_boxes);
  if (frames.empty()) {
    throw tracking::DataError(info.dir.string(), "the ground truth has no box to draw");
  }
  std::vector<tracking::ReferenceBox> references;
  for (int f : frames) references.push_back({f, *covered[static_cast<std::size_t>(f)]});
  const std::optional<tracking::ProjectJobResult> projected =
      tracking::RunProjectJob(info, trajectory, references, options.project, progress);
  if (!projected) return std::nullopt;

  // The session as the window has it: the drawn keyframes, then the
  // projection on every other frame (one step).
  AnnotationSession session{AnnotationTrack(info.Length())};
  for (const tracking::ReferenceBox& r : references) {
    FrameAnnotation drawn = Correction(r.box);
    drawn.keyframe = true;
    session.SetFrame(r.frame, drawn);
  }
  session.ApplyTrack(TrackFromProjection(*projected, references, options.project.projection),
                     "Project from camera poses");
  result.drawn = static_cast<int>(references.size());
  result.frames = length;
  for (int i = 0; i < length; ++i) {
    if (session.At(i).IsConfirmed()) continue;  // a drawn box
    if (Agrees(session.At(i).box, covered[static_cast<std::size_t>(i)], options.effort.accept_iou)) {
      session.AcceptProposals(i, i);
      ++result.accepted;
    } else {
      session.SetFrame(i, Correction(covered[static_cast<std::size_t>(i)]));
      ++result.corrections;
    }
  }
  return result;
}

}  // namespace rgbd::annotation
