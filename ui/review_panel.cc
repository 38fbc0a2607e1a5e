#include "ui/review_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QPushButton>
#include <QStatusBar>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "annotation/annotation_session.h"
#include "tracking/core/logging.h"
#include "tracking/io/sequence.h"
#include "ui/annotation_controller.h"
#include "ui/job_runner.h"
#include "ui/sequence_controller.h"
#include "ui/timeline_controller.h"

namespace rgbd::ui {
namespace {

using annotation::FlagStatus;
using annotation::ReviewFlag;

enum Column { kFrameColumn, kKindColumn, kStatusColumn, kMessageColumn };

// Enter on a flag jumps to its frame instead of reaching the window's
// Return shortcut (Accept Proposal).
class EnterFilter : public QObject {
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::ShortcutOverride) {
      const int key = static_cast<QKeyEvent*>(event)->key();
      if (key == Qt::Key_Return || key == Qt::Key_Enter) {
        event->accept();
        return true;
      }
    }
    return QObject::eventFilter(watched, event);
  }
};

QColor StatusColor(FlagStatus status) {
  switch (status) {
    case FlagStatus::kOpen:
      return QColor(200, 60, 40);
    case FlagStatus::kResolved:
      return QColor(40, 140, 60);
    case FlagStatus::kDismissed:
      return QColor(120, 120, 120);
  }
  return {};
}

}  // namespace

ReviewPanel::ReviewPanel(SequenceController* sequence, AnnotationController* annotation,
                         TimelineController* timeline, JobRunner* jobs, QMainWindow* window)
    : QObject(window),
      sequence_(sequence),
      annotation_(annotation),
      timeline_(timeline),
      jobs_(jobs),
      window_(window) {
  BuildDock(window);
  status_label_ = new QLabel(window);
  status_label_->setObjectName("reviewStatusLabel");
  window->statusBar()->addPermanentWidget(status_label_);
  connect(annotation_, &AnnotationController::sessionChanged, this, [this] {
    changed_.clear();
    Refresh();
    // A review left unfinished: show where it stands.
    const annotation::AnnotationSession* session = annotation_->session();
    if (session && annotation::CountOpen(session->reviewFlags()) > 0) ShowDock();
  });
  connect(annotation_, &AnnotationController::annotationChanged, this, [this](int first, int last) {
    const annotation::AnnotationSession* session = annotation_->session();
    if (!session || session->reviewFlags().empty()) return;
    const std::size_t before = changed_.size();
    for (int f = std::max(0, first); f <= last; ++f) changed_.insert(f);
    if (changed_.size() != before) {
      UpdateStatusLabel();
      UpdateSummary();
    }
  });
  // After the timeline, which clears its flags when a sequence opens.
  connect(sequence_, &SequenceController::opened, this, &ReviewPanel::Refresh);
  Refresh();
}

