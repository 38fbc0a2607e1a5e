#pragma once

#include <QObject>
#include <QString>
#include <set>
#include <vector>

#include "annotation/review.h"

class QComboBox;
class QDockWidget;
class QLabel;
class QMainWindow;
class QMenu;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace rgbd::ui {

class AnnotationController;
class JobRunner;
class SequenceController;
class TimelineController;

// The ground-truth review (issue 6): runs annotation::RunReview over the
// open annotation on the JobRunner (it reads every boxed frame's depth),
// lists the flags in a "Review" dock (frame, kind, status, message; open
// ones or all), jumps to a flag's frame on double-click or Enter, and sets
// a flag resolved, dismissed or open again. The open flags' frames go to the
// timeline (J / Shift+J jump to them) and their count to the status bar.
//
// Frames changed after a run started are counted in the summary and the
// status bar ("N changed since the checks"), until the next run.
//
// The flags live in the annotation session and are saved in the .rgbdann
// file. They are not undo steps and not journaled (the journal replays frame
// states): each run and each status change saves the annotation at once
// (atomically, as Ctrl+S does; the undo history stays), so a crash loses no
// decision.
class ReviewPanel : public QObject {
  Q_OBJECT

 public:
  ReviewPanel(SequenceController* sequence, AnnotationController* annotation,
              TimelineController* timeline, JobRunner* jobs, QMainWindow* window);

  // Annotate ▸ Review Ground Truth (Ctrl+Shift+R) and View ▸ Review.
  void BuildActions(QMenu* annotate, QMenu* view);

  QDockWidget* dock() const { return dock_; }
  QTreeWidget* list() const { return list_; }
  QLabel* statusLabel() const { return status_label_; }

  // Starts the checks; false (with failed()) when no annotation is open or
  // another job runs. When the job ends the new flags replace the old ones,
  // keeping the status of those that still apply (annotation::MergeReview).
  bool RunChecks();
  // Adds the flags of another check (a projection from camera poses) that
  // gives only flags of `kinds`: they replace the session's flags of those
  // kinds, keeping the status of those that still apply
  // (annotation::MergeReviewOfKinds); the other flags stay. Saves them with
  // the annotation and shows the dock when there are any. False when no
  // annotation is open.
  bool AddFlags(std::vector<annotation::ReviewFlag> flags,
                const std::set<annotation::FlagKind>& kinds);
  // Sets the status of flag `index` (into the session's reviewFlags()).
  bool SetStatus(int index, annotation::FlagStatus status);
  // Sets the status of the flags selected in the list.
  void SetSelectedStatus(annotation::FlagStatus status);
  // Lists all flags, or the open ones only (the default).
  void SetShowAll(bool all);

  annotation::ReviewOptions& options() { return options_; }

 signals:
  void jobStarted(const QString& text);
  void failed(const QString& title, const QString& message);
  void message(const QString& text);
  // The list of flags or a status changed.
  void flagsChanged();

 private:
  void BuildDock(QMainWindow* window);
  // The list, the timeline's flags, the status bar count and the buttons
  // from the session's flags.
  void Refresh();
  void UpdateButtons();
  // "Review: N open flag(s)", and the frames changed since the checks.
  void UpdateStatusLabel();
  // The counts, and the whole message of the current flag.
  void UpdateSummary();
  void ShowDock();
  void JumpToItem(QTreeWidgetItem* item);
  // Saves the flags with the annotation; false (the controller says why)
  // when it cannot.
  bool Persist();

  SequenceController* sequence_;
  AnnotationController* annotation_;
  TimelineController* timeline_;
  JobRunner* jobs_;
  QMainWindow* window_;
  QDockWidget* dock_ = nullptr;
  QTreeWidget* list_ = nullptr;
  QComboBox* filter_ = nullptr;
  QPushButton* resolve_ = nullptr;
  QPushButton* dismiss_ = nullptr;
  QPushButton* reopen_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* status_label_ = nullptr;
  annotation::ReviewOptions options_;
  bool show_all_ = false;
  // Frames changed (edits, undo, proposals) since the last run started: its
  // flags may no longer hold there.
  std::set<int> changed_;
};

}  // namespace rgbd::ui
