#pragma once

#include <vector>

#include "annotation/annotation_track.h"
#include "tracking/project/project_job.h"

namespace rgbd::annotation {

// The annotation a projection (tracking/project/project_job.h) gives: on
// the reference frames the drawn box, a manual keyframe; on the others the
// projected box, visible or partly occluded as its visible share says, an
// unreviewed proposal (nobody has looked at it); without a box, fully
// occluded when enough of the object's points fall on the image (hidden by
// something nearer) and out of view otherwise; frames without a camera pose
// are left unannotated.
AnnotationTrack TrackFromProjection(const tracking::ProjectJobResult& result,
                                    const std::vector<tracking::ReferenceBox>& references,
                                    const tracking::ProjectionOptions& options = {});

}  // namespace rgbd::annotation
