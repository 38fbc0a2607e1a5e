#include "ui/sequence_controller.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <filesystem>
#include <vector>

#include "tests/test_support.h"
#include "tests/ui/ui_fixtures.h"

namespace rgbd::ui {
namespace {

TEST(SequenceControllerTest, OpensStepsAndClampsToTheSequence) {
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 6);
  SequenceController controller;
  QSignalSpy changed(&controller, &SequenceController::frameChanged);
  QString error;
  ASSERT_TRUE(controller.Open(QString::fromStdString(seq.string()), &error)) << error.toStdString();
  EXPECT_EQ(controller.length(), 6);
  ASSERT_TRUE(controller.frame());
  // Frame 0's colour encodes its index (see WriteTinyPtbSequence).
  EXPECT_EQ(controller.frame()->color.at<cv::Vec3b>(0, 0)[1], 0);
  controller.Step(1);
  controller.Step(1);
  EXPECT_EQ(controller.index(), 2);
  EXPECT_EQ(controller.frame()->color.at<cv::Vec3b>(0, 0)[1], 2 * 40);
  controller.Step(100);
  EXPECT_EQ(controller.index(), 5);
  controller.Step(-100);
  EXPECT_EQ(controller.index(), 0);
  EXPECT_EQ(changed.count(), 5);  // open + four moves
}

TEST(SequenceControllerTest, AFailedOpenKeepsTheCurrentSequence) {
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 3);
  SequenceController controller;
  QString error;
  ASSERT_TRUE(controller.Open(QString::fromStdString(seq.string()), &error));
  controller.SetIndex(2);
  const auto bad = dir.path() / "not_a_sequence";
  std::filesystem::create_directories(bad);
  EXPECT_FALSE(controller.Open(QString::fromStdString(bad.string()), &error));
  EXPECT_TRUE(error.contains("not_a_sequence")) << error.toStdString();
  EXPECT_EQ(controller.length(), 3);
  EXPECT_EQ(controller.index(), 2);
}

TEST(SequenceControllerTest, AMissingFrameFileIsReportedAndTheSequenceStaysOpen) {
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 4);
  // Removed before opening: the prefetcher would otherwise have read it already.
  const auto files = tracking::ReadSequenceInfo(seq).frames;
  std::filesystem::remove(files[3].color);
  SequenceController controller;
  QString error;
  ASSERT_TRUE(controller.Open(QString::fromStdString(seq.string()), &error));
  QSignalSpy failed(&controller, &SequenceController::frameFailed);
  controller.SetIndex(3);
  ASSERT_EQ(failed.count(), 1);
  EXPECT_TRUE(failed.at(0).at(1).toString().contains(
      QString::fromStdString(files[3].color.filename().string())));
  EXPECT_FALSE(controller.frame());
  controller.SetIndex(1);
  EXPECT_TRUE(controller.frame());
}

TEST(SequenceControllerTest, PlaysToTheEndAndStops) {
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 5);
  SequenceController controller;
  QString error;
  ASSERT_TRUE(controller.Open(QString::fromStdString(seq.string()), &error));
  QSignalSpy playing(&controller, &SequenceController::playingChanged);
  controller.SetPlaying(true);
  QTRY_COMPARE_WITH_TIMEOUT(controller.index(), 4, 3000);
  QTRY_VERIFY_WITH_TIMEOUT(!controller.playing(), 1000);
  EXPECT_EQ(playing.count(), 2);
}

// Frame i's colour has green 40 * i % 256 (WriteTinyPtbSequence).
int GreenOf(const SequenceController& controller) {
  return controller.frame()->color.at<cv::Vec3b>(0, 0)[1];
}

