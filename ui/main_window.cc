#include "ui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <filesystem>
#include <functional>
#include <memory>

#include "annotation/annotation_io.h"
#include "annotation/export.h"
#include "tracking/core/logging.h"
#include "tracking/synth/synth_suite.h"
#include "tracking/trackers/depth_model.h"
#include "tracking/trackers/tracker.h"
#include "ui/annotation_controller.h"
#include "ui/benchmark_runner.h"
#include "ui/depth_histogram_panel.h"
#include "ui/failure_inspector.h"
#include "ui/frame_view.h"
#include "ui/job_runner.h"
#include "ui/key_map.h"
#include "ui/key_map_dialog.h"
#include "ui/log_panel.h"
#include "ui/point_cloud_view.h"
#include "ui/projection_runner.h"
#include "ui/review_panel.h"
#include "ui/sequence_controller.h"
#include "ui/shortcuts_dialog.h"
#include "ui/timeline_controller.h"
#include "ui/timeline_strip.h"

namespace rgbd::ui {
namespace {

constexpr int kMaxRecent = 10;
const char* const kRecentKey = "recentSequences";

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      controller_(new SequenceController(this)),
      annotation_(new AnnotationController(controller_, this)),
      jobs_(new JobRunner(this)),
      view_(new FrameView(this)),
      log_(new LogPanel(this)),
      depth_panel_(new DepthHistogramPanel(this)),
      inspector_(new FailureInspector(controller_, view_, jobs_, this)),
      benchmark_(new BenchmarkRunner(controller_, inspector_, jobs_, this)),
      keys_(new KeyMap(this)),
      timeline_(new TimelineStrip(this)),
      timeline_controller_(new TimelineController(controller_, annotation_, timeline_, this)),
      point_cloud_(new PointCloudView(this)),
      review_(new ReviewPanel(controller_, annotation_, timeline_controller_, jobs_, this)),
      projection_(new ProjectionRunner(controller_, annotation_, review_, jobs_, this)) {
  setWindowTitle(tr("rgbdtrack annotator"));
  setWindowIcon(QIcon(":/icons/rgbdtrack.svg"));
  setAcceptDrops(true);
  resize(1280, 860);

  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(view_, 1);
  layout->addWidget(timeline_);
  setCentralWidget(central);
  BuildNavigationBar();

  auto* log_dock = new QDockWidget(tr("Log"), this);
  log_dock->setObjectName("logDock");
  log_dock->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, log_dock);
  resizeDocks({log_dock}, {70}, Qt::Vertical);  // a few lines; the frame gets the room
  auto* depth_dock = new QDockWidget(tr("Depth"), this);
  depth_dock->setObjectName("depthDock");
  depth_dock->setWidget(depth_panel_);
  addDockWidget(Qt::RightDockWidgetArea, depth_dock);
  resizeDocks({depth_dock}, {340}, Qt::Horizontal);
  // A tab beside the depth panel, closed until asked for: it needs OpenGL,
  // and it only computes while shown.
  auto* cloud_dock = new QDockWidget(tr("3D"), this);
  cloud_dock->setObjectName("pointCloudDock");
  cloud_dock->setWidget(point_cloud_);
  addDockWidget(Qt::RightDockWidgetArea, cloud_dock);
  tabifyDockWidget(depth_dock, cloud_dock);
  cloud_dock->hide();
  depth_dock->raise();

  cursor_label_ = new QLabel(this);
  sequence_label_ = new QLabel(tr("no sequence"), this);
  statusBar()->addWidget(sequence_label_, 1);
  statusBar()->addPermanentWidget(cursor_label_);

  BuildActions();
  log_dock->toggleViewAction()->setShortcut(QKeySequence("Ctrl+L"));
  findChild<QMenu*>("viewMenu")->addAction(log_dock->toggleViewAction());
  findChild<QMenu*>("viewMenu")->addAction(depth_dock->toggleViewAction());
  QAction* show_3d = cloud_dock->toggleViewAction();
  show_3d->setText(tr("&3D View"));
  show_3d->setShortcut(QKeySequence("Ctrl+3"));
  findChild<QMenu*>("viewMenu")->addAction(show_3d);
  // Opened as a tab, it comes to the front, with room for a 3D view.
  connect(show_3d, &QAction::triggered, cloud_dock, [this, cloud_dock](bool on) {
    if (!on) return;
    cloud_dock->raise();
    if (!cloud_dock->isFloating() && cloud_dock->width() < 480) {
      resizeDocks({cloud_dock}, {480}, Qt::Horizontal);
    }
  });
  keys_->AddMenus(menuBar());  // after the last action with a key

