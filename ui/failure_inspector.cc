#include "ui/failure_inspector.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QScrollArea>
#include <QToolButton>
#include <QVBoxLayout>
#include <memory>
#include <optional>

#include "tracking/core/logging.h"
#include "tracking/io/sequence.h"
#include "tracking/trackers/track_job.h"
#include "tracking/trackers/tracker.h"
#include "ui/failure_plot.h"
#include "ui/form_dialog.h"
#include "ui/job_runner.h"
#include "ui/results_model.h"
#include "ui/sequence_controller.h"

namespace rgbd::ui {
namespace {

using tracking::FailureType;

}  // namespace

FailureInspector::FailureInspector(SequenceController* sequence, FrameView* view,
                                   JobRunner* jobs, QMainWindow* window)
    : QObject(window),
      sequence_(sequence),
      view_(view),
      jobs_(jobs),
      window_(window),
      model_(new ResultsModel(this)) {
  BuildDock(window);
  connect(sequence_, &SequenceController::opened, this, &FailureInspector::OnOpened);
  connect(sequence_, &SequenceController::frameChanged, plot_, &FailurePlot::SetCurrentFrame);
  connect(model_, &ResultsModel::changed, this, &FailureInspector::OnModelChanged);
  connect(plot_, &FailurePlot::frameClicked, sequence_, &SequenceController::SetIndex);
}

void FailureInspector::BuildDock(QMainWindow* window) {
  auto* panel = new QWidget(window);
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(2);
  auto* bar = new QHBoxLayout;
  tracker_combo_ = new QComboBox(panel);
  tracker_combo_->setObjectName("failureTrackerCombo");
  tracker_combo_->setMinimumContentsLength(10);
  tracker_combo_->setToolTip(tr("The tracker whose failures [ and ] jump to (key ')"));
  visible_check_ = new QCheckBox(tr("shown"), panel);
  visible_check_->setObjectName("failureTrackerShown");
  type_combo_ = new QComboBox(panel);
  type_combo_->setObjectName("failureTypeCombo");
  type_combo_->setToolTip(tr("The failures [ and ] jump to (key \\)"));
  type_combo_->addItem(tr("All types"), static_cast<int>(FailureType::kNone));
  type_combo_->addItem(tr("Type I: low overlap"), static_cast<int>(FailureType::kTypeI));
  type_combo_->addItem(tr("Type II: box, no target"), static_cast<int>(FailureType::kTypeII));
  type_combo_->addItem(tr("Type III: target, no box"), static_cast<int>(FailureType::kTypeIII));
  auto* threshold = new QDoubleSpinBox(panel);
  threshold->setObjectName("failureThreshold");
  threshold->setRange(0.0, 1.0);
  threshold->setSingleStep(0.05);
  threshold->setDecimals(2);
  threshold->setValue(model_->options().threshold);
  threshold->setPrefix(tr("IoU < "));
  threshold->setToolTip(tr("Type I: overlap below this threshold r_t (as `rgbdtrack eval "
                           "--threshold`)"));
  auto* previous = new QToolButton(panel);
  previous->setText(tr("◀ Previous"));
  previous->setToolTip(tr("Previous failure ( [ )"));
  auto* next = new QToolButton(panel);
  next->setText(tr("Next ▶"));
  next->setToolTip(tr("Next failure ( ] )"));
  auto* compare = new QCheckBox(tr("Compare with"), panel);
  compare->setObjectName("failureCompareCheck");
  compare_combo_ = new QComboBox(panel);
  compare_combo_->setObjectName("failureCompareCombo");
  compare_combo_->setMinimumContentsLength(10);
  compare_combo_->setEnabled(false);
  bar->addWidget(new QLabel(tr("Tracker"), panel));
  bar->addWidget(tracker_combo_);
  bar->addWidget(visible_check_);
  bar->addSpacing(12);
  bar->addWidget(new QLabel(tr("Failures"), panel));
  bar->addWidget(type_combo_);
  bar->addWidget(threshold);
  bar->addWidget(previous);
  bar->addWidget(next);
  bar->addSpacing(12);
  bar->addWidget(compare);
  bar->addWidget(compare_combo_);
  bar->addStretch(1);
  report_label_ = new QLabel(panel);
  report_label_->setObjectName("failureReportLink");
  report_label_->setTextFormat(Qt::RichText);
  report_label_->setTextInteractionFlags(Qt::LinksAccessibleByMouse |
                                         Qt::LinksAccessibleByKeyboard);
  report_label_->setOpenExternalLinks(false);  // the window's opener opens it
  report_label_->hide();  // until Tracker ▸ Benchmark… wrote a report
  bar->addWidget(report_label_);
  layout->addLayout(bar);
  plot_ = new FailurePlot(model_, panel);
  auto* scroll = new QScrollArea(panel);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(plot_);
  layout->addWidget(scroll, 1);

  dock_ = new QDockWidget(tr("Failures"), window);
  dock_->setObjectName("failureDock");
  dock_->setWidget(panel);
  dock_->hide();  // added to the window by BuildActions, shown once results are loaded

  connect(tracker_combo_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          &FailureInspector::SetTracker);
  connect(compare_combo_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          &FailureInspector::SetCompareTracker);
  connect(type_combo_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    SetFailureType(static_cast<FailureType>(type_combo_->itemData(i).toInt()));
  });
  connect(threshold, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double t) {
    tracking::EvaluationOptions options = model_->options();
    options.threshold = t;
    model_->SetOptions(options);
  });
  connect(visible_check_, &QCheckBox::toggled, this,
          [this](bool on) { model_->SetVisible(tracker(), on); });
  connect(previous, &QToolButton::clicked, this,
          [this] { JumpToFailure(tracking::SearchDirection::kBackward); });
  connect(next, &QToolButton::clicked, this,
          [this] { JumpToFailure(tracking::SearchDirection::kForward); });
  connect(compare, &QCheckBox::toggled, this, &FailureInspector::SetCompare);
  connect(report_label_, &QLabel::linkActivated, this,
          [this](const QString& link) { emit openUrlRequested(QUrl(link)); });
  connect(view_, &QObject::destroyed, this, [this] { view_ = nullptr; });
  // The check box and the menu action show the same state.
  connect(this, &FailureInspector::overlaysChanged, compare, [this, compare] {
    const QSignalBlocker block(compare);
    compare->setChecked(this->compare());
  });
}

