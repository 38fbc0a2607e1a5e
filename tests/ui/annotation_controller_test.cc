// The annotation controller, driven through the real main window: mouse
// drags on the frame view, CVAT keys, undo, proposals, save, export and
// recovery of unsaved work.
#include "ui/annotation_controller.h"

#include <QAction>
#include <QMenuBar>
#include <QSignalSpy>

#include <gtest/gtest.h>
// Mouse moves as real events through the window (by default QTest only moves
// the cursor, which the offscreen platform does not turn into events).
#define QTEST_QPA_MOUSE_HANDLING
#include <QApplication>
#include <QTest>
#include <atomic>
#include <memory>

#include "annotation/annotation_io.h"
#include "annotation/journal.h"
#include "tests/test_support.h"
#include "tests/ui/ui_fixtures.h"
#include "tracking/trackers/tracker.h"
#include "ui/frame_view.h"
#include "ui/job_runner.h"
#include "ui/key_map.h"
#include "ui/main_window.h"
#include "ui/sequence_controller.h"
#include "ui/shortcuts_dialog.h"

namespace rgbd::ui {
namespace {

using annotation::Provenance;
using annotation::Visibility;

// Drags with the left button from one image position to another.
void Drag(FrameView* view, QPointF from, QPointF to) {
  const QPoint a = view->ImageToWidget(from).toPoint();
  const QPoint b = view->ImageToWidget(to).toPoint();
  QTest::mousePress(view, Qt::LeftButton, {}, a);
  QTest::mouseMove(view, (a + b) / 2);
  QTest::mouseMove(view, b);
  QTest::mouseRelease(view, Qt::LeftButton, {}, b);
}

void ExpectBox(const tracking::MaybeBox& box, double x, double y, double w, double h) {
  ASSERT_TRUE(box.has_value());
  EXPECT_NEAR(box->x, x, 1.0);
  EXPECT_NEAR(box->y, y, 1.0);
  EXPECT_NEAR(box->w, w, 1.0);
  EXPECT_NEAR(box->h, h, 1.0);
}

// Moves the box one pixel right a frame, each time less sure (0.8, 0.6, ...),
// and counts its initialisations.
class StepTracker : public tracking::Tracker {
 public:
  explicit StepTracker(std::shared_ptr<std::atomic<int>> inits)
      : inits_(std::move(inits)) {}
  std::string Name() const override { return "step"; }
  void Init(const tracking::RgbdFrame& /*frame*/, const tracking::Box& box) override {
    box_ = box;
    confidence_ = 1.0;
    ++*inits_;
  }
  tracking::TrackResult Update(const tracking::RgbdFrame& /*frame*/) override {
    box_.x += 1;
    confidence_ -= 0.2;
    return {box_, confidence_};
  }

 private:
  std::shared_ptr<std::atomic<int>> inits_;
  tracking::Box box_;
  double confidence_ = 1.0;
};

// Takes corrections itself (as the baseline does) and records them; told
// the target is gone, it proposes "no box" and goes on.
class CorrectableTracker : public tracking::Tracker {
 public:
  explicit CorrectableTracker(std::shared_ptr<std::vector<tracking::MaybeBox>> corrections)
      : corrections_(std::move(corrections)) {}
  std::string Name() const override { return "correctable"; }
  void Init(const tracking::RgbdFrame& /*frame*/, const tracking::Box& box) override {
    box_ = box;
  }
  tracking::TrackResult Update(const tracking::RgbdFrame& /*frame*/) override {
    if (!box_) return {std::nullopt, 0.5};
    box_->x += 1;
    return {box_, 0.9};
  }
  bool Correct(const tracking::RgbdFrame& /*frame*/, const tracking::MaybeBox& box) override {
    corrections_->push_back(box);
    box_ = box;
    return true;
  }

 private:
  std::shared_ptr<std::vector<tracking::MaybeBox>> corrections_;
  tracking::MaybeBox box_;
};

std::unique_ptr<MainWindow> ShownWindow() {
  auto window = std::make_unique<MainWindow>();
  window->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  return window;
}

class AnnotationControllerTest : public ::testing::Test {
 protected:
  void SetUp() override { seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 8); }
  QString SeqDir() const { return QString::fromStdString(seq.string()); }
  std::filesystem::path AnnotationFile() const { return seq / "tiny.rgbdann"; }

