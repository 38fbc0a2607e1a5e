#include "ui/frame_view.h"

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <cmath>

namespace rgbd::ui {
namespace {

// A 64x48 frame: left half red, right half blue; depth 1000 mm on the left,
// 3000 mm on the right, with one missing pixel.
std::shared_ptr<tracking::RgbdFrame> MakeFrame() {
  auto frame = std::make_shared<tracking::RgbdFrame>();
  frame->color = cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, 0, 255));
  frame->color(cv::Rect(32, 0, 32, 48)).setTo(cv::Scalar(255, 0, 0));
  frame->depth = cv::Mat(48, 64, CV_16UC1, cv::Scalar(1000));
  frame->depth(cv::Rect(32, 0, 32, 48)).setTo(cv::Scalar(3000));
  frame->depth.at<uint16_t>(10, 10) = 0;
  frame->camera.width = 64;
  frame->camera.height = 48;
  return frame;
}

// The colour shown for image pixel (col, row): the first widget pixel whose
// centre maps into it.
QColor PixelAtImage(FrameView& view, int col, int row) {
  const QImage shot = view.grab().toImage();
  for (int wy = 0; wy < shot.height(); ++wy) {
    for (int wx = 0; wx < shot.width(); ++wx) {
      const QPointF p = view.WidgetToImage(QPointF(wx + 0.5, wy + 0.5));
      if (static_cast<int>(std::floor(p.x())) == col && static_cast<int>(std::floor(p.y())) == row) {
        return shot.pixelColor(wx, wy);
      }
    }
  }
  return {};
}

class FrameViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    view.resize(400, 300);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.SetFrame(MakeFrame());
  }
  FrameView view;
};

TEST_F(FrameViewTest, ShowsColourAndDepthModes) {
  QColor left = PixelAtImage(view, 8, 24);
  QColor right = PixelAtImage(view, 56, 24);
  EXPECT_GT(left.red(), 200);
  EXPECT_LT(left.blue(), 60);
  EXPECT_GT(right.blue(), 200);

  view.SetMode(FrameView::Mode::kDepth);
  const tracking::DepthRange range = view.depthRange();
  const cv::Vec3b near = tracking::DepthColor(1000, range);
  left = PixelAtImage(view, 8, 24);
  EXPECT_NEAR(left.red(), near[2], 2);
  EXPECT_NEAR(left.green(), near[1], 2);
  EXPECT_NEAR(left.blue(), near[0], 2);
  const QColor missing = PixelAtImage(view, 10, 10);
  EXPECT_EQ(missing, QColor(0, 0, 0));
}

TEST_F(FrameViewTest, SideBySideMapsBothHalvesOntoTheImage) {
  const double fit_zoom = view.zoom();
  view.SetMode(FrameView::Mode::kSideBySide);
  // The content is twice as wide, so the fitted zoom shrinks.
  EXPECT_LT(view.zoom(), fit_zoom);
  const QPointF left = view.WidgetToImage(QPointF(200 - 100, 150));
  const QPointF right_half = view.WidgetToImage(QPointF(200 - 100 + 64 * view.zoom(), 150));
  EXPECT_NEAR(left.x(), right_half.x(), 1e-6);
  EXPECT_NEAR(left.y(), right_half.y(), 1e-6);
}

TEST_F(FrameViewTest, WheelZoomKeepsThePointUnderTheCursor) {
  const QPointF cursor(150, 120);
  const QPointF before = view.WidgetToImage(cursor);
  const double zoom_before = view.zoom();
  QWheelEvent wheel(cursor, view.mapToGlobal(cursor.toPoint()), QPoint(), QPoint(0, 240),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view, &wheel);
  EXPECT_NEAR(view.zoom(), zoom_before * 1.5625, 1e-9);  // two notches of 1.25
  const QPointF after = view.WidgetToImage(cursor);
  EXPECT_NEAR(before.x(), after.x(), 1e-6);
  EXPECT_NEAR(before.y(), after.y(), 1e-6);
  view.ZoomToFit();
  EXPECT_NEAR(view.zoom(), zoom_before, 1e-9);
}

TEST_F(FrameViewTest, ReportsDepthUnderTheCursor) {
  QSignalSpy spy(&view, &FrameView::cursorMoved);
  // Find the widget position of image pixel (50, 20): right half, 3000 mm.
  const double z = view.zoom();
  const QPointF zero = view.WidgetToImage(QPointF(0, 0));
  const QPoint at(static_cast<int>((50.5 - zero.x()) * z), static_cast<int>((20.5 - zero.y()) * z));
  QTest::mouseMove(&view, at);
  ASSERT_GE(spy.count(), 1);
  const QList<QVariant> args = spy.takeLast();
  EXPECT_TRUE(args.at(2).toBool());
  EXPECT_EQ(args.at(1).toInt(), 3000);
  EXPECT_NEAR(args.at(0).toPointF().x(), 50.5, 1.0);
}

}  // namespace
}  // namespace rgbd::ui