void FailureInspector::BuildFileActions(QMenu* file) {
  file->addSeparator();
  QAction* load = file->addAction(tr("Load &Results…"), this, &FailureInspector::ShowLoadDialog);
  load->setShortcut(QKeySequence("Ctrl+Shift+O"));
  unload_menu_ = file->addMenu(tr("Loaded Res&ults"));
  unload_menu_->setEnabled(false);
}

void FailureInspector::BuildActions(QMenu* view, QMenu* navigate, QMenu* tracker) {
  // Below the docks already at the bottom (the log), the full width of the
  // window: the plot's time axis wants it.
  window_->addDockWidget(Qt::BottomDockWidgetArea, dock_, Qt::Vertical);
  dock_->hide();
  view->addSeparator();

  compare_action_ = view->addAction(tr("Compare &Two Trackers"));
  compare_action_->setObjectName("compareTrackersAction");
  compare_action_->setCheckable(true);
  compare_action_->setShortcut(QKeySequence("Ctrl+4"));
  connect(compare_action_, &QAction::toggled, this, &FailureInspector::SetCompare);
  view->addAction(dock_->toggleViewAction());

  navigate->addSeparator();
  QAction* next = navigate->addAction(tr("Next &Failure"), this,
                                      [this] { JumpToFailure(tracking::SearchDirection::kForward); });
  next->setShortcut(QKeySequence("]"));
  next->setObjectName("nextFailureAction");
  QAction* previous = navigate->addAction(
      tr("Previous Fa&ilure"), this,
      [this] { JumpToFailure(tracking::SearchDirection::kBackward); });
  previous->setShortcut(QKeySequence("["));
  previous->setObjectName("previousFailureAction");
  QAction* type = navigate->addAction(tr("Cycle Failure Type (All, I, II, III)"), this,
                                      [this] { Cycle(type_combo_); });
  type->setShortcut(QKeySequence("\\"));
  QAction* which = navigate->addAction(tr("Cycle Inspected Tracker"), this,
                                       [this] { Cycle(tracker_combo_); });
  which->setShortcut(QKeySequence("'"));

  QAction* run = tracker->addAction(tr("&Run Tracker…"), this, &FailureInspector::ShowRunDialog);
  run->setShortcut(QKeySequence("Ctrl+R"));
}

