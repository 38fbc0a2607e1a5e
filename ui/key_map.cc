#include "ui/key_map.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QKeySequenceEdit>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QSettings>
#include <QTextEdit>
#include <algorithm>
#include <functional>
#include <map>

#include "tracking/core/logging.h"

namespace rgbd::ui {
namespace {

// "Fully &Occluded (no box)" -> "fully_occluded_no_box".
QString Slug(QString text) {
  text.remove('&');
  QString slug;
  bool gap = false;
  for (const QChar c : text.toLower()) {
    if (c.isLetterOrNumber() && c.unicode() < 128) {
      if (gap && !slug.isEmpty()) slug += '_';
      slug += c;
      gap = false;
    } else {
      gap = true;
    }
  }
  return slug;
}

QString Plain(QString text) {
  text.remove('&');
  text.remove(QChar(0x2026));  // …
  return text.trimmed();
}

QList<QKeySequence> NonEmpty(const QList<QKeySequence>& keys) {
  QList<QKeySequence> result;
  for (const QKeySequence& key : keys) {
    if (!key.isEmpty() && !result.contains(key)) result << key;
  }
  return result;
}

// The widgets that take typed keys for themselves.
bool IsTextField(QObject* object) {
  if (qobject_cast<QLineEdit*>(object) || qobject_cast<QTextEdit*>(object) ||
      qobject_cast<QPlainTextEdit*>(object) || qobject_cast<QAbstractSpinBox*>(object) ||
      qobject_cast<QKeySequenceEdit*>(object)) {
    return true;
  }
  const auto* combo = qobject_cast<QComboBox*>(object);
  return combo && combo->isEditable();
}

}  // namespace

KeyMap::KeyMap(QObject* parent) : QObject(parent) {
  if (qApp) qApp->installEventFilter(this);
}

KeyMap::~KeyMap() = default;

bool KeyMap::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::ShortcutOverride && IsTextField(watched)) {
    auto* key = static_cast<QKeyEvent*>(event);
    const auto chords = Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier;
    const bool function_key = key->key() >= Qt::Key_F1 && key->key() <= Qt::Key_F35;
    if (!(key->modifiers() & chords) && !function_key) {
      key->accept();  // the key goes to the field as a key press
      return true;
    }
  }
  return QObject::eventFilter(watched, event);
}

void KeyMap::AddMenus(const QMenuBar* bar) {
  std::function<void(const QMenu*, const QString&, const QString&)> walk =
      [this, &walk](const QMenu* menu, const QString& id_prefix, const QString& title) {
        for (QAction* action : menu->actions()) {
          if (action->menu()) {
            walk(action->menu(), id_prefix + Slug(action->menu()->title()) + ".", title);
            continue;
          }
          if (action->isSeparator() || action->shortcuts().isEmpty()) continue;
          const bool known = std::any_of(entries_.begin(), entries_.end(),
                                         [action](const Entry& e) { return e.action == action; });
          if (known) continue;
          QString id = action->objectName().isEmpty() ? id_prefix + Slug(action->text())
                                                      : action->objectName();
          for (int n = 2; Find(id); ++n) id = id.section('#', 0, 0) + "#" + QString::number(n);
          Add(id, title, action);
        }
      };
  for (QAction* top : bar->actions()) {
    if (const QMenu* menu = top->menu()) walk(menu, Slug(menu->title()) + ".", Plain(menu->title()));
  }
  for (const QString& conflict : Conflicts()) {
    tracking::LogWarning("Keyboard shortcut used twice (neither works): " +
                         conflict.toStdString());
  }
}

void KeyMap::Add(const QString& id, const QString& menu, QAction* action) {
  Entry entry;
  entry.id = id;
  entry.menu = menu;
  entry.text = Plain(action->text());
  entry.action = action;
  entry.defaults = NonEmpty(action->shortcuts());
  const QSettings settings;
  if (settings.contains(SettingsKey(id))) {
    const QString stored = settings.value(SettingsKey(id)).toString();
    Apply(entry, NonEmpty(QKeySequence::listFromString(stored, QKeySequence::PortableText)));
  }
  entries_.push_back(entry);
}

