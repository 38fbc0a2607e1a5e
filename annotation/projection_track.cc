#include "annotation/projection_track.h"

#include <stdexcept>

namespace rgbd::annotation {

AnnotationTrack TrackFromProjection(const tracking::ProjectJobResult& result,
                                    const std::vector<tracking::ReferenceBox>& references,
                                    const tracking::ProjectionOptions& options) {
  const int n = static_cast<int>(result.frames.size());
  if (result.poses.size() != result.frames.size()) {
    throw std::invalid_argument("TrackFromProjection: poses and frames differ in length");
  }
  AnnotationTrack track(n);
  for (int i = 0; i < n; ++i) {
    if (!result.poses[static_cast<std::size_t>(i)]) continue;
    const tracking::ProjectedObject& frame = result.frames[static_cast<std::size_t>(i)];
    FrameAnnotation annotation;
    annotation.provenance = Provenance::kUnreviewedProposal;
    if (frame.box) {
      annotation.box = frame.box;
      annotation.visibility =
          frame.partly_occluded ? Visibility::kPartlyOccluded : Visibility::kVisible;
    } else {
      const double on_image = frame.model_points > 0
                                  ? static_cast<double>(frame.in_image_points) / frame.model_points
                                  : 0.0;
      annotation.visibility = on_image >= options.min_visible_share ? Visibility::kFullyOccluded
                                                                    : Visibility::kOutOfView;
    }
    track.Set(i, annotation);
  }
  for (const tracking::ReferenceBox& reference : references) {
    if (reference.frame < 0 || reference.frame >= n) {
      throw std::invalid_argument("TrackFromProjection: reference frame outside the track");
    }
    FrameAnnotation annotation;
    annotation.box = reference.box;
    annotation.provenance = Provenance::kManual;
    annotation.keyframe = true;
    const tracking::ProjectedObject& frame = result.frames[static_cast<std::size_t>(reference.frame)];
    annotation.visibility =
        frame.box && frame.partly_occluded ? Visibility::kPartlyOccluded : Visibility::kVisible;
    track.Set(reference.frame, annotation);
  }
  return track;
}

}  // namespace rgbd::annotation
