#include "ui/sequence_controller.h"

#include <algorithm>
#include <exception>

#include "tracking/core/logging.h"

namespace rgbd::ui {
namespace {

// Reading ahead yields to the GUI thread (and to a Seek's worker, which
// reads the frame a drag waits for).
tracking::FrameCacheOptions CacheOptions() {
  tracking::FrameCacheOptions options;
  options.prefetch_nice = 10;
  return options;
}

}  // namespace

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

SequenceController::~SequenceController() { StopSeek(); }

bool SequenceController::Open(const QString& dir, QString* error) {
  std::unique_ptr<tracking::Sequence> opened_sequence;
  try {
    opened_sequence = tracking::Sequence::Open(dir.toStdString(), CacheOptions());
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
  StopSeek();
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
  StopSeek();
  sequence_.reset();
  frame_.reset();
  directory_.clear();
  index_ = 0;
  emit closed();
}

void SequenceController::SetIndex(int index) {
  seek_target_ = -1;  // a worker still reading finishes unseen
  ShowIndex(index);
}

void SequenceController::ShowIndex(int index) {
  if (!sequence_) return;
  index = std::clamp(index, 0, length() - 1);
  if (index == index_ && frame_) return;
  index_ = index;
  LoadCurrent();
}

void SequenceController::Seek(int index) {
  if (!sequence_) return;
  index = std::clamp(index, 0, length() - 1);
  if (seek_thread_) {
    seek_target_ = index;  // read once the frame being read is in
    return;
  }
  if ((index == index_ && frame_) || sequence_->Cache().Contains(index)) {
    SetIndex(index);
    return;
  }
  StartSeek(index);
}

void SequenceController::StartSeek(int index) {
  seek_target_ = index;
  seek_loaded_ = index;
  tracking::Sequence* sequence = sequence_.get();
  // Through the cache, which keeps the frame (and steers its prefetcher).
  seek_thread_ = QThread::create([sequence, index] {
    try {
      sequence->Frame(index);
    } catch (const std::exception&) {
      // Not cached: ShowIndex reads it again here and reports the error.
    }
  });
  const unsigned generation = ++seek_generation_;
  connect(seek_thread_, &QThread::finished, this, [this, generation] {
    if (generation == seek_generation_) OnSeekFinished();
  });
  seek_thread_->start();
}

void SequenceController::OnSeekFinished() {
  seek_thread_->wait();
  delete seek_thread_;
  seek_thread_ = nullptr;
  const int loaded = seek_loaded_;
  const int target = seek_target_;
  if (target < 0 || !sequence_) return;  // SetIndex came first
  if (target != loaded && !sequence_->Cache().Contains(target)) {
    // Show the drag's progress while the latest frame asked for is read.
    ShowIndex(loaded);
    if (seek_target_ >= 0 && !seek_thread_) StartSeek(seek_target_);
    return;
  }
  seek_target_ = -1;
  ShowIndex(target);
}

void SequenceController::StopSeek() {
  seek_target_ = -1;
  ++seek_generation_;
  if (!seek_thread_) return;
  seek_thread_->wait();  // one frame's decode at most
  delete seek_thread_;
  seek_thread_ = nullptr;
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