  test::TempDir dir;
  std::filesystem::path seq;
};

TEST_F(AnnotationControllerTest, StartsFromTheGroundTruthAndSavesItAsTheAnnotationFile) {
  auto window = ShownWindow();
  ASSERT_TRUE(window->OpenSequence(SeqDir()));
  AnnotationController* annotation = window->annotation();
  ASSERT_NE(annotation->session(), nullptr);
  EXPECT_EQ(annotation->file(), AnnotationFile());
  EXPECT_TRUE(std::filesystem::exists(AnnotationFile()));
  EXPECT_FALSE(annotation->IsDirty());
  EXPECT_EQ(annotation->session()->At(0).provenance, Provenance::kManual);
  ExpectBox(annotation->session()->At(0).box, 4, 5, 10, 8);
  EXPECT_EQ(annotation->session()->At(2).visibility, Visibility::kFullyOccluded);
  // The view edits the current frame's box.
  ExpectBox(window->frameView()->editBox(), 4, 5, 10, 8);
  EXPECT_FALSE(window->windowTitle().contains('*'));
}

TEST_F(AnnotationControllerTest, DrawsMovesNudgesOccludesUndoesProposesSavesAndExports) {
  auto window = ShownWindow();
  ASSERT_TRUE(window->OpenSequence(SeqDir()));
  AnnotationController* annotation = window->annotation();
  annotation::AnnotationSession* session = annotation->session();
  ASSERT_NE(session, nullptr);
  FrameView* view = window->frameView();
  ASSERT_GT(view->zoom(), 4.0);  // the 32x24 frame is blown up to fill the view
  // Frames 1-7 are left for the tracker.
  ASSERT_TRUE(session->Clear(1, 7));

  QSignalSpy changed(annotation, &AnnotationController::annotationChanged);
  // Draw a new box on empty space (the imported one is at 4,5 10x8).
  Drag(view, {18, 12}, {28, 20});
  EXPECT_EQ(changed.count(), 1);  // one drag, one edit
  ExpectBox(session->At(0).box, 18, 12, 10, 8);
  EXPECT_EQ(session->At(0).provenance, Provenance::kManual);
  EXPECT_EQ(session->At(0).visibility, Visibility::kVisible);
  ExpectBox(view->editBox(), 18, 12, 10, 8);
  EXPECT_TRUE(window->windowTitle().contains('*'));

  // Move it by dragging inside.
  Drag(view, {23, 16}, {18, 13});
  ExpectBox(session->At(0).box, 13, 9, 10, 8);
  // Resize it by the bottom-right handle.
  Drag(view, {23, 17}, {25, 19});
  ExpectBox(session->At(0).box, 13, 9, 12, 10);

  // Keys keep working after the mouse edits: the view has the focus.
  QTest::keyClick(view, Qt::Key_Right);
  ExpectBox(session->At(0).box, 14, 9, 12, 10);
  QTest::keyClick(view, Qt::Key_Left, Qt::ShiftModifier);
  ExpectBox(session->At(0).box, 4, 9, 12, 10);
  QTest::keyClick(view, Qt::Key_P);
  EXPECT_EQ(session->At(0).visibility, Visibility::kPartlyOccluded);
  QTest::keyClick(view, Qt::Key_P);
  EXPECT_EQ(session->At(0).visibility, Visibility::kVisible);

  QTest::keyClick(view, Qt::Key_Q);
  EXPECT_FALSE(session->At(0).box.has_value());
  EXPECT_EQ(session->At(0).visibility, Visibility::kFullyOccluded);
  EXPECT_FALSE(view->editBox().has_value());
  QTest::keyClick(view, Qt::Key_O);
  EXPECT_EQ(session->At(0).visibility, Visibility::kOutOfView);

  QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
  QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
  ExpectBox(session->At(0).box, 4, 9, 12, 10);
  EXPECT_EQ(session->At(0).visibility, Visibility::kVisible);
  QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(session->At(0).visibility, Visibility::kFullyOccluded);
  QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
  ExpectBox(session->At(0).box, 4, 9, 12, 10);

  QTest::keyClick(view, Qt::Key_K);
  EXPECT_TRUE(session->At(0).keyframe);

  // One step forward: the tracker proposes frame 1.
  QTest::keyClick(view, Qt::Key_F);
  EXPECT_EQ(window->controller()->index(), 1);
  EXPECT_EQ(session->At(1).provenance, Provenance::kUnreviewedProposal);
  EXPECT_EQ(view->editBox(), session->At(1).box);
  QTest::keyClick(view, Qt::Key_Return);
  EXPECT_EQ(session->At(1).provenance, Provenance::kAcceptedProposal);
  // A confirmed frame is never overwritten by the tracker.
  const annotation::FrameAnnotation accepted = session->At(1);
  QTest::keyClick(view, Qt::Key_D);
  QTest::keyClick(view, Qt::Key_F);
  EXPECT_EQ(session->At(1), accepted);

  QTest::keyClick(view, Qt::Key_S, Qt::ControlModifier);
  EXPECT_FALSE(annotation->IsDirty());
  EXPECT_FALSE(window->windowTitle().contains('*'));
  EXPECT_FALSE(annotation::HasJournal(AnnotationFile()));
  EXPECT_EQ(annotation::ReadAnnotation(AnnotationFile()), session->track());

  // Export what the screen shows; frame 1 made deterministic first.
  QTest::keyClick(view, Qt::Key_Q);
  QTest::keyClick(view, Qt::Key_Delete);
  EXPECT_FALSE(session->At(1).IsAnnotated());
  const auto out = dir.path() / "export";
  ASSERT_TRUE(annotation->Export(annotation::GroundTruthFormat::kPtb, out))
      << annotation->error().toStdString();
  const std::string text = test::ReadFile(out / "tiny.txt");
  const std::vector<std::string> expected = {"4,9,12,10,1",
                                             "NaN,NaN,NaN,NaN,1",
                                             "NaN,NaN,NaN,NaN,1",
                                             "NaN,NaN,NaN,NaN,1",
                                             "NaN,NaN,NaN,NaN,1",
                                             "NaN,NaN,NaN,NaN,1",
                                             "NaN,NaN,NaN,NaN,1",
                                             "NaN,NaN,NaN,NaN,1"};
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos;
       start = end + 1) {
    lines.push_back(text.substr(start, end - start));
  }
  EXPECT_EQ(start, text.size()) << "the last line ends with a newline";
  EXPECT_EQ(lines, expected);
}

