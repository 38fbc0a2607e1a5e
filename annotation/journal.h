#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "annotation/annotation_track.h"

namespace rgbd::annotation {

// The autosave journal of an annotation file: `<annotation file>.journal`
// beside it. Every change to the annotation since the last save is appended
// to it, and on disk, before the change is applied, so that a crash or a kill
// loses at most the edit in progress. Saving the annotation removes it.
//
// Format (text, one line per changed frame, then one line closing the entry):
//
// clang-format off
//   rgbdann-journal 1 length=281 crc=1c291ca3
//   7 set 12 visibility=visible provenance=manual keyframe=0 box=1,2,3,4 confidence=none crc=...
//   7 set 13 visibility=fully_occluded provenance=manual keyframe=0 box=none confidence=none crc=...
//   7 end edit frames=2 crc=...
// clang-format on
//
// The first word is the entry's sequence number (1, 2, 3, ... in order).
// Lines hold the frames' states after the change, so an undo or a redo is
// journaled like any edit, and replaying a journal twice changes nothing.
// crc is the CRC-32 of the text before " crc=", in hex: it tells a torn or
// damaged line from a good one.

// One frame's annotation after a change.
struct FrameState {
  int index = 0;
  FrameAnnotation annotation;
};

// What made a change (kept in the journal for the record; replay treats
// them all alike).
enum class ChangeKind { kEdit, kUndo, kRedo };
const char* ToToken(ChangeKind kind);

// Appends changes to the journal of one annotation file.
class Journal {
 public:
  // `<annotation file>.journal`.
  static std::filesystem::path PathFor(const std::filesystem::path& annotation_file);

  // The journal of `annotation_file`, for a track of `length` frames. A
  // journal already there (left by a crash, after Recover read it) is kept
  // and appended to; an incomplete last entry in it is cut off first (one
  // with no complete entry is removed), and so is everything from a
  // damaged line on, after a copy of the whole journal is written beside it
  // (`<journal>.damaged`, `.damaged.2`, ...). The file is created by the
  // first Append. Throws tracking::DataError when the journal there has a
  // damaged header or is for another length.
  Journal(const std::filesystem::path& annotation_file, int length);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // Appends one entry with the new states of the changed frames and flushes
  // it to disk (fsync) before returning. Throws tracking::DataError when it
  // cannot write; the entry then does not count. Empty `states` is a no-op.
  // Frame indices outside [0, length) are std::out_of_range.
  void Append(ChangeKind kind, const std::vector<FrameState>& states);

  // Removes the journal file (the annotation was saved). Later appends start
  // a new journal.
  void Discard();

  const std::filesystem::path& path() const { return path_; }
  int length() const { return length_; }
  // The sequence number of the last entry written (0 before any).
  int64_t last_sequence() const { return last_sequence_; }

 private:
  void OpenForAppend();

  std::filesystem::path path_;
  int length_ = 0;
  int64_t last_sequence_ = 0;
  int fd_ = -1;
};

// Whether `annotation_file` has a journal beside it: changes since the last
// save, left by a session that crashed or was closed without saving.
bool HasJournal(const std::filesystem::path& annotation_file);

// Renames the journal of `annotation_file` to `<journal>.set-aside` (or
// `.set-aside.2`, `.3`, ... when taken), for a user who chose not to recover
// it or whose journal is damaged: the next session starts from the saved
// file, and nothing is deleted. Call it before opening a session on the
// file, not while one is open. Returns the new name; none when there was no
// journal. Throws tracking::DataError when the rename fails.
std::optional<std::filesystem::path> SetJournalAside(
    const std::filesystem::path& annotation_file);

// The result of Recover.
struct Recovery {
  AnnotationTrack track{0};           // the saved annotation with the journal replayed
  bool journal_found = false;         // false: `track` is just the saved file
  int entries_replayed = 0;           // complete entries applied
  int frames_replayed = 0;            // frame lines applied
  std::vector<std::string> warnings;  // e.g. an incomplete last entry was dropped
};

// Replays the journal of `annotation_file` over the last saved annotation
// (over an empty track of the journal's length when the file was never
// saved). A torn last line or an entry without its closing line (killed
// mid-write) is dropped with a warning (logged and returned). A damaged
// line before the end stops the replay there: the longest valid prefix
// (every complete entry before it) is recovered, with a warning naming the
// journal and the line; Recover changes no file (the session's Journal
// keeps the damaged one aside). Throws tracking::DataError naming the
// journal and the line for a damaged header, and when neither file exists
// or the journal is for another length than the saved file.
Recovery Recover(const std::filesystem::path& annotation_file);

}  // namespace rgbd::annotation
