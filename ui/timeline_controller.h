#pragma once

#include <QObject>
#include <QString>
#include <optional>
#include <set>

namespace rgbd::annotation {
class AnnotationSession;
}

namespace rgbd::ui {

class AnnotationController;
class SequenceController;
class TimelineStrip;

// Keeps a TimelineStrip in step with the open sequence, its annotation
// session (every change) and the current frame; moves the current frame
// where the strip is clicked; and jumps to the next or previous unreviewed,
// flagged or key frame. Flagged frames are set from outside (a review of
// the ground truth) and cleared when another sequence opens.
class TimelineController : public QObject {
  Q_OBJECT

 public:
  TimelineController(SequenceController* sequence,
                     AnnotationController* annotation,
                     TimelineStrip* strip,
                     QObject* parent = nullptr);

  void SetFlagged(std::set<int> frames);
  const std::set<int>& flagged() const;

  // Each moves the current frame and returns true, or returns false and
  // says why with message() when there is no such frame.
  bool NextUnreviewed();
  bool PrevUnreviewed();
  bool NextFlagged();
  bool PrevFlagged();
  bool NextKeyframe();
  bool PrevKeyframe();

 signals:
  // Something to tell the user (no frame to jump to), for the status bar.
  void message(const QString& text);

 private:
  void Reload();
  bool JumpTo(std::optional<int> frame, const QString& none);

  SequenceController* sequence_;
  AnnotationController* annotation_;
  TimelineStrip* strip_;
};

}  // namespace rgbd::ui
