#pragma once

#include <QDialog>
#include <QList>

class QAction;

namespace rgbd::ui {

// Lists every menu action that has a shortcut, with its key, by menu.
class ShortcutsDialog : public QDialog {
  Q_OBJECT

 public:
  // `menus` are the menu bar's actions (each holding a menu).
  explicit ShortcutsDialog(const QList<QAction*>& menus, QWidget* parent = nullptr);

  int rowCount() const { return rows_; }

 private:
  int rows_ = 0;
};

}  // namespace rgbd::ui
