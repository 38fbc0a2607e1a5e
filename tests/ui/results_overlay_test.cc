// The failure inspector driven through the real main window: results files
// written here over a tiny sequence with ground truth, the boxes and key in
// the frame view (checked on grabbed pixels), the failure keys, a bad file,
// compare mode, the error plot and a tracker run from the GUI.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QDockWidget>
#include <QImage>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <cmath>
#include <functional>
#include <vector>

#include "tests/test_support.h"
#include "tests/ui/ui_fixtures.h"
#include "tracking/io/ptb_format.h"
#include "ui/failure_inspector.h"
#include "ui/failure_plot.h"
#include "ui/frame_view.h"
#include "ui/job_runner.h"
#include "ui/key_map.h"
#include "ui/main_window.h"
#include "ui/results_model.h"
#include "ui/sequence_controller.h"
#include "ui/shortcuts_dialog.h"

namespace rgbd::ui {
namespace {

using tracking::Box;
using tracking::FailureType;
using tracking::TrackResult;

const QColor kTruthGreen(80, 230, 80);

// The tiny sequence's ground truth: {4 + i, 5, 10, 8}, none on frame 2.
Box Truth(int i) { return Box{4.0 + i, 5, 10, 8}; }

// "kcf": the truth moved by (-1, -1) (IoU 63 / 97 = 0.65), except Type I on
// frames 1 and 6 (8 px to the right: IoU 16 / 144), Type II on frame 2 (a
// box where the target is absent) and Type III on frame 5 (no box).
std::vector<TrackResult> KcfResults() {
  std::vector<TrackResult> r(8);
  for (int i = 0; i < 8; ++i) {
    const Box t = Truth(i);
    r[i].box = Box{t.x - 1, t.y - 1, t.w, t.h};
  }
  r[1].box = Box{Truth(1).x + 8, 5, 10, 8};
  r[6].box = Box{Truth(6).x + 8, 5, 10, 8};
  r[5].box = std::nullopt;
  return r;
}

// "csrt": the truth moved by (+1, +1); no box on frame 2 (correct) and on
// frame 7 (Type III).
std::vector<TrackResult> CsrtResults() {
  std::vector<TrackResult> r(8);
  for (int i = 0; i < 8; ++i) {
    const Box t = Truth(i);
    r[i].box = Box{t.x + 1, t.y + 1, t.w, t.h};
  }
  r[2].box = std::nullopt;
  r[7].box = std::nullopt;
  return r;
}

// Whether `color` is within `radius` pixels of `at` in `image`.
bool HasColorNear(const QImage& image, QPointF at, const QColor& color, int radius = 3) {
  const int cx = static_cast<int>(std::lround(at.x()));
  const int cy = static_cast<int>(std::lround(at.y()));
  for (int y = cy - radius; y <= cy + radius; ++y) {
    for (int x = cx - radius; x <= cx + radius; ++x) {
      if (!image.valid(x, y)) continue;
      if (QColor(image.pixel(x, y)).rgb() == color.rgb()) return true;
    }
  }
  return false;
}

class ResultsOverlayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window.resize(1200, 900);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 8);
    ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
    kcf = dir.path() / "kcf_tiny.txt";
    tracking::WritePtbResults(kcf, KcfResults());
    // The RESDIR/<tracker>/<seq>.txt layout of `rgbdtrack track --dataset`.
    std::filesystem::create_directories(dir.path() / "res" / "csrt");
    csrt = dir.path() / "res" / "csrt" / "tiny.txt";
    tracking::WritePtbResults(csrt, CsrtResults());
  }
  FailureInspector* inspector() { return window.inspector(); }
  ResultsModel* model() { return window.inspector()->model(); }
  void LoadBoth() {
    ASSERT_EQ(inspector()->LoadFiles({QString::fromStdString(kcf.string()),
                                      QString::fromStdString(csrt.string())}),
              2);
  }
  QImage GrabView() { return window.frameView()->grab().toImage(); }
  // The widget position of the middle of `box`'s left edge, in pane `pane`.
  QPointF LeftEdge(const Box& box, int pane = 0) {
    return window.frameView()->ImageToWidget(QPointF(box.x + pane * 32, box.CenterY()));
  }

  test::TempDir dir;
  std::filesystem::path seq, kcf, csrt;
  MainWindow window;
};