  connect(controller_, &SequenceController::opened, this, &MainWindow::OnOpened);
  connect(controller_, &SequenceController::frameChanged, this, &MainWindow::OnFrameChanged);
  connect(view_, &FrameView::cursorMoved, this, &MainWindow::OnCursorMoved);
  connect(view_, &FrameView::boxEdited, annotation_, &AnnotationController::SetBox);
  // Live while a box is dragged; back to the kept box when the drag ends
  // (the controller may refuse the edit).
  connect(view_, &FrameView::boxDragged, depth_panel_, &DepthHistogramPanel::SetBox);
  connect(view_, &FrameView::boxDragged, point_cloud_, &PointCloudView::SetBox);
  connect(view_, &FrameView::boxEdited, this, &MainWindow::RefreshDepthPanel);
  connect(annotation_, &AnnotationController::sessionChanged, this, [this] {
    view_->SetEditable(annotation_->session() != nullptr);
    RefreshAnnotation();
    UpdateUndoActions();
    UpdateTitle();
  });
  connect(annotation_, &AnnotationController::annotationChanged, this,
          [this](int first, int last) {
            const int index = controller_->index();
            if (index >= first && index <= last) RefreshAnnotation();
            UpdateUndoActions();
          });
  connect(annotation_, &AnnotationController::dirtyChanged, this, &MainWindow::UpdateTitle);
  connect(inspector_, &FailureInspector::overlaysChanged, this, &MainWindow::RefreshOverlays);
  connect(inspector_, &FailureInspector::jobStarted, this, &MainWindow::ShowJobProgress);
  connect(inspector_, &FailureInspector::failed, this, &MainWindow::ShowError);
  connect(inspector_, &FailureInspector::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, 10000); });
  connect(inspector_, &FailureInspector::openUrlRequested, benchmark_, &BenchmarkRunner::OpenUrl);
  connect(benchmark_, &BenchmarkRunner::jobStarted, this, &MainWindow::ShowJobProgress);
  connect(benchmark_, &BenchmarkRunner::failed, this, &MainWindow::ShowError);
  connect(benchmark_, &BenchmarkRunner::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, 10000); });
  connect(review_, &ReviewPanel::jobStarted, this, &MainWindow::ShowJobProgress);
  connect(review_, &ReviewPanel::failed, this, &MainWindow::ShowError);
  connect(review_, &ReviewPanel::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, 10000); });
  connect(projection_, &ProjectionRunner::jobStarted, this, &MainWindow::ShowJobProgress);
  connect(projection_, &ProjectionRunner::failed, this, &MainWindow::ShowError);
  connect(projection_, &ProjectionRunner::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, 15000); });
  connect(annotation_, &AnnotationController::failed, this,
          [this](const QString& message) { statusBar()->showMessage(message, 10000); });
  connect(timeline_controller_, &TimelineController::message, this,
          [this](const QString& message) { statusBar()->showMessage(message, 5000); });
}

MainWindow::~MainWindow() = default;

