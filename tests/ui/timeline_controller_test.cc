// The timeline in the main window: in step with every edit and frame
// change, clicks that move the current frame, the jump keys, and the
// Interpolate and Import actions of the menus.
#include "ui/timeline_controller.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>

#include "annotation/annotation_session.h"
#include "annotation/export.h"
#include "tests/test_support.h"
#include "tests/ui/ui_fixtures.h"
#include "ui/annotation_controller.h"
#include "ui/frame_view.h"
#include "ui/main_window.h"
#include "ui/sequence_controller.h"
#include "ui/timeline_strip.h"

namespace rgbd::ui {
namespace {

using annotation::Provenance;
using annotation::TimelineState;
using annotation::Visibility;

class TimelineControllerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 8);
    ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
    session = window.annotation()->session();
    ASSERT_NE(session, nullptr);
  }
  QColor StripColor(int frame) {
    TimelineStrip* strip = window.timeline();
    return QColor(strip->grab().toImage().pixel(strip->XOf(frame),
                                                strip->StateBand().center().y() + 2));
  }
  void Key(Qt::Key key, Qt::KeyboardModifiers modifiers = {}) {
    QTest::keyClick(window.frameView(), key, modifiers);
  }
  int Index() const { return window.controller()->index(); }

  test::TempDir dir;
  std::filesystem::path seq;
  MainWindow window;
  annotation::AnnotationSession* session = nullptr;
};

TEST_F(TimelineControllerTest, TheStripFollowsEveryEditAndTheCurrentFrame) {
  TimelineStrip* strip = window.timeline();
  ASSERT_EQ(strip->length(), 8);
  // The ground truth: confirmed, frame 2 fully occluded.
  EXPECT_EQ(StripColor(1), TimelineStrip::ColorOf(TimelineState::kConfirmed));
  EXPECT_EQ(StripColor(2), TimelineStrip::ColorOf(TimelineState::kOccluded));
  ASSERT_TRUE(session->Clear(4, 7));
  EXPECT_EQ(StripColor(5), TimelineStrip::ColorOf(TimelineState::kUnreviewed));
  window.controller()->SetIndex(5);
  EXPECT_EQ(strip->current(), 5);
  Key(Qt::Key_O);  // out of view
  EXPECT_EQ(StripColor(4), TimelineStrip::ColorOf(TimelineState::kUnreviewed));
  window.controller()->SetIndex(3);
  EXPECT_EQ(StripColor(5), TimelineStrip::ColorOf(TimelineState::kAbsent));
  Key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(StripColor(5), TimelineStrip::ColorOf(TimelineState::kUnreviewed));
  // A click on the strip moves the current frame.
  QTest::mouseClick(strip, Qt::LeftButton, {}, QPoint(strip->XOf(6), strip->StateBand().center().y()));
  EXPECT_EQ(Index(), 6);
  EXPECT_EQ(strip->current(), 6);
  EXPECT_EQ(window.frameView()->editBox(), std::nullopt);
  // Another sequence replaces the strip's frames.
  const auto other = test::WriteTinyPtbSequence(dir.path(), "other", 5);
  window.timelineController()->SetFlagged({1});
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(other.string())));
  EXPECT_EQ(strip->length(), 5);
  EXPECT_TRUE(strip->flagged().empty());
}

TEST_F(TimelineControllerTest, KeysJumpToUnreviewedFlaggedAndKeyFrames) {
  ASSERT_TRUE(session->Clear(3, 3));
  ASSERT_TRUE(session->Clear(6, 6));
  Key(Qt::Key_U);
  EXPECT_EQ(Index(), 3);
  Key(Qt::Key_U);
  EXPECT_EQ(Index(), 6);
  Key(Qt::Key_U);  // none after: stays, and says so
  EXPECT_EQ(Index(), 6);
  EXPECT_TRUE(window.statusBar()->currentMessage().contains("No unreviewed frame after frame 7"))
      << window.statusBar()->currentMessage().toStdString();
  Key(Qt::Key_U, Qt::ShiftModifier);
  EXPECT_EQ(Index(), 3);

  Key(Qt::Key_J);
  EXPECT_EQ(Index(), 3);
  EXPECT_TRUE(window.statusBar()->currentMessage().contains("No frame is flagged"));
  window.timelineController()->SetFlagged({1, 5});
  EXPECT_EQ(window.timeline()->flagged(), (std::set<int>{1, 5}));
  Key(Qt::Key_J);
  EXPECT_EQ(Index(), 5);
  Key(Qt::Key_J, Qt::ShiftModifier);
  EXPECT_EQ(Index(), 1);

  Key(Qt::Key_K);  // keyframe at 1
  window.controller()->SetIndex(4);
  Key(Qt::Key_K);
  window.controller()->SetIndex(0);
  Key(Qt::Key_R);
  EXPECT_EQ(Index(), 1);
  Key(Qt::Key_R);
  EXPECT_EQ(Index(), 4);
  Key(Qt::Key_E);
  EXPECT_EQ(Index(), 1);
}

