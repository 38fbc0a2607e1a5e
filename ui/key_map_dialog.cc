#include "ui/key_map_dialog.h"

#include <QAction>
#include <QColor>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeySequenceEdit>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/key_map.h"

namespace rgbd::ui {

KeyMapDialog::KeyMapDialog(KeyMap* keys, QWidget* parent)
    : QDialog(parent),
      keys_(keys),
      table_(new QTableWidget(0, 4, this)),
      edit_(new QKeySequenceEdit(this)),
      target_(new QLabel(this)),
      message_(new QLabel(this)) {
  setWindowTitle(tr("Keyboard Shortcuts Settings"));
  table_->setObjectName("keyTable");
  table_->setHorizontalHeaderLabels({tr("Menu"), tr("Action"), tr("Key"), tr("Default")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
  edit_->setObjectName("keyEdit");
  message_->setObjectName("keyMessage");
  message_->setWordWrap(true);
  message_->setMinimumHeight(2 * message_->fontMetrics().height());

  auto* clear = new QPushButton(tr("&No Key"), this);
  clear->setObjectName("clearKey");
  auto* reset = new QPushButton(tr("&Default"), this);
  reset->setObjectName("resetKey");
  auto* editor = new QHBoxLayout;
  editor->addWidget(target_);
  editor->addWidget(edit_, 1);
  editor->addWidget(clear);
  editor->addWidget(reset);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  QPushButton* reset_all =
      buttons->addButton(tr("Restore &All Defaults"), QDialogButtonBox::ResetRole);
  reset_all->setObjectName("resetAllKeys");
  // Return and Escape belong to the key editor while it records.
  for (QAbstractButton* button : buttons->buttons()) {
    if (auto* push = qobject_cast<QPushButton*>(button)) push->setAutoDefault(false);
  }
  clear->setAutoDefault(false);
  reset->setAutoDefault(false);

  auto* layout = new QVBoxLayout(this);
  auto* hint = new QLabel(tr("Select an action, click the key field and press the new key."), this);
  filter_ = new QLineEdit(this);
  filter_->setObjectName("keyFilter");
  filter_->setPlaceholderText(tr("Filter by menu, action or key"));
  filter_->setClearButtonEnabled(true);
  connect(filter_, &QLineEdit::textChanged, this, &KeyMapDialog::ApplyFilter);
  layout->addWidget(hint);
  layout->addWidget(filter_);
  layout->addWidget(table_, 1);
  layout->addLayout(editor);
  layout->addWidget(message_);
  layout->addWidget(buttons);

  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(table_, &QTableWidget::itemSelectionChanged, this, &KeyMapDialog::OnSelectionChanged);
  connect(edit_, &QKeySequenceEdit::editingFinished, this, [this] {
    const QKeySequence pressed = edit_->keySequence();
    // One chord: the first key pressed.
    Assign(pressed.isEmpty() ? QKeySequence() : QKeySequence(pressed[0]));
  });
  connect(clear, &QPushButton::clicked, this, [this] { Assign(QKeySequence()); });
  connect(reset, &QPushButton::clicked, this, [this] {
    const QString id = selectedId();
    if (id.isEmpty()) return;
    keys_->ResetToDefaults(id);
    Refill();
    ShowMessage(tr("%1 has its default key again.").arg(KeyMap::Title(*keys_->Find(id))), false);
  });
  connect(reset_all, &QPushButton::clicked, this, [this] {
    keys_->ResetAllToDefaults();
    Refill();
    ShowMessage(tr("Every action has its default key again."), false);
  });
  Refill();
  if (table_->rowCount() > 0) table_->selectRow(0);
  resize(640, 620);
}

void KeyMapDialog::Refill() {
  const QString selected = selectedId();
  const QSignalBlocker block(table_);
  table_->setRowCount(0);
  const auto& entries = keys_->entries();
  for (int row = 0; row < static_cast<int>(entries.size()); ++row) {
    const KeyMap::Entry& entry = entries[static_cast<size_t>(row)];
    table_->insertRow(row);
    auto* menu = new QTableWidgetItem(entry.menu);
    menu->setData(Qt::UserRole, entry.id);
    table_->setItem(row, 0, menu);
    table_->setItem(row, 1, new QTableWidgetItem(entry.text));
    const QList<QKeySequence> current = entry.action->shortcuts();
    auto* key = new QTableWidgetItem(current.isEmpty() ? tr("none") : KeyMap::ToText(current));
    if (current != entry.defaults) {
      QFont bold = key->font();
      bold.setBold(true);
      key->setFont(bold);
    }
    // A key two actions share (a settings file from another version, say)
    // works for neither.
    for (const QKeySequence& k : current) {
      if (const KeyMap::Entry* other = keys_->ConflictOf(entry.id, k)) {
        key->setForeground(QColor(198, 40, 40));
        key->setToolTip(tr("%1 is also the key of %2: neither works until one changes.")
                            .arg(k.toString(QKeySequence::NativeText), KeyMap::Title(*other)));
      }
    }
    table_->setItem(row, 2, key);
    table_->setItem(row, 3, new QTableWidgetItem(KeyMap::ToText(entry.defaults)));
    if (entry.id == selected) table_->selectRow(row);
  }
  table_->resizeColumnToContents(0);
  table_->resizeColumnToContents(2);
  ApplyFilter();
}

void KeyMapDialog::ApplyFilter() {
  const QString text = filter_ ? filter_->text() : QString();
  for (int row = 0; row < table_->rowCount(); ++row) {
    bool match = text.isEmpty();
    for (int column = 0; column < table_->columnCount() && !match; ++column) {
      match = table_->item(row, column)->text().contains(text, Qt::CaseInsensitive);
    }
    table_->setRowHidden(row, !match);
  }
}

void KeyMapDialog::Select(const QString& id) {
  for (int row = 0; row < table_->rowCount(); ++row) {
    if (table_->item(row, 0)->data(Qt::UserRole).toString() == id) {
      table_->selectRow(row);
      return;
    }
  }
}

QString KeyMapDialog::selectedId() const {
  const QList<QTableWidgetItem*> items = table_->selectedItems();
  for (QTableWidgetItem* item : items) {
    if (item->column() == 0) return item->data(Qt::UserRole).toString();
  }
  return {};
}

void KeyMapDialog::OnSelectionChanged() {
  const KeyMap::Entry* entry = keys_->Find(selectedId());
  if (!entry) return;
  target_->setText(tr("%1:").arg(entry->text));
  const QList<QKeySequence> current = entry->action->shortcuts();
  const QSignalBlocker block(edit_);
  edit_->setKeySequence(current.isEmpty() ? QKeySequence() : current.first());
}

bool KeyMapDialog::Assign(const QKeySequence& key) {
  const QString id = selectedId();
  const KeyMap::Entry* entry = keys_->Find(id);
  if (!entry) return false;
  QString error;
  const QList<QKeySequence> keys = key.isEmpty() ? QList<QKeySequence>() : QList<QKeySequence>{key};
  if (!keys_->SetKeys(id, keys, &error)) {
    ShowMessage(error, true);
    OnSelectionChanged();  // the editor shows the key the action still has
    return false;
  }
  Refill();
  ShowMessage(key.isEmpty() ? tr("%1 has no key now.").arg(KeyMap::Title(*entry))
                            : tr("%1 is now %2.")
                                  .arg(KeyMap::Title(*entry),
                                       key.toString(QKeySequence::NativeText)),
              false);
  return true;
}

QString KeyMapDialog::message() const { return message_->text(); }

void KeyMapDialog::ShowMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? "color: #c62828; font-weight: bold;" : "color: palette(text);");
}

}  // namespace rgbd::ui
