#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tracking/core/box.h"

namespace rgbd::annotation {

// What the annotator says about the target in one frame (DESIGN.md section 6).
enum class Visibility {
  kVisible,         // box around the whole target
  kPartlyOccluded,  // box around the visible part only
  kFullyOccluded,   // no box
  kOutOfView,       // no box
};

// Where a frame's annotation came from.
enum class Provenance {
  kNone,                // not annotated yet
  kManual,              // drawn or confirmed by a person
  kAcceptedProposal,    // a tracker's proposal a person accepted
  kUnreviewedProposal,  // a tracker's proposal nobody has looked at
  kInterpolated,        // between two keyframes
};

const char* ToString(Visibility visibility);
const char* ToString(Provenance provenance);

// True for the states that carry a box: the box is the minimal box around the
// visible part of the target, and there is none when nothing is visible.
inline bool HasBox(Visibility v) {
  return v == Visibility::kVisible || v == Visibility::kPartlyOccluded;
}

// A confidence that was not given (manual frames, imported ground truth).
inline constexpr double kNoConfidence = std::numeric_limits<double>::quiet_NaN();

struct FrameAnnotation {
  tracking::MaybeBox box;
  Visibility visibility = Visibility::kVisible;
  Provenance provenance = Provenance::kNone;
  bool keyframe = false;
  // The tracker's confidence in a proposal (in [0, 1] for most trackers);
  // kNoConfidence when there is none.
  double confidence = kNoConfidence;

  bool HasConfidence() const { return !std::isnan(confidence); }
  bool IsAnnotated() const { return provenance != Provenance::kNone; }

  // A box exactly when the visibility says the target can be seen.
  bool IsConsistent() const {
    return box.has_value() == HasBox(visibility) && (!box || box->IsValid());
  }
  // What AnnotationTrack::Set accepts: a consistent annotation, or a frame
  // that is not annotated at all (and so has no box).
  bool IsValid() const { return IsAnnotated() ? IsConsistent() : !box.has_value(); }
  // Confirmed by a person: re-tracking never overwrites it.
  bool IsConfirmed() const {
    return provenance == Provenance::kManual ||
           provenance == Provenance::kAcceptedProposal;
  }
};

// Field by field; two missing confidences (NaN) are equal.
bool operator==(const FrameAnnotation& a, const FrameAnnotation& b);
inline bool operator!=(const FrameAnnotation& a, const FrameAnnotation& b) {
  return !(a == b);
}

// The most frames a track may have (over 3 days at 30 fps): readers refuse
// longer ones before allocating them.
inline constexpr int kMaxTrackLength = 10'000'000;

// The annotation of one target over a whole sequence, one entry per frame.
class AnnotationTrack {
 public:
  // `length` frames, none annotated. Throws std::invalid_argument for a
  // length outside [0, kMaxTrackLength].
  explicit AnnotationTrack(int length);

  // Ground truth read from a file: a box is a visible, manual frame; a
  // missing box (NaN row) is a fully occluded, manual frame; frames past the
  // end of a short ground truth are not annotated.
  static AnnotationTrack FromGroundTruth(const std::vector<tracking::MaybeBox>& boxes,
                                         int length);

  int Length() const { return static_cast<int>(frames_.size()); }
  const FrameAnnotation& At(int index) const;
  // Throws std::invalid_argument for an annotation that is not IsValid() (a
  // box on a fully occluded frame, say) and std::out_of_range for a bad index.
  void Set(int index, const FrameAnnotation& annotation);

  // The boxes as the benchmark formats store them: none where the target is
  // not visible or the frame is not annotated.
  std::vector<tracking::MaybeBox> Boxes() const;
  int CountAnnotated() const;
  const std::vector<FrameAnnotation>& Frames() const { return frames_; }

  bool operator==(const AnnotationTrack& other) const { return frames_ == other.frames_; }
  bool operator!=(const AnnotationTrack& other) const { return !(*this == other); }

 private:
  std::vector<FrameAnnotation> frames_;
};

}  // namespace rgbd::annotation