TEST_F(TimelineControllerTest, InterpolateBetweenKeyframesIsOneUndoAndNeverCrossesAnOcclusion) {
  // Keyframes on frames 0 and 4 (boxes at x 4 and 8); frame 2 is fully
  // occluded in the ground truth.
  Key(Qt::Key_K);
  window.controller()->SetIndex(4);
  Key(Qt::Key_K);
  ASSERT_TRUE(session->Clear(1, 1));
  ASSERT_TRUE(session->Clear(3, 3));
  window.controller()->SetIndex(1);
  const annotation::FrameAnnotation before = session->At(1);
  Key(Qt::Key_I);
  EXPECT_EQ(session->At(1), before);
  EXPECT_TRUE(window.statusBar()->currentMessage().contains("frame 3 is fully occluded"))
      << window.statusBar()->currentMessage().toStdString();

  ASSERT_TRUE(session->Clear(2, 2));
  Key(Qt::Key_I);
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(session->At(i).provenance, Provenance::kInterpolated) << i;
    ASSERT_TRUE(session->At(i).box.has_value());
    EXPECT_DOUBLE_EQ(session->At(i).box->x, 4.0 + i);
  }
  EXPECT_EQ(StripColor(2), TimelineStrip::ColorOf(TimelineState::kInterpolated));
  Key(Qt::Key_Z, Qt::ControlModifier);
  for (int i = 1; i <= 3; ++i) EXPECT_FALSE(session->At(i).IsAnnotated()) << i;
}

TEST_F(TimelineControllerTest, ImportReplacesTheAnnotationInOneUndoStep) {
  // The menu has an import for every export format.
  QMenu* imports = nullptr;
  for (QMenu* menu : window.menuBar()->findChildren<QMenu*>()) {
    if (menu->title() == "&Import Ground Truth") imports = menu;
  }
  ASSERT_NE(imports, nullptr);
  EXPECT_EQ(imports->actions().size(),
            static_cast<int>(annotation::AllGroundTruthFormats().size()));

  const auto out = dir.path() / "vot";
  ASSERT_TRUE(window.annotation()->Export(annotation::GroundTruthFormat::kVot, out));
  const annotation::AnnotationTrack exported = session->track();
  ASSERT_TRUE(session->Clear(0, 7));
  int changed = 0;
  ASSERT_TRUE(window.annotation()->Import(annotation::GroundTruthFormat::kVot, out, &changed))
      << window.annotation()->error().toStdString();
  EXPECT_EQ(changed, 8);
  EXPECT_EQ(session->track().Boxes(), exported.Boxes());
  EXPECT_EQ(session->At(2).visibility, Visibility::kFullyOccluded);
  EXPECT_EQ(StripColor(1), TimelineStrip::ColorOf(TimelineState::kConfirmed));
  Key(Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(session->track().CountAnnotated(), 0);
  // A folder without ground truth: a message naming the file, nothing changed.
  EXPECT_FALSE(window.annotation()->Import(annotation::GroundTruthFormat::kPtb,
                                           dir.path() / "nothing"));
  EXPECT_TRUE(window.annotation()->error().contains("nothing"))
      << window.annotation()->error().toStdString();
  EXPECT_EQ(session->track().CountAnnotated(), 0);
}

}  // namespace
}  // namespace rgbd::ui
