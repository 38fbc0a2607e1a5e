#include "tracking/core/logging.h"

#include "tracking/core/data_error.h"

#include <spdlog/sinks/base_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <map>
#include <memory>
#include <mutex>

namespace rgbd::tracking {
namespace {

spdlog::level::level_enum ToSpd(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return spdlog::level::debug;
    case LogLevel::kInfo:
      return spdlog::level::info;
    case LogLevel::kWarning:
      return spdlog::level::warn;
    case LogLevel::kError:
      return spdlog::level::err;
  }
  return spdlog::level::info;
}

LogLevel FromSpd(spdlog::level::level_enum level) {
  switch (level) {
    case spdlog::level::trace:
    case spdlog::level::debug:
      return LogLevel::kDebug;
    case spdlog::level::info:
      return LogLevel::kInfo;
    case spdlog::level::warn:
      return LogLevel::kWarning;
    default:
      return LogLevel::kError;
  }
}

// Forwards each message to the sinks added with AddLogSink.
class CallbackSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  int Add(LogSink sink) {
    std::lock_guard<std::mutex> lock(sinks_mutex_);
    sinks_[next_id_] = std::move(sink);
    return next_id_++;
  }
  void Remove(int id) {
    std::lock_guard<std::mutex> lock(sinks_mutex_);
    sinks_.erase(id);
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    const std::string text(msg.payload.data(), msg.payload.size());
    std::lock_guard<std::mutex> lock(sinks_mutex_);
    for (const auto& [id, sink] : sinks_) sink(FromSpd(msg.level), text);
  }
  void flush_() override {}

 private:
  std::mutex sinks_mutex_;
  std::map<int, LogSink> sinks_;
  int next_id_ = 1;
};

struct Logger {
  std::shared_ptr<CallbackSink> callbacks = std::make_shared<CallbackSink>();
  std::shared_ptr<spdlog::logger> logger;

  Logger() {
    auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    console->set_pattern("%^%l%$: %v");
    logger = std::make_shared<spdlog::logger>(
        "rgbdtrack", spdlog::sinks_init_list{console, callbacks});
    logger->set_level(spdlog::level::info);
  }
};

Logger& TheLogger() {
  static Logger logger;  // the process-wide facade; its state is only sinks
  return logger;
}

}  // namespace

void Log(LogLevel level, const std::string& message) {
  // A warning may quote what a hostile file holds (a 1 MB "category", binary
  // names): shown printable and bounded, as DataError's messages are.
  constexpr std::size_t kMaxShownLine = 1600;
  TheLogger().logger->log(ToSpd(level), "{}", Printable(message, kMaxShownLine));
}

int AddLogSink(LogSink sink) { return TheLogger().callbacks->Add(std::move(sink)); }

void RemoveLogSink(int id) { TheLogger().callbacks->Remove(id); }

void SetLogLevel(LogLevel level) { TheLogger().logger->set_level(ToSpd(level)); }

}  // namespace rgbd::tracking
