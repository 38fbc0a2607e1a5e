#include "tracking/core/logging.h"

#include <gtest/gtest.h>

#include <thread>

#include "tests/warning_capture.h"

namespace rgbd::tracking {
namespace {

TEST(LoggingTest, SinksGetMessagesFromAnyThreadUntilRemoved) {
  std::vector<std::pair<LogLevel, std::string>> seen;
  std::mutex mutex;
  const int id = AddLogSink([&](LogLevel level, const std::string& message) {
    std::lock_guard<std::mutex> lock(mutex);
    seen.emplace_back(level, message);
  });
  LogInfo("first");
  std::thread([] { LogError("from a worker"); }).join();
  RemoveLogSink(id);
  LogInfo("after removal");
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].first, LogLevel::kInfo);
  EXPECT_EQ(seen[0].second, "first");
  EXPECT_EQ(seen[1].first, LogLevel::kError);
  EXPECT_EQ(seen[1].second, "from a worker");
}

TEST(LoggingTest, MessagesBelowTheLevelAreDropped) {
  test::WarningCapture capture;
  std::vector<LogLevel> levels;
  const int id = AddLogSink([&](LogLevel level, const std::string&) { levels.push_back(level); });
  SetLogLevel(LogLevel::kError);
  LogWarning("dropped");
  LogError("kept");
  SetLogLevel(LogLevel::kInfo);
  LogDebug("dropped too");
  LogWarning("kept too");
  RemoveLogSink(id);
  EXPECT_EQ(levels, (std::vector<LogLevel>{LogLevel::kError, LogLevel::kWarning}));
  EXPECT_EQ(capture.Warnings(), std::vector<std::string>{"kept too"});
}

}  // namespace
}  // namespace rgbd::tracking
