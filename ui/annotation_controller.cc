#include "ui/annotation_controller.h"

#include <QGuiApplication>
#include <QMessageBox>
#include <QSettings>
#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <vector>

#include "annotation/annotation_io.h"
#include "annotation/annotation_location.h"
#include "annotation/journal.h"
#include "annotation/timeline.h"
#include "tracking/core/logging.h"
#include "tracking/io/sequence.h"
#include "ui/job_runner.h"
#include "ui/sequence_controller.h"

namespace rgbd::ui {
namespace {

using annotation::FrameAnnotation;
using annotation::Provenance;
using annotation::Visibility;

const char* const kTrackerKey = "annotation/tracker";

// Nobody can answer a dialog: tests, CI, a headless run.
bool NonInteractive() {
  return qEnvironmentVariableIsSet("CI") ||
         QGuiApplication::platformName() == QLatin1String("offscreen") ||
         QGuiApplication::platformName() == QLatin1String("minimal");
}

}  // namespace

AnnotationController::AnnotationController(SequenceController* sequence, QObject* parent)
    : QObject(parent),
      sequence_(sequence),
      tracker_name_(
          QSettings().value(kTrackerKey, kDefaultProposer).toString().toStdString()) {
  connect(sequence_, &SequenceController::opened, this, &AnnotationController::OnOpened);
  connect(sequence_, &SequenceController::closed, this, &AnnotationController::OnClosed);
}

AnnotationController::~AnnotationController() = default;

std::filesystem::path AnnotationController::file() const {
  return session_ ? session_->file() : std::filesystem::path();
}

const FrameAnnotation* AnnotationController::Current() const {
  if (!session_) return nullptr;
  const int index = sequence_->index();
  if (index < 0 || index >= session_->Length()) return nullptr;
  return &session_->At(index);
}

void AnnotationController::SetTrackerName(const std::string& name) {
  tracker_name_ = name;
  QSettings().setValue(kTrackerKey, QString::fromStdString(name));
  tracker_.reset();
  tracker_frame_ = -1;
}

void AnnotationController::SetTrackerFactory(TrackerFactory factory) {
  tracker_factory_ = std::move(factory);
  tracker_.reset();
  tracker_frame_ = -1;
}

AnnotationController::TrackerFactory AnnotationController::Factory() const {
  if (tracker_factory_) return tracker_factory_;
  return [name = tracker_name_] { return tracking::CreateTracker(name); };
}

bool AnnotationController::AskToRecover(const annotation::Recovery& recovery) const {
  if (recovery_prompt_) return recovery_prompt_(recovery);
  if (NonInteractive()) return true;
  QString text =
      tr("The annotation of this sequence has %1 unsaved change(s) from a session that "
         "ended without saving. Recover them?\n\nNo keeps them aside in a file and "
         "starts from the last save.")
          .arg(recovery.entries_replayed);
  // A damaged or torn journal: say what is not recovered.
  for (const std::string& warning : recovery.warnings) {
    text += "\n\n" + QString::fromStdString(warning);
  }
  const auto answer = QMessageBox::question(nullptr,
                                            tr("Recover unsaved annotation"),
                                            text,
                                            QMessageBox::Yes | QMessageBox::No,
                                            QMessageBox::Yes);
  return answer == QMessageBox::Yes;
}

void AnnotationController::OnOpened() {
  OnClosed();
  ++generation_;
  const tracking::SequenceInfo& info = sequence_->sequence()->Info();
  const std::filesystem::path beside =
      info.dir / (info.name + annotation::kAnnotationFileExtension);
  const std::filesystem::path file = annotation::AnnotationFileFor(
      info.dir, info.name, annotation::IsWritableFolder(info.dir), annotation::UserDataHome());
  try {
    if (file != beside) {
      // A read-only sequence folder: the annotation (and its journal) lives
      // in the user's data folder, starting from one shipped beside the
      // sequence if there is one.
      std::filesystem::create_directories(file.parent_path());
      if (!std::filesystem::exists(file) && !annotation::HasJournal(file) &&
          std::filesystem::is_regular_file(beside)) {
        std::filesystem::copy_file(beside, file);
      }
      tracking::LogInfo("The sequence folder " + info.dir.string() +
                        " cannot be written; the annotation is kept in " + file.string());
    }
    if (annotation::HasJournal(file)) {
      bool recover = true;
      try {
        recover = AskToRecover(annotation::Recover(file));
      } catch (const std::exception& e) {
        // A damaged journal: keep it aside and start from the saved file.
        tracking::LogWarning(std::string("Journal not recovered: ") + e.what());
        recover = false;
      }
      if (!recover) {
        if (auto aside = annotation::SetJournalAside(file)) {
          tracking::LogInfo("Unsaved changes kept in " + aside->string());
        }
      }
    }
    if (!std::filesystem::exists(file) && !annotation::HasJournal(file) &&
        !info.ground_truth.empty()) {
      // The ground truth is the starting annotation, saved as the file at once
      // so that every edit from here on is journaled.
      auto session = std::make_unique<annotation::AnnotationSession>(
          annotation::AnnotationTrack::FromGroundTruth(info.ground_truth, info.Length()));
      session->SaveAs(file);
      session_ = std::move(session);
      tracking::LogInfo("Annotation started from the ground truth: " + file.string());
    } else {
      annotation::Recovery recovery;
      session_ = std::make_unique<annotation::AnnotationSession>(
          annotation::AnnotationSession::Open(file, info.Length(), &recovery));
      if (recovery.journal_found) {
        tracking::LogInfo("Recovered " + std::to_string(recovery.entries_replayed) +
                          " unsaved change(s) of " + file.string());
      }
    }
  } catch (const std::exception& e) {
    session_.reset();
    Fail(QString::fromStdString(e.what()));
  }
  if (session_) {
    session_->AddChangeListener([this](int first, int last) {
      emit annotationChanged(first, last);
      if (session_->IsDirty() != last_dirty_) {
        last_dirty_ = session_->IsDirty();
        emit dirtyChanged(last_dirty_);
      }
    });
    last_dirty_ = session_->IsDirty();
  }
  emit sessionChanged();
  emit dirtyChanged(IsDirty());
}

void AnnotationController::OnClosed() {
  tracker_.reset();
  tracker_frame_ = -1;
  tracker_box_.reset();
  if (!session_) return;
  if (session_->IsDirty()) Save();  // the journal has the changes if this fails
  session_.reset();
  last_dirty_ = false;
  emit sessionChanged();
}

bool AnnotationController::Fail(const QString& message) {
  error_ = message;
  tracking::LogError(message.toStdString());
  emit failed(message);
  return false;
}

bool AnnotationController::Set(const FrameAnnotation& annotation) {
  if (!Current()) return false;
  try {
    return session_->SetFrame(sequence_->index(), annotation);
  } catch (const std::exception& e) {
    return Fail(QString::fromStdString(e.what()));
  }
}

bool AnnotationController::SetBox(const tracking::Box& box) {
  const FrameAnnotation* current = Current();
  if (!current || !box.IsValid()) return false;
  FrameAnnotation a;
  a.box = box;
  a.visibility = current->visibility == Visibility::kPartlyOccluded
                     ? Visibility::kPartlyOccluded
                     : Visibility::kVisible;
  a.provenance = Provenance::kManual;
  a.keyframe = current->keyframe;
  return Set(a);
}

bool AnnotationController::Nudge(int dx, int dy) {
  const FrameAnnotation* current = Current();
  if (!current || !current->box) return false;
  tracking::Box box = *current->box;
  const auto frame = sequence_->frame();
  double max_x = box.x + dx;
  double max_y = box.y + dy;
  if (frame && !frame->color.empty()) {
    max_x = std::max(0.0, frame->color.cols - box.w);
    max_y = std::max(0.0, frame->color.rows - box.h);
  }
  box.x = std::clamp(box.x + dx, 0.0, max_x);
  box.y = std::clamp(box.y + dy, 0.0, max_y);
  return SetBox(box);
}

bool AnnotationController::SetNoBox(Visibility visibility) {
  const FrameAnnotation* current = Current();
  if (!current || annotation::HasBox(visibility)) return false;
  FrameAnnotation a;
  a.visibility = visibility;
  a.provenance = Provenance::kManual;
  a.keyframe = current->keyframe;
  return Set(a);
}

bool AnnotationController::TogglePartlyOccluded() {
  const FrameAnnotation* current = Current();
  if (!current || !current->box) return false;
  FrameAnnotation a = *current;
  a.visibility = a.visibility == Visibility::kPartlyOccluded
                     ? Visibility::kVisible
                     : Visibility::kPartlyOccluded;
  a.provenance = Provenance::kManual;  // a person looked at the frame
  a.confidence = annotation::kNoConfidence;
  return Set(a);
}

bool AnnotationController::ToggleKeyframe() {
  const FrameAnnotation* current = Current();
  if (!current) return false;
  FrameAnnotation a = *current;
  a.keyframe = !a.keyframe;
  return Set(a);
}

bool AnnotationController::AcceptProposal() {
  if (!Current()) return false;
  const int index = sequence_->index();
  return session_->AcceptProposals(index, index) > 0;
}

bool AnnotationController::ClearFrame() {
  if (!Current()) return false;
  try {
    const int index = sequence_->index();
    return session_->Clear(index, index);
  } catch (const std::exception& e) {
    return Fail(QString::fromStdString(e.what()));
  }
}

bool AnnotationController::Undo() {
  if (!session_) return false;
  try {
    return session_->Undo();
  } catch (const std::exception& e) {
    return Fail(QString::fromStdString(e.what()));
  }
}

bool AnnotationController::Redo() {
  if (!session_) return false;
  try {
    return session_->Redo();
  } catch (const std::exception& e) {
    return Fail(QString::fromStdString(e.what()));
  }
}

bool AnnotationController::Save() {
  if (!session_) return false;
  try {
    session_->Save();
  } catch (const std::exception& e) {
    return Fail(tr("Could not save the annotation (the unsaved changes are kept in the "
                   "journal): %1")
                    .arg(QString::fromStdString(e.what())));
  }
  if (last_dirty_) {
    last_dirty_ = false;
    emit dirtyChanged(false);
  }
  return true;
}

void AnnotationController::StepForward() {
  const int from = sequence_->index();
  sequence_->Step(1);
  const int to = sequence_->index();
  if (to == from + 1) Propose(from, to);
}

void AnnotationController::Propose(int from, int to) {
  if (!session_ || to >= session_->Length()) return;
  const FrameAnnotation& previous = session_->At(from);
  if (!previous.IsAnnotated() || session_->At(to).IsConfirmed()) return;
  // The tracker is live when it proposed the previous frame: then a
  // correction there (another box, or none) is told to it, and it keeps
  // what it learnt; otherwise it starts from the previous frame's box.
  const bool live = tracker_ && tracker_frame_ == from;
  if (!live && !previous.box) return;
  try {
    tracking::Sequence* sequence = sequence_->sequence();
    if (!live) {
      if (!tracker_) tracker_ = Factory()();
      tracker_->Init(*sequence->Frame(from), *previous.box);
    } else if (tracker_box_ != previous.box &&
               !tracker_->Correct(*sequence->Frame(from), previous.box)) {
      // This tracker cannot search for a target it was told is gone: no
      // proposals until the next drawn box.
      tracker_.reset();
      tracker_frame_ = -1;
      return;
    }
    const auto frame = sequence_->frame();
    if (!frame) return;
    const tracking::TrackResult result = tracker_->Update(*frame);
    tracker_frame_ = to;
    tracker_box_ = result.box;
    session_->ApplyProposals(to, {result});
  } catch (const std::exception& e) {
    tracker_.reset();
    tracker_frame_ = -1;
    Fail(tr("No proposal: %1").arg(QString::fromStdString(e.what())));
  }
}

bool AnnotationController::TrackForward(JobRunner* jobs) {
  const FrameAnnotation* current = Current();
  if (!current || !current->box)
    return Fail(tr("Track forward needs a box on this frame."));
  const int from = sequence_->index();
  // Stops before the first confirmed frame: from there the person's boxes lead.
  int count = 0;
  while (from + 1 + count < session_->Length() &&
         !session_->At(from + 1 + count).IsConfirmed()) {
    ++count;
  }
  if (count == 0) return Fail(tr("No frame to track: the next frame is confirmed."));
  auto results = std::make_shared<std::vector<annotation::Proposal>>();
  // The job reads the frames through its own sequence object: no cache is
  // shared with the GUI thread, and closing the sequence cannot pull it away.
  const tracking::SequenceInfo info = sequence_->sequence()->Info();
  const tracking::Box box = *current->box;
  const TrackerFactory factory = Factory();
  JobRunner::Job job = [info, box, from, count, results, factory](
                           const tracking::ProgressCallback& progress) {
    tracking::Sequence sequence(info);
    const std::unique_ptr<tracking::Tracker> tracker = factory();
    tracker->Init(*sequence.Frame(from), box);
    for (int k = 0; k < count; ++k) {
      if (!progress(static_cast<double>(k) / count)) return;
      const tracking::TrackResult result = tracker->Update(*sequence.Frame(from + 1 + k));
      if (!result.box || result.confidence < kMinTrackConfidence) break;
      results->push_back(result);
    }
    progress(1.0);
  };
  const int generation = generation_;
  QString busy;
  const bool started = jobs->StartIfIdle(
      tr("track forward"), std::move(job), this,
      [this, results, from, generation](bool /*ok*/, bool /*cancelled*/, const QString& error) {
        if (!error.isEmpty())
          Fail(tr("Tracking stopped: %1").arg(error));
        const int proposed = static_cast<int>(results->size());
        if (session_ && generation == generation_ && proposed > 0) {
          try {
            session_->ApplyProposals(from + 1, *results);
          } catch (const std::exception& e) {
            Fail(QString::fromStdString(e.what()));
          }
          // The single-step tracker does not know where this one went.
          tracker_frame_ = -1;
          sequence_->SetIndex(from + proposed);
        }
        emit trackingFinished(proposed);
      },
      &busy);
  if (!started) return Fail(busy);
  return true;
}

bool AnnotationController::Export(annotation::GroundTruthFormat format,
                                  const std::filesystem::path& dir) {
  if (!session_) return Fail(tr("No annotation to export."));
  try {
    annotation::ExportOptions options;
    options.sequence_name = sequence_->sequence()->Name();
    const auto files =
        annotation::ExportGroundTruth(session_->track(), format, dir, options);
    tracking::LogInfo("Exported " + std::string(annotation::ToString(format)) +
                      " ground truth to " + dir.string() + " (" +
                      std::to_string(files.size()) + " file(s))");
    return true;
  } catch (const std::exception& e) {
    return Fail(tr("Export failed: %1").arg(QString::fromStdString(e.what())));
  }
}

bool AnnotationController::Import(annotation::GroundTruthFormat format,
                                  const std::filesystem::path& dir,
                                  int* changed) {
  if (changed) *changed = 0;
  if (!session_) return Fail(tr("No annotation to import into: open a sequence first."));
  try {
    annotation::ImportOptions options;
    options.length = session_->Length();
    options.sequence_name = sequence_->sequence()->Name();
    const annotation::AnnotationTrack track =
        annotation::ImportGroundTruth(format, dir, options);
    int differing = 0;
    for (int i = 0; i < track.Length(); ++i) differing += track.At(i) != session_->At(i);
    session_->SetRange(0, track.Frames(),
                       std::string("Import ") + annotation::ToString(format) + " ground truth");
    if (changed) *changed = differing;
    tracking::LogInfo("Imported " + std::string(annotation::ToString(format)) +
                      " ground truth from " + dir.string() + " (" + std::to_string(differing) +
                      " frame(s) changed)");
    return true;
  } catch (const std::exception& e) {
    return Fail(tr("Import failed: %1").arg(QString::fromStdString(e.what())));
  }
}

bool AnnotationController::InterpolateKeyframes() {
  if (!Current()) return false;
  const int index = sequence_->index();
  const auto span = annotation::KeyframesAround(session_->track(), index);
  if (!span) {
    return Fail(tr("Interpolate: mark a keyframe (K) on a confirmed box before and after "
                   "frame %1.")
                    .arg(index + 1));
  }
  const auto [a, b] = *span;
  const QString prefix = tr("Interpolate between keyframes %1 and %2: ").arg(a + 1).arg(b + 1);
  // The session's reasons count frames from 0; the window counts from 1.
  for (int end : {a, b}) {
    const FrameAnnotation& frame = session_->At(end);
    if (!frame.IsConfirmed() || !frame.box)
      return Fail(prefix + tr("keyframe %1 has no confirmed box.").arg(end + 1));
  }
  for (int k = a + 1; k < b; ++k) {
    const FrameAnnotation& frame = session_->At(k);
    if (frame.IsAnnotated() && !frame.box) {
      return Fail(prefix + tr("frame %1 is %2, and interpolation never crosses a frame "
                              "without a box.")
                               .arg(k + 1)
                               .arg(annotation::ToString(frame.visibility)));
    }
  }
  std::string why_not;
  try {
    if (session_->Interpolate(a, b, &why_not)) return true;
  } catch (const std::exception& e) {
    why_not = e.what();
  }
  return Fail(prefix + QString::fromStdString(why_not));
}

}  // namespace rgbd::ui