TEST_F(AnnotationControllerTest, StepsReinitialiseTheTrackerOnlyAfterACorrection) {
  auto window = ShownWindow();
  ASSERT_TRUE(window->OpenSequence(SeqDir()));
  AnnotationController* annotation = window->annotation();
  auto inits = std::make_shared<std::atomic<int>>(0);
  annotation->SetTrackerFactory([inits] { return std::make_unique<StepTracker>(inits); });
  annotation::AnnotationSession* session = annotation->session();
  ASSERT_TRUE(session->Clear(1, 7));
  FrameView* view = window->frameView();
  QTest::keyClick(view, Qt::Key_F);
  ExpectBox(session->At(1).box, 5, 5, 10, 8);
  EXPECT_NEAR(session->At(1).confidence, 0.8, 1e-9);
  EXPECT_EQ(inits->load(), 1);
  // An unchanged proposal: the tracker goes on from where it is.
  QTest::keyClick(view, Qt::Key_F);
  ExpectBox(session->At(2).box, 6, 5, 10, 8);
  EXPECT_EQ(inits->load(), 1);
  // A correction: the next step starts again from the corrected box.
  QTest::keyClick(view, Qt::Key_Right);
  QTest::keyClick(view, Qt::Key_F);
  EXPECT_EQ(inits->load(), 2);
  ExpectBox(session->At(3).box, 8, 5, 10, 8);
  EXPECT_EQ(session->At(2).provenance, Provenance::kManual);
  EXPECT_EQ(session->At(3).provenance, Provenance::kUnreviewedProposal);
  // A frame without a box proposes nothing.
  QTest::keyClick(view, Qt::Key_Q);
  QTest::keyClick(view, Qt::Key_F);
  EXPECT_FALSE(session->At(4).IsAnnotated());
}

