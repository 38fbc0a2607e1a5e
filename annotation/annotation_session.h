#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "annotation/annotation_track.h"
#include "annotation/journal.h"
#include "annotation/review.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::annotation {

// A tracker's proposal for one frame: a box (none = target lost) and the
// tracker's confidence.
using Proposal = tracking::TrackResult;

// An editing session on one annotation track: every change goes through it,
// is one undo step, is journaled to disk before it is applied (when the
// session has a file), and is announced to the listeners. The GUI keeps one
// session per open sequence and draws from track().
//
// Rules the edits keep (DESIGN.md section 6):
// - tracker output (ApplyProposals) never overwrites a confirmed frame;
// - interpolation never crosses a frame annotated without a box, and never
//   overwrites a confirmed frame.
//
// Edits that would change nothing record nothing (no undo step, no journal
// entry) and report so. Invalid arguments throw (std::invalid_argument for
// an annotation that is not FrameAnnotation::IsValid(), std::out_of_range for
// frames outside the track); a journal that cannot be written throws
// tracking::DataError, and the edit is then not applied.
//
// Not thread-safe: one thread (the GUI's) owns the session; a tracker
// running on a worker hands its output over with ApplyProposals.
class AnnotationSession {
 public:
  // Called after every change with the first and last frame it touched
  // (inclusive). Listeners must not throw or edit the session.
  using ChangeListener = std::function<void(int first, int last)>;

  // A session on `track` in memory only: no file, no journal. It starts
  // clean; SaveAs gives it a file.
  explicit AnnotationSession(AnnotationTrack track);

  // A session on the annotation file `file` for a sequence of `length`
  // frames (-1: take the length from the file). Reads the file, or starts
  // `length` frames not annotated when it does not exist yet; replays a
  // journal left by a crash (see Recover; its result goes to `recovery` when
  // given) and journals every change from then on. A session with replayed
  // changes starts dirty. Throws tracking::DataError for a damaged file or
  // journal, or a file with another length.
  //
  // To ask the user first: HasJournal(file) says there is unsaved work;
  // Recover(file) shows what it holds; SetJournalAside(file) before Open
  // starts from the saved file instead, keeping the journal's copy.
  static AnnotationSession Open(const std::filesystem::path& file,
                                int length,
                                Recovery* recovery = nullptr);

  AnnotationSession(AnnotationSession&&) noexcept;
  AnnotationSession& operator=(AnnotationSession&&) noexcept;
  ~AnnotationSession();

  const AnnotationTrack& track() const { return track_; }
  int Length() const { return track_.Length(); }
  const FrameAnnotation& At(int index) const { return track_.At(index); }
  // The annotation file; empty for a session in memory only.
  const std::filesystem::path& file() const { return file_; }

  // --- Edits: each is one undo step. ---

  // Replaces one frame. Returns false when it already was `annotation`.
  bool SetFrame(int index, const FrameAnnotation& annotation);
  // Replaces frames first, first + 1, ... with `frames`. Returns false when
  // nothing changed.
  bool SetRange(int first,
                const std::vector<FrameAnnotation>& frames,
                const std::string& label = "Set frames");
  // Makes frames [first, last] not annotated, confirmed ones too.
  bool Clear(int first, int last);
  // Writes a tracker's output for frames first, first + 1, ... as unreviewed
  // proposals (with their confidence), on the frames that are not confirmed
  // only: a box is a visible frame, no box (or one without area) a fully
  // occluded one; keyframe flags are kept. Returns the number of frames that
  // changed.
  int ApplyProposals(int first, const std::vector<Proposal>& proposals);
  // Writes the annotated frames of `projected` (a track of this length, as
  // TrackFromProjection gives it: unreviewed proposals with their
  // visibility) on the frames that are not confirmed; the frames' keyframe
  // flags are kept, confirmed frames and frames `projected` leaves
  // unannotated are not touched. One undo step, labelled `label`. Returns
  // the number of frames that changed. Throws std::invalid_argument for a
  // track of another length.
  int ApplyTrack(const AnnotationTrack& projected, const std::string& label);
  // Confirms the unreviewed proposals in [first, last] (provenance becomes
  // kAcceptedProposal); with `min_confidence`, only those with a confidence
  // of at least that. Returns the number of frames accepted.
  int AcceptProposals(int first,
                      int last,
                      std::optional<double> min_confidence = std::nullopt);
  // Fills the frames between a and b (a < b) that are not confirmed with
  // boxes interpolated linearly between confirmed boxes: a, b and any
  // confirmed frame with a box in between (piecewise). Both ends must be
  // confirmed frames with a box. Refuses (returns false, changes nothing,
  // says why in `why_not` when given) when a frame strictly between is
  // annotated without a box (fully occluded or out of view, by a person or a
  // tracker), when the ends are not confirmed boxes, or when there is no frame
  // to fill. Interpolated frames have provenance kInterpolated, no
  // confidence, no keyframe flag, and are partly occluded when either of
  // their two anchors is.
  bool Interpolate(int a, int b, std::string* why_not = nullptr);