TEST_F(ResultsOverlayTest, DrawsTheTruthAndEachTrackerInItsColourWithAKey) {
  LoadBoth();
  ASSERT_EQ(model()->size(), 2);
  EXPECT_EQ(model()->at(0).name, "kcf");   // kcf_tiny.txt
  EXPECT_EQ(model()->at(1).name, "csrt");  // csrt/tiny.txt
  const QColor blue = model()->at(0).color;
  const QColor red = model()->at(1).color;
  EXPECT_NE(blue, red);
  EXPECT_NE(blue, kTruthGreen);
  EXPECT_TRUE(window.inspector()->dock()->isVisible());

  window.controller()->SetIndex(0);
  const std::vector<LegendEntry>& legend = window.frameView()->legend();
  ASSERT_EQ(legend.size(), 3u);
  EXPECT_EQ(legend[0].text, "ground truth");
  EXPECT_EQ(legend[0].color, kTruthGreen);
  EXPECT_EQ(legend[1].text, "kcf: IoU 0.65 · error 1.4 px") << legend[1].text.toStdString();
  EXPECT_EQ(legend[1].color, blue);
  EXPECT_FALSE(legend[1].dashed);
  EXPECT_TRUE(legend[2].text.startsWith("csrt: IoU 0.65"));
  EXPECT_EQ(legend[2].color, red);

  const QImage image = GrabView();
  const Box truth = Truth(0);
  const Box k = *KcfResults()[0].box;
  const Box c = *CsrtResults()[0].box;
  EXPECT_TRUE(HasColorNear(image, LeftEdge(truth), kTruthGreen));
  EXPECT_TRUE(HasColorNear(image, LeftEdge(k), blue));
  EXPECT_TRUE(HasColorNear(image, LeftEdge(c), red));
  // Each box in its own place: a zoomed pixel apart, no colour on another's edge.
  EXPECT_FALSE(HasColorNear(image, LeftEdge(k), red));
  EXPECT_FALSE(HasColorNear(image, LeftEdge(c), blue));

  // On a failure frame the key says which type, and the box is dashed.
  window.controller()->SetIndex(1);
  ASSERT_EQ(window.frameView()->legend().size(), 3u);
  EXPECT_TRUE(window.frameView()->legend()[1].text.endsWith("· Type I"))
      << window.frameView()->legend()[1].text.toStdString();
  EXPECT_TRUE(window.frameView()->legend()[1].dashed);
  window.controller()->SetIndex(2);
  EXPECT_EQ(window.frameView()->legend()[0].text, "ground truth: target absent");
  EXPECT_EQ(window.frameView()->legend()[1].text, "kcf: box, target absent · Type II");
  EXPECT_EQ(window.frameView()->legend()[2].text, "csrt: no box (correct)");

  // Hidden, then unloaded: the key and the boxes follow.
  window.controller()->SetIndex(0);
  model()->SetVisible(0, false);
  EXPECT_EQ(window.frameView()->legend().size(), 2u);
  EXPECT_FALSE(HasColorNear(GrabView(), LeftEdge(k), blue));
  model()->SetVisible(0, true);
  model()->Remove(model()->IndexOf("csrt"));
  ASSERT_EQ(window.frameView()->legend().size(), 2u);
  EXPECT_FALSE(HasColorNear(GrabView(), LeftEdge(c), red));
  model()->Clear();
  EXPECT_TRUE(window.frameView()->legend().empty());
}

