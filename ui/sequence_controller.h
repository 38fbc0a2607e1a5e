#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>

#include "tracking/core/rgbd_frame.h"
#include "tracking/io/sequence.h"

namespace rgbd::ui {

// The open sequence and the current frame; the windows observe it. Frames
// come from the sequence's prefetching cache, so stepping is instant once
// the prefetcher is ahead of the cursor.
class SequenceController : public QObject {
  Q_OBJECT

 public:
  explicit SequenceController(QObject* parent = nullptr);
  ~SequenceController() override;

  // Opens the sequence in `dir`; on failure keeps the current one and
  // returns false with the reader's message (naming the file) in `error`.
  bool Open(const QString& dir, QString* error);
  void Close();

  bool IsOpen() const { return sequence_ != nullptr; }
  tracking::Sequence* sequence() const { return sequence_.get(); }
  QString directory() const { return directory_; }
  int index() const { return index_; }
  int length() const { return sequence_ ? sequence_->Length() : 0; }
  // The current frame, or null when it could not be read.
  std::shared_ptr<const tracking::RgbdFrame> frame() const { return frame_; }
  bool playing() const { return timer_.isActive(); }

 public slots:
  void SetIndex(int index);
  void Step(int delta);
  void SetPlaying(bool playing);
  void TogglePlaying() { SetPlaying(!playing()); }

 signals:
  void opened();
  void closed();
  // The current frame changed; frame() is null when it failed to load (the
  // message names the file).
  void frameChanged(int index);
  void frameFailed(int index, const QString& message);
  void playingChanged(bool playing);

 private:
  void LoadCurrent();

  std::unique_ptr<tracking::Sequence> sequence_;
  QString directory_;
  int index_ = 0;
  std::shared_ptr<const tracking::RgbdFrame> frame_;
  QTimer timer_;
};

}  // namespace rgbd::ui
