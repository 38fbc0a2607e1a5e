#include "ui/main_window.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include "tests/test_support.h"
#include "tests/ui/ui_fixtures.h"
#include "tracking/io/ptb_format.h"
#include "ui/annotation_controller.h"
#include "ui/frame_view.h"
#include "ui/job_runner.h"
#include "ui/key_map.h"
#include "ui/sequence_controller.h"
#include "ui/shortcuts_dialog.h"

namespace rgbd::ui {
namespace {

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 8);
  }
  test::TempDir dir;
  std::filesystem::path seq;
  MainWindow window;
};

TEST_F(MainWindowTest, OpensASequenceAndStepsWithCvatKeys) {
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
  auto* slider = window.findChild<QSlider*>("frameSlider");
  ASSERT_NE(slider, nullptr);
  EXPECT_EQ(slider->maximum(), 7);
  QTest::keyClick(&window, Qt::Key_F);
  QTest::keyClick(&window, Qt::Key_F);
  QTest::keyClick(&window, Qt::Key_F);
  QTest::keyClick(&window, Qt::Key_D);
  EXPECT_EQ(window.controller()->index(), 2);
  EXPECT_EQ(slider->value(), 2);
  // Keys keep working after a mouse click in the view.
  QTest::mouseClick(window.frameView(), Qt::LeftButton, {}, QPoint(50, 50));
  QTest::keyClick(window.frameView(), Qt::Key_F);
  EXPECT_EQ(window.controller()->index(), 3);
  QTest::keyClick(&window, Qt::Key_End);
  EXPECT_EQ(window.controller()->index(), 7);
  slider->setValue(1);
  EXPECT_EQ(window.controller()->index(), 1);
  EXPECT_TRUE(window.recentSequences().contains(QString::fromStdString(seq.string())));
}

// A drag of the slider never waits for a decode (SequenceController::Seek):
// the frame comes when read, and the handle stays where the hand put it.
TEST_F(MainWindowTest, DraggingTheSliderShowsTheFrameWithoutPullingTheHandleBack) {
  const auto long_seq = test::WriteTinyPtbSequence(dir.path(), "long", 200);
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(long_seq.string())));
  auto* slider = window.findChild<QSlider*>("frameSlider");
  ASSERT_NE(slider, nullptr);
  slider->setSliderDown(true);  // as a press on the handle does
  slider->setSliderPosition(120);
  slider->setSliderPosition(150);
  QTRY_COMPARE_WITH_TIMEOUT(window.controller()->index(), 150, 5000);
  EXPECT_EQ(slider->sliderPosition(), 150);
  slider->setSliderDown(false);
  EXPECT_EQ(slider->value(), 150);
  // Not dragged, a new value is shown at once.
  slider->setValue(190);
  EXPECT_EQ(window.controller()->index(), 190);
  QTest::keyClick(&window, Qt::Key_F);
  EXPECT_EQ(window.controller()->index(), 191);
  EXPECT_EQ(slider->value(), 191);
}

// Tracker ▸ Proposing Tracker: CSRT on a first run (the fewest corrections
// on the tune split), one checked entry per tracker, and the choice is
// remembered for the next window.
TEST_F(MainWindowTest, TheProposingTrackerIsChosenInTheMenuAndRemembered) {
  QSettings().remove("annotation/tracker");
  {
    MainWindow first;
    EXPECT_EQ(first.annotation()->trackerName(), "csrt");
    auto* csrt = first.findChild<QAction*>("proposer_csrt");
    auto* rgbdocc = first.findChild<QAction*>("proposer_rgbdocc");
    ASSERT_NE(csrt, nullptr);
    ASSERT_NE(rgbdocc, nullptr);
    EXPECT_TRUE(csrt->isChecked());
    EXPECT_FALSE(rgbdocc->isChecked());
    rgbdocc->trigger();
    EXPECT_EQ(first.annotation()->trackerName(), "rgbdocc");
    EXPECT_TRUE(rgbdocc->isChecked());
    EXPECT_FALSE(csrt->isChecked());
  }
  MainWindow second;
  EXPECT_EQ(second.annotation()->trackerName(), "rgbdocc");
  EXPECT_TRUE(second.findChild<QAction*>("proposer_rgbdocc")->isChecked());
  QSettings().remove("annotation/tracker");
}

TEST_F(MainWindowTest, ABadFolderShowsTheReadersMessageAndKeepsTheSequence) {
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
  window.controller()->SetIndex(4);
  const auto broken = dir.path() / "broken";
  std::filesystem::create_directories(broken);
  test::WriteFile(broken / "frames.json", "{\"length\": 3,");  // truncated JSON
  EXPECT_FALSE(window.OpenSequence(QString::fromStdString(broken.string())));
  auto* box = window.findChild<QMessageBox*>("errorBox");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains("frames.json")) << box->text().toStdString();
  box->close();
  EXPECT_EQ(window.controller()->length(), 8);
  EXPECT_EQ(window.controller()->index(), 4);
}

TEST_F(MainWindowTest, ViewModeKeysSwitchTheFrameView) {
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
  QTest::keyClick(&window, Qt::Key_2);
  EXPECT_EQ(window.frameView()->mode(), FrameView::Mode::kDepth);
  QTest::keyClick(&window, Qt::Key_4);
  EXPECT_EQ(window.frameView()->mode(), FrameView::Mode::kSideBySide);
  QTest::keyClick(&window, Qt::Key_1);
  EXPECT_EQ(window.frameView()->mode(), FrameView::Mode::kColor);
}

TEST_F(MainWindowTest, TheShortcutListNamesTheNavigationKeys) {
  ShortcutsDialog dialog(*window.keyMap());
  EXPECT_GE(dialog.rowCount(), 10);
}

TEST_F(MainWindowTest, GeneratesTheDemoOffTheGuiThreadAndOpensIt) {
  const QString demo = QString::fromStdString((dir.path() / "cache" / "demo").string());
  QSignalSpy finished(window.jobs(), &JobRunner::finished);
  window.OpenDemo(demo);
  ASSERT_TRUE(window.jobs()->IsRunning());
  ASSERT_TRUE(finished.wait(240000));
  EXPECT_TRUE(finished.at(0).at(0).toBool()) << finished.at(0).at(2).toString().toStdString();
  ASSERT_TRUE(window.controller()->IsOpen());
  EXPECT_GE(window.controller()->length(), 100);
  EXPECT_FALSE(window.controller()->sequence()->Info().ground_truth.empty());
  // The second time it opens at once, without rendering.
  MainWindow again;
  again.OpenDemo(demo);
  EXPECT_FALSE(again.jobs()->IsRunning());
  EXPECT_TRUE(again.controller()->IsOpen());
}

}  // namespace
}  // namespace rgbd::ui