void MainWindow::BuildNavigationBar() {
  auto* bar = new QWidget(this);
  auto* layout = new QHBoxLayout(bar);
  layout->setContentsMargins(8, 4, 8, 4);
  auto* play = new QToolButton(bar);
  play->setText(tr("Play"));
  play->setCheckable(true);
  play->setObjectName("playButton");
  slider_ = new QSlider(Qt::Horizontal, bar);
  slider_->setObjectName("frameSlider");
  slider_->setEnabled(false);
  frame_label_ = new QLabel(tr("frame – / –"), bar);
  frame_label_->setMinimumWidth(140);
  annotation_label_ = new QLabel(bar);
  annotation_label_->setObjectName("annotationLabel");
  annotation_label_->setMinimumWidth(220);
  layout->addWidget(play);
  layout->addWidget(slider_, 1);
  layout->addWidget(frame_label_);
  layout->addWidget(annotation_label_);
  centralWidget()->layout()->addWidget(bar);

  // A drag asks for frames faster than they decode: those not decoded yet
  // are read off the GUI thread, and the drag never waits for them.
  connect(slider_, &QSlider::valueChanged, controller_, [this](int value) {
    if (slider_->isSliderDown()) {
      controller_->Seek(value);
    } else {
      controller_->SetIndex(value);
    }
  });
  // Where the hand left it, unless a frame it asked for is still on its way.
  connect(slider_, &QSlider::sliderReleased, this, [this] {
    if (controller_->seeking()) return;
    const QSignalBlocker block(slider_);
    slider_->setValue(controller_->index());
  });
  connect(play, &QToolButton::toggled, controller_, &SequenceController::SetPlaying);
  connect(controller_, &SequenceController::playingChanged, play, [play](bool playing) {
    play->setChecked(playing);
    play->setText(playing ? tr("Pause") : tr("Play"));
  });
}

