#pragma once

#include <functional>
#include <string>

namespace rgbd::tracking {

// The one logging facade of the core. Messages go to stderr by default (never
// stdout, which belongs to the commands' output); the GUI adds a sink that
// shows them in its log panel.
enum class LogLevel { kDebug, kInfo, kWarning, kError };

void Log(LogLevel level, const std::string& message);
inline void LogDebug(const std::string& m) { Log(LogLevel::kDebug, m); }
inline void LogInfo(const std::string& m) { Log(LogLevel::kInfo, m); }
inline void LogWarning(const std::string& m) { Log(LogLevel::kWarning, m); }
inline void LogError(const std::string& m) { Log(LogLevel::kError, m); }

using LogSink = std::function<void(LogLevel, const std::string&)>;

// Adds a sink that receives every message from then on (from any thread);
// returns an id for RemoveLogSink.
int AddLogSink(LogSink sink);
void RemoveLogSink(int id);

// Messages below `level` are dropped; the default is kInfo.
void SetLogLevel(LogLevel level);

}  // namespace rgbd::tracking
