// The key map through the real main window: every key registered once,
// remapped keys saved in the settings (a throwaway folder: ui_test_main),
// conflicts refused by name, the help and settings dialogs, and keys that
// stay out of text fields but keep working after a mouse edit.
#include "ui/key_map.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QKeySequenceEdit>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
// Mouse moves as real events through the window.
#define QTEST_QPA_MOUSE_HANDLING
#include <QTest>

#include "annotation/annotation_session.h"
#include "tests/test_support.h"
#include "tests/ui/ui_fixtures.h"
#include "ui/annotation_controller.h"
#include "ui/frame_view.h"
#include "ui/key_map_dialog.h"
#include "ui/main_window.h"
#include "ui/sequence_controller.h"
#include "ui/shortcuts_dialog.h"

namespace rgbd::ui {
namespace {

const QString kNextUnreviewed = "navigate.next_unreviewed_frame";

QString KeyInHelp(const ShortcutsDialog& dialog, const QString& action) {
  auto* table = dialog.findChild<QTableWidget*>("shortcutTable");
  for (int row = 0; table && row < table->rowCount(); ++row) {
    if (table->item(row, 1)->text() == action) return table->item(row, 2)->text();
  }
  return {};
}

class KeyMapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QSettings().remove("keys");
    seq = test::WriteTinyPtbSequence(dir.path(), "tiny", 8);
  }
  void TearDown() override { QSettings().remove("keys"); }
  test::TempDir dir;
  std::filesystem::path seq;
};

TEST_F(KeyMapTest, EveryKeyOfTheWindowIsRegisteredAndNoTwoActionsShareOne) {
  MainWindow window;
  const KeyMap* keys = window.keyMap();
  EXPECT_TRUE(keys->Conflicts().isEmpty()) << keys->Conflicts().join("\n").toStdString();
  EXPECT_GE(keys->entries().size(), 40u);
  const KeyMap::Entry* next = keys->Find(kNextUnreviewed);
  ASSERT_NE(next, nullptr);
  EXPECT_EQ(next->menu, "Navigate");
  EXPECT_EQ(next->defaults, QList<QKeySequence>{QKeySequence("U")});
  ASSERT_NE(keys->Find("edit.undo"), nullptr);
  EXPECT_EQ(keys->Keys("edit.undo"), QList<QKeySequence>{QKeySequence("Ctrl+Z")});
  // CVAT's step keys next to ours.
  EXPECT_EQ(keys->Keys("navigate.forward_10_frames"),
            (QList<QKeySequence>{QKeySequence("V"), QKeySequence("Shift+F")}));
  ASSERT_NE(keys->Find("settings.keyboard_shortcuts"), nullptr);
}

TEST_F(KeyMapTest, ARemappedKeyIsSavedUsedAndListedInTheHelp) {
  {
    MainWindow window;
    KeyMap* keys = window.keyMap();
    QString error;
    ASSERT_TRUE(keys->SetKeys(kNextUnreviewed, {QKeySequence("Ctrl+U")}, &error))
        << error.toStdString();
    EXPECT_EQ(QSettings().value("keys/" + kNextUnreviewed).toString(), "Ctrl+U");
    EXPECT_EQ(keys->Find(kNextUnreviewed)->action->shortcut(), QKeySequence("Ctrl+U"));
    ShortcutsDialog help(*keys);
    EXPECT_EQ(KeyInHelp(help, "Next Unreviewed Frame"),
              QKeySequence("Ctrl+U").toString(QKeySequence::NativeText));
  }
  // A new window (a new run) has the user's key.
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
  EXPECT_EQ(window.keyMap()->Keys(kNextUnreviewed), QList<QKeySequence>{QKeySequence("Ctrl+U")});
  ASSERT_TRUE(window.annotation()->session()->Clear(5, 7));
  QTest::keyClick(window.frameView(), Qt::Key_U);  // no longer its key
  EXPECT_EQ(window.controller()->index(), 0);
  QTest::keyClick(window.frameView(), Qt::Key_U, Qt::ControlModifier);
  EXPECT_EQ(window.controller()->index(), 5);
  // Back to the default: the setting goes.
  window.keyMap()->ResetToDefaults(kNextUnreviewed);
  EXPECT_FALSE(QSettings().contains("keys/" + kNextUnreviewed));
  EXPECT_EQ(window.keyMap()->Keys(kNextUnreviewed), QList<QKeySequence>{QKeySequence("U")});
}