void ReviewPanel::BuildDock(QMainWindow* window) {
  auto* panel = new QWidget(window);
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(3);
  auto* bar = new QHBoxLayout;
  auto* run = new QPushButton(tr("Run checks"), panel);
  run->setObjectName("reviewRunButton");
  run->setToolTip(tr("Check every annotated frame again (Annotate ▸ Review Ground Truth)"));
  filter_ = new QComboBox(panel);
  filter_->setObjectName("reviewFilter");
  filter_->addItem(tr("Open flags"));
  filter_->addItem(tr("All flags"));
  bar->addWidget(run);
  bar->addWidget(filter_);
  bar->addStretch(1);
  layout->addLayout(bar);

  list_ = new QTreeWidget(panel);
  list_->setObjectName("reviewList");
  list_->setColumnCount(4);
  list_->setHeaderLabels({tr("Frame"), tr("Check"), tr("Status"), tr("What it measured")});
  list_->setRootIsDecorated(false);
  list_->setUniformRowHeights(true);
  list_->setAlternatingRowColors(true);
  list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  list_->header()->setSectionResizeMode(kFrameColumn, QHeaderView::ResizeToContents);
  list_->header()->setSectionResizeMode(kKindColumn, QHeaderView::ResizeToContents);
  list_->header()->setSectionResizeMode(kStatusColumn, QHeaderView::ResizeToContents);
  list_->setToolTip(tr("Double-click or Enter: go to the frame"));
  list_->installEventFilter(new EnterFilter(list_));
  layout->addWidget(list_, 1);

  auto* buttons = new QHBoxLayout;
  resolve_ = new QPushButton(tr("Resolve"), panel);
  resolve_->setObjectName("reviewResolveButton");
  resolve_->setToolTip(tr("The frame was wrong and is fixed now"));
  dismiss_ = new QPushButton(tr("Dismiss"), panel);
  dismiss_->setObjectName("reviewDismissButton");
  dismiss_->setToolTip(tr("The frame is right: the check was wrong"));
  reopen_ = new QPushButton(tr("Reopen"), panel);
  reopen_->setObjectName("reviewReopenButton");
  buttons->addWidget(resolve_);
  buttons->addWidget(dismiss_);
  buttons->addWidget(reopen_);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  summary_ = new QLabel(panel);
  summary_->setObjectName("reviewSummary");
  summary_->setWordWrap(true);
  layout->addWidget(summary_);

  dock_ = new QDockWidget(tr("Review"), window);
  dock_->setObjectName("reviewDock");
  dock_->setWidget(panel);
  dock_->hide();  // added to the window by BuildActions, shown when checks run

  connect(run, &QPushButton::clicked, this, &ReviewPanel::RunChecks);
  connect(filter_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { SetShowAll(i == 1); });
  connect(list_, &QTreeWidget::itemActivated, this, &ReviewPanel::JumpToItem);
  connect(list_, &QTreeWidget::itemSelectionChanged, this, &ReviewPanel::UpdateButtons);
  connect(list_, &QTreeWidget::currentItemChanged, this, &ReviewPanel::UpdateSummary);
  connect(resolve_, &QPushButton::clicked, this,
          [this] { SetSelectedStatus(FlagStatus::kResolved); });
  connect(dismiss_, &QPushButton::clicked, this,
          [this] { SetSelectedStatus(FlagStatus::kDismissed); });
  connect(reopen_, &QPushButton::clicked, this,
          [this] { SetSelectedStatus(FlagStatus::kOpen); });
}

void ReviewPanel::BuildActions(QMenu* annotate, QMenu* view) {
  window_->addDockWidget(Qt::RightDockWidgetArea, dock_, Qt::Vertical);
  dock_->hide();
  annotate->addSeparator();
  QAction* run = annotate->addAction(tr("Review &Ground Truth"), this, &ReviewPanel::RunChecks);
  run->setObjectName("reviewGroundTruthAction");
  run->setShortcut(QKeySequence("Ctrl+Shift+R"));
  view->addAction(dock_->toggleViewAction());
}

void ReviewPanel::SetShowAll(bool all) {
  show_all_ = all;
  if (filter_->currentIndex() != (all ? 1 : 0)) {
    const QSignalBlocker block(filter_);
    filter_->setCurrentIndex(all ? 1 : 0);
  }
  Refresh();
}

void ReviewPanel::Refresh() {
  const annotation::AnnotationSession* session = annotation_->session();
  static const std::vector<ReviewFlag> kNone;
  const std::vector<ReviewFlag>& flags = session ? session->reviewFlags() : kNone;
  // Keep the selection (by flag index) and the row, so that the reviewer
  // goes on with the next flag when a dismissed one leaves the list.
  std::set<int> selected;
  for (const QTreeWidgetItem* item : list_->selectedItems()) {
    selected.insert(item->data(kFrameColumn, Qt::UserRole).toInt());
  }
  const int row = list_->currentIndex().row();
  {
    const QSignalBlocker block(list_);
    list_->clear();
    for (int i = 0; i < static_cast<int>(flags.size()); ++i) {
      const ReviewFlag& f = flags[i];
      if (!show_all_ && f.status != FlagStatus::kOpen) continue;
      auto* item = new QTreeWidgetItem(list_);
      item->setText(kFrameColumn, QString::number(f.frame + 1));
      item->setData(kFrameColumn, Qt::UserRole, i);
      item->setTextAlignment(kFrameColumn, Qt::AlignRight | Qt::AlignVCenter);
      item->setText(kKindColumn, annotation::ToString(f.kind));
      item->setText(kStatusColumn, annotation::ToString(f.status));
      item->setForeground(kStatusColumn, StatusColor(f.status));
      item->setText(kMessageColumn, QString::fromStdString(f.message));
      item->setToolTip(kMessageColumn, QString::fromStdString(f.message));
    }
    bool any = false;
    for (int r = 0; r < list_->topLevelItemCount(); ++r) {
      QTreeWidgetItem* item = list_->topLevelItem(r);
      if (selected.count(item->data(kFrameColumn, Qt::UserRole).toInt())) {
        item->setSelected(true);
        if (!any) list_->setCurrentItem(item, 0, QItemSelectionModel::NoUpdate);
        any = true;
      }
    }
    if (!any && list_->topLevelItemCount() > 0) {
      list_->setCurrentItem(
          list_->topLevelItem(std::clamp(row, 0, list_->topLevelItemCount() - 1)));
    }
  }
  timeline_->SetFlagged(annotation::OpenFlagFrames(flags));
  UpdateStatusLabel();
  UpdateSummary();
  UpdateButtons();
  emit flagsChanged();
}

