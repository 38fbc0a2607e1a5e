#include "ui/sequence_controller.h"

#include <algorithm>
#include <exception>

#include "tracking/core/logging.h"

namespace rgbd::ui {

SequenceController::SequenceController(QObject* parent) : QObject(parent) {
  timer_.setInterval(33);  // the Kinect's 30 frames per second
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (index_ + 1 >= length()) {
      SetPlaying(false);
      return;
    }
    Step(1);
  });
}

SequenceController::~SequenceController() = default;

bool SequenceController::Open(const QString& dir, QString* error) {
  std::unique_ptr<tracking::Sequence> opened_sequence;
  try {
    opened_sequence = tracking::Sequence::Open(dir.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    tracking::LogError(e.what());
    return false;
  }
  if (opened_sequence->Length() == 0) {
    if (error) *error = tr("%1: the sequence has no frames").arg(dir);
    return false;
  }
  SetPlaying(false);
  sequence_ = std::move(opened_sequence);
  directory_ = dir;
  index_ = 0;
  tracking::LogInfo("opened " + sequence_->Name() + " (" + tracking::ToString(sequence_->Info().format) +
                    ", " + std::to_string(sequence_->Length()) + " frames)");
  emit opened();
  LoadCurrent();
  return true;
}

void SequenceController::Close() {
  SetPlaying(false);
  sequence_.reset();
  frame_.reset();
  directory_.clear();
  index_ = 0;
  emit closed();
}

void SequenceController::SetIndex(int index) {
  if (!sequence_) return;
  index = std::clamp(index, 0, length() - 1);
  if (index == index_ && frame_) return;
  index_ = index;
  LoadCurrent();
}

void SequenceController::Step(int delta) { SetIndex(index_ + delta); }

void SequenceController::SetPlaying(bool playing) {
  if (playing == timer_.isActive()) return;
  if (playing && !sequence_) return;
  if (playing) {
    timer_.start();
  } else {
    timer_.stop();
  }
  emit playingChanged(playing);
}

void SequenceController::LoadCurrent() {
  try {
    frame_ = sequence_->Frame(index_);
  } catch (const std::exception& e) {
    // A bad frame file stops playback and is shown; the sequence stays open.
    frame_.reset();
    SetPlaying(false);
    tracking::LogError(e.what());
    emit frameChanged(index_);
    emit frameFailed(index_, QString::fromStdString(e.what()));
    return;
  }
  emit frameChanged(index_);
}

}  // namespace rgbd::ui
