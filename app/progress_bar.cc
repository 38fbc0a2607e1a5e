#include "app/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace rgbd::app {

ProgressBar::ProgressBar(std::string label, std::FILE* out)
    : label_(std::move(label)), out_(out), tty_(isatty(fileno(out)) != 0) {}

ProgressBar::~ProgressBar() {
  if (!finished_ && tty_ && last_percent_ >= 0) std::fputc('\n', out_);
}

void ProgressBar::Update(double fraction, const std::string& detail) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int percent = static_cast<int>(std::floor(fraction * 100.0));
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    // Redraw at most 20 times a second, and always on a new percentage.
    if (percent == last_percent_ && now - last_draw_ < std::chrono::milliseconds(50)) return;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(filled, '#');
    bar.resize(kWidth, '.');
    std::fprintf(out_, "\r%s [%s] %3d%% %s\033[K", label_.c_str(), bar.c_str(), percent,
                 detail.c_str());
    std::fflush(out_);
  } else {
    if (percent / 10 == last_percent_ / 10 && last_percent_ >= 0) return;
    std::fprintf(out_, "%s %3d%% %s\n", label_.c_str(), percent / 10 * 10, detail.c_str());
  }
  last_percent_ = percent;
  last_draw_ = now;
}

void ProgressBar::Finish(const std::string& detail) {
  if (finished_) return;
  finished_ = true;
  if (tty_) {
    std::fprintf(out_, "\r%s done %s\033[K\n", label_.c_str(), detail.c_str());
  } else {
    std::fprintf(out_, "%s done %s\n", label_.c_str(), detail.c_str());
  }
  std::fflush(out_);
}

}  // namespace rgbd::app