void MainWindow::BuildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open Sequence…"), this, &MainWindow::ShowOpenDialog);
  open->setShortcut(QKeySequence::Open);
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  RebuildRecentMenu();
  file->addSeparator();
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QMenu* annotate = menuBar()->addMenu(tr("&Annotate"));
  BuildAnnotationActions(file, edit, annotate);
  inspector_->BuildFileActions(file);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  // Ctrl+Q, not QKeySequence::Quit: the standard key is empty on some
  // platforms (offscreen), which would leave Quit out of the key map.
  quit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setObjectName("viewMenu");
  auto* modes = new QActionGroup(this);
  const struct {
    const char* text;
    const char* key;
    FrameView::Mode mode;
  } kModes[] = {{"&Colour", "1", FrameView::Mode::kColor},
                {"&Depth", "2", FrameView::Mode::kDepth},
                {"&Blend", "3", FrameView::Mode::kBlend},
                {"&Side by Side", "4", FrameView::Mode::kSideBySide}};
  for (const auto& m : kModes) {
    QAction* action = view->addAction(tr(m.text));
    action->setShortcut(QKeySequence(m.key));
    action->setCheckable(true);
    action->setChecked(m.mode == view_->mode());
    action->setActionGroup(modes);
    const FrameView::Mode mode = m.mode;
    connect(action, &QAction::triggered, view_, [this, mode] { view_->SetMode(mode); });
  }
  view->addSeparator();
  QAction* fit = view->addAction(tr("Zoom to &Fit"), view_, &FrameView::ZoomToFit);
  fit->setShortcut(QKeySequence("0"));

  // CVAT's keys (DESIGN.md section 6).
  QMenu* navigate = menuBar()->addMenu(tr("&Navigate"));
  const struct {
    const char* text;
    const char* key;
    int delta;
  } kSteps[] = {{"&Next Frame", "F", 1},
                {"&Previous Frame", "D", -1},
                {"Forward 10 Frames", "V; Shift+F", 10},
                {"Back 10 Frames", "C; Shift+D", -10}};
  for (const auto& s : kSteps) {
    QAction* action = navigate->addAction(tr(s.text));
    action->setShortcuts(QKeySequence::listFromString(s.key));
    action->setAutoRepeat(true);  // holding F or D plays through the sequence
    const int delta = s.delta;
    if (delta == 1) {  // one frame forward also asks the tracker for a proposal
      connect(action, &QAction::triggered, annotation_, &AnnotationController::StepForward);
      continue;
    }
    connect(action, &QAction::triggered, controller_, [this, delta] { controller_->Step(delta); });
  }
  QAction* first = navigate->addAction(tr("&First Frame"), controller_,
                                       [this] { controller_->SetIndex(0); });
  first->setShortcut(QKeySequence(Qt::Key_Home));
  QAction* last = navigate->addAction(tr("&Last Frame"), controller_,
                                      [this] { controller_->SetIndex(controller_->length() - 1); });
  last->setShortcut(QKeySequence(Qt::Key_End));
  QAction* play = navigate->addAction(tr("&Play / Pause"), controller_,
                                      &SequenceController::TogglePlaying);
  play->setShortcut(QKeySequence(Qt::Key_Space));
  navigate->addSeparator();
  // Review jumps: CVAT's R / E for keyframes; U (unreviewed) and J (flagged) are ours.
  const struct {
    const char* text;
    const char* key;
    bool (TimelineController::*jump)();
  } kJumps[] = {{"Next &Unreviewed Frame", "U", &TimelineController::NextUnreviewed},
                {"Previous Unreviewed Frame", "Shift+U", &TimelineController::PrevUnreviewed},
                {"Next Fla&gged Frame", "J", &TimelineController::NextFlagged},
                {"Previous Flagged Frame", "Shift+J", &TimelineController::PrevFlagged},
                {"Next &Keyframe", "R", &TimelineController::NextKeyframe},
                {"Previous Keyframe", "E", &TimelineController::PrevKeyframe}};
  for (const auto& j : kJumps) {
    QAction* action = navigate->addAction(tr(j.text));
    action->setShortcut(QKeySequence(j.key));
    TimelineController* timeline = timeline_controller_;
    const auto jump = j.jump;
    connect(action, &QAction::triggered, timeline, [timeline, jump] { (timeline->*jump)(); });
  }

  QMenu* tracker = menuBar()->addMenu(tr("&Tracker"));
  // Which tracker proposes the next frame's box; remembered in the settings.
  QMenu* proposer = tracker->addMenu(tr("&Proposing Tracker"));
  auto* proposers = new QActionGroup(proposer);
  for (const std::string& name : tracking::TrackerNames()) {
    QAction* action = proposer->addAction(QString::fromStdString(name));
    action->setObjectName(QString::fromStdString("proposer_" + name));
    action->setCheckable(true);
    action->setChecked(name == annotation_->trackerName());
    proposers->addAction(action);
    connect(action, &QAction::triggered, this, [this, name] {
      annotation_->SetTrackerName(name);
      statusBar()->showMessage(tr("%1 proposes the boxes.").arg(QString::fromStdString(name)),
                               3000);
    });
  }
  tracker->addSeparator();
  inspector_->BuildActions(view, navigate, tracker);
  benchmark_->BuildActions(tracker);
  review_->BuildActions(annotate, view);
  projection_->BuildActions(annotate);

  QMenu* settings = menuBar()->addMenu(tr("&Settings"));
  QAction* key_settings =
      settings->addAction(tr("&Keyboard Shortcuts…"), this, &MainWindow::ShowKeyMapDialog);
  key_settings->setShortcut(QKeySequence("Ctrl+,"));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* keys = help->addAction(tr("&Keyboard Shortcuts"), this, &MainWindow::ShowShortcuts);
  keys->setShortcut(QKeySequence::HelpContents);
  help->addAction(tr("&About rgbdtrack"), this, [this] {
    QMessageBox::about(this, tr("About rgbdtrack"),
                       tr("<b>rgbdtrack</b> 0.1.0<br>Annotate, track and benchmark RGBD "
                          "video, after Song &amp; Xiao, <i>Tracking Revisited using RGBD "
                          "Camera: Baseline and Benchmark</i>."));
  });

  // Shortcuts act on the whole window, whichever child has the focus (but a
  // text field keeps its typing keys: KeyMap).
  for (QMenu* menu : {file, edit, annotate, view, navigate, tracker, settings, help}) {
    addActions(menu->actions());
  }
}

