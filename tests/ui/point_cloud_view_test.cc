#include "ui/point_cloud_view.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QImage>
#include <QTest>
#include <iostream>

#include "tests/test_support.h"
#include "tests/ui/ui_fixtures.h"
#include "ui/main_window.h"
#include "ui/sequence_controller.h"

namespace rgbd::ui {
namespace {

// The VTK widget needs an OpenGL context, which Qt's offscreen platform
// does not give (ctest runs this test under xvfb-run when it is installed).
#define RGBD_REQUIRE_OPENGL()                                                          \
  if (QGuiApplication::platformName() == "offscreen" ||                                \
      QGuiApplication::platformName() == "minimal") {                                  \
    GTEST_SKIP() << "the 3D view needs OpenGL: run under xvfb-run (Debian package "    \
                    "xvfb), not QT_QPA_PLATFORM="                                       \
                 << QGuiApplication::platformName().toStdString();                     \
  }

const tracking::Box kBox{240, 140, 160, 200};

// 640x480 with the PTB Kinect intrinsics: a wall at 3500 mm (blue-grey), the
// target at 2000 mm over the box (grey), its left 30% covered by an
// occluder at 1200 mm (dark grey). No colour is green or orange, so tinted
// pixels can only be the highlight.
std::shared_ptr<tracking::RgbdFrame> MakeFrame() {
  auto frame = std::make_shared<tracking::RgbdFrame>();
  frame->color = cv::Mat(480, 640, CV_8UC3, cv::Scalar(150, 120, 110));  // BGR
  frame->depth = cv::Mat(480, 640, CV_16UC1, cv::Scalar(3500));
  frame->depth(cv::Rect(240, 140, 160, 200)).setTo(2000);
  frame->color(cv::Rect(240, 140, 160, 200)).setTo(cv::Scalar(128, 128, 128));
  frame->depth(cv::Rect(240, 140, 48, 200)).setTo(1200);
  frame->color(cv::Rect(240, 140, 48, 200)).setTo(cv::Scalar(70, 70, 70));
  return frame;
}

struct PixelCounts {
  int background = 0;
  int green = 0;   // the target's tint
  int orange = 0;  // the occluder's
  int other = 0;
};

PixelCounts CountPixels(const QImage& image) {
  PixelCounts n;
  const QImage rgb = image.convertToFormat(QImage::Format_RGB888);
  for (int y = 0; y < rgb.height(); ++y) {
    const uchar* row = rgb.constScanLine(y);
    for (int x = 0; x < rgb.width(); ++x) {
      const int r = row[3 * x], g = row[3 * x + 1], b = row[3 * x + 2];
      if (r < 40 && g < 40 && b < 45) {
        ++n.background;
      } else if (g > r + 60 && g > b + 40) {
        ++n.green;
      } else if (r > g + 60 && r > b + 100) {
        ++n.orange;
      } else {
        ++n.other;
      }
    }
  }
  return n;
}

class PointCloudViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    RGBD_REQUIRE_OPENGL();
    view.resize(480, 420);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  }
  PointCloudView view;
};

TEST_F(PointCloudViewTest, BuildsTheExpectedPointsOfASyntheticFrame) {
  EXPECT_EQ(view.pointCount(), 0);
  EXPECT_EQ(view.status(), "No frame");
  view.SetInput(MakeFrame(), kBox);
  // Stride 2: 320 x 240 points; the box holds 80 x 100 of them, 24 columns
  // of which are the occluder's.
  EXPECT_EQ(view.pointCount(), 320 * 240);
  EXPECT_EQ(view.occluderCount(), 24 * 100);
  EXPECT_EQ(view.targetCount(), 56 * 100);
  EXPECT_NEAR(view.target().mean_mm, 2000.0, 1e-9);
  ASSERT_TRUE(view.occluder().IsValid());
  EXPECT_NEAR(view.occluder().mean_mm, 1200.0, 1e-9);
  EXPECT_TRUE(view.status().contains("target")) << view.status().toStdString();
  EXPECT_TRUE(view.status().contains("occluder"));
  // Not asserted (timings are for benchmarks): what a frame change costs.
  for (int i = 0; i < 3; ++i) {
    view.SetInput(MakeFrame(), kBox);
    std::cout << "cloud of 640x480 at stride 2: fits and points " << view.lastBuildMs()
              << " ms, VTK data " << view.lastUploadMs() << " ms\n";
  }

  view.SetBox(std::nullopt);
  EXPECT_EQ(view.pointCount(), 320 * 240);
  EXPECT_EQ(view.targetCount(), 0);
  EXPECT_EQ(view.occluderCount(), 0);
  EXPECT_TRUE(view.status().contains("no box"));
  // The right part of the box only: no occluder.
  view.SetBox(tracking::Box{300, 140, 100, 200});
  EXPECT_EQ(view.targetCount(), 50 * 100);
  EXPECT_EQ(view.occluderCount(), 0);
  EXPECT_FALSE(view.occluder().IsValid());
}

