#include "annotation/effort.h"

#include <stdexcept>

#include "annotation/annotation_session.h"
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
    corrections += r.corrections;
  }
  return frames > 0 ? 100.0 * static_cast<double>(corrections) / static_cast<double>(frames) : 0.0;
}

}  // namespace rgbd::annotation
