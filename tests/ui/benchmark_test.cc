// Tracker ▸ Benchmark… through the real main window: a two-sequence dataset
// and results folder written here, the real EvalJob on the JobRunner, the
// HTML report with a section a tracker, the (injected) opener, the Failures
// dock's link to a tracker's section, and a bad results file.
#include <QAction>
#include <QCheckBox>
#include <QDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QUrl>
#include <filesystem>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/ui/ui_fixtures.h"
#include "tracking/io/dataset.h"
#include "tracking/io/ptb_format.h"
#include "ui/benchmark_runner.h"
#include "ui/failure_inspector.h"
#include "ui/html_report.h"
#include "ui/job_runner.h"
#include "ui/main_window.h"
#include "ui/results_model.h"

namespace rgbd::ui {
namespace {

using tracking::Box;
using tracking::TrackResult;

// The tiny sequence's ground truth {4 + i, 5, 10, 8} moved by (dx, dy); no
// box on frame 2, where the target is absent.
std::vector<TrackResult> Shifted(int frames, double dx, double dy) {
  std::vector<TrackResult> r(frames);
  for (int i = 0; i < frames; ++i) {
    if (i != 2) r[i].box = Box{4.0 + i + dx, 5 + dy, 10, 8};
  }
  return r;
}

std::string Str(const QString& s) { return s.toStdString(); }
QString Q(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

class BenchmarkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window.resize(1200, 900);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    window.benchmark()->SetUrlOpener([this](const QUrl& url) {
      opened.push_back(url);
      return true;
    });
    // A dataset of two sequences with a manifest, and RESDIR/<tracker>/<seq>.txt.
    dataset = dir / "dataset";
    results = dir / "res";
    test::WriteTinyPtbSequence(dataset, "tiny", 8);
    test::WriteTinyPtbSequence(dataset, "other", 6);
    tracking::WriteManifest(
        dataset / "manifest.json",
        {{"tiny", {"rigid", "occlusion"}}, {"other", {"human", "no_occlusion"}}});
    for (const char* tracker : {"kcf", "csrt"}) {
      std::filesystem::create_directories(results / tracker);
    }
    tracking::WritePtbResults(results / "kcf" / "tiny.txt", Shifted(8, -1, -1));
    tracking::WritePtbResults(results / "kcf" / "other.txt", Shifted(6, 6, 0));
    tracking::WritePtbResults(results / "csrt" / "tiny.txt", Shifted(8, 1, 1));
    tracking::WritePtbResults(results / "csrt" / "other.txt", Shifted(6, 0, 0));
    report = dir / "report";
  }
  FailureInspector* inspector() { return window.inspector(); }
  void OpenTinyWithResults() {
    ASSERT_TRUE(window.OpenSequence(Q(dataset / "tiny")));
    ASSERT_EQ(inspector()->LoadFiles(
                  {Q(results / "kcf" / "tiny.txt"), Q(results / "csrt" / "tiny.txt")}),
              2);
  }

