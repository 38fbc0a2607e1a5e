#include "annotation/annotation_track.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rgbd::annotation {

const char* ToString(Visibility visibility) {
  switch (visibility) {
    case Visibility::kVisible:
      return "visible";
    case Visibility::kPartlyOccluded:
      return "partly occluded";
    case Visibility::kFullyOccluded:
      return "fully occluded";
    case Visibility::kOutOfView:
      return "out of view";
  }
  return "?";
}

const char* ToString(Provenance provenance) {
  switch (provenance) {
    case Provenance::kNone:
      return "not annotated";
    case Provenance::kManual:
      return "manual";
    case Provenance::kAcceptedProposal:
      return "accepted proposal";
    case Provenance::kUnreviewedProposal:
      return "unreviewed proposal";
    case Provenance::kInterpolated:
      return "interpolated";
  }
  return "?";
}

bool operator==(const FrameAnnotation& a, const FrameAnnotation& b) {
  const bool same_confidence = a.confidence == b.confidence ||
                               (std::isnan(a.confidence) && std::isnan(b.confidence));
  return a.box == b.box && a.visibility == b.visibility && a.provenance == b.provenance &&
         a.keyframe == b.keyframe && same_confidence;
}

AnnotationTrack::AnnotationTrack(int length) {
  if (length < 0 || length > kMaxTrackLength) {
    throw std::invalid_argument("AnnotationTrack: length " + std::to_string(length) +
                                " outside 0-" + std::to_string(kMaxTrackLength));
  }
  frames_.resize(static_cast<size_t>(length));
}

AnnotationTrack AnnotationTrack::FromGroundTruth(
    const std::vector<tracking::MaybeBox>& boxes, int length) {
  AnnotationTrack track(length);
  const int n = std::min(length, static_cast<int>(boxes.size()));
  for (int i = 0; i < n; ++i) {
    FrameAnnotation& frame = track.frames_[i];
    frame.box = boxes[i];
    frame.visibility = boxes[i] ? Visibility::kVisible : Visibility::kFullyOccluded;
    frame.provenance = Provenance::kManual;
  }
  return track;
}

const FrameAnnotation& AnnotationTrack::At(int index) const {
  return frames_.at(static_cast<size_t>(index));
}

void AnnotationTrack::Set(int index, const FrameAnnotation& annotation) {
  if (!annotation.IsValid()) {
    throw std::invalid_argument(
        std::string("AnnotationTrack::Set: a ") + ToString(annotation.visibility) +
        " frame " + (annotation.box ? "with an invalid box or a box" : "without a box"));
  }
  frames_.at(static_cast<size_t>(index)) = annotation;
}

std::vector<tracking::MaybeBox> AnnotationTrack::Boxes() const {
  std::vector<tracking::MaybeBox> boxes;
  boxes.reserve(frames_.size());
  for (const FrameAnnotation& frame : frames_) {
    boxes.push_back(frame.provenance == Provenance::kNone ? std::nullopt : frame.box);
  }
  return boxes;
}

int AnnotationTrack::CountAnnotated() const {
  return static_cast<int>(
      std::count_if(frames_.begin(), frames_.end(), [](const auto& f) {
        return f.provenance != Provenance::kNone;
      }));
}

}  // namespace rgbd::annotation
