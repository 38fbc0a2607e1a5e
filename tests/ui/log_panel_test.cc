#include "ui/log_panel.h"

#include <gtest/gtest.h>

#include <QTest>
#include <thread>

namespace rgbd::ui {
namespace {

TEST(LogPanelTest, ShowsMessagesLoggedFromAnotherThread) {
  LogPanel panel;
  std::thread worker([] { tracking::LogWarning("depth/d-0-1.png: not a 16-bit PNG"); });
  worker.join();
  // Delivered through the event loop, so it arrives once events are processed.
  QTRY_VERIFY_WITH_TIMEOUT(panel.toPlainText().contains("not a 16-bit PNG"), 2000);
  EXPECT_TRUE(panel.toPlainText().contains("warning"));
}

TEST(LogPanelTest, ADestroyedPanelLeavesTheOthersWorking) {
  LogPanel kept;
  { LogPanel gone; }
  // The destroyed panel's sink is gone: logging reaches only the live one
  // (AddressSanitizer would flag a use of the destroyed panel).
  tracking::LogInfo("after one panel is gone");
  QTRY_VERIFY_WITH_TIMEOUT(kept.toPlainText().contains("after one panel is gone"), 2000);
  EXPECT_EQ(kept.toPlainText().count("after one panel is gone"), 1);
}

}  // namespace
}  // namespace rgbd::ui