TEST_F(AnnotationControllerTest, ALiveTrackerIsToldOfCorrectionsAndSearchesThroughOcclusions) {
  auto window = ShownWindow();
  ASSERT_TRUE(window->OpenSequence(SeqDir()));
  AnnotationController* annotation = window->annotation();
  auto corrections = std::make_shared<std::vector<tracking::MaybeBox>>();
  annotation->SetTrackerFactory(
      [corrections] { return std::make_unique<CorrectableTracker>(corrections); });
  annotation::AnnotationSession* session = annotation->session();
  ASSERT_TRUE(session->Clear(1, 7));
  FrameView* view = window->frameView();
  QTest::keyClick(view, Qt::Key_F);
  QTest::keyClick(view, Qt::Key_F);
  ExpectBox(session->At(2).box, 6, 5, 10, 8);
  EXPECT_TRUE(corrections->empty());
  // A nudge at frame 2 reaches the tracker as a correction, not a restart.
  QTest::keyClick(view, Qt::Key_Right);
  QTest::keyClick(view, Qt::Key_F);
  ASSERT_EQ(corrections->size(), 1u);
  ExpectBox(corrections->at(0), 7, 5, 10, 8);
  ExpectBox(session->At(3).box, 8, 5, 10, 8);
  // "Fully occluded" at frame 3: told, it goes on and proposes "no box".
  QTest::keyClick(view, Qt::Key_Q);
  QTest::keyClick(view, Qt::Key_F);
  ASSERT_EQ(corrections->size(), 2u);
  EXPECT_FALSE(corrections->at(1).has_value());
  EXPECT_EQ(session->At(4).provenance, Provenance::kUnreviewedProposal);
  EXPECT_FALSE(session->At(4).box.has_value());
  // Its "no box" accepted as it is, the next step asks it again.
  QTest::keyClick(view, Qt::Key_F);
  EXPECT_EQ(session->At(5).provenance, Provenance::kUnreviewedProposal);
  EXPECT_EQ(corrections->size(), 2u);
}