void ReviewPanel::UpdateStatusLabel() {
  const annotation::AnnotationSession* session = annotation_->session();
  if (!session || session->reviewFlags().empty()) {
    status_label_->clear();
    return;
  }
  QString text = tr("Review: %n open flag(s)", "", annotation::CountOpen(session->reviewFlags()));
  if (!changed_.empty()) {
    text += tr(" · %n frame(s) changed since the checks", "", static_cast<int>(changed_.size()));
  }
  status_label_->setText(text);
}

void ReviewPanel::UpdateSummary() {
  const annotation::AnnotationSession* session = annotation_->session();
  if (!session) {
    summary_->setText(tr("No annotation open."));
    return;
  }
  const std::vector<ReviewFlag>& flags = session->reviewFlags();
  if (flags.empty()) {
    summary_->setText(tr("No flags. Run checks to look for likely mistakes."));
    return;
  }
  QString text = tr("<b>%1</b> of %2 flag(s) open · J / Shift+J: next / previous")
                     .arg(annotation::CountOpen(flags))
                     .arg(flags.size());
  if (const QTreeWidgetItem* item = list_->currentItem()) {
    const int index = item->data(kFrameColumn, Qt::UserRole).toInt();
    if (index >= 0 && index < static_cast<int>(flags.size())) {
      const ReviewFlag& f = flags[index];
      text += tr("<br>Frame %1, %2: %3")
                  .arg(f.frame + 1)
                  .arg(annotation::ToString(f.kind),
                       QString::fromStdString(f.message).toHtmlEscaped());
    }
  }
  if (!changed_.empty()) {
    text += tr("<br><i>%n frame(s) changed since the checks ran: run them again to update "
               "the flags.</i>",
               "", static_cast<int>(changed_.size()));
  }
  summary_->setText(text);
}

void ReviewPanel::UpdateButtons() {
  const bool any = !list_->selectedItems().isEmpty();
  resolve_->setEnabled(any);
  dismiss_->setEnabled(any);
  reopen_->setEnabled(any);
}

void ReviewPanel::JumpToItem(QTreeWidgetItem* item) {
  const annotation::AnnotationSession* session = annotation_->session();
  if (!item || !session) return;
  const int index = item->data(kFrameColumn, Qt::UserRole).toInt();
  if (index < 0 || index >= static_cast<int>(session->reviewFlags().size())) return;
  const ReviewFlag& flag = session->reviewFlags()[index];
  sequence_->SetIndex(flag.frame);
  emit message(tr("Frame %1: %2 (%3)")
                   .arg(flag.frame + 1)
                   .arg(annotation::ToString(flag.kind),
                        QString::fromStdString(flag.message)));
}

void ReviewPanel::ShowDock() {
  if (dock_->isVisible()) return;
  dock_->show();
  // Room for a dozen flags under the depth panel.
  window_->resizeDocks({dock_}, {360}, Qt::Vertical);
}

bool ReviewPanel::Persist() {
  const bool saved = annotation_->Save();
  Refresh();
  return saved;
}

bool ReviewPanel::SetStatus(int index, FlagStatus status) {
  annotation::AnnotationSession* session = annotation_->session();
  if (!session || index < 0 || index >= static_cast<int>(session->reviewFlags().size())) {
    return false;
  }
  if (!session->SetFlagStatus(static_cast<std::size_t>(index), status)) return false;
  Persist();
  return true;
}

