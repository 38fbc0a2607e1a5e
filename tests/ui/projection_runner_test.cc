// Annotate ▸ Project from Camera Poses… through the real main window: a
// synthetic static target seen by a moving camera, its exact poses as a TUM
// trajectory beside the sequence, boxes drawn on keyframes, the real
// RunProjectJob on the JobRunner; the boxes against the exact ground truth,
// the drawn and corrected frames kept, one undo step, the Review dock's
// flags, and the errors.
#include "ui/projection_runner.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDockWidget>
#include <QLineEdit>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "annotation/annotation_session.h"
#include "tests/test_support.h"
#include "tests/tracking/project/project_fixtures.h"
#include "tracking/io/sequence_info.h"
#include "tracking/synth/synth_scene.h"
#include "ui/annotation_controller.h"
#include "ui/job_runner.h"
#include "ui/main_window.h"
#include "ui/review_panel.h"
#include "ui/sequence_controller.h"

namespace rgbd::ui {
namespace {

using annotation::Provenance;
using tracking::Box;

std::string Str(const QString& s) { return s.toStdString(); }
QString Q(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

constexpr int kFrames = 40;
constexpr double kLag = 0.040;

class ProjectionRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window.resize(1280, 860);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    const tracking::SynthSpec spec = tracking::testing::StaticTargetSpec(kFrames);
    seq = dir / "static_box";
    ASSERT_TRUE(tracking::WriteSynthSequence(spec, seq));
    // The poses on the frames' own clock, stamped 40 ms late.
    tracking::testing::WriteTumTrajectory(
        tracking::SynthScene(spec), kLag, seq / "poses.txt", 0.0);
    truth = tracking::ReadSequenceInfo(seq).ground_truth;
    ASSERT_EQ(truth.size(), static_cast<std::size_t>(kFrames));
    ASSERT_TRUE(window.OpenSequence(Q(seq)));
    ASSERT_NE(session(), nullptr);
    // The annotation started from the sequence's ground truth: start afresh,
    // as a person annotating a new recording does.
    session()->Clear(0, kFrames - 1);
  }
  annotation::AnnotationSession* session() { return window.annotation()->session(); }
  ProjectionRunner* runner() { return window.projection(); }
  // A box drawn on frame `frame` and marked a keyframe, through the controller.
  void DrawKeyframe(int frame, const Box& box) {
    window.controller()->SetIndex(frame);
    ASSERT_TRUE(window.annotation()->SetBox(box));
    ASSERT_TRUE(window.annotation()->ToggleKeyframe());
  }

