#pragma once

#include <QDialog>

namespace rgbd::ui {

class KeyMap;

// Lists every action of the key map with its keys (the user's, when they
// remapped it), by menu.
class ShortcutsDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ShortcutsDialog(const KeyMap& keys, QWidget* parent = nullptr);

  int rowCount() const { return rows_; }

 private:
  int rows_ = 0;
};

}  // namespace rgbd::ui