TEST_F(ResultsOverlayTest, FailureKeysJumpToTheNextFailureOfTheChosenType) {
  LoadBoth();
  auto* type_combo = window.findChild<QComboBox*>("failureTypeCombo");
  ASSERT_NE(type_combo, nullptr);
  const auto at = [this] { return window.controller()->index(); };
  // kcf fails on frames 1 (I), 2 (II), 5 (III), 6 (I).
  window.controller()->SetIndex(0);
  const std::vector<int> all = {1, 2, 5, 6, 6};
  for (int expected : all) {
    QTest::keyClick(&window, Qt::Key_BracketRight);
    EXPECT_EQ(at(), expected);
  }
  QTest::keyClick(&window, Qt::Key_BracketLeft);
  EXPECT_EQ(at(), 5);

  QTest::keyClick(&window, Qt::Key_Backslash);  // All -> Type I
  EXPECT_EQ(inspector()->failureType(), FailureType::kTypeI);
  EXPECT_EQ(type_combo->currentIndex(), 1);
  window.controller()->SetIndex(0);
  QTest::keyClick(&window, Qt::Key_BracketRight);
  EXPECT_EQ(at(), 1);
  QTest::keyClick(&window, Qt::Key_BracketRight);
  EXPECT_EQ(at(), 6);
  QTest::keyClick(&window, Qt::Key_BracketLeft);
  EXPECT_EQ(at(), 1);

  QTest::keyClick(&window, Qt::Key_Backslash);  // Type II
  window.controller()->SetIndex(0);
  QTest::keyClick(&window, Qt::Key_BracketRight);
  EXPECT_EQ(at(), 2);
  QTest::keyClick(&window, Qt::Key_BracketRight);  // no later one: stays
  EXPECT_EQ(at(), 2);

  type_combo->setCurrentIndex(3);  // Type III, from the chooser
  EXPECT_EQ(inspector()->failureType(), FailureType::kTypeIII);
  window.controller()->SetIndex(0);
  QTest::keyClick(&window, Qt::Key_BracketRight);
  EXPECT_EQ(at(), 5);

  // The other tracker: csrt's only failure is Type III on frame 7.
  QTest::keyClick(&window, Qt::Key_Apostrophe);
  EXPECT_EQ(inspector()->tracker(), 1);
  window.controller()->SetIndex(0);
  QTest::keyClick(&window, Qt::Key_BracketRight);
  EXPECT_EQ(at(), 7);
  QTest::keyClick(&window, Qt::Key_Backslash);  // back to All
  EXPECT_EQ(inspector()->failureType(), FailureType::kNone);
  QTest::keyClick(&window, Qt::Key_BracketLeft);
  EXPECT_EQ(at(), 7);  // nothing earlier
}

TEST_F(ResultsOverlayTest, ABadFileNamesFileAndLineAndKeepsTheLoadedResults) {
  ASSERT_EQ(inspector()->LoadFiles({QString::fromStdString(kcf.string())}), 1);
  const auto bad = dir.path() / "mil_tiny.txt";
  test::WriteFile(bad, "4,5,14,13,0\n5,5,15,13,0\n6,5,x,13,0\n");
  EXPECT_EQ(inspector()->LoadFiles({QString::fromStdString(bad.string())}), 0);
  auto* box = window.findChild<QMessageBox*>("errorBox");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains(QString::fromStdString(bad.string()) + ":3"))
      << box->text().toStdString();
  box->close();
  ASSERT_EQ(model()->size(), 1);
  EXPECT_EQ(model()->at(0).name, "kcf");
  EXPECT_EQ(model()->at(0).analysis.CountFrames(), 4);
  window.controller()->SetIndex(0);
  EXPECT_EQ(window.frameView()->legend().size(), 2u);
}

TEST_F(ResultsOverlayTest, CompareModeShowsOneTrackerInEachPane) {
  LoadBoth();
  window.controller()->SetIndex(0);
  QTest::keyClick(&window, Qt::Key_4, Qt::ControlModifier);
  ASSERT_TRUE(window.frameView()->comparePanes());
  const std::vector<LegendEntry>& legend = window.frameView()->legend();
  ASSERT_EQ(legend.size(), 3u);
  EXPECT_EQ(legend[0].pane, -1);  // the ground truth in both
  EXPECT_EQ(legend[1].pane, 0);
  EXPECT_TRUE(legend[1].text.startsWith("kcf"));
  EXPECT_EQ(legend[2].pane, 1);
  EXPECT_TRUE(legend[2].text.startsWith("csrt"));

  const QImage image = GrabView();
  const QColor blue = model()->at(0).color;
  const QColor red = model()->at(1).color;
  const Box k = *KcfResults()[0].box;
  const Box c = *CsrtResults()[0].box;
  EXPECT_TRUE(HasColorNear(image, LeftEdge(Truth(0), 0), kTruthGreen));
  EXPECT_TRUE(HasColorNear(image, LeftEdge(Truth(0), 1), kTruthGreen));
  EXPECT_TRUE(HasColorNear(image, LeftEdge(k, 0), blue));
  EXPECT_FALSE(HasColorNear(image, LeftEdge(c, 0), red));
  EXPECT_TRUE(HasColorNear(image, LeftEdge(c, 1), red));
  EXPECT_FALSE(HasColorNear(image, LeftEdge(k, 1), blue));

  QTest::keyClick(&window, Qt::Key_4, Qt::ControlModifier);
  EXPECT_FALSE(window.frameView()->comparePanes());
}