void FailureInspector::Cycle(QComboBox* combo) {
  if (combo->count() > 0) combo->setCurrentIndex((combo->currentIndex() + 1) % combo->count());
}

void FailureInspector::OnOpened() {
  const tracking::SequenceInfo& info = sequence_->sequence()->Info();
  model_->SetSequence(QString::fromStdString(info.name), info.ground_truth);
}

void FailureInspector::OnModelChanged() {
  const QString current = tracker_combo_->currentText();
  const QString compared = compare_combo_->currentText();
  {
    const QSignalBlocker block_a(tracker_combo_);
    const QSignalBlocker block_b(compare_combo_);
    tracker_combo_->clear();
    compare_combo_->clear();
    for (int i = 0; i < model_->size(); ++i) {
      const LoadedResults& e = model_->at(i);
      QPixmap swatch(12, 12);
      swatch.fill(e.color);
      tracker_combo_->addItem(QIcon(swatch), e.name);
      compare_combo_->addItem(QIcon(swatch), e.name);
    }
    tracker_combo_->setCurrentIndex(std::max(0, model_->IndexOf(current)));
    // The right pane keeps its tracker unless that is the left pane's one
    // and another is loaded.
    const int a = tracker_combo_->currentIndex();
    int b = model_->IndexOf(compared);
    if (b < 0 || (b == a && model_->size() > 1)) b = a == 0 ? std::min(1, model_->size() - 1) : 0;
    compare_combo_->setCurrentIndex(b);
  }
  {
    const QSignalBlocker block(visible_check_);
    visible_check_->setEnabled(!model_->empty());
    visible_check_->setChecked(model_->empty() || model_->at(tracker()).visible);
  }
  plot_->SetHighlighted(tracker());
  plot_->SetLength(sequence_->length());
  UpdateReportLink();
  if (unload_menu_) {
    unload_menu_->clear();
    for (int i = 0; i < model_->size(); ++i) {
      const LoadedResults& e = model_->at(i);
      QAction* shown = unload_menu_->addAction(tr("Show %1").arg(e.name));
      shown->setCheckable(true);
      shown->setChecked(e.visible);
      connect(shown, &QAction::toggled, this, [this, i](bool on) { model_->SetVisible(i, on); });
    }
    unload_menu_->addSeparator();
    for (int i = 0; i < model_->size(); ++i) {
      const QString name = model_->at(i).name;
      unload_menu_->addAction(tr("Unload %1").arg(name), this, [this, name] {
        model_->Remove(model_->IndexOf(name));
      });
    }
    unload_menu_->addAction(tr("Unload All"), model_, &ResultsModel::Clear);
    unload_menu_->setEnabled(!model_->empty());
  }
  if (model_->empty() && compare()) SetCompare(false);
  emit overlaysChanged();
}

int FailureInspector::tracker() const {
  return model_->empty() ? -1 : std::clamp(tracker_combo_->currentIndex(), 0, model_->size() - 1);
}

void FailureInspector::SetTracker(int index) {
  if (index < 0 || index >= model_->size()) return;
  if (tracker_combo_->currentIndex() != index) {
    tracker_combo_->setCurrentIndex(index);  // comes back here
    return;
  }
  {
    const QSignalBlocker block(visible_check_);
    visible_check_->setChecked(model_->at(index).visible);
  }
  plot_->SetHighlighted(index);
  UpdateReportLink();
  emit overlaysChanged();
}

void FailureInspector::SetReport(const QString& index_html,
                                 const QHash<QString, QString>& anchors) {
  report_index_ = index_html;
  report_anchors_ = anchors;
  UpdateReportLink();
}

QUrl FailureInspector::ReportLink(int index) const {
  if (report_index_.isEmpty() || index < 0 || index >= model_->size()) return {};
  const auto it = report_anchors_.find(model_->at(index).name);
  if (it == report_anchors_.end()) return {};
  QUrl url = QUrl::fromLocalFile(report_index_);
  url.setFragment(*it);
  return url;
}

