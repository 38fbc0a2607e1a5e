#include "app/progress_bar.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace rgbd::app {
namespace {

std::string Contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string out;
  char buffer[256];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) out.append(buffer, n);
  return out;
}

TEST(ProgressBarTest, OffATerminalItPrintsALineEveryTenPercent) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    ProgressBar bar("synth", file);
    for (int i = 0; i <= 200; ++i) bar.Update(i / 200.0);
    bar.Finish("/tmp/out");
  }
  const std::string text = Contents(file);
  std::fclose(file);
  int lines = 0;
  for (char c : text) lines += c == '\n';
  EXPECT_EQ(lines, 12);  // 0 %, 10 %, ..., 100 %, and "done"
  EXPECT_NE(text.find("synth  50% "), std::string::npos) << text;
  EXPECT_NE(text.find("synth done /tmp/out"), std::string::npos);
  EXPECT_EQ(text.find('\r'), std::string::npos);  // no redraws in a log
}

TEST(ProgressBarTest, ClampsFractionsOutsideZeroToOne) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    ProgressBar bar("eval", file);
    bar.Update(-0.5);
    bar.Update(1.7);
  }
  const std::string text = Contents(file);
  std::fclose(file);
  EXPECT_NE(text.find("eval   0% "), std::string::npos) << text;
  EXPECT_NE(text.find("eval 100% "), std::string::npos) << text;
}

}  // namespace
}  // namespace rgbd::app