  test::TempDir dir;
  std::filesystem::path dataset, results, report;
  std::vector<QUrl> opened;
  MainWindow window;
};

TEST_F(BenchmarkTest, TheActionEvaluatesTheDatasetWritesTheReportAndOpensIt) {
  OpenTinyWithResults();
  QSignalSpy written(window.benchmark(), &BenchmarkRunner::reportWritten);
  QSignalSpy finished(window.jobs(), &JobRunner::finished);
  // Tracker ▸ Benchmark… (Ctrl+B): the dialog proposes the dataset (the open
  // sequence's parent has a manifest) and RESDIR (the loaded files').
  bool answered = false;
  QString proposed_dataset, proposed_results;
  std::function<void()> answer = [&] {
    auto* dialog = window.findChild<QDialog*>("benchmarkDialog");
    if (!dialog || !dialog->isVisible()) {
      QTimer::singleShot(20, answer);
      return;
    }
    proposed_dataset = dialog->findChild<QLineEdit*>("benchmarkDataset")->text();
    proposed_results = dialog->findChild<QLineEdit*>("benchmarkResults")->text();
    dialog->findChild<QLineEdit*>("benchmarkReport")->setText(Q(report));
    answered = true;
    dialog->accept();
  };
  QTimer::singleShot(0, answer);
  QAction* action = window.findChild<QAction*>("benchmarkAction");
  ASSERT_NE(action, nullptr);
  EXPECT_EQ(action->shortcut(), QKeySequence("Ctrl+B"));
  QTest::keyClick(&window, Qt::Key_B, Qt::ControlModifier);
  ASSERT_TRUE(answered);
  EXPECT_EQ(Str(proposed_dataset),
            std::filesystem::absolute(dataset).lexically_normal().string());
  EXPECT_EQ(Str(proposed_results),
            std::filesystem::absolute(results).lexically_normal().string());
  EXPECT_TRUE(window.jobs()->IsRunning());  // off the GUI thread
  ASSERT_TRUE(written.count() > 0 || written.wait(60000));
  ASSERT_EQ(finished.count(), 1);
  EXPECT_TRUE(finished.at(0).at(0).toBool()) << Str(finished.at(0).at(2).toString());

  const auto index = report / "index.html";
  ASSERT_TRUE(std::filesystem::exists(index));
  const std::string html = test::ReadFile(index);
  EXPECT_NE(html.find("id=\"tracker-kcf\""), std::string::npos);
  EXPECT_NE(html.find("id=\"tracker-csrt\""), std::string::npos);
  EXPECT_NE(html.find(">other<"),
            std::string::npos);  // the whole dataset, not the open sequence
  EXPECT_EQ(Str(window.benchmark()->reportIndex()), index.string());
  ASSERT_EQ(opened.size(), 1u);
  EXPECT_EQ(opened[0], QUrl::fromLocalFile(Q(index)));
}

TEST_F(BenchmarkTest,
       TheLoadedResultsAloneAreStagedAndTheDockLinksEachTrackerToItsSection) {
  // A sequence outside any dataset, results from anywhere (one from the GUI,
  // never saved, with a space in its name).
  const auto seq = test::WriteTinyPtbSequence(dir / "loose", "tiny", 8);
  ASSERT_TRUE(window.OpenSequence(Q(seq)));
  const auto kcf = dir / "kcf_tiny.txt";
  tracking::WritePtbResults(kcf, Shifted(8, -1, -1));
  ASSERT_EQ(inspector()->LoadFiles({Q(kcf)}), 1);
  inspector()->model()->Add("my tracker", Shifted(8, 2, 0));
  ASSERT_EQ(inspector()->model()->size(), 2);
  EXPECT_TRUE(window.benchmark()->SuggestedRequest().dataset_dir.isEmpty());

  QSignalSpy written(window.benchmark(), &BenchmarkRunner::reportWritten);
  ASSERT_TRUE(window.benchmark()->Start({QString(), QString(), Q(report), false}));
  ASSERT_TRUE(written.wait(60000));
  const std::string html = test::ReadFile(report / "index.html");
  EXPECT_NE(html.find("id=\"tracker-kcf\""), std::string::npos);
  EXPECT_NE(html.find("id=\"tracker-my_20tracker\""), std::string::npos);
  ASSERT_EQ(opened.size(), 1u);
  EXPECT_EQ(opened[0], QUrl::fromLocalFile(Q(report / "index.html")));

  // The Failures dock: a link to the chosen tracker's section.
  QLabel* link = inspector()->reportLabel();
  ASSERT_NE(link, nullptr);
  EXPECT_FALSE(link->isHidden());
  inspector()->SetTracker(0);
  QUrl expected = QUrl::fromLocalFile(Q(report / "index.html"));
  expected.setFragment("tracker-kcf");
  EXPECT_EQ(inspector()->ReportLink(0), expected);
  EXPECT_TRUE(link->text().contains("index.html#tracker-kcf")) << Str(link->text());
  inspector()->SetTracker(1);
  EXPECT_TRUE(link->text().contains("index.html#tracker-my_20tracker"))
      << Str(link->text());
  // Clicking it opens that section with the window's opener.
  emit link->linkActivated(inspector()->ReportLink(1).toString(QUrl::FullyEncoded));
  ASSERT_EQ(opened.size(), 2u);
  EXPECT_EQ(opened[1].fragment(), "tracker-my_20tracker");
  EXPECT_EQ(opened[1].toLocalFile(), Q(report / "index.html"));
}

TEST_F(BenchmarkTest, ABadResultsFileIsAnErrorNamingItAndOpensNothing) {
  OpenTinyWithResults();
  const auto bad = results / "csrt" / "other.txt";
  test::WriteFile(bad, "4,5,14,13,0\n5,5,15,13,0\n6,5,x,13,0\n");
  QSignalSpy finished(window.jobs(), &JobRunner::finished);
  QSignalSpy failed(window.benchmark(), &BenchmarkRunner::failed);
  ASSERT_TRUE(window.benchmark()->Start({Q(dataset), Q(results), Q(report), false}));
  ASSERT_TRUE(finished.wait(60000));
  ASSERT_EQ(failed.count(), 1);
  auto* box = window.findChild<QMessageBox*>("errorBox");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains(Q(bad) + ":3")) << Str(box->text());
  box->close();
  EXPECT_TRUE(opened.empty());
  EXPECT_FALSE(std::filesystem::exists(report / "index.html"));
  EXPECT_TRUE(window.benchmark()->reportIndex().isEmpty());
  EXPECT_TRUE(inspector()->reportLabel()->isHidden());

