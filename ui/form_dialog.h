#pragma once

#include <QDialog>
#include <QFormLayout>
#include <QString>

namespace rgbd::ui {

// Lays out `dialog` as the window's small job dialogs are: `form` (its
// rows), a word-wrapped `note` under it, and OK / Cancel; then runs it.
// Returns whether the person pressed OK. The dialog owns `form` afterwards.
bool ExecFormDialog(QDialog& dialog, QFormLayout* form, const QString& note);

}  // namespace rgbd::ui
