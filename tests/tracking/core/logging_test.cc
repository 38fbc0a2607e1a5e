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

// A warning quoting a hostile file (a 1 MB manifest word, binary bytes, a
// terminal escape) reaches the sinks printable and bounded, as DataError's
// messages do.
TEST(LoggingTest, MessagesAreShownPrintableAndBounded) {
  test::WarningCapture capture;
  LogWarning(std::string("a.csv: \"x\x1b[2J\0y\"", 16) + " \xC3\xA9 ok\nnext line");
  LogWarning("b.csv: " + std::string(1 << 20, 'x'));
  const auto warnings = capture.Warnings();
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("\"x\\x1B[2J\\x00y\" \xC3\xA9 ok\nnext line"), std::string::npos)
      << warnings[0];
  EXPECT_LT(warnings[1].size(), 2000u);
  EXPECT_EQ(warnings[1].rfind("b.csv: xxx", 0), 0u);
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
