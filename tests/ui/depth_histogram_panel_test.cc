#include "ui/depth_histogram_panel.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMouseEvent>
#include <QStringList>
#include <QTest>
#include <QtCharts/QAbstractSeries>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include "tests/annotation/depth_fixtures.h"
#include "tests/test_support.h"
#include "tests/ui/ui_fixtures.h"
#include "tracking/io/ptb_format.h"
#include "ui/annotation_controller.h"
#include "ui/frame_view.h"
#include "ui/main_window.h"
#include "ui/sequence_controller.h"

namespace rgbd::ui {
namespace {

using test::kOccludedBox;
using test::OccludedBoxFrame;

int VisibleSeries(const QtCharts::QChart* chart) {
  int n = 0;
  for (const QtCharts::QAbstractSeries* s : chart->series()) n += s->isVisible() ? 1 : 0;
  return n;
}

TEST(DepthHistogramPanel, ShowsTheSeriesAndFollowsTheBox) {
  DepthHistogramPanel panel;
  panel.resize(360, 300);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  EXPECT_EQ(VisibleSeries(panel.chart()), 0);
  EXPECT_TRUE(panel.summary().contains("No frame"));

  const auto frame = OccludedBoxFrame();
  panel.SetInput(frame, kOccludedBox);
  // Histogram, target, occluder, mu - sigma.
  EXPECT_EQ(panel.chart()->series().size(), 4);
  EXPECT_EQ(VisibleSeries(panel.chart()), 4);
  EXPECT_TRUE(panel.summary().contains("0.3")) << panel.summary().toStdString();
  EXPECT_TRUE(panel.summary().contains("occluder"));

  // The right part of the box only: no occluder.
  panel.SetBox(tracking::Box{300, 100, 100, 200});
  EXPECT_NEAR(panel.data().target.mean_mm, 2000.0, 20.0);
  EXPECT_FALSE(panel.data().occluder.IsValid());
  EXPECT_EQ(VisibleSeries(panel.chart()), 3);
  EXPECT_FALSE(panel.summary().contains("occluder"));

  panel.SetBox(std::nullopt);
  EXPECT_EQ(VisibleSeries(panel.chart()), 0);
  EXPECT_TRUE(panel.summary().contains("No box"));

  auto blank = std::make_shared<tracking::RgbdFrame>(*frame);
  blank->depth = cv::Mat(480, 640, CV_16UC1, cv::Scalar(0));
  panel.SetInput(blank, kOccludedBox);
  EXPECT_EQ(VisibleSeries(panel.chart()), 0);
  EXPECT_TRUE(panel.summary().contains("No depth"));
}

TEST(DepthHistogramPanel, DrawsTheCurvesOfItsDataInMetres) {
  DepthHistogramPanel panel;
  panel.resize(360, 300);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  panel.SetInput(OccludedBoxFrame(), kOccludedBox);
  const annotation::DepthPanelData& data = panel.data();
  const auto [lo, hi] = data.RangeMm();
  const QList<QtCharts::QAbstractSeries*> series = panel.chart()->series();
  ASSERT_EQ(series.size(), 4);
  const tracking::DepthGaussian* fits[] = {&data.target, &data.occluder};
  for (int i = 0; i < 2; ++i) {
    const auto* line = qobject_cast<QtCharts::QLineSeries*>(series[i + 1]);
    ASSERT_NE(line, nullptr);
    const auto curve = data.Curve(*fits[i], lo, hi);
    ASSERT_EQ(line->count(), static_cast<int>(curve.size()));
    for (int k = 0; k < line->count(); ++k) {
      EXPECT_DOUBLE_EQ(line->at(k).x(), curve[static_cast<size_t>(k)].first / 1000.0);
      EXPECT_DOUBLE_EQ(line->at(k).y(), curve[static_cast<size_t>(k)].second);
    }
  }
  // The axis holds the range (rounded outwards to nice numbers).
  const auto* x_axis = qobject_cast<QtCharts::QValueAxis*>(
      panel.chart()->axes(Qt::Horizontal).value(0));
  ASSERT_NE(x_axis, nullptr);
  EXPECT_LE(x_axis->min(), lo / 1000.0);
  EXPECT_GE(x_axis->max(), hi / 1000.0);
}

TEST(DepthHistogramPanel, AHiddenPanelCatchesUpWhenShown) {
  DepthHistogramPanel panel;
  panel.SetInput(OccludedBoxFrame(), kOccludedBox);
  EXPECT_FALSE(panel.data().has_box);  // not computed while hidden
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  EXPECT_TRUE(panel.data().HasDepth());
  EXPECT_NEAR(panel.data().target.mean_mm, 2000.0, 20.0);
}

void SendMouse(QWidget* widget, QEvent::Type type, QPoint pos, Qt::MouseButtons buttons) {
  QMouseEvent event(type, pos, widget->mapToGlobal(pos),
                    type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons,
                    Qt::NoModifier);
  QApplication::sendEvent(widget, &event);
}

TEST(FrameViewDrag, ReportsTheBoxOnEveryMoveOfADrag) {
  FrameView view;
  view.resize(640, 480);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.SetFrame(OccludedBoxFrame());
  view.ZoomToFit();
  view.SetEditable(true);
  std::vector<tracking::Box> dragged;
  std::vector<tracking::Box> edited;
  QObject::connect(&view, &FrameView::boxDragged,
                   [&dragged](tracking::Box box) { dragged.push_back(box); });
  QObject::connect(&view, &FrameView::boxEdited,
                   [&edited](tracking::Box box) { edited.push_back(box); });
  const QPoint a = view.ImageToWidget(QPointF(100, 100)).toPoint();
  const QPoint b = view.ImageToWidget(QPointF(200, 150)).toPoint();
  const QPoint c = view.ImageToWidget(QPointF(300, 200)).toPoint();
  SendMouse(&view, QEvent::MouseButtonPress, a, Qt::LeftButton);
  SendMouse(&view, QEvent::MouseMove, b, Qt::LeftButton);
  SendMouse(&view, QEvent::MouseMove, c, Qt::LeftButton);
  EXPECT_EQ(dragged.size(), 2u);
  EXPECT_TRUE(edited.empty());
  ASSERT_FALSE(dragged.empty());
  EXPECT_NEAR(dragged.back().Right(), 300.0, 2.0);
  EXPECT_NEAR(dragged.front().Right(), 200.0, 2.0);
  SendMouse(&view, QEvent::MouseButtonRelease, c, Qt::NoButton);
  ASSERT_EQ(edited.size(), 1u);
  EXPECT_NEAR(edited[0].Right(), 300.0, 2.0);
  // A move without a drag reports nothing.
  SendMouse(&view, QEvent::MouseMove, a, Qt::NoButton);
  EXPECT_EQ(dragged.size(), 2u);
}

TEST(MainWindowDepthDock, FollowsTheFrame) {
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 6);
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* dock = window.findChild<QDockWidget*>("depthDock");
  ASSERT_NE(dock, nullptr);
  EXPECT_EQ(dock->windowTitle(), "Depth");
  EXPECT_EQ(window.dockWidgetArea(dock), Qt::RightDockWidgetArea);
  EXPECT_TRUE(dock->isVisible());
  DepthHistogramPanel* panel = window.depthPanel();
  ASSERT_EQ(dock->widget(), panel);
  EXPECT_FALSE(panel->data().has_box);

  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
  ASSERT_TRUE(panel->box().has_value());
  EXPECT_NEAR(panel->data().target.mean_mm, 1000.0, 5.0);  // depth 1000 + 100 * index
  window.controller()->SetIndex(3);
  EXPECT_NEAR(panel->data().target.mean_mm, 1300.0, 5.0);
  window.controller()->SetIndex(2);  // no box on frame 2
  EXPECT_FALSE(panel->data().has_box);
  EXPECT_TRUE(panel->summary().contains("No box"));
  window.controller()->SetIndex(4);
  EXPECT_NEAR(panel->data().target.mean_mm, 1400.0, 5.0);