void MainWindow::BuildAnnotationActions(QMenu* file, QMenu* edit, QMenu* annotate) {
  using annotation::Visibility;
  QAction* save = file->addAction(tr("&Save Annotation"), annotation_, &AnnotationController::Save);
  save->setShortcut(QKeySequence::Save);
  QMenu* exports = file->addMenu(tr("&Export Ground Truth"));
  for (const annotation::GroundTruthFormat format : annotation::AllGroundTruthFormats()) {
    const QString name = annotation::ToString(format);
    exports->addAction(name.toUpper() + tr("…"), this, [this, name] { ShowExportDialog(name); });
  }
  QMenu* imports = file->addMenu(tr("&Import Ground Truth"));
  for (const annotation::GroundTruthFormat format : annotation::AllGroundTruthFormats()) {
    const QString name = annotation::ToString(format);
    imports->addAction(name.toUpper() + tr("…"), this, [this, name] { ShowImportDialog(name); });
  }

  undo_ = edit->addAction(tr("&Undo"), annotation_, &AnnotationController::Undo);
  undo_->setShortcut(QKeySequence("Ctrl+Z"));
  undo_->setEnabled(false);
  redo_ = edit->addAction(tr("&Redo"), annotation_, &AnnotationController::Redo);
  redo_->setShortcut(QKeySequence("Ctrl+Shift+Z"));
  redo_->setEnabled(false);

  // CVAT's keys where it has one (DESIGN.md section 6).
  const struct {
    const char* text;
    const char* key;
    std::function<void()> run;
  } kEdits[] = {
      {"Fully &Occluded (no box)", "Q",
       [this] { annotation_->SetNoBox(Visibility::kFullyOccluded); }},
      {"Out of &View (no box)", "O", [this] { annotation_->SetNoBox(Visibility::kOutOfView); }},
      {"&Partly Occluded", "P", [this] { annotation_->TogglePartlyOccluded(); }},
      {"&Keyframe", "K", [this] { annotation_->ToggleKeyframe(); }},
      {"&Clear Frame", "Del", [this] { annotation_->ClearFrame(); }},
      {"Tighten to &Depth", "G", [this] { TightenBoxToDepth(); }},
  };
  for (const auto& e : kEdits) {
    QAction* action = annotate->addAction(tr(e.text), annotation_, e.run);
    action->setShortcut(QKeySequence(e.key));
  }
  QAction* accept = annotate->addAction(tr("&Accept Proposal"), annotation_,
                                        &AnnotationController::AcceptProposal);
  accept->setShortcuts({QKeySequence(Qt::Key_Return), QKeySequence(Qt::Key_Enter)});
  QAction* track = annotate->addAction(tr("&Track Forward"), this, &MainWindow::TrackForward);
  track->setShortcut(QKeySequence("T"));
  QAction* interpolate = annotate->addAction(tr("&Interpolate Between Keyframes"), annotation_,
                                             &AnnotationController::InterpolateKeyframes);
  interpolate->setShortcut(QKeySequence("I"));
  connect(annotation_, &AnnotationController::trackingFinished, this, [this](int proposed) {
    statusBar()->showMessage(tr("Tracked %n frame(s) forward; review the proposals.", "", proposed),
                             10000);
  });
  annotate->addSeparator();
  const struct {
    const char* text;
    const char* key;
    int dx;
    int dy;
  } kNudges[] = {{"Nudge Left", "Left", -1, 0},        {"Nudge Right", "Right", 1, 0},
                 {"Nudge Up", "Up", 0, -1},            {"Nudge Down", "Down", 0, 1},
                 {"Nudge Left 10", "Shift+Left", -10, 0}, {"Nudge Right 10", "Shift+Right", 10, 0},
                 {"Nudge Up 10", "Shift+Up", 0, -10},  {"Nudge Down 10", "Shift+Down", 0, 10}};
  for (const auto& n : kNudges) {
    const int dx = n.dx;
    const int dy = n.dy;
    QAction* action = annotate->addAction(tr(n.text), annotation_,
                                          [this, dx, dy] { annotation_->Nudge(dx, dy); });
    action->setShortcut(QKeySequence(n.key));
    action->setAutoRepeat(true);
  }
}

void MainWindow::ShowExportDialog(const QString& format) {
  const auto parsed = annotation::ParseGroundTruthFormat(format.toStdString());
  if (!parsed || !annotation_->session()) return;
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Export %1 ground truth into").arg(format.toUpper()), controller_->directory());
  if (dir.isEmpty()) return;
  if (annotation_->Export(*parsed, dir.toStdString())) {
    statusBar()->showMessage(tr("Exported %1 ground truth to %2").arg(format.toUpper(), dir),
                             10000);
  } else {
    ShowError(tr("Export failed"), annotation_->error());
  }
}

