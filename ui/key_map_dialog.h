#pragma once

#include <QDialog>
#include <QString>

class QKeySequence;
class QKeySequenceEdit;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace rgbd::ui {

class KeyMap;

// Settings ▸ Keyboard Shortcuts: every action of the key map with its key
// and default; the key pressed in the editor replaces the selected action's
// keys at once (saved in the settings). A key another action has is refused
// with a message naming that action.
class KeyMapDialog : public QDialog {
  Q_OBJECT

 public:
  explicit KeyMapDialog(KeyMap* keys, QWidget* parent = nullptr);

  // Selects the row of `id` (the editor then edits it).
  void Select(const QString& id);
  QString selectedId() const;
  // Gives the selected action `key` (empty: no key); false, with message(),
  // when another action has it.
  bool Assign(const QKeySequence& key);
  QString message() const;

 private:
  void Refill();
  void ApplyFilter();
  void OnSelectionChanged();
  void ShowMessage(const QString& text, bool error);

  KeyMap* keys_;
  QTableWidget* table_;
  QKeySequenceEdit* edit_;
  QLabel* target_;
  QLabel* message_;
  QLineEdit* filter_ = nullptr;
};

}  // namespace rgbd::ui