  // A results folder that does not exist: said at once, naming it.
  failed.clear();
  const auto nowhere = dir / "nowhere";
  EXPECT_FALSE(window.benchmark()->Start({Q(dataset), Q(nowhere), Q(report), false}));
  ASSERT_EQ(failed.count(), 1);
  EXPECT_TRUE(failed.at(0).at(1).toString().contains(Q(nowhere)))
      << Str(failed.at(0).at(1).toString());
  EXPECT_FALSE(window.jobs()->IsRunning());
}

// Issue 15: a dataset whose sequence folders are symlinks to folders outside
// it is refused by the job, the message naming the link and saying how to
// allow it; the dialog's "Read sequences linked from outside the dataset"
// (unticked by default) reads it.
TEST_F(BenchmarkTest, SequencesLinkedFromOutsideTheDatasetNeedTheDialogsBox) {
  const auto linked = dir / "linked";
  std::filesystem::create_directories(linked);
  for (const char* name : {"tiny", "other"}) {
    std::filesystem::create_directory_symlink(dataset / name, linked / name);
  }
  tracking::WriteManifest(linked / "manifest.json",
                          {{"tiny", {"rigid"}}, {"other", {"human"}}});
  QSignalSpy finished(window.jobs(), &JobRunner::finished);
  QSignalSpy failed(window.benchmark(), &BenchmarkRunner::failed);
  ASSERT_TRUE(window.benchmark()->Start({Q(linked), Q(results), Q(report), false}));
  ASSERT_TRUE(finished.wait(60000));
  ASSERT_EQ(failed.count(), 1);
  const QString text = failed.at(0).at(1).toString();
  EXPECT_TRUE(text.contains(Q(linked / "tiny") + ": a symlink to")) << Str(text);
  EXPECT_TRUE(text.contains("outside the dataset folder " + Q(linked))) << Str(text);
  EXPECT_TRUE(text.contains("tick “Read sequences linked from outside the dataset”"))
      << Str(text);
  if (auto* box = window.findChild<QMessageBox*>("errorBox")) box->close();
  EXPECT_FALSE(std::filesystem::exists(report / "index.html"));

  QSignalSpy written(window.benchmark(), &BenchmarkRunner::reportWritten);
  bool answered = false;
  bool ticked_by_default = true;
  std::function<void()> answer = [&] {
    auto* dialog = window.findChild<QDialog*>("benchmarkDialog");
    if (!dialog || !dialog->isVisible()) {
      QTimer::singleShot(20, answer);
      return;
    }
    dialog->findChild<QLineEdit*>("benchmarkDataset")->setText(Q(linked));
    dialog->findChild<QLineEdit*>("benchmarkResults")->setText(Q(results));
    dialog->findChild<QLineEdit*>("benchmarkReport")->setText(Q(report));
    auto* follow = dialog->findChild<QCheckBox*>("benchmarkFollowLinks");
    if (follow) {
      ticked_by_default = follow->isChecked();
      follow->setChecked(true);
    }
    answered = true;
    dialog->accept();
  };
  QTimer::singleShot(0, answer);
  QTest::keyClick(&window, Qt::Key_B, Qt::ControlModifier);
  ASSERT_TRUE(answered);
  EXPECT_FALSE(ticked_by_default);
  ASSERT_TRUE(written.count() > 0 || written.wait(60000));
  EXPECT_TRUE(std::filesystem::exists(report / "index.html"));
  EXPECT_EQ(failed.count(), 1);
}

TEST_F(BenchmarkTest, WithoutResultsOrGroundTruthNothingStarts) {
  QSignalSpy failed(window.benchmark(), &BenchmarkRunner::failed);
  EXPECT_FALSE(window.benchmark()->Start({}));  // no sequence
  ASSERT_TRUE(window.OpenSequence(Q(dataset / "tiny")));
  EXPECT_FALSE(window.benchmark()->Start({}));  // no results loaded
  ASSERT_EQ(failed.count(), 2);
  EXPECT_TRUE(failed.at(1).at(1).toString().startsWith("No results loaded"));
  EXPECT_FALSE(window.jobs()->IsRunning());
}

}  // namespace
}  // namespace rgbd::ui