void FailureInspector::UpdateReportLink() {
  if (report_index_.isEmpty()) {
    report_label_->hide();
    return;
  }
  report_label_->show();
  const int index = tracker();
  const QUrl url = ReportLink(index);
  if (url.isEmpty()) {
    report_label_->setText(tr("<span style=\"color:gray\">Report section</span>"));
    report_label_->setToolTip(index < 0 ? tr("No tracker chosen")
                                        : tr("%1 is not in the last benchmark report (%2)")
                                              .arg(model_->at(index).name, report_index_));
    return;
  }
  report_label_->setText(tr("<a href=\"%1\">Report section</a>")
                             .arg(url.toString(QUrl::FullyEncoded).toHtmlEscaped()));
  report_label_->setToolTip(tr("Open %1's section of the benchmark report (%2)")
                                .arg(model_->at(index).name, url.toDisplayString()));
}

void FailureInspector::SetCompareTracker(int index) {
  if (index < 0 || index >= model_->size()) return;
  if (compare_combo_->currentIndex() != index) {
    compare_combo_->setCurrentIndex(index);
    return;
  }
  emit overlaysChanged();
}

void FailureInspector::SetFailureType(FailureType type) {
  type_ = type;
  const int item = type_combo_->findData(static_cast<int>(type));
  if (item >= 0 && type_combo_->currentIndex() != item) {
    const QSignalBlocker block(type_combo_);
    type_combo_->setCurrentIndex(item);
  }
}

bool FailureInspector::compare() const { return view_ && view_->comparePanes(); }

void FailureInspector::SetCompare(bool compare) {
  if (!view_) return;
  if (compare_action_ && compare_action_->isChecked() != compare) {
    const QSignalBlocker block(compare_action_);
    compare_action_->setChecked(compare);
  }
  compare_combo_->setEnabled(compare);
  if (view_->comparePanes() == compare) return;
  view_->SetComparePanes(compare);
  emit overlaysChanged();
}

const tracking::FailureAnalysis* FailureInspector::Analysis(int index) const {
  if (index < 0 || index >= model_->size()) return nullptr;
  return &model_->at(index).analysis;
}

QString FailureInspector::TypeName(FailureType type) const {
  return type == FailureType::kNone ? tr("failure")
                                    : tr("Type %1 failure").arg(tracking::ToString(type));
}

bool FailureInspector::JumpToFailure(tracking::SearchDirection direction) {
  const tracking::FailureAnalysis* analysis = Analysis(tracker());
  if (!analysis || !sequence_->IsOpen()) {
    emit message(tr("No results loaded: File ▸ Load Results… or Tracker ▸ Run Tracker…"));
    return false;
  }
  const auto span = tracking::NextFailure(analysis->spans, sequence_->index(), type_, direction);
  const QString name = model_->at(tracker()).name;
  if (!span) {
    emit message(direction == tracking::SearchDirection::kForward
                     ? tr("No later %1 of %2.").arg(TypeName(type_), name)
                     : tr("No earlier %1 of %2.").arg(TypeName(type_), name));
    return false;
  }
  sequence_->SetIndex(span->first);
  emit message(tr("%1: Type %2 failure, frames %3–%4 (%5 frames)")
                   .arg(name, tracking::ToString(span->type))
                   .arg(span->first + 1)
                   .arg(span->last + 1)
                   .arg(span->Length()));
  return true;
}

std::vector<std::pair<int, int>> FailureInspector::ShownTrackers() const {
  std::vector<std::pair<int, int>> shown;
  if (compare()) {
    shown.push_back({tracker(), 0});
    shown.push_back({compare_combo_->currentIndex(), 1});
  } else {
    for (int i = 0; i < model_->size(); ++i) {
      if (model_->at(i).visible) shown.push_back({i, -1});
    }
  }
  return shown;
}