void ReviewPanel::SetSelectedStatus(FlagStatus status) {
  annotation::AnnotationSession* session = annotation_->session();
  if (!session) return;
  bool changed = false;
  for (const QTreeWidgetItem* item : list_->selectedItems()) {
    const int index = item->data(kFrameColumn, Qt::UserRole).toInt();
    if (index >= 0 && index < static_cast<int>(session->reviewFlags().size())) {
      changed = session->SetFlagStatus(static_cast<std::size_t>(index), status) || changed;
    }
  }
  if (!changed) return;
  if (!show_all_ && status != FlagStatus::kOpen) list_->clearSelection();  // they leave the list
  Persist();
}

bool ReviewPanel::AddFlags(std::vector<ReviewFlag> flags,
                           const std::set<annotation::FlagKind>& kinds) {
  annotation::AnnotationSession* session = annotation_->session();
  if (!session) return false;
  const bool any = !flags.empty();
  session->SetReviewFlags(
      annotation::MergeReviewOfKinds(std::move(flags), session->reviewFlags(), kinds));
  if (any) ShowDock();
  Persist();
  return true;
}

bool ReviewPanel::RunChecks() {
  const annotation::AnnotationSession* session = annotation_->session();
  if (!sequence_->IsOpen() || !session) {
    emit failed(tr("Review ground truth"), tr("Open a sequence with an annotation first."));
    return false;
  }
  // The job reads the depth through its own Sequence (no cache shared with
  // the GUI thread) and checks a copy of the track.
  const tracking::SequenceInfo info = sequence_->sequence()->Info();
  auto track = std::make_shared<const annotation::AnnotationTrack>(session->track());
  const annotation::ReviewOptions options = options_;
  auto result = std::make_shared<std::optional<std::vector<ReviewFlag>>>();
  auto unread = std::make_shared<int>(0);
  JobRunner::Job job = [info, track, options, result,
                        unread](const tracking::ProgressCallback& progress) {
    tracking::Sequence sequence(info);
    annotation::ReviewInput input;
    input.track = track.get();
    input.tagged = annotation::VisibilityFromTags(info.tags, track->Length());
    input.depth = [&sequence, unread](int frame) {
      try {
        if (const auto f = sequence.Frame(frame)) return f->depth;
      } catch (const std::exception& e) {
        tracking::LogWarning(std::string("Review: ") + e.what());
      }
      ++*unread;
      return cv::Mat();
    };
    *result = annotation::RunReview(input, options, progress);
  };
  const std::filesystem::path file = annotation_->file();
  QString busy;
  const bool started = jobs_->StartIfIdle(
      tr("review"), std::move(job), this,
      [this, result, unread, file](bool ok, bool cancelled, const QString& error) {
        if (!error.isEmpty()) {
          emit failed(tr("Review ground truth"), tr("The checks failed: %1").arg(error));
          return;
        }
        annotation::AnnotationSession* now = annotation_->session();
        if (cancelled || !ok || !*result) {
          emit message(tr("Review: cancelled; the flags are unchanged."));
          return;
        }
        if (!now || now->file() != file) return;  // another sequence opened meanwhile
        // The projection's flags (ProjectionFlagKinds) are not these checks'.
        now->SetReviewFlags(annotation::MergeReviewOfKinds(std::move(**result), now->reviewFlags(),
                                                           annotation::ReviewCheckKinds()));
        ShowDock();
        Persist();
        const auto& flags = now->reviewFlags();
        QString text = tr("Review: %n flag(s), ", "", static_cast<int>(flags.size())) +
                       tr("%n open.", "", annotation::CountOpen(flags));
        if (*unread > 0) text += tr(" The depth of %n frame(s) could not be read (see the log).", "", *unread);
        emit message(text);
      },
      &busy);
  if (!started) {
    emit failed(tr("Review ground truth"), busy);
    return false;
  }
  // The job checks the track as it is now.
  changed_.clear();
  UpdateStatusLabel();
  emit jobStarted(tr("Checking the ground truth of %1…").arg(QString::fromStdString(info.name)));
  return true;
}

}  // namespace rgbd::ui