TEST_F(KeyMapTest, AKeyAnotherActionHasIsRefusedNamingThatAction) {
  MainWindow window;
  KeyMap* keys = window.keyMap();
  QString error;
  EXPECT_FALSE(keys->SetKeys(kNextUnreviewed, {QKeySequence("F")}, &error));
  EXPECT_TRUE(error.contains("Navigate \u25B8 Next Frame")) << error.toStdString();
  EXPECT_EQ(keys->Keys(kNextUnreviewed), QList<QKeySequence>{QKeySequence("U")});
  EXPECT_FALSE(QSettings().contains("keys/" + kNextUnreviewed));
  // No key at all is allowed, and saved as such.
  EXPECT_TRUE(keys->SetKeys(kNextUnreviewed, {}, &error));
  EXPECT_TRUE(keys->Keys(kNextUnreviewed).isEmpty());
  EXPECT_EQ(QSettings().value("keys/" + kNextUnreviewed).toString(), "");
  MainWindow again;
  EXPECT_TRUE(again.keyMap()->Keys(kNextUnreviewed).isEmpty());
}

TEST_F(KeyMapTest, TheSettingsDialogTakesAPressedKeyRefusesATakenOneAndResets) {
  MainWindow window;  // not shown: its own keys stay quiet
  KeyMap* keys = window.keyMap();
  KeyMapDialog dialog(keys);
  dialog.show();
  dialog.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&dialog));
  dialog.Select(kNextUnreviewed);
  ASSERT_EQ(dialog.selectedId(), kNextUnreviewed);
  auto* edit = dialog.findChild<QKeySequenceEdit*>("keyEdit");
  ASSERT_NE(edit, nullptr);
  EXPECT_EQ(edit->keySequence(), QKeySequence("U"));
  const auto press = [edit](Qt::Key key, Qt::KeyboardModifiers modifiers = {}) {
    edit->setFocus();
    edit->clear();
    QSignalSpy finished(edit, &QKeySequenceEdit::editingFinished);
    QTest::keyClick(edit, key, modifiers);
    return finished.wait(5000);
  };
  ASSERT_TRUE(press(Qt::Key_T));  // Track Forward's
  EXPECT_TRUE(dialog.message().contains("Track Forward")) << dialog.message().toStdString();
  EXPECT_EQ(keys->Keys(kNextUnreviewed), QList<QKeySequence>{QKeySequence("U")});
  EXPECT_EQ(edit->keySequence(), QKeySequence("U"));
  if (qEnvironmentVariableIsSet("RGBD_UI_SCREENSHOTS")) {
    dialog.grab().save(qEnvironmentVariable("RGBD_UI_SCREENSHOTS") + "/key_conflict.png");
  }

  ASSERT_TRUE(press(Qt::Key_Y));
  EXPECT_EQ(keys->Keys(kNextUnreviewed), QList<QKeySequence>{QKeySequence("Y")});
  EXPECT_EQ(QSettings().value("keys/" + kNextUnreviewed).toString(), "Y");
  EXPECT_TRUE(dialog.message().contains("Next Unreviewed Frame is now Y"))
      << dialog.message().toStdString();
  if (qEnvironmentVariableIsSet("RGBD_UI_SCREENSHOTS")) {
    dialog.grab().save(qEnvironmentVariable("RGBD_UI_SCREENSHOTS") + "/key_settings.png");
    ShortcutsDialog help(*keys);
    help.show();
    QTest::qWait(100);
    help.grab().save(qEnvironmentVariable("RGBD_UI_SCREENSHOTS") + "/shortcuts_help.png");
  }

  // The filter keeps the matching rows (it is a text field: the keys type).
  auto* filter = dialog.findChild<QLineEdit*>("keyFilter");
  auto* table = dialog.findChild<QTableWidget*>("keyTable");
  ASSERT_NE(filter, nullptr);
  ASSERT_NE(table, nullptr);
  filter->setFocus();
  QTest::keyClicks(filter, "unrev");
  int shown = 0;
  for (int row = 0; row < table->rowCount(); ++row) shown += !table->isRowHidden(row);
  EXPECT_EQ(shown, 2);  // next and previous unreviewed frame
  EXPECT_EQ(keys->Keys(kNextUnreviewed), QList<QKeySequence>{QKeySequence("Y")});

  auto* reset_all = dialog.findChild<QPushButton*>("resetAllKeys");
  ASSERT_NE(reset_all, nullptr);
  QTest::mouseClick(reset_all, Qt::LeftButton);
  EXPECT_EQ(keys->Keys(kNextUnreviewed), QList<QKeySequence>{QKeySequence("U")});
  EXPECT_FALSE(QSettings().contains("keys/" + kNextUnreviewed));
}