void MainWindow::ShowImportDialog(const QString& format) {
  const auto parsed = annotation::ParseGroundTruthFormat(format.toStdString());
  if (!parsed) return;
  if (!annotation_->session()) {
    ShowError(tr("Import failed"), tr("Open a sequence first: the ground truth is imported into "
                                      "its annotation."));
    return;
  }
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Import %1 ground truth from").arg(format.toUpper()), controller_->directory());
  if (dir.isEmpty()) return;
  int changed = 0;
  if (annotation_->Import(*parsed, dir.toStdString(), &changed)) {
    statusBar()->showMessage(
        tr("Imported %1 ground truth from %2: %n frame(s) changed; Undo takes it back.", "",
           changed)
            .arg(format.toUpper(), dir),
        10000);
  } else {
    ShowError(tr("Import failed"), annotation_->error());
  }
}

void MainWindow::ShowKeyMapDialog() {
  KeyMapDialog dialog(keys_, this);
  dialog.exec();
}

void MainWindow::UpdateUndoActions() {
  const annotation::AnnotationSession* session = annotation_->session();
  undo_->setEnabled(session && session->CanUndo());
  redo_->setEnabled(session && session->CanRedo());
  undo_->setText(session && session->CanUndo()
                     ? tr("&Undo %1").arg(QString::fromStdString(session->UndoLabel()))
                     : tr("&Undo"));
  redo_->setText(session && session->CanRedo()
                     ? tr("&Redo %1").arg(QString::fromStdString(session->RedoLabel()))
                     : tr("&Redo"));
}

void MainWindow::UpdateTitle() {
  if (!controller_->IsOpen()) {
    setWindowTitle(tr("rgbdtrack annotator"));
    return;
  }
  const QString name = QString::fromStdString(controller_->sequence()->Name());
  setWindowTitle(tr("%1%2 – rgbdtrack annotator").arg(name, annotation_->IsDirty() ? "*" : ""));
}

void MainWindow::RefreshDepthPanel() {
  const auto frame = controller_->frame();
  std::optional<tracking::Box> box;
  if (annotation_->session()) {
    if (const annotation::FrameAnnotation* current = annotation_->Current()) box = current->box;
  } else if (controller_->IsOpen()) {
    const auto& truth = controller_->sequence()->Info().ground_truth;
    const int index = controller_->index();
    if (index >= 0 && index < static_cast<int>(truth.size())) box = truth[index];
  }
  depth_panel_->SetInput(frame, box);
  point_cloud_->SetInput(frame, box);
}

void MainWindow::RefreshAnnotation() {
  RefreshDepthPanel();
  const annotation::FrameAnnotation* current = annotation_->Current();
  if (!current) {
    view_->SetEditBox(std::nullopt);
    annotation_label_->setText(annotation_->session() ? QString() : tr("no annotation"));
    return;
  }
  const bool proposal = current->provenance == annotation::Provenance::kUnreviewedProposal ||
                        current->provenance == annotation::Provenance::kInterpolated;
  view_->SetEditBox(current->box, proposal);
  QString text = current->IsAnnotated() ? QString(annotation::ToString(current->visibility))
                                        : tr("not annotated");
  if (current->IsAnnotated()) text += QString(" · ") + annotation::ToString(current->provenance);
  if (current->HasConfidence()) text += tr(" %1").arg(current->confidence, 0, 'f', 2);
  if (current->keyframe) text += tr(" · keyframe");
  annotation_label_->setText(text);
}

void MainWindow::ShowShortcuts() {
  ShortcutsDialog dialog(*keys_, this);
  dialog.exec();
}

void MainWindow::ShowOpenDialog() {
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Open RGBD Sequence (PTB, TUM or VOT-RGBD folder)"), controller_->directory());
  if (!dir.isEmpty()) OpenSequence(dir);
}

bool MainWindow::OpenSequence(const QString& dir, QString* error_out) {
  QString error;
  if (!controller_->Open(dir, &error)) {
    statusBar()->showMessage(tr("Could not open %1").arg(dir), 10000);
    ShowError(tr("Could not open sequence"), error);
    if (error_out) *error_out = error;
    return false;
  }
  AddRecent(dir);
  return true;
}