  // --- Undo and redo (journaled as the frame states they restore). ---

  bool CanUndo() const { return done_ > 0; }
  bool CanRedo() const { return done_ < history_.size(); }
  // Return false when there is nothing to undo / redo.
  bool Undo();
  bool Redo();
  // The labels for the menu ("Interpolate frames 12-40"); "" when none.
  std::string UndoLabel() const;
  std::string RedoLabel() const;

  // --- Saving. ---

  // Whether the track differs from what was last saved (undoing back to the
  // saved state makes the session clean again), or the review flags changed
  // since.
  bool IsDirty() const { return !saved_at_ || *saved_at_ != done_ || flags_dirty_; }
  // Writes the track atomically to file() and then removes the journal.
  // Throws std::logic_error for a session without a file and
  // tracking::DataError when the file cannot be written (the journal is then
  // kept).
  void Save();
  // Saves to `file` and makes it the session's file (the old journal is
  // removed; a new one is kept beside `file`).
  void SaveAs(const std::filesystem::path& file);

  // --- Review flags (review.h), saved with the track. ---
  //
  // They are not frame edits: no undo step, no journal entry (the journal
  // replays frame states only). A change makes the session dirty, and the
  // GUI saves at once after a reviewer's decision, so none is lost.

  const std::vector<ReviewFlag>& reviewFlags() const { return flags_; }
  // Replaces the flags (a new run of the checks). Throws
  // std::invalid_argument for a flag on a frame outside the track. Returns
  // false when they already were `flags`.
  bool SetReviewFlags(std::vector<ReviewFlag> flags);
  // Sets the status of flag `index`; false when it already had it.
  // std::out_of_range for a bad index.
  bool SetFlagStatus(std::size_t index, FlagStatus status);

  // --- Listeners. ---

  // Returns an id for RemoveChangeListener.
  int AddChangeListener(ChangeListener listener);
  void RemoveChangeListener(int id);

  // --- Navigation (searches exclude `from` itself; none when not found). ---

  // The next frame after `from` that is not confirmed: not annotated, an
  // unreviewed proposal or interpolated.
  std::optional<int> NextUnreviewed(int from) const;
  std::optional<int> PrevUnreviewed(int from) const;
  std::optional<int> NextKeyframe(int from) const;
  std::optional<int> PrevKeyframe(int from) const;

 private:
  struct Change {
    int index = 0;
    FrameAnnotation before;
    FrameAnnotation after;
  };
  struct Edit {
    std::string label;
    std::vector<Change> changes;
  };

  // Records `frames` (index -> new state) as one undo step; frames that
  // already have that state are left out. Returns false when none changed.
  bool Commit(const std::string& label, const std::vector<FrameState>& frames);
  // Journals, applies and announces one direction of an edit.
  // Journals and applies one direction of `edit`; returns the range of frames
  // it changed, for the caller to Notify once the history is up to date.
  std::pair<int, int> Apply(const Edit& edit, bool forward, ChangeKind kind);
  void Notify(int first, int last) const;
  void CheckRange(int first, int last, const char* what) const;
  std::optional<int> Find(int from,
                          int step,
                          bool (*match)(const FrameAnnotation&)) const;
  std::vector<FrameState> InterpolatedFrames(int a, int b) const;
  std::string WhyNotInterpolate(int a, int b) const;

  AnnotationTrack track_;
  std::filesystem::path file_;
  std::unique_ptr<Journal> journal_;
  std::vector<Edit> history_;
  std::size_t done_ = 0;  // history_[0, done_) is applied
  // done_ when last saved; none when that state can no longer be reached.
  std::optional<std::size_t> saved_at_ = 0;
  std::vector<ReviewFlag> flags_;
  bool flags_dirty_ = false;
  std::vector<std::pair<int, ChangeListener>> listeners_;
  int next_listener_id_ = 1;
};

}  // namespace rgbd::annotation
