#pragma once

#include <QPlainTextEdit>

#include "tracking/core/logging.h"

namespace rgbd::ui {

// Shows the core's log messages (from any thread) as they arrive.
class LogPanel : public QPlainTextEdit {
  Q_OBJECT

 public:
  explicit LogPanel(QWidget* parent = nullptr);
  ~LogPanel() override;

 public slots:
  void Append(int level, const QString& message);

 private:
  int sink_id_ = 0;
};

}  // namespace rgbd::ui
