#include "ui/timeline_controller.h"

#include <utility>

#include "annotation/annotation_session.h"
#include "annotation/timeline.h"
#include "ui/annotation_controller.h"
#include "ui/sequence_controller.h"
#include "ui/timeline_strip.h"

namespace rgbd::ui {

TimelineController::TimelineController(SequenceController* sequence,
                                       AnnotationController* annotation,
                                       TimelineStrip* strip,
                                       QObject* parent)
    : QObject(parent), sequence_(sequence), annotation_(annotation), strip_(strip) {
  connect(sequence_, &SequenceController::opened, this, [this] {
    strip_->SetFlagged({});
    Reload();
  });
  connect(sequence_, &SequenceController::closed, this, [this] {
    strip_->SetFlagged({});
    strip_->SetLength(0);
  });
  connect(annotation_, &AnnotationController::sessionChanged, this, &TimelineController::Reload);
  connect(annotation_, &AnnotationController::annotationChanged, this, [this](int first, int last) {
    if (const annotation::AnnotationSession* session = annotation_->session()) {
      strip_->UpdateFrames(session->track(), first, last);
    }
  });
  connect(sequence_, &SequenceController::frameChanged, strip_, &TimelineStrip::SetCurrent);
  connect(strip_, &TimelineStrip::frameRequested, sequence_, &SequenceController::SetIndex);
  Reload();
}

void TimelineController::Reload() {
  if (const annotation::AnnotationSession* session = annotation_->session()) {
    strip_->SetTrack(session->track());
  } else {
    strip_->SetLength(sequence_->length());
  }
  strip_->SetCurrent(sequence_->IsOpen() ? sequence_->index() : -1);
}

void TimelineController::SetFlagged(std::set<int> frames) { strip_->SetFlagged(std::move(frames)); }

const std::set<int>& TimelineController::flagged() const { return strip_->flagged(); }

bool TimelineController::JumpTo(std::optional<int> frame, const QString& none) {
  if (!frame) {
    emit message(none);
    return false;
  }
  sequence_->SetIndex(*frame);
  return true;
}

bool TimelineController::NextUnreviewed() {
  const annotation::AnnotationSession* session = annotation_->session();
  const int index = sequence_->index();
  return JumpTo(session ? session->NextUnreviewed(index) : std::nullopt,
                tr("No unreviewed frame after frame %1.").arg(index + 1));
}

bool TimelineController::PrevUnreviewed() {
  const annotation::AnnotationSession* session = annotation_->session();
  const int index = sequence_->index();
  return JumpTo(session ? session->PrevUnreviewed(index) : std::nullopt,
                tr("No unreviewed frame before frame %1.").arg(index + 1));
}

bool TimelineController::NextFlagged() {
  const int index = sequence_->index();
  return JumpTo(annotation::NextFlagged(flagged(), index),
                flagged().empty() ? tr("No frame is flagged.")
                                  : tr("No flagged frame after frame %1.").arg(index + 1));
}

bool TimelineController::PrevFlagged() {
  const int index = sequence_->index();
  return JumpTo(annotation::PrevFlagged(flagged(), index),
                flagged().empty() ? tr("No frame is flagged.")
                                  : tr("No flagged frame before frame %1.").arg(index + 1));
}

bool TimelineController::NextKeyframe() {
  const annotation::AnnotationSession* session = annotation_->session();
  const int index = sequence_->index();
  return JumpTo(session ? session->NextKeyframe(index) : std::nullopt,
                tr("No keyframe after frame %1.").arg(index + 1));
}

bool TimelineController::PrevKeyframe() {
  const annotation::AnnotationSession* session = annotation_->session();
  const int index = sequence_->index();
  return JumpTo(session ? session->PrevKeyframe(index) : std::nullopt,
                tr("No keyframe before frame %1.").arg(index + 1));
}

}  // namespace rgbd::ui
