#include "ui/job_runner.h"

#include <QMetaObject>
#include <exception>

namespace rgbd::ui {

JobRunner::JobRunner(QObject* parent) : QObject(parent) {}

JobRunner::~JobRunner() {
  if (thread_) {
    cancel_->store(true);
    thread_->wait();
    delete thread_;
  }
}

bool JobRunner::Start(const QString& name, Job job) {
  if (thread_) return false;
  name_ = name;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  error_ = std::make_shared<QString>();
  auto cancel = cancel_;
  auto error = error_;
  thread_ = QThread::create([this, job = std::move(job), cancel, error] {
    const tracking::ProgressCallback progress = [this, cancel](double fraction) {
      // Queued: the worker never blocks on the GUI thread.
      QMetaObject::invokeMethod(
          this, [this, fraction] { emit progressChanged(fraction); }, Qt::QueuedConnection);
      return !cancel->load();
    };
    try {
      job(progress);
    } catch (const std::exception& e) {
      *error = QString::fromStdString(e.what());
    } catch (...) {
      *error = QStringLiteral("unknown error");
    }
  });
  connect(thread_, &QThread::finished, this, &JobRunner::OnThreadFinished);
  thread_->start();
  return true;
}

bool JobRunner::StartIfIdle(const QString& name, Job job, const QObject* context,
                            Finished on_finished, QString* why) {
  if (thread_) {
    if (why) *why = tr("Another job is running (%1).").arg(name_);
    return false;
  }
  // One-shot: the connection goes with the first finished(), this job's.
  auto connection = std::make_shared<QMetaObject::Connection>();
  *connection = connect(this, &JobRunner::finished, context,
                        [connection, on_finished = std::move(on_finished)](
                            bool ok, bool cancelled, const QString& error) {
                          QObject::disconnect(*connection);
                          on_finished(ok, cancelled, error);
                        });
  Start(name, std::move(job));  // idle: it starts
  return true;
}

void JobRunner::Cancel() {
  if (cancel_) cancel_->store(true);
}

void JobRunner::OnThreadFinished() {
  thread_->wait();
  delete thread_;
  thread_ = nullptr;
  const bool cancelled = cancel_->load();
  const QString error = *error_;
  emit finished(error.isEmpty() && !cancelled, cancelled, error);
}

}  // namespace rgbd::ui