TEST_F(AnnotationControllerTest, TracksForwardOffTheGuiThreadUntilTheConfidenceDrops) {
  auto window = ShownWindow();
  ASSERT_TRUE(window->OpenSequence(SeqDir()));
  AnnotationController* annotation = window->annotation();
  auto inits = std::make_shared<std::atomic<int>>(0);
  annotation->SetTrackerFactory([inits] { return std::make_unique<StepTracker>(inits); });
  annotation::AnnotationSession* session = annotation->session();
  ASSERT_TRUE(session->Clear(1, 7));
  QSignalSpy finished(annotation, &AnnotationController::trackingFinished);
  QSignalSpy changed(annotation, &AnnotationController::annotationChanged);
  QTest::keyClick(window->frameView(), Qt::Key_T);
  ASSERT_TRUE(window->jobs()->IsRunning() || finished.count() == 1);
  ASSERT_TRUE(finished.count() == 1 || finished.wait(10000));
  // 0.8, 0.6, 0.4 pass; 0.2 is below kMinTrackConfidence.
  EXPECT_EQ(finished.at(0).at(0).toInt(), 3);
  EXPECT_EQ(changed.count(), 1);  // one ApplyProposals
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(session->At(i).provenance, Provenance::kUnreviewedProposal) << i;
    ExpectBox(session->At(i).box, 4 + i, 5, 10, 8);
  }
  EXPECT_FALSE(session->At(4).IsAnnotated());
  EXPECT_EQ(window->controller()->index(), 3);
  // The progress dialog is gone and the window has the keys again.
  MainWindow* main = window.get();
  EXPECT_TRUE(QTest::qWaitFor(
      [main] {
        return QApplication::activeWindow() == main && QApplication::focusWidget() &&
               QApplication::focusWidget()->window() == main;
      },
      5000));
  // One undo takes the whole run back.
  QTest::keyClick(window->frameView(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_FALSE(session->At(1).IsAnnotated());
  EXPECT_FALSE(session->At(3).IsAnnotated());
}

TEST_F(AnnotationControllerTest, TrackForwardWhileAnotherJobRunsSaysWhichAndProposesNothing) {
  auto window = ShownWindow();
  ASSERT_TRUE(window->OpenSequence(SeqDir()));
  AnnotationController* annotation = window->annotation();
  ASSERT_TRUE(annotation->session()->Clear(1, 7));
  test::BusyJob busy(window->jobs(), "block");
  ASSERT_TRUE(busy.started());
  QSignalSpy tracked(annotation, &AnnotationController::trackingFinished);
  EXPECT_FALSE(annotation->TrackForward(window->jobs()));
  EXPECT_EQ(annotation->error(), "Another job is running (block).");
  ASSERT_TRUE(busy.Finish());
  EXPECT_EQ(tracked.count(), 0);
  EXPECT_FALSE(annotation->session()->At(1).IsAnnotated());
}

TEST_F(AnnotationControllerTest, TheShortcutListNamesTheAnnotationKeys) {
  auto window = ShownWindow();
  QStringList keys;
  for (QAction* action : window->actions()) keys << action->shortcut().toString();
  for (const char* key : {"Q",
                          "O",
                          "P",
                          "K",
                          "T",
                          "Return",
                          "Del",
                          "Ctrl+Z",
                          "Ctrl+Shift+Z",
                          "Ctrl+S",
                          "Left",
                          "Shift+Right"}) {
    EXPECT_TRUE(keys.contains(key)) << key;
  }
  // Navigation and views (about 13) and the annotation keys (about 20).
  ShortcutsDialog dialog(*window->keyMap());
  EXPECT_GE(dialog.rowCount(), 30);
}

TEST_F(AnnotationControllerTest, AClickWithoutADragChangesNothing) {
  auto window = ShownWindow();
  ASSERT_TRUE(window->OpenSequence(SeqDir()));
  QSignalSpy changed(window->annotation(), &AnnotationController::annotationChanged);
  QTest::mouseClick(window->frameView(),
                    Qt::LeftButton,
                    {},
                    window->frameView()->ImageToWidget({25, 20}).toPoint());
  EXPECT_EQ(changed.count(), 0);
  EXPECT_FALSE(window->annotation()->IsDirty());
}

TEST_F(AnnotationControllerTest, RecoversEditsOfAWindowClosedWithoutSaving) {
  {
    auto window = ShownWindow();
    ASSERT_TRUE(window->OpenSequence(SeqDir()));
    Drag(window->frameView(), {18, 12}, {28, 20});
    QTest::keyClick(window->frameView(), Qt::Key_F);
    QTest::keyClick(window->frameView(), Qt::Key_K);
    EXPECT_TRUE(window->annotation()->IsDirty());
  }  // destroyed without closing: nothing saved
  ASSERT_TRUE(annotation::HasJournal(AnnotationFile()));
  auto window = ShownWindow();
  int asked = 0;
  window->annotation()->SetRecoveryPrompt([&asked](const annotation::Recovery& recovery) {
    ++asked;
    EXPECT_TRUE(recovery.journal_found);
    return true;
  });
  ASSERT_TRUE(window->OpenSequence(SeqDir()));
  EXPECT_EQ(asked, 1);
  annotation::AnnotationSession* session = window->annotation()->session();
  ASSERT_NE(session, nullptr);
  ExpectBox(session->At(0).box, 18, 12, 10, 8);
  EXPECT_TRUE(session->At(1).keyframe);
  EXPECT_TRUE(window->annotation()->IsDirty());
  EXPECT_TRUE(window->windowTitle().contains('*'));
  // Closing saves: the journal goes, the file has the edits.
  window->close();
  EXPECT_FALSE(annotation::HasJournal(AnnotationFile()));
  ExpectBox(annotation::ReadAnnotation(AnnotationFile()).At(0).box, 18, 12, 10, 8);
}

TEST_F(AnnotationControllerTest, DecliningRecoveryStartsFromTheSavedFile) {
  {
    auto window = ShownWindow();
    ASSERT_TRUE(window->OpenSequence(SeqDir()));
    Drag(window->frameView(), {18, 12}, {28, 20});
  }
  auto window = ShownWindow();
  window->annotation()->SetRecoveryPrompt(
      [](const annotation::Recovery&) { return false; });
  ASSERT_TRUE(window->OpenSequence(SeqDir()));
  ExpectBox(window->annotation()->session()->At(0).box, 4, 5, 10, 8);
  EXPECT_FALSE(window->annotation()->IsDirty());
  EXPECT_FALSE(annotation::HasJournal(AnnotationFile()));
}

}  // namespace
}  // namespace rgbd::ui
