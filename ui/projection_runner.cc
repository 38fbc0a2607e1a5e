#include "ui/projection_runner.h"

#include <QAction>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QStringList>
#include <QToolButton>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "annotation/annotation_session.h"
#include "annotation/projection_review.h"
#include "annotation/projection_track.h"
#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/io/poses.h"
#include "tracking/io/sequence.h"
#include "ui/annotation_controller.h"
#include "ui/form_dialog.h"
#include "ui/job_runner.h"
#include "ui/review_panel.h"
#include "ui/sequence_controller.h"

namespace rgbd::ui {
namespace {

// What the job hands back to the GUI thread.
struct Outcome {
  std::optional<tracking::ProjectJobResult> result;
  std::optional<annotation::AnnotationTrack> track;
  std::vector<annotation::ReviewFlag> flags;
};

QString Frames(const std::vector<tracking::ReferenceBox>& references) {
  QStringList frames;
  for (const tracking::ReferenceBox& r : references)
    frames << QString::number(r.frame + 1);
  return frames.join(", ");
}

}  // namespace

ProjectionRunner::ProjectionRunner(SequenceController* sequence,
                                   AnnotationController* annotation,
                                   ReviewPanel* review,
                                   JobRunner* jobs,
                                   QMainWindow* window)
    : QObject(window),
      sequence_(sequence),
      annotation_(annotation),
      review_(review),
      jobs_(jobs),
      window_(window) {}

void ProjectionRunner::BuildActions(QMenu* annotate) {
  annotate->addSeparator();
  QAction* action = annotate->addAction(
      tr("Project from Camera &Poses…"), this, &ProjectionRunner::ShowDialog);
  action->setObjectName("projectAction");
  action->setShortcut(QKeySequence("Ctrl+Shift+P"));
}

std::vector<tracking::ReferenceBox> ProjectionRunner::ReferenceBoxes() const {
  std::vector<tracking::ReferenceBox> references;
  const annotation::AnnotationSession* session = annotation_->session();
  if (!session) return references;
  for (int i = 0; i < session->Length(); ++i) {
    const annotation::FrameAnnotation& a = session->At(i);
    if (a.keyframe && a.IsConfirmed() && a.box) references.push_back({i, *a.box});
  }
  return references;
}

QString ProjectionRunner::SuggestedPoses() const {
  if (!sequence_->IsOpen()) return {};
  const std::filesystem::path dir = sequence_->sequence()->Info().dir;
  for (const char* name : {"poses.txt", "groundtruth.txt", "pose"}) {
    std::error_code error;
    if (std::filesystem::exists(dir / name, error)) {
      return QString::fromStdString((dir / name).lexically_normal().string());
    }
  }
  return {};
}

bool ProjectionRunner::Start(const Request& request) {
  const QString title = tr("Project from camera poses");
  if (!sequence_->IsOpen() || !annotation_->session()) {
    emit failed(title, tr("Open a sequence with an annotation first."));
    return false;
  }
  const std::vector<tracking::ReferenceBox> references = ReferenceBoxes();
  if (references.empty()) {
    emit failed(title,
                tr("Draw the object's box on one to three frames seen from different "
                   "sides and mark each a keyframe (K): the projection starts from the "
                   "keyframes with a confirmed box, and there is none."));
    return false;
  }
  if (references.size() > 3) {
    emit failed(title,
                tr("The projection uses one to three keyframes with a box, and there "
                   "are %1 (frames %2). Unmark the keyframes (K) you do not want as "
                   "references.")
                    .arg(references.size())
                    .arg(Frames(references)));
    return false;
  }
  const std::filesystem::path poses = request.poses.trimmed().toStdString();
  std::error_code error;
  if (poses.empty() || !std::filesystem::exists(poses, error)) {
    emit failed(title,
                poses.empty()
                    ? tr("Name the camera poses: a TUM trajectory file or a folder of "
                         "per-frame matrices.")
                    : tr("%1: no such file or folder.").arg(request.poses.trimmed()));
    return false;
  }
  if (request.time_offset_s && !(std::fabs(*request.time_offset_s) < 1e5)) {
    emit failed(title, tr("The time offset must be a number of seconds."));
    return false;
  }

  // The job reads the frames through its own Sequence info (no cache shared
  // with the GUI thread) and builds the track off the GUI thread too.
  const tracking::SequenceInfo info = sequence_->sequence()->Info();
  tracking::ProjectJobOptions options;
  options.time_offset_s = request.time_offset_s;
  options.projection.margin_px = request.margin_px;
  auto outcome = std::make_shared<Outcome>();
  JobRunner::Job job = [info, poses, references, options, outcome](
                           const tracking::ProgressCallback& progress) {
    const tracking::CameraTrajectory trajectory =
        tracking::ReadTrajectory(poses, info.Length());
    std::optional<tracking::ProjectJobResult> result =
        tracking::RunProjectJob(info, trajectory, references, options, progress);
    if (!result) return;  // cancelled
    if (result->estimate && !result->estimate->found) {
      throw tracking::DataError(
          poses.string(),
          "no pair of frames has poses over the time offsets tried; give "
          "the time offset");
    }
    outcome->track =
        annotation::TrackFromProjection(*result, references, options.projection);
    outcome->flags = annotation::ReviewProjection(*result);
    outcome->result = std::move(result);
  };
  const std::filesystem::path file = annotation_->file();
  QString busy;
  const bool started = jobs_->StartIfIdle(
      tr("projection"),
      std::move(job),
      this,
      [this, outcome, file, title, poses, given = request.time_offset_s.has_value()](
          bool ok, bool cancelled, const QString& job_error) {
        if (!job_error.isEmpty()) {
          emit failed(title,
                      tr("The projection failed; the annotation is unchanged.\n\n%1")
                          .arg(job_error));
          return;
        }
        if (cancelled || !ok || !outcome->track) {
          emit message(tr("Projection cancelled; the annotation is unchanged."));
          return;
        }
        annotation::AnnotationSession* session = annotation_->session();
        if (!session || session->file() != file)
          return;  // another sequence opened meanwhile
        int changed = 0;
        try {
          changed = session->ApplyTrack(
              *outcome->track,
              "Project from camera poses (" + poses.filename().string() + ")");
        } catch (const std::exception& e) {
          emit failed(title, QString::fromStdString(e.what()));
          return;
        }
        const tracking::ProjectJobResult& result = *outcome->result;
        const int flags = static_cast<int>(outcome->flags.size());
        review_->AddFlags(std::move(outcome->flags), annotation::ProjectionFlagKinds());
        const QString how = result.estimate ? tr("estimated from the depth")
                            : given         ? tr("given")
                                            : tr("none: one pose per frame");
        const QString text =
            tr("Projected from %1: %2 frame(s) changed, time offset %3 s (%4), model of "
               "%5 "
               "points, %6 review flag(s).")
                .arg(QString::fromStdString(poses.filename().string()))
                .arg(changed)
                .arg(result.time_offset_s, 0, 'f', 4)
                .arg(how)
                .arg(result.model_points)
                .arg(flags) +
            (changed == 0
                 ? tr(" Every frame is confirmed or already had these boxes: confirmed "
                      "frames are never overwritten (Clear Frame them to project "
                      "there).")
                 : QString());
        tracking::LogInfo(text.toStdString());
        last_ = result;
        emit message(text);
        emit projected(changed, flags);
      },
      &busy);
  if (!started) {
    emit failed(title, busy);
    return false;
  }
  emit jobStarted(tr("Projecting the object of frames %1 into %2 frames…")
                      .arg(Frames(references))
                      .arg(info.Length()));
  return true;
}

void ProjectionRunner::ShowDialog() {
  QDialog dialog(window_);
  dialog.setObjectName("projectDialog");
  dialog.setWindowTitle(tr("Project from Camera Poses"));
  auto* poses = new QLineEdit(SuggestedPoses(), &dialog);
  poses->setObjectName("projectPoses");
  poses->setPlaceholderText(tr("poses.txt (TUM) or a folder of <n>.txt matrices"));
  poses->setMinimumWidth(420);
  auto* file = new QToolButton(&dialog);
  file->setText(tr("File…"));
  connect(file, &QToolButton::clicked, &dialog, [&dialog, poses] {
    const QString chosen = QFileDialog::getOpenFileName(
        &dialog, tr("Camera poses (TUM trajectory)"), poses->text());
    if (!chosen.isEmpty()) poses->setText(chosen);
  });
  auto* folder = new QToolButton(&dialog);
  folder->setText(tr("Folder…"));
  connect(folder, &QToolButton::clicked, &dialog, [&dialog, poses] {
    const QString chosen = QFileDialog::getExistingDirectory(
        &dialog, tr("Camera poses (one 4x4 matrix a frame)"), poses->text());
    if (!chosen.isEmpty()) poses->setText(chosen);
  });
  auto* row = new QHBoxLayout;
  row->addWidget(poses, 1);
  row->addWidget(file);
  row->addWidget(folder);
  auto* offset = new QLineEdit(&dialog);
  offset->setObjectName("projectOffset");
  offset->setPlaceholderText(tr("estimated from the depth"));
  auto* margin = new QDoubleSpinBox(&dialog);
  margin->setObjectName("projectMargin");
  margin->setRange(0.0, 100.0);
  margin->setDecimals(1);
  margin->setSuffix(tr(" px"));
  auto* form = new QFormLayout;
  form->addRow(tr("Camera poses"), row);
  form->addRow(tr("Time offset (s)"), offset);
  form->addRow(tr("Box margin"), margin);
  const std::vector<tracking::ReferenceBox> references = ReferenceBoxes();
  const QString uses =
      references.empty()
          ? tr("There is no keyframe with a box yet: draw the object on one to "
               "three frames and mark each a keyframe (K).")
          : tr("The object is taken from the keyframes %1.").arg(Frames(references));
  if (!ExecFormDialog(
          dialog,
          form,
          uses + " " +
              tr("Its box is projected into every frame, as <tt>rgbdtrack "
                 "project</tt> does, and written as unreviewed proposals on the "
                 "frames that are not confirmed (one undo step). Pose time = frame "
                 "time + offset; leave the offset empty to estimate it."))) {
    return;
  }
  Request request;
  request.poses = poses->text();
  request.margin_px = margin->value();
  const QString offset_text = offset->text().trimmed();
  if (!offset_text.isEmpty()) {
    bool number = false;
    const double value = offset_text.toDouble(&number);
    if (!number) {
      emit failed(
          tr("Project from camera poses"),
          tr("The time offset \"%1\" is not a number of seconds.").arg(offset_text));
      return;
    }
    request.time_offset_s = value;
  }
  Start(request);
}

}  // namespace rgbd::ui
