#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace rgbd::app {

// A terminal progress bar on stderr. On a terminal it redraws one line; when
// stderr is not a terminal (CI logs, pipes) it prints a line every 10 %.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label, std::FILE* out = stderr);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // `fraction` in [0, 1]; `detail` is shown after the percentage.
  void Update(double fraction, const std::string& detail = "");
  void Finish(const std::string& detail = "");

 private:
  std::string label_;
  std::FILE* out_;
  bool tty_;
  bool finished_ = false;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace rgbd::app
