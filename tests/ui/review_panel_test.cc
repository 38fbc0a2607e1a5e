// The Review dock in the main window: runs the ground-truth checks on the
// job runner, lists the flags at their frames, feeds the open ones to the
// timeline (J / Shift+J), and keeps their statuses in the annotation file.
#include "ui/review_panel.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <QTreeWidget>
#include <cstdio>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "annotation/annotation_io.h"
#include "annotation/annotation_session.h"
#include "tests/test_support.h"
#include "tests/ui/ui_fixtures.h"
#include "tracking/io/vot_format.h"
#include "ui/annotation_controller.h"
#include "ui/frame_view.h"
#include "ui/job_runner.h"
#include "ui/key_map.h"
#include "ui/main_window.h"
#include "ui/sequence_controller.h"
#include "ui/timeline_controller.h"
#include "ui/timeline_strip.h"

namespace rgbd::ui {
namespace {

using annotation::FlagKind;
using annotation::FlagStatus;

constexpr int kFrames = 12;

// A VOT-RGBD sequence of 64x48 frames at 1.5 m whose 16x12 box moves right
// one pixel a frame, with two planted mistakes: frame 5 (index) is 26 px
// wide (a size spike, 1.625x), and frame 3 is tagged fully occluded although
// its ground truth has a box (an inconsistency).
std::filesystem::path WritePlantedVotSequence(const std::filesystem::path& parent) {
  const auto dir = parent / "planted";
  std::filesystem::create_directories(dir / "color");
  std::filesystem::create_directories(dir / "depth");
  std::ofstream(dir / "sequence") << "channels.color=color/%08d.jpg\n"
                                     "channels.depth=depth/%08d.png\n";
  std::vector<tracking::MaybeBox> truth;
  std::string occluded;
  for (int i = 0; i < kFrames; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%08d", i + 1);
    cv::imwrite((dir / "color" / (std::string(name) + ".jpg")).string(),
                cv::Mat(48, 64, CV_8UC3, cv::Scalar(30, 20 * i % 256, 200)));
    cv::imwrite((dir / "depth" / (std::string(name) + ".png")).string(),
                cv::Mat(48, 64, CV_16UC1, cv::Scalar(1500)));
    truth.push_back(tracking::Box{10.0 + i, 10, i == 5 ? 26.0 : 16.0, 12});
    occluded += i == 3 ? "1\n" : "0\n";
  }
  tracking::WriteVotGroundTruth(dir / "groundtruth.txt", truth);
  std::ofstream(dir / "full-occlusion.tag") << occluded;
  return dir;
}

class ReviewPanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    seq = WritePlantedVotSequence(dir.path());
    ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
    ASSERT_NE(window.annotation()->session(), nullptr);
    list = window.review()->list();
  }
  void RunChecks() {
    QSignalSpy finished(window.jobs(), &JobRunner::finished);
    ASSERT_TRUE(window.review()->RunChecks());
    ASSERT_TRUE(finished.count() == 1 || finished.wait(20000));
    QTest::qWait(10);  // the job's own finished() slot has run
  }
  // "frame kind status" of every row of the list.
  std::vector<std::string> Rows() const {
    std::vector<std::string> rows;
    for (int r = 0; r < list->topLevelItemCount(); ++r) {
      const QTreeWidgetItem* item = list->topLevelItem(r);
      rows.push_back((item->text(0) + " " + item->text(1) + " " + item->text(2)).toStdString());
    }
    return rows;
  }
  QPushButton* Button(const char* name) { return window.findChild<QPushButton*>(name); }
  int Index() const { return window.controller()->index(); }

  test::TempDir dir;
  std::filesystem::path seq;
  MainWindow window;
  QTreeWidget* list = nullptr;
};

