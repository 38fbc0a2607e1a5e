#pragma once

#include <QHash>
#include <QObject>
#include <QString>
#include <QUrl>
#include <QStringList>
#include <utility>
#include <vector>

#include "tracking/eval/evaluation.h"
#include "tracking/eval/failure_spans.h"
#include "ui/frame_view.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QDockWidget;
class QMainWindow;
class QMenu;

namespace rgbd::ui {

class FailurePlot;
class JobRunner;
class ResultsModel;
class SequenceController;

// Inspecting tracker failures (issue 6): loads tracker results over the open
// sequence (ResultsModel), gives the frame view the ground truth and each
// tracker's box with a key, shows the overlap and centre error plot in a
// bottom dock, jumps between failures of a chosen type and tracker, shows
// two trackers side by side, and runs a registered tracker over the sequence
// on the JobRunner. The main window only adds its menus and asks it for the
// overlays of a frame.
class FailureInspector : public QObject {
  Q_OBJECT

 public:
  FailureInspector(SequenceController* sequence, FrameView* view, JobRunner* jobs,
                   QMainWindow* window);

  // File ▸ Load Results… and Loaded Results (show, hide, unload).
  void BuildFileActions(QMenu* file);
  // View ▸ Compare Two Trackers and the dock, Navigate ▸ failure jumps,
  // Tracker ▸ Run Tracker….
  void BuildActions(QMenu* view, QMenu* navigate, QMenu* tracker);

  ResultsModel* model() const { return model_; }
  FailurePlot* plot() const { return plot_; }
  QDockWidget* dock() const { return dock_; }

  // The ground truth and the visible trackers' boxes of `frame` (in compare
  // mode, one tracker a pane); empty when no results are loaded.
  std::vector<BoxOverlay> Overlays(int frame) const;
  // The key of the same boxes, with each tracker's overlap and failure type
  // on `frame`.
  std::vector<LegendEntry> Legend(int frame) const;

  // Loads results files; each bad file is reported (naming the file and
  // line) by failed() and changes nothing. Returns how many loaded.
  int LoadFiles(const QStringList& files);
  // Runs tracker `name` (tracking::TrackerNames()) over the open sequence on
  // the JobRunner, then loads its results; when `save_to` is not empty they
  // are also written there. False (with failed()) when it cannot start.
  bool RunTracker(const QString& name, const QString& save_to = {});

  // The failure type the keys jump to (kNone: any) and the tracker whose
  // failures they follow (an index into the model).
  void SetFailureType(tracking::FailureType type);
  tracking::FailureType failureType() const { return type_; }
  void SetTracker(int index);
  int tracker() const;
  // The tracker of the right pane in compare mode.
  void SetCompareTracker(int index);
  void SetCompare(bool compare);
  bool compare() const;

  // The report of the last Tracker ▸ Benchmark… (its index.html) and the
  // section anchor of each tracker in it, by tracker name; the dock then
  // links the chosen tracker to its section.
  void SetReport(const QString& index_html, const QHash<QString, QString>& anchors);
  // index.html#<anchor> of the tracker at `index` in the model; empty
  // without a report or when the report does not have that tracker.
  QUrl ReportLink(int index) const;
  // The dock's "Report section" label.
  QLabel* reportLabel() const { return report_label_; }

  // Moves to the start of the next (previous) failure span of the chosen
  // type and tracker; false, with a message, when there is none.
  bool JumpToFailure(tracking::SearchDirection direction);

 signals:
  // The overlays or the key changed: the window redraws the current frame.
  void overlaysChanged();
  // A job started: the window shows its progress.
  void jobStarted(const QString& text);
  void failed(const QString& title, const QString& message);
  void message(const QString& text);
  // The report link was clicked: the window opens the URL.
  void openUrlRequested(const QUrl& url);

 private:
  void BuildDock(QMainWindow* window);
  void ShowLoadDialog();
  void ShowDock();
  void ShowRunDialog();
  void OnModelChanged();
  void OnOpened();
  void UpdateReportLink();
  void Cycle(QComboBox* combo);
  QString TypeName(tracking::FailureType type) const;
  const tracking::FailureAnalysis* Analysis(int index) const;
  // (model index, pane) of the trackers drawn: the visible ones in both
  // panes, or in compare mode the chosen one left and the compared one right.
  std::vector<std::pair<int, int>> ShownTrackers() const;

  SequenceController* sequence_;
  FrameView* view_;
  JobRunner* jobs_;
  QMainWindow* window_;
  ResultsModel* model_;
  FailurePlot* plot_ = nullptr;
  QDockWidget* dock_ = nullptr;
  QComboBox* tracker_combo_ = nullptr;
  QComboBox* compare_combo_ = nullptr;
  QComboBox* type_combo_ = nullptr;
  QCheckBox* visible_check_ = nullptr;
  QLabel* report_label_ = nullptr;
  QString report_index_;
  QHash<QString, QString> report_anchors_;
  QAction* compare_action_ = nullptr;
  QMenu* unload_menu_ = nullptr;
  tracking::FailureType type_ = tracking::FailureType::kNone;
};

}  // namespace rgbd::ui