TEST_F(KeyMapTest, AStoredKeyAnotherActionHasIsReportedAndMarked) {
  // Settings from elsewhere giving Next Unreviewed Frame the key of Next Frame.
  QSettings().setValue("keys/" + kNextUnreviewed, "F");
  MainWindow window;
  const QStringList conflicts = window.keyMap()->Conflicts();
  ASSERT_EQ(conflicts.size(), 1);
  EXPECT_TRUE(conflicts[0].startsWith("F: ")) << conflicts[0].toStdString();
  EXPECT_TRUE(conflicts[0].contains("Next Unreviewed Frame"));
  KeyMapDialog dialog(window.keyMap());
  auto* table = dialog.findChild<QTableWidget*>("keyTable");
  ASSERT_NE(table, nullptr);
  int marked = 0;
  for (int row = 0; row < table->rowCount(); ++row) {
    marked += !table->item(row, 2)->toolTip().isEmpty();
  }
  EXPECT_EQ(marked, 2);  // both actions
  // Resetting one of them ends it.
  window.keyMap()->ResetToDefaults(kNextUnreviewed);
  EXPECT_TRUE(window.keyMap()->Conflicts().isEmpty());
}

// Drags with the left button from one image position to another.
void Drag(FrameView* view, QPointF from, QPointF to) {
  const QPoint a = view->ImageToWidget(from).toPoint();
  const QPoint b = view->ImageToWidget(to).toPoint();
  QTest::mousePress(view, Qt::LeftButton, {}, a);
  QTest::mouseMove(view, (a + b) / 2);
  QTest::mouseMove(view, b);
  QTest::mouseRelease(view, Qt::LeftButton, {}, b);
}

TEST_F(KeyMapTest, KeysGoToATextFieldWithTheFocusAndToTheWindowAfterAMouseDraw) {
  MainWindow window;
  auto* dock = new QDockWidget("Notes", &window);
  auto* field = new QLineEdit(dock);
  dock->setWidget(field);
  window.addDockWidget(Qt::RightDockWidgetArea, dock);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
  ASSERT_TRUE(window.OpenSequence(QString::fromStdString(seq.string())));
  annotation::AnnotationSession* session = window.annotation()->session();
  ASSERT_TRUE(session->Clear(1, 7));
  ASSERT_EQ(session->ApplyProposals(1, {{tracking::Box{5, 5, 10, 8}, 0.7}}), 1);
  window.controller()->SetIndex(1);
  const annotation::FrameAnnotation proposal = session->At(1);

  field->setFocus();
  ASSERT_TRUE(QTest::qWaitFor([field] { return QApplication::focusWidget() == field; }, 2000));
  // Letters, Return, the arrows and Space: typed, not shortcuts.
  QTest::keyClick(field, Qt::Key_F);
  QTest::keyClick(field, Qt::Key_U);
  QTest::keyClick(field, Qt::Key_Return);  // would accept the proposal
  QTest::keyClick(field, Qt::Key_Up);      // would nudge the box
  QTest::keyClick(field, Qt::Key_Space);   // would play
  EXPECT_EQ(field->text(), "fu ");
  EXPECT_EQ(window.controller()->index(), 1);
  EXPECT_EQ(session->At(1), proposal);
  EXPECT_FALSE(window.controller()->playing());
  // A key with Ctrl still reaches the window.
  EXPECT_TRUE(window.annotation()->IsDirty());
  QTest::keyClick(field, Qt::Key_S, Qt::ControlModifier);
  EXPECT_FALSE(window.annotation()->IsDirty());

  // A box drawn with the mouse on frame 1, then the keys work again.
  Drag(window.frameView(), {18, 12}, {28, 20});
  EXPECT_EQ(session->At(1).provenance, annotation::Provenance::kManual);
  QTest::keyClick(&window, Qt::Key_U);
  EXPECT_EQ(window.controller()->index(), 2);
  QTest::keyClick(&window, Qt::Key_U, Qt::ShiftModifier);
  EXPECT_EQ(window.controller()->index(), 2) << "frames 0 and 1 are confirmed";
  QTest::keyClick(&window, Qt::Key_D);
  EXPECT_EQ(window.controller()->index(), 1);
}

}  // namespace
}  // namespace rgbd::ui