const KeyMap::Entry* KeyMap::Find(const QString& id) const {
  for (const Entry& entry : entries_) {
    if (entry.id == id) return &entry;
  }
  return nullptr;
}

KeyMap::Entry* KeyMap::FindMutable(const QString& id) {
  return const_cast<Entry*>(static_cast<const KeyMap*>(this)->Find(id));
}

QList<QKeySequence> KeyMap::Keys(const QString& id) const {
  const Entry* entry = Find(id);
  return entry ? entry->action->shortcuts() : QList<QKeySequence>();
}

const KeyMap::Entry* KeyMap::ConflictOf(const QString& id, const QKeySequence& key) const {
  if (key.isEmpty()) return nullptr;
  for (const Entry& entry : entries_) {
    if (entry.id != id && entry.action->shortcuts().contains(key)) return &entry;
  }
  return nullptr;
}

QStringList KeyMap::Conflicts() const {
  std::map<QString, QStringList> users;  // key -> actions
  for (const Entry& entry : entries_) {
    for (const QKeySequence& key : entry.action->shortcuts()) {
      users[key.toString(QKeySequence::PortableText)] << Title(entry);
    }
  }
  QStringList conflicts;
  for (const auto& [key, titles] : users) {
    if (titles.size() > 1) conflicts << key + ": " + titles.join(", ");
  }
  return conflicts;
}

bool KeyMap::SetKeys(const QString& id, const QList<QKeySequence>& keys, QString* error) {
  Entry* entry = FindMutable(id);
  if (!entry) {
    if (error) *error = tr("There is no action %1.").arg(id);
    return false;
  }
  const QList<QKeySequence> wanted = NonEmpty(keys);
  for (const QKeySequence& key : wanted) {
    if (const Entry* other = ConflictOf(id, key)) {
      if (error) {
        *error = tr("%1 is already the key of %2. Give that action another key first, or "
                    "choose another key.")
                     .arg(key.toString(QKeySequence::NativeText), Title(*other));
      }
      return false;
    }
  }
  Apply(*entry, wanted);
  QSettings settings;
  if (wanted == entry->defaults) {
    settings.remove(SettingsKey(id));
  } else {
    settings.setValue(SettingsKey(id), QKeySequence::listToString(wanted, QKeySequence::PortableText));
  }
  emit keysChanged(id);
  return true;
}

void KeyMap::ResetToDefaults(const QString& id) {
  Entry* entry = FindMutable(id);
  if (!entry) return;
  // A default another action took over is left off rather than shared.
  QList<QKeySequence> keys;
  for (const QKeySequence& key : entry->defaults) {
    if (!ConflictOf(id, key)) keys << key;
  }
  Apply(*entry, keys);
  QSettings settings;
  if (keys == entry->defaults) {
    settings.remove(SettingsKey(id));
  } else {
    settings.setValue(SettingsKey(id), QKeySequence::listToString(keys, QKeySequence::PortableText));
  }
  emit keysChanged(id);
}

void KeyMap::ResetAllToDefaults() {
  QSettings settings;
  for (Entry& entry : entries_) {
    Apply(entry, entry.defaults);
    settings.remove(SettingsKey(entry.id));
  }
  emit keysChanged(QString());
}

void KeyMap::Apply(Entry& entry, const QList<QKeySequence>& keys) {
  entry.action->setShortcuts(keys);
}

QString KeyMap::ToText(const QList<QKeySequence>& keys) {
  QStringList texts;
  for (const QKeySequence& key : keys) texts << key.toString(QKeySequence::NativeText);
  return texts.join(", ");
}

QString KeyMap::Title(const Entry& entry) {
  return entry.menu + QString::fromUtf8(" \u25B8 ") + entry.text;
}

}  // namespace rgbd::ui
