#pragma once

#include <QObject>
#include <QString>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "annotation/annotation_session.h"
#include "annotation/export.h"
#include "tracking/core/box.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::ui {

class JobRunner;
class SequenceController;

// Track forward stops at the first proposal less sure than this.
inline constexpr double kMinTrackConfidence = 0.3;

// The annotation of the open sequence: Qt glue over one
// annotation::AnnotationSession on `<seq dir>/<seq name>.rgbdann`, opened
// (or created from the ground truth) whenever the sequence controller opens
// a sequence. Every edit acts on the current frame and is one undo step;
// changes are announced by annotationChanged(). Edits are refused (return
// false) while no session is open. Errors never escape: they come back as
// false and the message of error().
// The proposing tracker of a first run: the one of fewest corrections in
// `rgbdtrack effort --accept 0.7`, chosen on the tune split (corrections per
// 100 frames: CSRT 14.6, RGBDOcc 19.6, KCF 26.2) and reported on the test
// split in the README. CSRT always proposes a box; the baseline, better on
// success, gives none while it thinks the target occluded, and each of those
// frames where the target is visible is a box to draw.
inline constexpr const char* kDefaultProposer = "csrt";

class AnnotationController : public QObject {
  Q_OBJECT

 public:
  // Decides whether to replay the journal an earlier session left behind.
  using RecoveryPrompt = std::function<bool(const annotation::Recovery& recovery)>;
  // Makes the tracker for proposals; called on the GUI thread and, for Track
  // forward, on a worker thread.
  using TrackerFactory = std::function<std::unique_ptr<tracking::Tracker>()>;

  explicit AnnotationController(SequenceController* sequence, QObject* parent = nullptr);
  ~AnnotationController() override;

  // The session of the open sequence; null when none is open (no sequence,
  // or its annotation file is damaged).
  annotation::AnnotationSession* session() const { return session_.get(); }
  // The annotation file of the open sequence (empty when none).
  std::filesystem::path file() const;
  bool IsDirty() const { return session_ && session_->IsDirty(); }
  // The current frame's annotation; null when no session is open.
  const annotation::FrameAnnotation* Current() const;

  // Replaces the default prompt (a QMessageBox, or "recover" without asking
  // when there is no one to ask: offscreen or under CI).
  void SetRecoveryPrompt(RecoveryPrompt prompt) { recovery_prompt_ = std::move(prompt); }
  // The tracker for proposals: kDefaultProposer unless the setting
  // annotation/tracker names another. Setting it remembers it there.
  void SetTrackerName(const std::string& name);
  const std::string& trackerName() const { return tracker_name_; }
  // Replaces the tracker (tests use one that moves the box predictably);
  // null returns to CreateTracker(trackerName()).
  void SetTrackerFactory(TrackerFactory factory);

  // --- Edits of the current frame (each one undo step). ---

  // A box drawn or corrected by hand: manual, visible (partly occluded when
  // the frame was marked so); the keyframe flag is kept.
  bool SetBox(const tracking::Box& box);
  // Moves the box by whole pixels, staying inside the image.
  bool Nudge(int dx, int dy);
  // A manual frame without a box: kFullyOccluded or kOutOfView.
  bool SetNoBox(annotation::Visibility visibility);
  // Visible <-> partly occluded, for a frame with a box.
  bool TogglePartlyOccluded();
  bool ToggleKeyframe();
  // Confirms the proposal on this frame.
  bool AcceptProposal();
  // Makes the frame not annotated.
  bool ClearFrame();
  bool Undo();
  bool Redo();
  // Saves atomically; false (with error()) when it fails, the journal then
  // still holding the changes.
  bool Save();

  // Steps one frame forward; when the frame left has a box, the tracker
  // proposes one for the new frame (unless it is confirmed). Synchronous: a
  // single tracker step takes milliseconds.
  void StepForward();
  // Tracks from the current frame (which needs a box) frame after frame on a
  // `jobs` job, off the GUI thread, until the end, a confirmed frame, a lost
  // target, a confidence below kMinTrackConfidence or Cancel. The proposals
  // are applied in one step (one undo) when the job ends, cancelled too, and
  // the current frame moves to the last one. False when it cannot start.
  bool TrackForward(JobRunner* jobs);

  // Writes the annotation in `format` into `dir`; false with error() when it
  // cannot.
  bool Export(annotation::GroundTruthFormat format, const std::filesystem::path& dir);
  // Replaces the whole annotation by the ground truth in `format` read from
  // `dir`, as one undo step (to review existing ground truth); sets
  // `changed` to the number of frames it changed. False with error() when
  // the files cannot be read (the annotation is then unchanged).
  bool Import(annotation::GroundTruthFormat format,
              const std::filesystem::path& dir,
              int* changed = nullptr);
  // Interpolates between the keyframes around the current frame
  // (annotation::KeyframesAround), as one undo step; false with error()
  // saying why when there are no two keyframes or the session refuses (a
  // frame without a box between them, say).
  bool InterpolateKeyframes();

  // The message of the last failure.
  const QString& error() const { return error_; }

 signals:
  // A session was opened (or none could be: session() is null).
  void sessionChanged();
  // Frames [first, last] changed; also after undo, redo and proposals.
  void annotationChanged(int first, int last);
  void dirtyChanged(bool dirty);
  // Something failed; the text says what (for the log and the status bar).
  void failed(const QString& message);
  // A TrackForward job ended with `proposed` frames.
  void trackingFinished(int proposed);

 private:
  void OnOpened();
  void OnClosed();
  bool Set(const annotation::FrameAnnotation& annotation);
  bool Fail(const QString& message);
  void Propose(int from, int to);
  bool AskToRecover(const annotation::Recovery& recovery) const;
  TrackerFactory Factory() const;

  SequenceController* sequence_;
  std::unique_ptr<annotation::AnnotationSession> session_;
  RecoveryPrompt recovery_prompt_;
  std::string tracker_name_;
  TrackerFactory tracker_factory_;
  std::unique_ptr<tracking::Tracker> tracker_;
  // The frame the tracker last saw and the box it had there; a different box
  // on that frame now (a correction) makes the next proposal re-initialise.
  int tracker_frame_ = -1;
  tracking::MaybeBox tracker_box_;
  bool last_dirty_ = false;
  int generation_ = 0;  // counts sessions, so a late job result finds its own
  QString error_;
};

}  // namespace rgbd::ui
