#include "ui/shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/key_map.h"

namespace rgbd::ui {

ShortcutsDialog::ShortcutsDialog(const KeyMap& keys, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Keyboard Shortcuts"));
  auto* table = new QTableWidget(0, 3, this);
  table->setObjectName("shortcutTable");
  table->setHorizontalHeaderLabels({tr("Menu"), tr("Action"), tr("Key")});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionMode(QAbstractItemView::NoSelection);
  table->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
  for (const KeyMap::Entry& entry : keys.entries()) {
    const QList<QKeySequence> current = entry.action->shortcuts();
    if (current.isEmpty()) continue;
    table->insertRow(rows_);
    table->setItem(rows_, 0, new QTableWidgetItem(entry.menu));
    table->setItem(rows_, 1, new QTableWidgetItem(entry.text));
    table->setItem(rows_, 2, new QTableWidgetItem(KeyMap::ToText(current)));
    ++rows_;
  }
  table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  table->resizeColumnToContents(0);
  auto* hint = new QLabel(tr("Change them in Settings \u25B8 Keyboard Shortcuts. Keys without "
                             "Ctrl or Alt go to a text field while it has the focus."),
                          this);
  hint->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table);
  layout->addWidget(hint);
  layout->addWidget(buttons);
  resize(560, 560);
}

}  // namespace rgbd::ui
