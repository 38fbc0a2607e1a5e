#include "ui/shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMenu>
#include <QTableWidget>
#include <QVBoxLayout>

namespace rgbd::ui {

ShortcutsDialog::ShortcutsDialog(const QList<QAction*>& menus, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Keyboard Shortcuts"));
  auto* table = new QTableWidget(0, 3, this);
  table->setObjectName("shortcutTable");
  table->setHorizontalHeaderLabels({tr("Menu"), tr("Action"), tr("Key")});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  for (QAction* menu_action : menus) {
    QMenu* menu = menu_action->menu();
    if (!menu) continue;
    const QString menu_name = menu->title().remove('&');
    for (QAction* action : menu->actions()) {
      if (action->shortcut().isEmpty()) continue;
      table->insertRow(rows_);
      table->setItem(rows_, 0, new QTableWidgetItem(menu_name));
      table->setItem(rows_, 1, new QTableWidgetItem(action->text().remove('&')));
      table->setItem(rows_, 2,
                     new QTableWidgetItem(action->shortcut().toString(QKeySequence::NativeText)));
      ++rows_;
    }
  }
  table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table);
  layout->addWidget(buttons);
  resize(520, 480);
}

}  // namespace rgbd::ui
