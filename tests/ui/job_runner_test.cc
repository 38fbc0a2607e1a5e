#include "ui/job_runner.h"

#include <gtest/gtest.h>

#include <QObject>
#include <QSignalSpy>
#include <QString>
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

TEST(JobRunnerTest, StartIfIdleRefusesWhileAJobRunsAndTellsEachCallerOfItsOwnEnd) {
  JobRunner runner;
  QObject context;
  QSignalSpy finished(&runner, &JobRunner::finished);
  std::atomic<bool> release{false};
  std::atomic<bool> second_ran{false};
  struct End {
    int calls = 0;
    bool ok = false;
    QString error;
  };
  End first_end;
  End second_end;
  End third_end;
  const auto record = [](End* end) {
    return [end](bool ok, bool /*cancelled*/, const QString& error) {
      ++end->calls;
      end->ok = ok;
      end->error = error;
    };
  };
  QString why;
  ASSERT_TRUE(runner.StartIfIdle(
      "first",
      [&](const tracking::ProgressCallback&) {
        while (!release.load()) QThread::msleep(1);
      },
      &context, record(&first_end), &why));
  EXPECT_TRUE(why.isEmpty());
  // Refused while "first" runs: nothing starts, and the reason names it.
  EXPECT_FALSE(runner.StartIfIdle(
      "second", [&](const tracking::ProgressCallback&) { second_ran = true; }, &context,
      record(&second_end), &why));
  EXPECT_EQ(why, "Another job is running (first).");
  EXPECT_EQ(runner.name(), "first");
  release = true;
  ASSERT_TRUE(finished.wait(5000));
  EXPECT_EQ(first_end.calls, 1);
  EXPECT_TRUE(first_end.ok);
  EXPECT_EQ(second_end.calls, 0);
  EXPECT_FALSE(second_ran.load());

  // Idle again: it runs, and only the new caller hears of this end.
  ASSERT_TRUE(runner.StartIfIdle(
      "third",
      [](const tracking::ProgressCallback&) { throw std::runtime_error("no frames"); },
      &context, record(&third_end)));
  ASSERT_TRUE(finished.wait(5000));
  EXPECT_EQ(third_end.calls, 1);
  EXPECT_FALSE(third_end.ok);
  EXPECT_EQ(third_end.error, "no frames");
  EXPECT_EQ(first_end.calls, 1);
  EXPECT_EQ(second_end.calls, 0);
}

TEST(JobRunnerTest, StartIfIdleDoesNotCallBackADestroyedContext) {
  JobRunner runner;
  QSignalSpy finished(&runner, &JobRunner::finished);
  std::atomic<bool> release{false};
  int calls = 0;
  {
    QObject context;
    ASSERT_TRUE(runner.StartIfIdle(
        "outlived",
        [&](const tracking::ProgressCallback&) {
          while (!release.load()) QThread::msleep(1);
        },
        &context, [&calls](bool, bool, const QString&) { ++calls; }));
  }
  release = true;
  ASSERT_TRUE(finished.wait(5000));
  EXPECT_EQ(calls, 0);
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