TEST_F(PointCloudViewTest, RendersTheCloudWithTheTargetAndOccluderTints) {
  view.SetInput(MakeFrame(), kBox);
  const QImage image = view.RenderToImage();
  // Not asserted: a warm render and read-back (the first compiles shaders).
  for (int i = 0; i < 3; ++i) {
    QElapsedTimer timer;
    timer.start();
    view.RenderToImage();
    std::cout << "render and read back " << image.width() << "x" << image.height() << ": "
              << timer.nsecsElapsed() / 1e6 << " ms\n";
  }
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 400);
  const PixelCounts n = CountPixels(image);
  const int total = image.width() * image.height();
  // From the sensor the cloud fills the view like the image does.
  EXPECT_GT(n.other + n.green + n.orange, total / 2);
  // The box is 1/12 of the image, its target part 70 % of that.
  EXPECT_GT(n.green, total / 40);
  EXPECT_GT(n.orange, total / 100);
  EXPECT_GT(n.green, n.orange);

  view.SetHighlight(false);  // the image's own colours: neither tint
  const PixelCounts plain = CountPixels(view.RenderToImage());
  EXPECT_EQ(plain.green, 0);
  EXPECT_EQ(plain.orange, 0);
  EXPECT_GT(plain.other, total / 2);
}

TEST_F(PointCloudViewTest, OrbitsAndResetsToTheSensorsView) {
  view.SetInput(MakeFrame(), kBox);
  const QImage sensor = view.RenderToImage();
  view.Orbit(35.0, 20.0);
  const QImage orbited = view.RenderToImage();
  EXPECT_NE(orbited, sensor);
  // Seen from the side, the cloud leaves more of the background showing.
  EXPECT_GT(CountPixels(orbited).background, CountPixels(sensor).background);
  view.ResetView();
  EXPECT_EQ(view.RenderToImage(), sensor);
}

TEST_F(PointCloudViewTest, BiggerPointsCoverMore) {
  // Stride 2 with one-pixel points leaves gaps that bigger points close.
  view.SetInput(MakeFrame(), std::nullopt);
  view.SetPointSize(1);
  const int small = CountPixels(view.RenderToImage()).background;
  view.SetPointSize(4);
  const int big = CountPixels(view.RenderToImage()).background;
  EXPECT_LT(big, small);
}

TEST(PointCloudViewHidden, ComputesOnlyWhenShown) {
  RGBD_REQUIRE_OPENGL();
  PointCloudView view;
  view.SetInput(MakeFrame(), kBox);
  EXPECT_EQ(view.pointCount(), 0);  // not computed while hidden
  view.resize(400, 300);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  EXPECT_EQ(view.pointCount(), 320 * 240);
  EXPECT_EQ(view.targetCount(), 56 * 100);
}

TEST(MainWindow3dDock, IsAHiddenTabThatFollowsTheFrameAndTheBox) {
  RGBD_REQUIRE_OPENGL();
  test::TempDir dir;
  const auto seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 6);
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  auto* dock = window.findChild<QDockWidget*>("pointCloudDock");
  ASSERT_NE(dock, nullptr);
  EXPECT_EQ(dock->windowTitle(), "3D");
  EXPECT_EQ(window.dockWidgetArea(dock), Qt::RightDockWidgetArea);
  EXPECT_FALSE(dock->isVisible());
  PointCloudView* cloud = window.pointCloudView();
  ASSERT_EQ(dock->widget(), cloud);
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
  EXPECT_EQ(cloud->pointCount(), 0);  // hidden: nothing computed

  dock->toggleViewAction()->trigger();
  ASSERT_TRUE(dock->isVisible());
  EXPECT_TRUE(cloud->isVisible());  // its tab is in front
  // 32x24 frames at stride 2; the box x 4..13, y 5..12: 5 x 4 samples.
  EXPECT_EQ(cloud->pointCount(), 16 * 12);
  EXPECT_EQ(cloud->targetCount(), 5 * 4);
  EXPECT_NEAR(cloud->target().mean_mm, 1000.0, 1e-9);
  window.controller()->SetIndex(3);  // box x 7..16, depth 1300
  EXPECT_EQ(cloud->targetCount(), 5 * 4);
  EXPECT_NEAR(cloud->target().mean_mm, 1300.0, 1e-9);
  window.controller()->SetIndex(2);  // no box
  EXPECT_EQ(cloud->targetCount(), 0);
  EXPECT_TRUE(cloud->status().contains("no box"));

  dock->toggleViewAction()->trigger();
  EXPECT_FALSE(dock->isVisible());
  window.controller()->SetIndex(4);
  EXPECT_NEAR(cloud->target().mean_mm, 0.0, 1e-9);  // not followed while hidden
  dock->toggleViewAction()->trigger();
  EXPECT_NEAR(cloud->target().mean_mm, 1400.0, 1e-9);
  EXPECT_EQ(cloud->targetCount(), 5 * 4);
}

}  // namespace
}  // namespace rgbd::ui