TEST_F(ResultsOverlayTest, ThePlotShowsTheFailuresAndAClickJumpsThere) {
  LoadBoth();
  FailurePlot* plot = inspector()->plot();
  QApplication::processEvents();
  ASSERT_TRUE(plot->isVisible());
  ASSERT_GT(plot->width(), 200);
  EXPECT_EQ(plot->length(), 8);
  QTest::mouseClick(plot, Qt::LeftButton, {}, QPoint(static_cast<int>(plot->XOf(5)), 30));
  EXPECT_EQ(window.controller()->index(), 5);
  // The Type III band of kcf's frame 5 and the Type I band of frame 6, in
  // kcf's overlap row (below the 20 px key).
  const QImage image = plot->grab().toImage();
  const QColor band3 = QColor(image.pixel(static_cast<int>(plot->XOf(5)) + 3, 24));
  const QColor band1 = QColor(image.pixel(static_cast<int>(plot->XOf(6)) + 3, 24));
  const QColor clear = QColor(image.pixel(static_cast<int>(plot->XOf(3)) + 3, 24));
  EXPECT_GT(band3.red(), band3.green() + 60);   // red
  EXPECT_GT(band1.red(), band1.blue() + 60);    // orange
  EXPECT_LT(clear.red(), 80);                   // the plain background
}

// More frames than pixels: each pixel column shows its frames' range, and a
// span of failures still shows as a band.
TEST(FailurePlotTest, PaintsThousandsOfFramesAsBandsAndColumns) {
  constexpr int kFrames = 6000;
  ResultsModel model;
  model.SetSequence("long", std::vector<tracking::MaybeBox>(kFrames, Box{100, 100, 40, 40}));
  std::vector<TrackResult> results(kFrames);
  for (int i = 0; i < kFrames; ++i) results[i].box = Box{100, 100, 40, 40};
  // Type III on frames 3000 .. 3599 (a tenth of the axis).
  for (int i = 3000; i < 3600; ++i) results[i].box = std::nullopt;
  model.Add("long", std::move(results));
  ASSERT_EQ(model.at(0).analysis.spans.size(), 1u);
  FailurePlot plot(&model);
  plot.SetLength(kFrames);
  plot.resize(700, 120);
  const QImage image = plot.grab().toImage();
  const int band_x = static_cast<int>(plot.XOf(3300));
  const int clear_x = static_cast<int>(plot.XOf(1000));
  const QColor band(image.pixel(band_x, 30));
  const QColor clear(image.pixel(clear_x, 30));
  EXPECT_GT(band.red(), band.green() + 60) << band.name().toStdString();
  EXPECT_LT(clear.red(), 80);
  // Overlap 1 at the top of the tracker's row, in its colour.
  bool curve = false;
  for (int y = 17; y < 25 && !curve; ++y) {
    curve = QColor(image.pixel(clear_x, y)) == model.at(0).color;
  }
  EXPECT_TRUE(curve);
  // About 11 frames a pixel column.
  EXPECT_NEAR(plot.FrameAt(static_cast<int>(plot.XOf(4500))), 4500, 12);
}

TEST_F(ResultsOverlayTest, TheThresholdChangesWhatIsTypeI) {
  LoadBoth();
  auto* threshold = window.findChild<QDoubleSpinBox*>("failureThreshold");
  ASSERT_NE(threshold, nullptr);
  EXPECT_EQ(threshold->value(), 0.5);
  EXPECT_EQ(model()->at(0).analysis.CountFrames(FailureType::kTypeI), 2);
  threshold->setValue(0.1);  // kcf's IoU 16 / 144 = 0.11 on frames 1 and 6 now passes
  EXPECT_EQ(model()->at(0).analysis.CountFrames(FailureType::kTypeI), 0);
  EXPECT_EQ(model()->at(0).analysis.CountFrames(), 2);  // II on 2, III on 5
  window.controller()->SetIndex(1);
  EXPECT_EQ(window.frameView()->legend()[1].text, "kcf: IoU 0.11 · error 8.0 px");
  threshold->setValue(0.7);  // 63 / 97 = 0.65 everywhere else now fails
  EXPECT_EQ(model()->at(0).analysis.CountFrames(FailureType::kTypeI), 6);
}

