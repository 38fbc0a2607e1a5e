#include "ui/job_runner.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QThread>
#include <atomic>
#include <stdexcept>

namespace rgbd::ui {
namespace {

TEST(JobRunnerTest, RunsOffTheGuiThreadAndReportsProgress) {
  JobRunner runner;
  QSignalSpy progress(&runner, &JobRunner::progressChanged);
  QSignalSpy finished(&runner, &JobRunner::finished);
  std::atomic<bool> on_gui_thread{true};
  QThread* gui = QThread::currentThread();
  ASSERT_TRUE(runner.Start("count", [&](const tracking::ProgressCallback& report) {
    on_gui_thread = QThread::currentThread() == gui;
    for (int i = 1; i <= 4; ++i) report(i / 4.0);
  }));
  EXPECT_TRUE(runner.IsRunning());
  EXPECT_FALSE(runner.Start("second", [](const tracking::ProgressCallback&) {}));
  ASSERT_TRUE(finished.wait(5000));
  EXPECT_FALSE(on_gui_thread.load());
  EXPECT_FALSE(runner.IsRunning());
  ASSERT_EQ(progress.count(), 4);
  EXPECT_DOUBLE_EQ(progress.at(3).at(0).toDouble(), 1.0);
  const QList<QVariant> end = finished.takeFirst();
  EXPECT_TRUE(end.at(0).toBool());
  EXPECT_FALSE(end.at(1).toBool());
  EXPECT_TRUE(end.at(2).toString().isEmpty());
}

TEST(JobRunnerTest, CancelStopsTheJobAtItsNextCheck) {
  JobRunner runner;
  QSignalSpy finished(&runner, &JobRunner::finished);
  std::atomic<int> steps{0};
  ASSERT_TRUE(runner.Start("endless", [&](const tracking::ProgressCallback& report) {
    while (report(0.5)) {
      ++steps;
      QThread::msleep(1);
    }
  }));
  // Cancel once the job is surely running (bounded wait, not a timing assertion).
  for (int i = 0; i < 5000 && steps.load() == 0; ++i) QThread::msleep(1);
  ASSERT_GT(steps.load(), 0);
  runner.Cancel();
  ASSERT_TRUE(finished.wait(5000));
  const QList<QVariant> end = finished.takeFirst();
  EXPECT_FALSE(end.at(0).toBool());
  EXPECT_TRUE(end.at(1).toBool());
}

TEST(JobRunnerTest, AnExceptionBecomesTheErrorMessage) {
  JobRunner runner;
  QSignalSpy finished(&runner, &JobRunner::finished);
  ASSERT_TRUE(runner.Start("fails", [](const tracking::ProgressCallback&) {
    throw std::runtime_error("seq/frames.json: missing key 'length'");
  }));
  ASSERT_TRUE(finished.wait(5000));
  const QList<QVariant> end = finished.takeFirst();
  EXPECT_FALSE(end.at(0).toBool());
  EXPECT_FALSE(end.at(1).toBool());
  EXPECT_EQ(end.at(2).toString(), "seq/frames.json: missing key 'length'");
  // The runner is free again.
  EXPECT_TRUE(runner.Start("again", [](const tracking::ProgressCallback&) {}));
  ASSERT_TRUE(finished.wait(5000));
}

TEST(JobRunnerTest, DestroyingARunningJobCancelsAndWaits) {
  std::atomic<bool> returned{false};
  {
    JobRunner runner;
    ASSERT_TRUE(runner.Start("endless", [&](const tracking::ProgressCallback& report) {
      while (report(0.1)) QThread::msleep(1);
      returned = true;
    }));
    QThread::msleep(10);
  }
  EXPECT_TRUE(returned.load());
}

}  // namespace
}  // namespace rgbd::ui