  test::TempDir dir;
  std::filesystem::path seq;
  std::vector<tracking::MaybeBox> truth;
  MainWindow window;
};

TEST_F(ProjectionRunnerTest, TheActionProjectsTheKeyframesBoxesIntoEveryFrame) {
  // Three drawn boxes from the three stretches of the camera's slide, and a
  // person's correction on frame 30 (not a keyframe) that must survive.
  for (int frame : {0, 19, 33}) {
    ASSERT_TRUE(truth[frame]) << frame;
    DrawKeyframe(frame, *truth[frame]);
  }
  ASSERT_TRUE(truth[30]);
  const Box corrected{truth[30]->x + 3, truth[30]->y, truth[30]->w, truth[30]->h};
  window.controller()->SetIndex(30);
  ASSERT_TRUE(window.annotation()->SetBox(corrected));
  EXPECT_EQ(runner()->ReferenceBoxes().size(), 3u);
  EXPECT_EQ(Str(runner()->SuggestedPoses()),
            (seq / "poses.txt").lexically_normal().string());
  const std::string undo_before = session()->UndoLabel();

  QSignalSpy projected(runner(), &ProjectionRunner::projected);
  QSignalSpy finished(window.jobs(), &JobRunner::finished);
  bool answered = false;
  QString proposed;
  std::function<void()> answer = [&] {
    auto* dialog = window.findChild<QDialog*>("projectDialog");
    if (!dialog || !dialog->isVisible()) {
      QTimer::singleShot(20, answer);
      return;
    }
    proposed = dialog->findChild<QLineEdit*>("projectPoses")->text();
    answered = true;
    dialog->accept();  // the suggested poses, the offset estimated
  };
  QTimer::singleShot(0, answer);
  QAction* action = window.findChild<QAction*>("projectAction");
  ASSERT_NE(action, nullptr);
  EXPECT_EQ(action->shortcut(), QKeySequence("Ctrl+Shift+P"));
  // The window has the keys (under xvfb-run there is no window manager to
  // activate it).
  QApplication::setActiveWindow(&window);
  QTest::keyClick(&window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
  ASSERT_TRUE(answered);
  EXPECT_EQ(Str(proposed), (seq / "poses.txt").lexically_normal().string());
  EXPECT_TRUE(window.jobs()->IsRunning());  // off the GUI thread
  ASSERT_TRUE(projected.count() > 0 || projected.wait(120000));
  ASSERT_EQ(finished.count(), 1);
  EXPECT_TRUE(finished.at(0).at(0).toBool()) << Str(finished.at(0).at(2).toString());

  ASSERT_TRUE(runner()->lastResult());
  const tracking::ProjectJobResult& result = *runner()->lastResult();
  ASSERT_TRUE(result.estimate);
  EXPECT_NEAR(result.time_offset_s, kLag, 0.005);
  // The drawn keyframes and the correction are kept; the other frames are
  // the projection's, unreviewed.
  for (int frame : {0, 19, 33}) {
    EXPECT_EQ(session()->At(frame).provenance, Provenance::kManual) << frame;
    EXPECT_TRUE(session()->At(frame).keyframe) << frame;
    EXPECT_EQ(*session()->At(frame).box, *truth[frame]) << frame;
  }
  EXPECT_EQ(*session()->At(30).box, corrected);
  EXPECT_EQ(session()->At(30).provenance, Provenance::kManual);
  int visible = 0, good = 0, presence_differs = 0;
  double sum_iou = 0.0;
  for (int i = 0; i < kFrames; ++i) {
    if (i == 0 || i == 19 || i == 30 || i == 33) continue;
    const annotation::FrameAnnotation& a = session()->At(i);
    EXPECT_EQ(a.provenance, Provenance::kUnreviewedProposal) << i;
    if (truth[i]) ++visible;
    if (truth[i].has_value() != a.box.has_value()) ++presence_differs;
    if (truth[i] && a.box) {
      const double iou = tracking::Iou(*truth[i], *a.box);
      sum_iou += iou;
      good += iou >= 0.9 ? 1 : 0;
    }
  }
  std::printf(
      "GUI projection: offset %.4f s, IoU >= 0.9 on %d of %d visible frames, mean IoU "
      "%.3f, presence differs on %d, %d flag(s)\n",
      result.time_offset_s,
      good,
      visible,
      visible > 0 ? sum_iou / visible : 0.0,
      presence_differs,
      projected.at(0).at(1).toInt());
  ASSERT_GT(visible, 25);
  EXPECT_GE(good, std::ceil(0.95 * visible));
  EXPECT_EQ(presence_differs, 0);
  EXPECT_EQ(projected.at(0).at(0).toInt(), kFrames - 4);

  // The Review dock holds the projection's flags (the scene's camera slides
  // fast through the middle of its path).
  const int flags = projected.at(0).at(1).toInt();
  EXPECT_EQ(static_cast<int>(session()->reviewFlags().size()), flags);
  for (const annotation::ReviewFlag& f : session()->reviewFlags()) {
    EXPECT_TRUE(annotation::ProjectionFlagKinds().count(f.kind)) << f.message;
  }
  if (flags > 0) {
    EXPECT_TRUE(window.review()->dock()->isVisible());
  }
  if (const char* shot = std::getenv("RGBD_PROJECTION_SCREENSHOT")) {
    window.controller()->SetIndex(25);
    QTest::qWait(200);
    window.grab().save(shot);
  }

  // One undo step, journaled: undone, the frames are as before.
  EXPECT_EQ(session()->UndoLabel().rfind("Project from camera poses", 0), 0u)
      << session()->UndoLabel();
  EXPECT_TRUE(annotation::HasJournal(session()->file()) || !session()->IsDirty());
  ASSERT_TRUE(window.annotation()->Undo());
  EXPECT_EQ(session()->UndoLabel(), undo_before);
  EXPECT_FALSE(session()->At(5).IsAnnotated());
  EXPECT_EQ(*session()->At(30).box, corrected);
  ASSERT_TRUE(window.annotation()->Redo());
  EXPECT_EQ(session()->At(5).provenance, Provenance::kUnreviewedProposal);
}

TEST_F(ProjectionRunnerTest, WithoutUsableKeyframesOrPosesNothingStarts) {
  QSignalSpy failed(runner(), &ProjectionRunner::failed);
  const ProjectionRunner::Request request{Q(seq / "poses.txt"), std::nullopt, 0.0};
  EXPECT_FALSE(runner()->Start(request));  // no keyframe
  ASSERT_EQ(failed.count(), 1);
  EXPECT_TRUE(failed.at(0).at(1).toString().contains("keyframe"))
      << Str(failed.at(0).at(1).toString());
  for (int frame : {0, 10, 19, 33}) DrawKeyframe(frame, *truth[frame]);
  EXPECT_FALSE(runner()->Start(request));  // four
  ASSERT_EQ(failed.count(), 2);
  EXPECT_TRUE(
      failed.at(1).at(1).toString().contains("there are 4 (frames 1, 11, 20, 34)"))
      << Str(failed.at(1).at(1).toString());
  window.controller()->SetIndex(10);
  ASSERT_TRUE(window.annotation()->ToggleKeyframe());
  EXPECT_FALSE(runner()->Start({Q(dir / "nowhere.txt"), std::nullopt, 0.0}));
  ASSERT_EQ(failed.count(), 3);
  EXPECT_TRUE(failed.at(2).at(1).toString().contains(Q(dir / "nowhere.txt")));
  EXPECT_FALSE(window.jobs()->IsRunning());
}

TEST_F(ProjectionRunnerTest, ABadPosesFileIsAnErrorNamingItAndChangesNothing) {
  for (int frame : {0, 19}) DrawKeyframe(frame, *truth[frame]);
  const auto bad = dir / "bad_poses.txt";
  test::WriteFile(
      bad, "# timestamp tx ty tz qx qy qz qw\n0.0 0 0 0 0 0 0 1\n0.1 0 0 x 0 0 0 1\n");
  const annotation::AnnotationTrack before = session()->track();
  QSignalSpy finished(window.jobs(), &JobRunner::finished);
  QSignalSpy failed(runner(), &ProjectionRunner::failed);
  ASSERT_TRUE(runner()->Start({Q(bad), std::nullopt, 0.0}));
  ASSERT_TRUE(finished.wait(60000));
  ASSERT_EQ(failed.count(), 1);
  auto* box = window.findChild<QMessageBox*>("errorBox");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains(Q(bad) + ":3")) << Str(box->text());
  EXPECT_TRUE(box->text().contains("unchanged")) << Str(box->text());
  box->close();
  EXPECT_EQ(session()->track(), before);
  EXPECT_FALSE(runner()->lastResult());

  // A keyframe box on a frame the trajectory does not reach: the job says
  // which frame has no pose, naming the sequence.
  test::WriteFile(dir / "short.txt", "5.0 0 0 0 0 0 0 1\n5.03 0 0 0 0 0 0 1\n");
  failed.clear();
  ASSERT_TRUE(runner()->Start({Q(dir / "short.txt"), 0.0, 0.0}));
  ASSERT_TRUE(finished.wait(60000));
  ASSERT_EQ(failed.count(), 1);
  EXPECT_TRUE(failed.at(0).at(1).toString().contains("has no camera pose"))
      << Str(failed.at(0).at(1).toString());
  EXPECT_TRUE(failed.at(0).at(1).toString().contains(Q(seq)))
      << Str(failed.at(0).at(1).toString());
  EXPECT_EQ(session()->track(), before);
}

}  // namespace
}  // namespace rgbd::ui