TEST_F(ResultsOverlayTest, RunsATrackerFromTheGuiAndShowsItsResults) {
  const auto saved = dir.path() / "mosse_tiny.txt";
  QSignalSpy finished(window.jobs(), &JobRunner::finished);
  // Tracker > Run Tracker… (Ctrl+R): pick mosse and a file in the dialog.
  bool answered = false;
  std::function<void()> answer = [&] {
    auto* dialog = window.findChild<QDialog*>("runTrackerDialog");
    if (!dialog || !dialog->isVisible()) {
      QTimer::singleShot(20, answer);
      return;
    }
    dialog->findChild<QComboBox*>("runTrackerName")->setCurrentText("mosse");
    dialog->findChild<QLineEdit*>("runTrackerSaveTo")
        ->setText(QString::fromStdString(saved.string()));
    answered = true;
    dialog->accept();
  };
  QTimer::singleShot(0, answer);
  QTest::keyClick(&window, Qt::Key_R, Qt::ControlModifier);
  ASSERT_TRUE(answered);
  EXPECT_TRUE(window.jobs()->IsRunning());  // off the GUI thread
  ASSERT_TRUE(finished.wait(60000));
  EXPECT_TRUE(finished.at(0).at(0).toBool()) << finished.at(0).at(2).toString().toStdString();
  ASSERT_EQ(model()->size(), 1);
  EXPECT_EQ(model()->at(0).name, "mosse");
  ASSERT_EQ(model()->at(0).results.size(), 8u);
  // Frame 0 is the init box (init.txt = the first ground-truth box).
  ASSERT_TRUE(model()->at(0).results[0].box);
  EXPECT_EQ(*model()->at(0).results[0].box, Truth(0));
  EXPECT_EQ(model()->at(0).analysis.Size(), 8);
  window.controller()->SetIndex(0);
  ASSERT_EQ(window.frameView()->legend().size(), 2u);
  EXPECT_TRUE(window.frameView()->legend()[1].text.startsWith("mosse: IoU 1.00"));
  // Saved as a PTB results file too.
  const auto reread = tracking::ReadPtbResults(saved);
  EXPECT_EQ(reread.size(), 8u);
}

TEST_F(ResultsOverlayTest, WhileAnotherJobRunsRunTrackerSaysWhichAndStartsNothing) {
  test::BusyJob busy(window.jobs(), "block");
  ASSERT_TRUE(busy.started());
  QSignalSpy failed(inspector(), &FailureInspector::failed);
  QSignalSpy started(inspector(), &FailureInspector::jobStarted);
  EXPECT_FALSE(inspector()->RunTracker("mosse"));
  ASSERT_EQ(failed.count(), 1);
  EXPECT_EQ(failed.at(0).at(0).toString(), "Run tracker");
  EXPECT_EQ(failed.at(0).at(1).toString(), "Another job is running (block).");
  EXPECT_EQ(started.count(), 0);
  ASSERT_TRUE(busy.Finish());
  EXPECT_EQ(model()->size(), 0);  // the refused run heard nothing of the other job's end
}

TEST_F(ResultsOverlayTest, TheShortcutListHasTheFailureKeys) {
  ShortcutsDialog dialog(*window.keyMap());
  auto* table = dialog.findChild<QTableWidget*>("shortcutTable");
  ASSERT_NE(table, nullptr);
  QStringList keys;
  for (int r = 0; r < table->rowCount(); ++r) {
    keys << table->item(r, 1)->text() + "=" + table->item(r, 2)->text();
  }
  EXPECT_TRUE(keys.contains("Next Failure=]")) << keys.join(", ").toStdString();
  EXPECT_TRUE(keys.contains("Previous Failure=[")) << keys.join(", ").toStdString();
  // No key is bound twice.
  QStringList bound;
  for (int r = 0; r < table->rowCount(); ++r) bound << table->item(r, 2)->text();
  bound.removeDuplicates();
  EXPECT_EQ(bound.size(), table->rowCount());
}

}  // namespace
}  // namespace rgbd::ui