  // The View menu toggles it.
  dock->toggleViewAction()->trigger();
  EXPECT_FALSE(dock->isVisible());
  window.controller()->SetIndex(5);
  dock->toggleViewAction()->trigger();
  EXPECT_TRUE(dock->isVisible());
  EXPECT_NEAR(panel->data().target.mean_mm, 1500.0, 5.0);
}

// 64x48 frames: a wall at 3000 mm and the target, x 20..35, y 10..29, at
// 1500 mm; the ground truth is a loose box around it.
std::filesystem::path WriteLooseBoxSequence(const std::filesystem::path& parent) {
  const auto dir = parent / "loose";
  tracking::Intrinsics camera;
  camera.width = 64;
  camera.height = 48;
  camera.cx = 32;
  camera.cy = 24;
  tracking::PtbSequenceWriter writer(dir, camera);
  std::vector<tracking::MaybeBox> truth;
  for (int i = 0; i < 3; ++i) {
    tracking::RgbdFrame frame;
    frame.index = i;
    frame.camera = camera;
    frame.color = cv::Mat(48, 64, CV_8UC3, cv::Scalar(60, 60, 60));
    frame.depth = cv::Mat(48, 64, CV_16UC1, cv::Scalar(3000));
    frame.depth(cv::Rect(20, 10, 16, 20)).setTo(1500);
    frame.color_timestamp_us = i * 33333;
    frame.depth_timestamp_us = i * 33333;
    writer.Append(frame);
    truth.push_back(tracking::Box{16, 8, 24, 24});
  }
  writer.SetGroundTruth(truth);
  writer.SetInitBox(tracking::Box{16, 8, 24, 24});
  writer.Finish();
  return dir;
}

TEST(MainWindowDepthDock, GTightensTheBoxToItsDepthInOneUndoStep) {
  test::TempDir dir;
  const auto seq = WriteLooseBoxSequence(dir.path());
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
  ASSERT_NE(window.annotation()->Current(), nullptr);
  ASSERT_TRUE(window.annotation()->Current()->box.has_value());
  const tracking::Box loose = *window.annotation()->Current()->box;
  EXPECT_EQ(loose, (tracking::Box{16, 8, 24, 24}));

  QStringList keys;
  for (QAction* action : window.actions()) keys << action->shortcut().toString();
  EXPECT_EQ(keys.count("G"), 1);  // the Annotate menu's, listed by the shortcuts dialog

  QTest::keyClick(&window, Qt::Key_G);
  ASSERT_TRUE(window.annotation()->Current()->box.has_value());
  const tracking::Box tight = *window.annotation()->Current()->box;
  EXPECT_NEAR(tight.x, 20, 1.0);
  EXPECT_NEAR(tight.y, 10, 1.0);
  EXPECT_NEAR(tight.w, 16, 1.0);
  EXPECT_NEAR(tight.h, 20, 1.0);
  EXPECT_EQ(window.annotation()->Current()->provenance, annotation::Provenance::kManual);
  EXPECT_EQ(window.frameView()->editBox(), std::optional<tracking::Box>(tight));
  EXPECT_EQ(window.depthPanel()->box(), std::optional<tracking::Box>(tight));
  EXPECT_NEAR(window.depthPanel()->data().occlusion, 0.0, 1e-9);

  // Once more changes nothing; one undo brings the loose box back.
  QTest::keyClick(&window, Qt::Key_G);
  EXPECT_EQ(*window.annotation()->Current()->box, tight);
  // Through the controller, not Ctrl+Z: after a session's first edit the
  // Undo action is still disabled (AnnotationSession::Commit notifies its
  // listeners before it records the edit).
  ASSERT_TRUE(window.annotation()->Undo());
  EXPECT_EQ(*window.annotation()->Current()->box, loose);
  EXPECT_FALSE(window.annotation()->session()->CanUndo());
}

TEST(MainWindowDepthDock, FollowsADragLive) {
  test::TempDir dir;
  const auto seq = WriteLooseBoxSequence(dir.path());
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
  FrameView* view = window.frameView();
  ASSERT_TRUE(view->editable());
  DepthHistogramPanel* panel = window.depthPanel();
  EXPECT_EQ(panel->box(), std::optional<tracking::Box>(tracking::Box{16, 8, 24, 24}));
  // Draws a new box on the wall, away from the current one.
  const QPoint a = view->ImageToWidget(QPointF(44, 34)).toPoint();
  const QPoint b = view->ImageToWidget(QPointF(60, 46)).toPoint();
  SendMouse(view, QEvent::MouseButtonPress, a, Qt::LeftButton);
  SendMouse(view, QEvent::MouseMove, b, Qt::LeftButton);
  ASSERT_TRUE(panel->box().has_value());
  EXPECT_NEAR(panel->box()->x, 44, 1.0);
  EXPECT_NEAR(panel->data().target.mean_mm, 3000.0, 5.0);
  SendMouse(view, QEvent::MouseButtonRelease, b, Qt::NoButton);
  ASSERT_TRUE(window.annotation()->Current()->box.has_value());
  EXPECT_EQ(panel->box(), window.annotation()->Current()->box);
}

}  // namespace
}  // namespace rgbd::ui