void MainWindow::OpenDemo(const QString& dir) {
  if (QFileInfo::exists(dir + "/frames.json")) {
    OpenSequence(dir);
    return;
  }
  // First run: render the demo into a temporary folder and rename it, so that
  // an interrupted run never leaves half a sequence behind. The folder keeps
  // its final name inside, as PTB names the ground truth after it.
  const std::filesystem::path target = dir.toStdString();
  const std::filesystem::path partial = target.parent_path() / ".partial" / target.filename();
  JobRunner::Job job = [target, partial](const tracking::ProgressCallback& progress) {
    std::filesystem::remove_all(partial);
    std::filesystem::create_directories(partial.parent_path());
    if (!tracking::WriteSynthSequence(tracking::DemoSpec(), partial, progress)) return;
    std::filesystem::rename(partial, target);
    std::filesystem::remove(partial.parent_path());
  };
  QString busy;
  const bool started = jobs_->StartIfIdle(
      tr("demo"), std::move(job), this,
      [this, dir](bool ok, bool /*cancelled*/, const QString& error) {
        if (ok) {
          OpenSequence(dir);
        } else if (!error.isEmpty()) {
          ShowError(tr("Demo sequence"), error);
        }
      },
      &busy);
  if (!started) {
    ShowError(tr("Demo sequence"), busy);
    return;
  }
  ShowJobProgress(tr("Rendering the demo sequence (first run only)…"));
}

void MainWindow::ShowJobProgress(const QString& text) {
  if (!jobs_->IsRunning()) return;
  auto* dialog = new QProgressDialog(text, tr("Cancel"), 0, 1000, this);
  dialog->setWindowModality(Qt::WindowModal);
  dialog->setMinimumDuration(0);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  // A modal QProgressDialog's setValue() runs processEvents(), where the
  // job's finished() can close (and delete) the dialog while setValue() is
  // still using it; the close then waits until setValue() has returned.
  struct State {
    bool in_set_value = false;
    bool finished = false;
  };
  auto state = std::make_shared<State>();
  const auto close = [this, dialog] {
    dialog->reset();  // stops its timer: it must not show itself again
    dialog->close();
    // The keys go back to the window (not every platform does this itself).
    if (isVisible()) activateWindow();
  };
  connect(jobs_, &JobRunner::progressChanged, dialog, [dialog, state, close](double f) {
    if (state->finished || state->in_set_value) return;
    state->in_set_value = true;
    dialog->setValue(static_cast<int>(f * 1000));
    state->in_set_value = false;
    if (state->finished) close();
  });
  connect(dialog, &QProgressDialog::canceled, jobs_, &JobRunner::Cancel);
  // Closed on the first finished() after it opened: the one of its job.
  auto connection = std::make_shared<QMetaObject::Connection>();
  *connection = connect(jobs_, &JobRunner::finished, dialog, [state, close, connection] {
    disconnect(*connection);
    state->finished = true;
    if (!state->in_set_value) close();
  });
}

void MainWindow::TightenBoxToDepth() {
  const annotation::FrameAnnotation* current = annotation_->Current();
  const auto frame = controller_->frame();
  if (!current || !current->box || !frame || frame->depth.empty()) {
    statusBar()->showMessage(tr("Tighten to depth: this frame has no box."), 5000);
    return;
  }
  const tracking::Box box = *current->box;
  const tracking::DepthGaussian target = tracking::FitTargetDepth(frame->depth, box);
  const tracking::MaybeBox tight =
      target.IsValid() ? tracking::TightenToDepth(frame->depth, box, target) : std::nullopt;
  if (!tight) {
    statusBar()->showMessage(tr("Tighten to depth: too little of the box agrees with its depth."),
                             5000);
    return;
  }
  if (*tight == box) {
    statusBar()->showMessage(tr("Tighten to depth: the box already fits its depth."), 5000);
    return;
  }
  annotation_->SetBox(*tight);
}