// 200 frames: a frame far from those shown is in no prefetch window, so the
// cache does not have it when Seek asks.
TEST(SequenceControllerTest, SeekReadsAFrameNotCachedOffTheGuiThreadThenShowsIt) {
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 200);
  SequenceController controller;
  QString error;
  ASSERT_TRUE(controller.Open(QString::fromStdString(seq.string()), &error));
  QSignalSpy changed(&controller, &SequenceController::frameChanged);
  ASSERT_FALSE(controller.sequence()->Cache().Contains(150));
  controller.Seek(150);
  // Not shown yet: the current frame stays until the worker has read it.
  EXPECT_TRUE(controller.seeking());
  EXPECT_EQ(controller.index(), 0);
  EXPECT_EQ(changed.count(), 0);
  QTRY_COMPARE_WITH_TIMEOUT(controller.index(), 150, 5000);
  EXPECT_FALSE(controller.seeking());
  EXPECT_EQ(changed.count(), 1);
  EXPECT_EQ(GreenOf(controller), 150 * 40 % 256);
  // A cached frame is shown at once, as SetIndex does.
  ASSERT_TRUE(controller.sequence()->Cache().Contains(0));
  controller.Seek(0);
  EXPECT_EQ(controller.index(), 0);
  EXPECT_FALSE(controller.seeking());
}

TEST(SequenceControllerTest, SeeksWhileOneReadsAreCoalescedIntoTheLatest) {
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 200);
  SequenceController controller;
  QString error;
  ASSERT_TRUE(controller.Open(QString::fromStdString(seq.string()), &error));
  std::vector<int> shown;
  QObject::connect(&controller, &SequenceController::frameChanged,
                   [&shown](int index) { shown.push_back(index); });
  controller.Seek(100);  // read by the worker
  for (int i = 101; i <= 140; ++i) controller.Seek(i);  // while it reads
  QTRY_VERIFY_WITH_TIMEOUT(!controller.seeking(), 5000);
  EXPECT_EQ(controller.index(), 140);
  EXPECT_EQ(GreenOf(controller), 140 * 40 % 256);
  // At most the frame being read and the latest asked for; none in between
  // (unless the prefetcher had it, when it is shown at once).
  ASSERT_FALSE(shown.empty());
  EXPECT_LE(shown.size(), 2u);
  EXPECT_EQ(shown.back(), 140);
  if (shown.size() == 2) {
    EXPECT_EQ(shown.front(), 100);
  }
}

TEST(SequenceControllerTest, SetIndexWinsOverASeekStillReading) {
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 200);
  SequenceController controller;
  QString error;
  ASSERT_TRUE(controller.Open(QString::fromStdString(seq.string()), &error));
  controller.Seek(180);
  ASSERT_TRUE(controller.seeking());
  controller.SetIndex(3);
  EXPECT_FALSE(controller.seeking());
  EXPECT_EQ(controller.index(), 3);
  // The worker's frame arrives and is not shown.
  QTRY_VERIFY_WITH_TIMEOUT(controller.sequence()->Cache().Contains(180), 5000);
  QTest::qWait(50);
  EXPECT_EQ(controller.index(), 3);
  EXPECT_EQ(GreenOf(controller), 3 * 40);
}

TEST(SequenceControllerTest, OpeningOrClosingWhileASeekReadsIsSafe) {
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 200);
  const auto other = test::WriteTinyPtbSequence(dir.path(), "other", 4);
  SequenceController controller;
  QString error;
  ASSERT_TRUE(controller.Open(QString::fromStdString(seq.string()), &error));
  controller.Seek(190);
  ASSERT_TRUE(controller.Open(QString::fromStdString(other.string()), &error));
  EXPECT_FALSE(controller.seeking());
  QTest::qWait(50);  // the stopped seek's finish must not reach the new sequence
  EXPECT_EQ(controller.length(), 4);
  EXPECT_EQ(controller.index(), 0);
  ASSERT_TRUE(controller.Open(QString::fromStdString(seq.string()), &error));
  controller.Seek(170);
  controller.Close();
  QTest::qWait(50);
  EXPECT_FALSE(controller.IsOpen());
  EXPECT_EQ(controller.index(), 0);
}

TEST(SequenceControllerTest, SeekToAFrameThatCannotBeReadReportsIt) {
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 200);
  std::filesystem::remove(tracking::ReadSequenceInfo(seq).frames[160].color);
  SequenceController controller;
  QString error;
  ASSERT_TRUE(controller.Open(QString::fromStdString(seq.string()), &error));
  QSignalSpy failed(&controller, &SequenceController::frameFailed);
  controller.Seek(160);
  QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
  EXPECT_EQ(controller.index(), 160);
  EXPECT_FALSE(controller.frame());
  EXPECT_FALSE(controller.seeking());
}

}  // namespace
}  // namespace rgbd::ui
