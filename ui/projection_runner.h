#pragma once

#include <QObject>
#include <QString>
#include <optional>
#include <vector>

#include "tracking/project/project_job.h"

class QMainWindow;
class QMenu;

namespace rgbd::ui {

class AnnotationController;
class JobRunner;
class ReviewPanel;
class SequenceController;

// Annotate ▸ Project from Camera Poses… (issue 18): the box of a static
// object in every frame, from the camera's poses and the boxes drawn on 1-3
// keyframes. Runs tracking::RunProjectJob on the JobRunner (it reads every
// frame's depth), as `rgbdtrack project` does; then writes the result into
// the annotation as unreviewed proposals on the frames that are not
// confirmed (annotation::TrackFromProjection, AnnotationSession::ApplyTrack:
// one undo step, journaled like every edit), and adds the projection's
// flags (annotation::ReviewProjection: frames off the depth, a fast camera)
// to the Review dock. The time offset it used is said in the status bar and
// the log.
class ProjectionRunner : public QObject {
  Q_OBJECT

 public:
  struct Request {
    // A TUM trajectory file or a folder of per-frame 4x4 matrices.
    QString poses;
    // Pose time = frame time + this; none: estimated from the depth.
    std::optional<double> time_offset_s;
    // Pixels added on each side of every projected box.
    double margin_px = 0.0;
  };

  ProjectionRunner(SequenceController* sequence,
                   AnnotationController* annotation,
                   ReviewPanel* review,
                   JobRunner* jobs,
                   QMainWindow* window);

  // Annotate ▸ Project from Camera Poses….
  void BuildActions(QMenu* annotate);

  // The reference boxes: the confirmed keyframes with a box (frames from 0).
  std::vector<tracking::ReferenceBox> ReferenceBoxes() const;
  // What the dialog proposes: the sequence folder's poses.txt,
  // groundtruth.txt (TUM) or pose/ (ScanNet) when there is one; empty
  // otherwise.
  QString SuggestedPoses() const;

  // Starts the projection; false (with failed()) when it cannot start: no
  // annotation open, no or more than three reference keyframes, no poses
  // named or they do not exist, another job running. A bad poses file or a
  // box without object depth comes from the job as failed() naming the
  // file; the annotation is then unchanged.
  bool Start(const Request& request);

  // The last projection applied (none before).
  const std::optional<tracking::ProjectJobResult>& lastResult() const { return last_; }

 signals:
  void jobStarted(const QString& text);
  void failed(const QString& title, const QString& message);
  void message(const QString& text);
  // A projection was applied: `changed` frames, `flags` review flags.
  void projected(int changed, int flags);

 private:
  void ShowDialog();

  SequenceController* sequence_;
  AnnotationController* annotation_;
  ReviewPanel* review_;
  JobRunner* jobs_;
  QMainWindow* window_;
  std::optional<tracking::ProjectJobResult> last_;
};

}  // namespace rgbd::ui