TEST_F(ReviewPanelTest, ChecksListThePlantedMistakesAtTheirFramesAndJJumpsToThem) {
  EXPECT_FALSE(window.review()->dock()->isVisible());
  EXPECT_TRUE(window.timeline()->flagged().empty());
  // The menu action is in the key registry (remappable), and starts a job
  // the window shows progress for.
  const KeyMap::Entry* entry = window.keyMap()->Find("reviewGroundTruthAction");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(KeyMap::ToText(entry->defaults), "Ctrl+Shift+R");
  QSignalSpy started(window.review(), &ReviewPanel::jobStarted);
  QSignalSpy finished(window.jobs(), &JobRunner::finished);
  QTest::keyClick(window.frameView(), Qt::Key_R, Qt::ControlModifier | Qt::ShiftModifier);
  ASSERT_EQ(started.count(), 1);
  EXPECT_TRUE(started.at(0).at(0).toString().contains("planted"));
  ASSERT_TRUE(finished.count() == 1 || finished.wait(20000));
  QTest::qWait(10);
  EXPECT_TRUE(window.review()->dock()->isVisible());
  // Frames shown from 1: index 3 is "4", index 5 is "6".
  EXPECT_EQ(Rows(), (std::vector<std::string>{"4 inconsistent open", "6 size spike open"}));
  EXPECT_EQ(list->topLevelItem(1)->text(3).toStdString(),
            "width 1.62x the neighbours' median (26 vs 16)");
  EXPECT_EQ(window.timeline()->flagged(), (std::set<int>{3, 5}));
  EXPECT_EQ(window.review()->statusLabel()->text(), "Review: 2 open flag(s)");

  QTest::keyClick(window.frameView(), Qt::Key_J);
  EXPECT_EQ(Index(), 3);
  QTest::keyClick(window.frameView(), Qt::Key_J);
  EXPECT_EQ(Index(), 5);
  QTest::keyClick(window.frameView(), Qt::Key_J, Qt::ShiftModifier);
  EXPECT_EQ(Index(), 3);

  // Double-click and Enter on a row go to its frame (Enter does not accept
  // a proposal instead).
  window.controller()->SetIndex(0);
  const QRect second = list->visualItemRect(list->topLevelItem(1));
  ASSERT_TRUE(list->viewport()->rect().contains(second.center()))
      << second.y() << " in " << list->viewport()->height();
  // As a real double-click: a click, then the double-click event.
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, second.center());
  QTest::mouseDClick(list->viewport(), Qt::LeftButton, {}, second.center());
  EXPECT_EQ(Index(), 5);
  list->setFocus();
  list->setCurrentItem(list->topLevelItem(0));
  QTest::keyClick(list, Qt::Key_Return);
  EXPECT_EQ(Index(), 3);
}

TEST_F(ReviewPanelTest, DismissLeavesTheTimelineAndTheStatusesSurviveReopening) {
  RunChecks();
  ASSERT_EQ(list->topLevelItemCount(), 2);
  list->clearSelection();
  list->topLevelItem(1)->setSelected(true);  // the size spike at index 5
  EXPECT_TRUE(Button("reviewDismissButton")->isEnabled());
  QTest::mouseClick(Button("reviewDismissButton"), Qt::LeftButton);
  EXPECT_EQ(window.timeline()->flagged(), std::set<int>{3});
  EXPECT_EQ(Rows(), std::vector<std::string>{"4 inconsistent open"});
  EXPECT_EQ(window.review()->statusLabel()->text(), "Review: 1 open flag(s)");
  window.review()->SetShowAll(true);
  EXPECT_EQ(Rows(), (std::vector<std::string>{"4 inconsistent open", "6 size spike dismissed"}));
  // Resolve the other one from the full list.
  list->clearSelection();
  list->topLevelItem(0)->setSelected(true);
  QTest::mouseClick(Button("reviewResolveButton"), Qt::LeftButton);
  EXPECT_TRUE(window.timeline()->flagged().empty());
  EXPECT_EQ(window.review()->statusLabel()->text(), "Review: 0 open flag(s)");

  // Saved at once with the annotation (not left to a later Ctrl+S).
  EXPECT_FALSE(window.annotation()->IsDirty());
  const annotation::AnnotationFile saved =
      annotation::ReadAnnotationFile(window.annotation()->file());
  ASSERT_EQ(saved.flags.size(), 2u);
  EXPECT_EQ(saved.flags[0].status, FlagStatus::kResolved);
  EXPECT_EQ(saved.flags[1].status, FlagStatus::kDismissed);

  // Ctrl+S, another sequence, then this one again: the statuses are back.
  QTest::keyClick(window.frameView(), Qt::Key_S, Qt::ControlModifier);
  test::TempDir other;
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(WritePlantedVotSequence(other.path()).string())));
  EXPECT_TRUE(window.timeline()->flagged().empty());
  EXPECT_EQ(list->topLevelItemCount(), 0);
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
  const auto& flags = window.annotation()->session()->reviewFlags();
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_EQ(flags[0].frame, 3);
  EXPECT_EQ(flags[0].status, FlagStatus::kResolved);
  EXPECT_EQ(flags[1].frame, 5);
  EXPECT_EQ(flags[1].kind, FlagKind::kSizeSpike);
  EXPECT_EQ(flags[1].status, FlagStatus::kDismissed);

  // Reopen the spike, fix it, run again: the fixed spike is gone, the
  // resolved inconsistency (the tags still disagree) keeps its status.
  window.review()->SetStatus(1, FlagStatus::kOpen);
  EXPECT_EQ(window.timeline()->flagged(), std::set<int>{5});
  window.controller()->SetIndex(5);
  ASSERT_TRUE(window.annotation()->SetBox(tracking::Box{15, 10, 16, 12}));
  RunChecks();
  EXPECT_EQ(Rows(), std::vector<std::string>{"4 inconsistent resolved"});
  EXPECT_TRUE(window.timeline()->flagged().empty());
}

