// The main of the GUI tests: a QApplication on the offscreen platform (set by
// ctest; QT_QPA_PLATFORM=offscreen, or xcb under xvfb-run for the 3D view),
// then GoogleTest.
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>

#include "tests/test_support.h"
#include "ui/point_cloud_view.h"
#include "ui/resources.h"

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  // As the app does: VTK's widget needs its surface format before the
  // QApplication exists.
  rgbd::ui::SetDefaultSurfaceFormatFor3d();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("rgbdtrack-tests");
  QApplication::setApplicationName("rgbdtrack-tests");
  rgbd::ui::InitResources();
  // Settings (recent files) go to a throwaway folder, not the user's.
  QTemporaryDir settings_dir;
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_dir.path());
  ::testing::InitGoogleTest(&argc, argv);
  rgbd::test::FixSeeds();
  return RUN_ALL_TESTS();
}
