#include "ui/sequence_controller.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <filesystem>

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

}  // namespace
}  // namespace rgbd::ui
