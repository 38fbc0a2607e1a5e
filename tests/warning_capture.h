#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "tracking/core/logging.h"

namespace rgbd::test {

// Collects the warnings the core logs (from any thread) while it lives.
class WarningCapture {
 public:
  WarningCapture()
      : id_(tracking::AddLogSink([this](tracking::LogLevel level, const std::string& message) {
          if (level != tracking::LogLevel::kWarning) return;
          std::lock_guard<std::mutex> lock(mutex_);
          warnings_.push_back(message);
        })) {}
  ~WarningCapture() { tracking::RemoveLogSink(id_); }
  WarningCapture(const WarningCapture&) = delete;
  WarningCapture& operator=(const WarningCapture&) = delete;

  std::vector<std::string> Warnings() {
    std::lock_guard<std::mutex> lock(mutex_);
    return warnings_;
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> warnings_;
  int id_;
};

}  // namespace rgbd::test
