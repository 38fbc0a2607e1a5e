#pragma once

#include <QKeySequence>
#include <QList>
#include <QObject>
#include <QString>
#include <vector>

class QAction;
class QMenuBar;

namespace rgbd::ui {

// The registry of the window's keyboard shortcuts: every action with a key,
// its default keys and the user's own, kept in QSettings under keys/<id>
// (absent: the defaults; "" : no key). The shortcuts dialog lists it and the
// settings dialog edits it, so neither can go stale.
//
// It also keeps shortcuts out of text fields: while a line edit, text edit,
// spin box or key sequence editor has the focus, keys without Ctrl, Alt or
// Meta go to the field (letters, Space, Return, arrows, Delete), not to the
// window's actions; function keys (F1: help) still reach the window.
class KeyMap : public QObject {
  Q_OBJECT

 public:
  struct Entry {
    QString id;    // "navigate.next_unreviewed_frame": the settings key keys/<id>
    QString menu;  // "Navigate"
    QString text;  // "Next Unreviewed Frame"
    QAction* action = nullptr;
    QList<QKeySequence> defaults;
  };

  explicit KeyMap(QObject* parent = nullptr);
  ~KeyMap() override;

  // Registers every action with a shortcut in the menus of `bar` (submenus
  // too), with its shortcuts as its defaults, then gives it the user's keys.
  // An action's id is its objectName when it has one, else the menu's and
  // the action's text in lower case ("edit.undo"); renaming an action
  // without an objectName forgets its user keys. Logs a warning for every
  // key two actions share (Qt then fires neither).
  void AddMenus(const QMenuBar* bar);
  // Registers one action (see AddMenus).
  void Add(const QString& id, const QString& menu, QAction* action);

  const std::vector<Entry>& entries() const { return entries_; }
  const Entry* Find(const QString& id) const;
  QList<QKeySequence> Keys(const QString& id) const;

  // The entry other than `id` that has `key`; null when none has.
  const Entry* ConflictOf(const QString& id, const QKeySequence& key) const;
  // Every key held by more than one action, as "Key: Menu ▸ Action, ...".
  QStringList Conflicts() const;

  // Gives `id` the keys `keys` (empty: none) and saves them (the setting is
  // removed when they are the defaults). Refuses, saying why in `error`, a
  // key another action has, or an unknown id.
  bool SetKeys(const QString& id, const QList<QKeySequence>& keys, QString* error = nullptr);
  void ResetToDefaults(const QString& id);
  void ResetAllToDefaults();

  static QString SettingsKey(const QString& id) { return "keys/" + id; }
  // "Ctrl+Shift+Z, Return" as shown to the user.
  static QString ToText(const QList<QKeySequence>& keys);
  // "Navigate ▸ Next Frame".
  static QString Title(const Entry& entry);

 signals:
  void keysChanged(const QString& id);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void Apply(Entry& entry, const QList<QKeySequence>& keys);
  Entry* FindMutable(const QString& id);

  std::vector<Entry> entries_;
};

}  // namespace rgbd::ui