std::vector<BoxOverlay> FailureInspector::Overlays(int frame) const {
  std::vector<BoxOverlay> overlays;
  if (model_->empty()) return overlays;
  const auto& truth = model_->truth();
  if (frame >= 0 && frame < static_cast<int>(truth.size()) && truth[frame]) {
    overlays.push_back({*truth[frame], kGroundTruthColor, tr("ground truth"), false, -1});
  }
  const auto add = [&](int index, int pane) {
    if (index < 0 || index >= model_->size()) return;
    const LoadedResults& e = model_->at(index);
    if (frame < 0 || frame >= static_cast<int>(e.results.size()) || !e.results[frame].box) return;
    const bool failure = e.analysis.FailureAt(frame) != FailureType::kNone;
    overlays.push_back({*e.results[frame].box, e.color, e.name, failure, pane});
  };
  for (const auto& [index, pane] : ShownTrackers()) add(index, pane);
  return overlays;
}

std::vector<LegendEntry> FailureInspector::Legend(int frame) const {
  std::vector<LegendEntry> legend;
  if (model_->empty()) return legend;
  const auto& truth = model_->truth();
  const bool has_truth = frame >= 0 && frame < static_cast<int>(truth.size());
  legend.push_back({kGroundTruthColor,
                    !has_truth          ? tr("ground truth: none")
                    : truth[frame] ? tr("ground truth")
                                        : tr("ground truth: target absent"),
                    false, -1});
  const auto add = [&](int index, int pane) {
    if (index < 0 || index >= model_->size()) return;
    const LoadedResults& e = model_->at(index);
    const tracking::FailureAnalysis& a = e.analysis;
    QString text = e.name + ": ";
    const FailureType failure = a.FailureAt(frame);
    if (frame < 0 || frame >= a.Size()) {
      text += frame < static_cast<int>(e.results.size()) ? tr("not scored") : tr("no result");
    } else {
      switch (a.scores.cases[frame]) {
        case tracking::FrameCase::kBoth:
          text += tr("IoU %1 · error %2 px")
                      .arg(a.scores.overlaps[frame], 0, 'f', 2)
                      .arg(a.scores.center_errors[frame], 0, 'f', 1);
          break;
        case tracking::FrameCase::kTrackerOnly:
          text += tr("box, target absent");
          break;
        case tracking::FrameCase::kTruthOnly:
          text += tr("no box");
          break;
        case tracking::FrameCase::kNeither:
          text += tr("no box (correct)");
          break;
      }
      if (failure != FailureType::kNone) text += tr(" · Type %1").arg(tracking::ToString(failure));
    }
    legend.push_back({e.color, text, failure != FailureType::kNone, pane});
  };
  for (const auto& [index, pane] : ShownTrackers()) add(index, pane);
  return legend;
}

int FailureInspector::LoadFiles(const QStringList& files) {
  if (!sequence_->IsOpen()) {
    emit failed(tr("Could not load results"), tr("Open a sequence before loading its results."));
    return 0;
  }
  QStringList errors;
  int loaded = 0;
  for (const QString& file : files) {
    QString error;
    if (model_->Load(file, &error)) {
      ++loaded;
    } else {
      errors << error;
      tracking::LogError(error.toStdString());  // kept in the log panel after the box closes
    }
  }
  if (loaded > 0) {
    ShowDock();
    emit message(model_->truth().empty()
                     ? tr("Loaded %n result file(s); the sequence has no ground truth, so no "
                          "failures are classified.", "", loaded)
                     : tr("Loaded %n result file(s).", "", loaded));
  }
  if (!errors.isEmpty()) emit failed(tr("Could not load results"), errors.join("\n"));
  return loaded;
}

void FailureInspector::ShowDock() {
  if (dock_->isVisible()) return;
  dock_->show();
  // A tab beside the log (the frame keeps its height), in front.
  auto* log = window_->findChild<QDockWidget*>("logDock");
  if (log && log->isVisible() && !log->isFloating() &&
      window_->dockWidgetArea(log) == window_->dockWidgetArea(dock_)) {
    window_->tabifyDockWidget(log, dock_);
    dock_->raise();
  }
  // Room for the controls and two trackers' rows; more scroll.
  window_->resizeDocks({dock_}, {plot_->minimumSizeHint().height() + 40}, Qt::Vertical);
}

void FailureInspector::ShowLoadDialog() {
  const QStringList files = QFileDialog::getOpenFileNames(
      window_, tr("Load Tracker Results (PTB results files)"), sequence_->directory(),
      tr("PTB results (*.txt);;All files (*)"));
  if (!files.isEmpty()) LoadFiles(files);
}

