#include "ui/log_panel.h"

#include <QDateTime>
#include <QMetaObject>

namespace rgbd::ui {

LogPanel::LogPanel(QWidget* parent) : QPlainTextEdit(parent) {
  setReadOnly(true);
  setMaximumBlockCount(2000);
  sink_id_ = tracking::AddLogSink([this](tracking::LogLevel level, const std::string& text) {
    const QString message = QString::fromStdString(text);
    const int level_value = static_cast<int>(level);
    QMetaObject::invokeMethod(
        this, [this, level_value, message] { Append(level_value, message); },
        Qt::QueuedConnection);
  });
}

LogPanel::~LogPanel() { tracking::RemoveLogSink(sink_id_); }

void LogPanel::Append(int level, const QString& message) {
  static const char* const kNames[] = {"debug", "info", "warning", "error"};
  const char* name = level >= 0 && level < 4 ? kNames[level] : "info";
  appendPlainText(QString("%1 %2: %3")
                      .arg(QDateTime::currentDateTime().toString("hh:mm:ss"), name, message));
}

}  // namespace rgbd::ui