TEST_F(ReviewPanelTest, FramesChangedAfterTheChecksAreCountedUntilTheyRunAgain) {
  RunChecks();
  ASSERT_EQ(window.review()->statusLabel()->text(), "Review: 2 open flag(s)");
  QLabel* summary = window.findChild<QLabel*>("reviewSummary");
  ASSERT_NE(summary, nullptr);
  EXPECT_FALSE(summary->text().contains("changed since"));
  // Mend the size spike at frame 5 and nudge frame 7: two frames changed.
  window.controller()->SetIndex(5);
  ASSERT_TRUE(window.annotation()->SetBox(tracking::Box{15, 10, 16, 12}));
  window.controller()->SetIndex(7);
  ASSERT_TRUE(window.annotation()->Nudge(1, 0));
  EXPECT_EQ(window.review()->statusLabel()->text(),
            "Review: 2 open flag(s) · 2 frame(s) changed since the checks");
  EXPECT_TRUE(summary->text().contains("2 frame(s) changed since the checks ran"));
  // The same frame again: still two.
  ASSERT_TRUE(window.annotation()->Nudge(1, 0));
  EXPECT_TRUE(window.review()->statusLabel()->text().endsWith("2 frame(s) changed since the checks"));
  // A new run checks the mended frame: one flag left, nothing stale.
  RunChecks();
  EXPECT_EQ(Rows(), std::vector<std::string>{"4 inconsistent open"});
  EXPECT_EQ(window.review()->statusLabel()->text(), "Review: 1 open flag(s)");
  EXPECT_FALSE(summary->text().contains("changed since"));
}

TEST_F(ReviewPanelTest, WhileAnotherJobRunsTheChecksSayWhichAndStartNothing) {
  test::BusyJob busy(window.jobs(), "block");
  ASSERT_TRUE(busy.started());
  QSignalSpy failed(window.review(), &ReviewPanel::failed);
  QSignalSpy started(window.review(), &ReviewPanel::jobStarted);
  EXPECT_FALSE(window.review()->RunChecks());
  ASSERT_EQ(failed.count(), 1);
  EXPECT_EQ(failed.at(0).at(0).toString(), "Review ground truth");
  EXPECT_EQ(failed.at(0).at(1).toString(), "Another job is running (block).");
  EXPECT_EQ(started.count(), 0);
  ASSERT_TRUE(busy.Finish());
  // The refused run heard nothing of the other job's end.
  EXPECT_EQ(window.review()->list()->topLevelItemCount(), 0);
  RunChecks();
  EXPECT_EQ(Rows(), (std::vector<std::string>{"4 inconsistent open", "6 size spike open"}));
}

}  // namespace
}  // namespace rgbd::ui
