#pragma once

#include <QObject>
#include <QString>
#include <QThread>
#include <atomic>
#include <functional>
#include <memory>

#include "tracking/core/progress.h"

namespace rgbd::ui {

// Runs one Qt-free job at a time on a worker thread. The job gets a progress
// callback; progress and the end are delivered as queued signals on the GUI
// thread, and Cancel() makes the callback return false so that the job stops
// at its next check. Exceptions thrown by the job never reach the event loop:
// they arrive as the error text of finished().
class JobRunner : public QObject {
  Q_OBJECT

 public:
  using Job = std::function<void(const tracking::ProgressCallback& progress)>;

  explicit JobRunner(QObject* parent = nullptr);
  ~JobRunner() override;  // cancels a running job and waits for it

  // What a caller of StartIfIdle is told at its job's end: finished()'s
  // arguments.
  using Finished = std::function<void(bool ok, bool cancelled, const QString& error)>;

  // False (and nothing starts) while another job runs.
  bool Start(const QString& name, Job job);
  // Start() for a caller that wants to hear of its own job's end: calls
  // `on_finished` once, when this job ends (on `context`'s thread; not at all
  // if `context` is destroyed first), and never for a later job. While
  // another job runs nothing starts and `why` (when given) says which one,
  // as a sentence for the user.
  bool StartIfIdle(const QString& name, Job job, const QObject* context, Finished on_finished,
                   QString* why = nullptr);
  bool IsRunning() const { return thread_ != nullptr; }
  const QString& name() const { return name_; }

 public slots:
  void Cancel();

 signals:
  void progressChanged(double fraction);
  // ok: the job returned normally; cancelled: it stopped because of Cancel();
  // error: the message of the exception it threw.
  void finished(bool ok, bool cancelled, const QString& error);

 private:
  void OnThreadFinished();

  QString name_;
  QThread* thread_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::shared_ptr<QString> error_;
};

}  // namespace rgbd::ui