bool FailureInspector::RunTracker(const QString& name, const QString& save_to) {
  if (!sequence_->IsOpen()) {
    emit failed(tr("Run tracker"), tr("Open a sequence first."));
    return false;
  }
  // The job reads the frames through its own Sequence (no cache shared with
  // the GUI thread) and runs tracking::RunTracker, as `rgbdtrack track` does.
  const tracking::SequenceInfo info = sequence_->sequence()->Info();
  const std::string tracker_name = name.toStdString();
  const std::string file = save_to.toStdString();
  auto run = std::make_shared<std::optional<tracking::TrackRun>>();
  JobRunner::Job job = [info, tracker_name, file, run](const tracking::ProgressCallback& progress) {
    tracking::Sequence sequence(info);
    const std::unique_ptr<tracking::Tracker> tracker = tracking::CreateTracker(tracker_name);
    *run = tracking::RunTracker(*tracker, sequence, progress);
    if (*run && !file.empty()) tracking::WritePtbResults(file, (*run)->results);
  };
  const QString sequence_dir = sequence_->directory();
  QString busy;
  const bool started = jobs_->StartIfIdle(
      tr("run %1").arg(name), std::move(job), this,
      [this, run, name, save_to, sequence_dir](bool ok, bool cancelled, const QString& error) {
        if (!error.isEmpty()) {
          emit failed(tr("Run tracker"), tr("%1 failed: %2").arg(name, error));
          return;
        }
        if (cancelled || !ok || !*run) {
          emit message(tr("%1: cancelled.").arg(name));
          return;
        }
        if (!sequence_->IsOpen() || sequence_->directory() != sequence_dir) return;
        const QString shown = QString::fromStdString((*run)->tracker);
        model_->Add(shown.isEmpty() ? name : shown, std::move((*run)->results),
                    save_to.isEmpty() ? QString() : QFileInfo(save_to).absoluteFilePath());
        ShowDock();
        emit message(tr("%1 ran at %2 fps%3.")
                         .arg(name)
                         .arg((*run)->timing.Fps(), 0, 'f', 1)
                         .arg(save_to.isEmpty() ? QString() : tr("; saved to %1").arg(save_to)));
      },
      &busy);
  if (!started) {
    emit failed(tr("Run tracker"), busy);
    return false;
  }
  emit jobStarted(tr("Running %1 over %2…").arg(name, QString::fromStdString(info.name)));
  return true;
}

void FailureInspector::ShowRunDialog() {
  if (!sequence_->IsOpen()) {
    emit failed(tr("Run tracker"), tr("Open a sequence first."));
    return;
  }
  QDialog dialog(window_);
  dialog.setObjectName("runTrackerDialog");
  dialog.setWindowTitle(tr("Run Tracker"));
  auto* names = new QComboBox(&dialog);
  names->setObjectName("runTrackerName");
  for (const std::string& n : tracking::TrackerNames()) names->addItem(QString::fromStdString(n));
  auto* save = new QLineEdit(&dialog);
  save->setObjectName("runTrackerSaveTo");
  save->setPlaceholderText(tr("optional: save the results as a PTB results file"));
  auto* browse = new QToolButton(&dialog);
  browse->setText(tr("…"));
  connect(browse, &QToolButton::clicked, &dialog, [this, &dialog, save, names] {
    const QString suggested = QFileInfo(sequence_->directory()).dir().filePath(
        names->currentText() + "_" + model_->sequenceName() + ".txt");
    const QString file = QFileDialog::getSaveFileName(&dialog, tr("Save results as"), suggested,
                                                      tr("PTB results (*.txt)"));
    if (!file.isEmpty()) save->setText(file);
  });
  auto* save_row = new QHBoxLayout;
  save_row->addWidget(save, 1);
  save_row->addWidget(browse);
  auto* form = new QFormLayout;
  form->addRow(tr("Tracker"), names);
  form->addRow(tr("Save to"), save_row);
  if (!ExecFormDialog(dialog, form,
                      tr("Runs from the sequence's initial box over every frame, then shows "
                         "its results against the ground truth."))) {
    return;
  }
  RunTracker(names->currentText(), save->text().trimmed());
}

}  // namespace rgbd::ui
