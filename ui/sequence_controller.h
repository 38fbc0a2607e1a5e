#pragma once

#include <QObject>
#include <QString>
#include <QThread>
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
  // True while a Seek is still on its way to the frame asked for last.
  bool seeking() const { return seek_target_ >= 0; }

 public slots:
  // Shows frame `index` now, decoding it here when the cache does not have
  // it; a Seek still on its way is dropped.
  void SetIndex(int index);
  // For a slider drag, which asks for frames faster than they decode: a frame
  // in the cache is shown at once (as SetIndex); another is read on a worker
  // thread while the current one stays, and shown when ready. Seeks made
  // while it reads are coalesced into the latest, which is read next (the
  // frame just read is shown meanwhile), so the GUI thread never waits for a
  // decode. frameChanged() comes as each frame is shown.
  void Seek(int index);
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
  // SetIndex without dropping a Seek.
  void ShowIndex(int index);
  void LoadCurrent();
  void StartSeek(int index);
  void OnSeekFinished();
  // Waits for a seek's worker (before its sequence goes) and drops the seek.
  void StopSeek();

  std::unique_ptr<tracking::Sequence> sequence_;
  QString directory_;
  int index_ = 0;
  std::shared_ptr<const tracking::RgbdFrame> frame_;
  QTimer timer_;
  QThread* seek_thread_ = nullptr;  // reading seek_loaded_ into the cache
  int seek_loaded_ = -1;
  int seek_target_ = -1;      // the frame the last Seek asked for; -1: none
  unsigned seek_generation_ = 0;  // a stopped seek's late finish is ignored
};

}  // namespace rgbd::ui