void MainWindow::TrackForward() {
  if (annotation_->TrackForward(jobs_)) ShowJobProgress(tr("Tracking forward…"));
}

void MainWindow::ShowError(const QString& title, const QString& message) {
  // Window-modal but not blocking: the event loop (and any job) keeps running.
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setObjectName("errorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

QStringList MainWindow::recentSequences() const {
  return QSettings().value(kRecentKey).toStringList();
}

void MainWindow::AddRecent(const QString& dir) {
  QStringList recent = recentSequences();
  const QString canonical = QFileInfo(dir).absoluteFilePath();
  recent.removeAll(canonical);
  recent.prepend(canonical);
  while (recent.size() > kMaxRecent) recent.removeLast();
  QSettings().setValue(kRecentKey, recent);
  RebuildRecentMenu();
}

void MainWindow::RebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = recentSequences();
  for (const QString& dir : recent) {
    recent_menu_->addAction(dir, this, [this, dir] { OpenSequence(dir); });
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

void MainWindow::OnOpened() {
  const tracking::SequenceInfo& info = controller_->sequence()->Info();
  UpdateTitle();
  sequence_label_->setText(tr("%1 · %2 · %3 frames · %4×%5")
                               .arg(QString::fromStdString(info.name),
                                    tracking::ToString(info.format))
                               .arg(info.Length())
                               .arg(info.camera.width)
                               .arg(info.camera.height));
  const QSignalBlocker block(slider_);
  slider_->setEnabled(true);
  slider_->setRange(0, info.Length() - 1);
  slider_->setValue(0);
  view_->ZoomToFit();
}

void MainWindow::OnFrameChanged(int index) {
  // While a drag holds the slider, or its frame is on its way, the slider
  // stays where the hand put it.
  if (!slider_->isSliderDown() && !controller_->seeking()) {
    const QSignalBlocker block(slider_);
    slider_->setValue(index);
  }
  frame_label_->setText(tr("frame %1 / %2").arg(index + 1).arg(controller_->length()));
  const auto frame = controller_->frame();
  if (!frame) {
    view_->SetMessage(tr("Frame %1 could not be read.").arg(index + 1));
    depth_panel_->SetInput(nullptr, std::nullopt);
    point_cloud_->SetInput(nullptr, std::nullopt);
    return;
  }
  view_->SetFrame(frame);
  RefreshOverlays();
  RefreshAnnotation();
}

void MainWindow::RefreshOverlays() {
  if (!controller_->IsOpen()) return;
  const int index = controller_->index();
  std::vector<BoxOverlay> overlays = inspector_->Overlays(index);
  const auto& truth = controller_->sequence()->Info().ground_truth;
  // With an annotation open the ground truth is its starting point, not a
  // second box to draw (unless results are compared with it).
  if (overlays.empty() && !annotation_->session() && index < static_cast<int>(truth.size()) &&
      truth[index]) {
    overlays.push_back({*truth[index], kGroundTruthColor, tr("ground truth"), false});
  }
  view_->SetOverlays(std::move(overlays));
  view_->SetLegend(inspector_->Legend(index));
}

void MainWindow::OnCursorMoved(QPointF image_pos, int depth_mm, bool inside) {
  if (!inside) {
    cursor_label_->clear();
    return;
  }
  cursor_label_->setText(tr("x %1  y %2  depth %3")
                             .arg(image_pos.x(), 0, 'f', 1)
                             .arg(image_pos.y(), 0, 'f', 1)
                             .arg(depth_mm > 0 ? tr("%1 mm").arg(depth_mm) : tr("missing")));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    QFileInfo info(url.toLocalFile());
    if (info.isDir()) {
      OpenSequence(info.absoluteFilePath());
      event->acceptProposedAction();
      return;
    }
    if (info.isFile()) {  // a file inside a sequence folder opens that folder
      OpenSequence(info.absolutePath());
      event->acceptProposedAction();
      return;
    }
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  jobs_->Cancel();
  controller_->SetPlaying(false);
  // Nothing is lost either way (the journal holds the changes), so no question.
  if (annotation_->IsDirty()) annotation_->Save();
  event->accept();
}

}  // namespace rgbd::ui
