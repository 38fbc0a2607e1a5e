#include "annotation/journal.h"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "annotation/annotation_io.h"
#include "annotation/annotation_session.h"
#include "tests/test_support.h"
#include "tests/warning_capture.h"
#include "tracking/core/data_error.h"

namespace rgbd::annotation {
namespace {

using tracking::Box;
using tracking::DataError;

FrameAnnotation Manual(double x) {
  return {Box{x, 2, 30, 40}, Visibility::kVisible, Provenance::kManual, false};
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// A saved file of `length` frames with a session whose edits are journaled.
struct Fixture {
  test::TempDir dir;
  std::filesystem::path file = dir / "seq.rgbdann";
  std::filesystem::path journal = Journal::PathFor(file);

  AnnotationSession Open(int length = 10) {
    return AnnotationSession::Open(file, length);
  }
  std::string JournalText() const { return test::ReadFile(journal); }
};

TEST(JournalTest, EveryEditIsInTheJournalAtOnceInTheDocumentedFormat) {
  Fixture f;
  AnnotationSession session = f.Open(5);
  EXPECT_FALSE(HasJournal(f.file));  // created by the first edit
  session.SetRange(1, {Manual(1), Manual(2), Manual(3)});
  const std::vector<std::string> lines = Lines(f.JournalText());
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("rgbdann-journal 1 length=5 crc=", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind(
                "1 set 1 visibility=visible provenance=manual keyframe=0 box=1,2,30,40 "
                "confidence=none crc=",
                0),
            0u)
      << lines[1];
  EXPECT_EQ(lines[4].rfind("1 end edit frames=3 crc=", 0), 0u) << lines[4];
  // Not saved, yet nothing is lost.
  EXPECT_EQ(Recover(f.file).track, session.track());
}

TEST(JournalTest, JournalCountsEntriesAndChecksFrames) {
  Fixture f;
  Journal journal(f.file, 3);
  EXPECT_EQ(journal.path(), f.dir / "seq.rgbdann.journal");
  journal.Append(ChangeKind::kEdit, {});
  EXPECT_EQ(journal.last_sequence(), 0);
  EXPECT_FALSE(HasJournal(f.file));
  journal.Append(ChangeKind::kEdit, {{2, Manual(1)}});
  journal.Append(ChangeKind::kUndo, {{2, FrameAnnotation{}}, {0, Manual(2)}});
  EXPECT_EQ(journal.last_sequence(), 2);
  EXPECT_THROW(journal.Append(ChangeKind::kEdit, {{3, Manual(1)}}), std::out_of_range);
  EXPECT_EQ(journal.last_sequence(), 2);
  const Recovery recovery = Recover(f.file);
  EXPECT_EQ(recovery.entries_replayed, 2);
  EXPECT_FALSE(recovery.track.At(2).IsAnnotated());
  EXPECT_EQ(recovery.track.At(0), Manual(2));
  // A second writer continues the numbering.
  Journal(f.file, 3).Append(ChangeKind::kRedo, {{1, Manual(3)}});
  EXPECT_NE(f.JournalText().find("3 end redo frames=1"), std::string::npos);
  journal.Discard();
  EXPECT_FALSE(HasJournal(f.file));
  EXPECT_EQ(journal.last_sequence(), 0);
}

TEST(JournalTest, UndoAndRedoAreJournaledAsTheStatesTheyRestore) {
  Fixture f;
  AnnotationSession session = f.Open();
  session.SetFrame(0, Manual(1));
  session.SetFrame(0, Manual(2));
  session.SetRange(3, {Manual(3), Manual(4)});
  session.Undo();
  session.Undo();
  session.Redo();
  const Recovery recovery = Recover(f.file);
  EXPECT_TRUE(recovery.journal_found);
  EXPECT_EQ(recovery.entries_replayed, 6);
  EXPECT_EQ(recovery.frames_replayed, 8);
  EXPECT_TRUE(recovery.warnings.empty());
  EXPECT_EQ(recovery.track, session.track());
  EXPECT_EQ(*recovery.track.At(0).box, (Box{2, 2, 30, 40}));
  EXPECT_FALSE(recovery.track.At(3).IsAnnotated());
  EXPECT_NE(f.JournalText().find("end undo frames=2"), std::string::npos);
  EXPECT_NE(f.JournalText().find("end redo frames=1"), std::string::npos);
}

TEST(JournalTest, SaveRemovesTheJournalAndRecoverThenReadsTheSavedFile) {
  Fixture f;
  AnnotationSession session = f.Open();
  session.SetFrame(4, Manual(4));
  session.Save();
  EXPECT_FALSE(HasJournal(f.file));
  const Recovery recovery = Recover(f.file);
  EXPECT_FALSE(recovery.journal_found);
  EXPECT_EQ(recovery.track, session.track());
  session.SetFrame(5, Manual(5));  // a new journal over the new save
  const Recovery after = Recover(f.file);
  EXPECT_EQ(after.entries_replayed, 1);
  EXPECT_EQ(after.track, session.track());
}

TEST(JournalTest, ReplayingAnOldJournalOverTheNewerSaveChangesNothing) {
  // A crash between the rename of the save and the removal of the journal.
  Fixture f;
  AnnotationSession session = f.Open();
  session.SetFrame(1, Manual(1));
  session.SetFrame(1, Manual(7));
  session.Undo();
  const std::string journal = f.JournalText();
  session.Save();
  test::WriteFile(f.journal, journal);
  EXPECT_EQ(Recover(f.file).track, ReadAnnotation(f.file));
}

TEST(JournalTest, ATruncatedLastLineIsDroppedWithAWarning) {
  Fixture f;
  {
    AnnotationSession session = f.Open();
    session.SetFrame(0, Manual(1));
    session.SetFrame(1, Manual(2));
    session.SetFrame(2, Manual(3));
  }
  const std::string text = f.JournalText();
  // Cut the last entry's closing line in the middle, as a kill during the write would.
  test::WriteFile(f.journal, text.substr(0, text.size() - 12));
  test::WarningCapture warnings;
  const Recovery recovery = Recover(f.file);
  EXPECT_EQ(recovery.entries_replayed, 2);
  EXPECT_TRUE(recovery.track.At(1).IsAnnotated());
  EXPECT_FALSE(recovery.track.At(2).IsAnnotated());
  ASSERT_EQ(recovery.warnings.size(), 2u);  // the torn line, and the entry it leaves open
  EXPECT_NE(recovery.warnings[0].find(f.journal.string() + ":7"), std::string::npos)
      << recovery.warnings[0];
  EXPECT_EQ(warnings.Warnings(), recovery.warnings);

  // Reopening cuts the torn entry off, so that new edits follow good lines.
  {
    AnnotationSession session = AnnotationSession::Open(f.file, 10);
    EXPECT_TRUE(session.IsDirty());
    EXPECT_EQ(session.track(), recovery.track);
    session.SetFrame(9, Manual(9));
  }
  const Recovery again = Recover(f.file);
  EXPECT_TRUE(again.warnings.empty());
  EXPECT_EQ(again.entries_replayed, 3);
  EXPECT_TRUE(again.track.At(9).IsAnnotated());
  EXPECT_NE(f.JournalText().find("3 end edit"), std::string::npos);
}

TEST(JournalTest, AJournalCutAtAnyByteRecoversTheEntriesBeforeTheCut) {
  Fixture f;
  {
    AnnotationSession session = f.Open(6);
    session.Save();
    session.SetFrame(0, Manual(1));
    session.SetRange(1, {Manual(2), Manual(3)});
    session.Undo();
    session.Clear(0, 5);
  }
  const std::string text = f.JournalText();
  std::vector<std::size_t> entry_ends;  // byte offsets just after each "end" line
  for (std::size_t at = text.find(" end "); at != std::string::npos;
       at = text.find(" end ", at + 1)) {
    entry_ends.push_back(text.find('\n', at) + 1);
  }
  ASSERT_EQ(entry_ends.size(), 4u);
  for (std::size_t cut = 0; cut <= text.size(); ++cut) {
    test::WriteFile(f.journal, text.substr(0, cut));
    int complete = 0;
    while (complete < 4 && entry_ends[complete] <= cut) ++complete;
    try {
      const Recovery recovery = Recover(f.file);
      ASSERT_EQ(recovery.entries_replayed, complete) << "cut at byte " << cut;
      EXPECT_EQ(recovery.warnings.empty(),
                cut == 0 || (complete > 0 && entry_ends[complete - 1] == cut) ||
                    text.find('\n') + 1 == cut)
          << "cut at byte " << cut;
    } catch (const DataError& error) {
      FAIL() << "cut at byte " << cut << ": " << error.what();
    }
  }
}

TEST(JournalTest, AnEntryWithoutItsClosingLineIsDropped) {
  Fixture f;
  {
    AnnotationSession session = f.Open();
    session.SetFrame(0, Manual(1));
    session.SetRange(1, {Manual(2), Manual(3)});
  }
  std::vector<std::string> lines = Lines(f.JournalText());
  lines.pop_back();  // "2 end edit frames=2"
  test::WriteFile(f.journal, Join(lines));
  const Recovery recovery = Recover(f.file);
  EXPECT_EQ(recovery.entries_replayed, 1);
  EXPECT_FALSE(recovery.track.At(1).IsAnnotated());  // all of the entry or none of it
  EXPECT_FALSE(recovery.track.At(2).IsAnnotated());
  EXPECT_EQ(recovery.warnings.size(), 1u);
}

// Damage before the end (a flipped byte, a lost entry, a blank line): the
// replay keeps every complete change before the damaged line and warns,
// naming the journal and the line. Only a damaged header is an error.
TEST(JournalTest, ADamagedLineBeforeTheEndRecoversEveryChangeBeforeIt) {
  Fixture f;
  {
    AnnotationSession session = f.Open();
    for (int i = 0; i < 3; ++i) session.SetFrame(i, Manual(10 + i));
  }
  // Line 1 the header, then one "set" and one "end" line per change.
  const std::vector<std::string> good = Lines(f.JournalText());
  ASSERT_EQ(good.size(), 7u);
  auto expect_prefix = [&](std::vector<std::string> lines, int line, const char* words,
                           int entries) {
    test::WriteFile(f.journal, Join(lines));
    const Recovery recovery = Recover(f.file);
    EXPECT_EQ(recovery.entries_replayed, entries) << words;
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(recovery.track.At(i).IsAnnotated(), i < entries) << words << " frame " << i;
    }
    ASSERT_EQ(recovery.warnings.size(), 1u) << words;
    const std::string& warning = recovery.warnings[0];
    EXPECT_NE(warning.find(f.journal.string() + ":" + std::to_string(line) + ":"),
              std::string::npos)
        << warning;
    EXPECT_NE(warning.find(words), std::string::npos) << warning;
    EXPECT_NE(warning.find("the replay stops there"), std::string::npos) << warning;
    EXPECT_EQ(test::ReadFile(f.journal), Join(lines));  // Recover changes nothing
  };
  std::vector<std::string> flipped = good;
  flipped[3][flipped[3].find("box=11") + 4] = '7';  // x 11 -> 71: checksum mismatch
  expect_prefix(flipped, 4, "checksum", 1);
  std::vector<std::string> dropped = good;
  dropped.erase(dropped.begin() + 3, dropped.begin() + 5);  // the whole second change
  expect_prefix(dropped, 4, "out of order", 1);
  std::vector<std::string> blank = good;
  blank[2] = "";  // the first change's "end"
  expect_prefix(blank, 3, "checksum", 0);

  std::vector<std::string> header = good;
  header[0][header[0].find("length=") + 7] = '7';
  test::WriteFile(f.journal, Join(header));
  try {
    Recover(f.file);
    ADD_FAILURE() << "no DataError for a damaged header";
  } catch (const DataError& error) {
    EXPECT_EQ(error.file(), f.journal.string());
    EXPECT_EQ(error.line(), 1);
  }
}

// A session opened on a journal damaged at its fourth line: the change
// before it is recovered, the whole journal is kept beside it, and new
// edits follow the recovered change, so that a second crash loses nothing.
TEST(JournalTest, ASessionContinuesAfterTheDamageAndKeepsTheDamagedJournal) {
  Fixture f;
  {
    AnnotationSession session = f.Open();
    for (int i = 0; i < 3; ++i) session.SetFrame(i, Manual(10 + i));
  }
  std::vector<std::string> lines = Lines(f.JournalText());
  lines[3][lines[3].find("box=11") + 4] = '7';
  const std::string damaged = Join(lines);
  test::WriteFile(f.journal, damaged);
  test::WarningCapture warnings;
  {
    AnnotationSession session = f.Open();
    EXPECT_TRUE(session.At(0).IsAnnotated());
    EXPECT_FALSE(session.At(1).IsAnnotated());
    const std::filesystem::path copy = f.dir / "seq.rgbdann.journal.damaged";
    ASSERT_TRUE(std::filesystem::exists(copy));
    EXPECT_EQ(test::ReadFile(copy), damaged);
    session.SetFrame(5, Manual(50));
    // The crash: the session ends without saving.
  }
  bool named = false;
  for (const std::string& w : warnings.Warnings()) {
    named = named || w.find("damaged at line 4; kept whole as") != std::string::npos;
  }
  EXPECT_TRUE(named);
  const Recovery again = Recover(f.file);
  EXPECT_TRUE(again.warnings.empty());
  EXPECT_EQ(again.entries_replayed, 2);
  EXPECT_TRUE(again.track.At(0).IsAnnotated());
  EXPECT_FALSE(again.track.At(1).IsAnnotated());
  EXPECT_TRUE(again.track.At(5).IsAnnotated());
  // A second damaged journal gets its own copy.
  test::WriteFile(f.journal, damaged);
  { AnnotationSession session = f.Open(); }
  EXPECT_TRUE(std::filesystem::exists(f.dir / "seq.rgbdann.journal.damaged.2"));
}

TEST(JournalTest, ADamagedJournalCanBeSetAsideAndTheSavedFileOpened) {
  Fixture f;
  {
    AnnotationSession session = f.Open(4);
    session.SetFrame(0, Manual(1));
    session.Save();
    session.SetFrame(1, Manual(2));
    session.SetFrame(2, Manual(3));
  }
  std::string text = f.JournalText();
  text[text.find("box=2") + 4] = '9';
  test::WriteFile(f.journal, text);
  EXPECT_EQ(Recover(f.file).entries_replayed, 0);  // damaged in its first change
  const auto aside = SetJournalAside(f.file);
  ASSERT_TRUE(aside.has_value());
  EXPECT_EQ(aside->filename(), "seq.rgbdann.journal.set-aside");
  EXPECT_EQ(test::ReadFile(*aside), text);  // kept, not deleted
  EXPECT_FALSE(HasJournal(f.file));
  EXPECT_FALSE(SetJournalAside(f.file).has_value());
  AnnotationSession session = AnnotationSession::Open(f.file, 4);
  EXPECT_FALSE(session.IsDirty());
  EXPECT_TRUE(session.At(0).IsAnnotated());
  EXPECT_FALSE(session.At(1).IsAnnotated());
  session.SetFrame(3, Manual(4));
  EXPECT_EQ(Recover(f.file).track, session.track());  // a new journal
  EXPECT_EQ(SetJournalAside(f.file)->filename(), "seq.rgbdann.journal.set-aside.2");
}

TEST(JournalTest, AJournalForAnotherLengthIsRefused) {
  Fixture f;
  {
    AnnotationSession session = f.Open(10);
    session.SetFrame(0, Manual(1));
    session.Save();
    session.SetFrame(1, Manual(1));
  }
  WriteAnnotation(f.file, AnnotationTrack(12));
  EXPECT_THROW(Recover(f.file), DataError);
  EXPECT_THROW(Journal(f.file, 12), DataError);
}

// A journal that is a FIFO (a downloaded folder can hold one) blocked the
// annotator's open for ever; a symlink to /dev/zero was read until memory ran
// out. Both are refused, naming the journal.
TEST(JournalTest, AJournalThatIsNotARegularFileIsRefusedNotRead) {
  Fixture f;
  WriteAnnotation(f.file, AnnotationTrack(3));
  ASSERT_EQ(::mkfifo(f.journal.c_str(), 0600), 0);
  try {
    Recover(f.file);
    ADD_FAILURE() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(".journal: is a FIFO (named pipe), not a regular file"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(HasJournal(f.file));  // so that the annotator asks, and is told
  EXPECT_THROW(Journal(f.file, 3), DataError);
  std::filesystem::remove(f.journal);
  std::filesystem::create_symlink("/dev/zero", f.journal);
  EXPECT_THROW(Recover(f.file), DataError);
  EXPECT_THROW(Journal(f.file, 3), DataError);  // never appended to
  // Set aside, it no longer stands in the way.
  ASSERT_TRUE(SetJournalAside(f.file));
  EXPECT_FALSE(HasJournal(f.file));
  Journal journal(f.file, 3);
  journal.Append(ChangeKind::kEdit, {{1, Manual(2)}});
  EXPECT_EQ(*Recover(f.file).track.At(1).box, (Box{2, 2, 30, 40}));
}

TEST(JournalTest, AJournalWithoutASavedFileRecoversANewAnnotation) {
  Fixture f;
  {
    AnnotationSession session = f.Open(4);
    session.SetFrame(3, Manual(3));
  }
  ASSERT_FALSE(std::filesystem::exists(f.file));
  const Recovery recovery = Recover(f.file);
  EXPECT_EQ(recovery.track.Length(), 4);
  EXPECT_EQ(*recovery.track.At(3).box, (Box{3, 2, 30, 40}));
  EXPECT_THROW(Recover(f.dir / "other.rgbdann"), DataError);
}

TEST(JournalTest, AnEditThatCannotBeJournaledIsNotApplied) {
  Fixture f;
  AnnotationSession session = f.Open(4);
  std::filesystem::create_directories(f.journal);  // the journal cannot be opened
  EXPECT_THROW(session.SetFrame(0, Manual(1)), DataError);
  EXPECT_FALSE(session.At(0).IsAnnotated());
  EXPECT_FALSE(session.CanUndo());
  EXPECT_FALSE(session.IsDirty());
  std::filesystem::remove(f.journal);
  EXPECT_TRUE(session.SetFrame(0, Manual(1)));
  EXPECT_EQ(Recover(f.file).track, session.track());
}

TEST(JournalTest, AFailedSaveKeepsTheJournalAndTheDirtyFlag) {
  Fixture f;
  AnnotationSession session = f.Open(4);
  session.SetFrame(2, Manual(2));
  std::filesystem::create_directories(f.file / "x");  // a folder where the file should go
  EXPECT_THROW(session.Save(), DataError);
  EXPECT_TRUE(session.IsDirty());
  EXPECT_TRUE(HasJournal(f.file));
  std::filesystem::remove_all(f.file);
  EXPECT_EQ(Recover(f.file).track, session.track());
}

// Edit k (0-based) of the crash test: frames 3k, 3k + 1, 3k + 2 get boxes
// with x = k + 1 (one undo step), and every 7th edit is undone and redone.
void ApplyCrashEdit(AnnotationSession& session, int k) {
  const double x = k + 1;
  session.SetRange(3 * k, {Manual(x), Manual(x), Manual(x)});
  if (k % 7 == 3) {
    session.Undo();
    session.Redo();
  }
}

// The child: applies edits and reports each completed one through `fd`
// until it is killed.
[[noreturn]] void RunCrashChild(const std::filesystem::path& file,
                                int length,
                                int edits,
                                int fd) {
  try {
    AnnotationSession session = AnnotationSession::Open(file, length);
    for (int k = 0; k < edits; ++k) {
      ApplyCrashEdit(session, k);
      const int done = k + 1;
      if (::write(fd, &done, sizeof(done)) != sizeof(done)) ::_exit(3);
    }
  } catch (...) {
    ::_exit(2);
  }
  for (;;) ::pause();  // wait for the kill without saving
}

TEST(JournalTest, AKilledSessionLosesNoCompletedEdit) {
  Fixture f;
  constexpr int kEdits = 300;
  constexpr int kLength = 3 * kEdits;
  constexpr int kKillAfter = 60;
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(fds[0]);
    RunCrashChild(f.file, kLength, kEdits, fds[1]);
  }
  ::close(fds[1]);
  int reported = 0;
  for (int done = 0;
       reported < kKillAfter && ::read(fds[0], &done, sizeof(done)) == sizeof(done);) {
    reported = done;
  }
  ::kill(child, SIGKILL);  // while it keeps editing
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ::close(fds[0]);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
  ASSERT_EQ(reported, kKillAfter);

  const Recovery recovery = Recover(f.file);
  // Some prefix of the edits, at least every one that was reported complete,
  // each one whole or not at all.
  int applied = 0;
  while (applied < kEdits && recovery.track.At(3 * applied).IsAnnotated()) ++applied;
  EXPECT_GE(applied, kKillAfter);
  RecordProperty("edits_recovered", applied);
  for (int frame = 0; frame < kLength; ++frame) {
    const int k = frame / 3;
    if (k < applied) {
      ASSERT_TRUE(recovery.track.At(frame).box.has_value()) << "frame " << frame;
      EXPECT_EQ(recovery.track.At(frame).box->x, k + 1) << "frame " << frame;
    } else {
      EXPECT_FALSE(recovery.track.At(frame).IsAnnotated()) << "frame " << frame;
    }
  }
  // And a reopened session continues from there.
  AnnotationSession session = AnnotationSession::Open(f.file, kLength);
  EXPECT_EQ(session.track(), recovery.track);
  EXPECT_EQ(session.IsDirty(), applied > 0);
}

}  // namespace
}  // namespace rgbd::annotation
