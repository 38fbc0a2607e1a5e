#pragma once

#include <QLabel>
#include <QMainWindow>
#include <QSlider>
#include <QStringList>

namespace rgbd::ui {

class AnnotationController;
class BenchmarkRunner;
class DepthHistogramPanel;
class FailureInspector;
class FrameView;
class JobRunner;
class KeyMap;
class LogPanel;
class PointCloudView;
class ProjectionRunner;
class ReviewPanel;
class SequenceController;
class TimelineController;
class TimelineStrip;

// The annotator's main window: builds the menus and wires actions to the
// controllers and views; it holds no data of its own.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a sequence folder; shows the reader's message (also in *error when
  // given) and keeps the current sequence when it fails, returning false.
  bool OpenSequence(const QString& dir, QString* error = nullptr);
  // Opens the demo sequence in `dir`, generating it first (off the GUI thread,
  // with progress) when it does not exist yet.
  void OpenDemo(const QString& dir);

  SequenceController* controller() const { return controller_; }
  AnnotationController* annotation() const { return annotation_; }
  FrameView* frameView() const { return view_; }
  DepthHistogramPanel* depthPanel() const { return depth_panel_; }
  PointCloudView* pointCloudView() const { return point_cloud_; }
  JobRunner* jobs() const { return jobs_; }
  FailureInspector* inspector() const { return inspector_; }
  BenchmarkRunner* benchmark() const { return benchmark_; }

  KeyMap* keyMap() const { return keys_; }
  TimelineStrip* timeline() const { return timeline_; }
  TimelineController* timelineController() const { return timeline_controller_; }
  ReviewPanel* review() const { return review_; }
  ProjectionRunner* projection() const { return projection_; }
  QStringList recentSequences() const;

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void BuildActions();
  void BuildNavigationBar();
  void BuildAnnotationActions(QMenu* file, QMenu* edit, QMenu* annotate);
  void ShowExportDialog(const QString& format);
  void ShowImportDialog(const QString& format);
  void ShowKeyMapDialog();
  void TrackForward();
  // Replaces the current frame's box by the region agreeing with its
  // target depth (tracking::TightenToDepth), as one manual edit.
  void TightenBoxToDepth();
  // A non-blocking progress dialog for the running job, with Cancel; it
  // closes itself when the job ends.
  void ShowJobProgress(const QString& text);
  // Shows the current frame's annotation in the view and the labels.
  void RefreshAnnotation();
  // Shows the current frame and its box (the annotation's, else the ground
  // truth) in the depth panel and the 3D view.
  void RefreshDepthPanel();
  void UpdateTitle();
  // Enables Undo / Redo and names what they would undo / redo.
  void UpdateUndoActions();
  void ShowOpenDialog();
  void RebuildRecentMenu();
  void AddRecent(const QString& dir);
  void OnOpened();
  void OnFrameChanged(int index);
  // The ground truth and the loaded trackers' boxes of the current frame.
  void RefreshOverlays();
  void OnCursorMoved(QPointF image_pos, int depth_mm, bool inside);
  void ShowShortcuts();
  void ShowError(const QString& title, const QString& message);

  SequenceController* controller_;
  AnnotationController* annotation_;
  JobRunner* jobs_;
  FrameView* view_;
  LogPanel* log_;
  DepthHistogramPanel* depth_panel_;
  FailureInspector* inspector_;
  BenchmarkRunner* benchmark_;

  KeyMap* keys_;
  TimelineStrip* timeline_;
  TimelineController* timeline_controller_;
  PointCloudView* point_cloud_;
  ReviewPanel* review_;
  ProjectionRunner* projection_;
  QSlider* slider_ = nullptr;
  QLabel* frame_label_ = nullptr;
  QLabel* annotation_label_ = nullptr;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  QLabel* cursor_label_ = nullptr;
  QLabel* sequence_label_ = nullptr;
  QMenu* recent_menu_ = nullptr;
};

}  // namespace rgbd::ui
