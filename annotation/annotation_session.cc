#include "annotation/annotation_session.h"

#include <algorithm>
#include <stdexcept>

#include "annotation/annotation_io.h"
#include "tracking/core/data_error.h"
#include "tracking/core/text_io.h"

namespace rgbd::annotation {
namespace {

using tracking::Box;

Box Lerp(const Box& p, const Box& q, double t) {
  return {p.x + t * (q.x - p.x),
          p.y + t * (q.y - p.y),
          p.w + t * (q.w - p.w),
          p.h + t * (q.h - p.h)};
}

bool IsConfirmedBox(const FrameAnnotation& f) {
  return f.IsConfirmed() && f.box.has_value();
}

std::string RangeText(int first, int last) {
  return first == last ? std::to_string(first)
                       : std::to_string(first) + "-" + std::to_string(last);
}

}  // namespace

AnnotationSession::AnnotationSession(AnnotationTrack track) : track_(std::move(track)) {}

AnnotationSession::AnnotationSession(AnnotationSession&&) noexcept = default;
AnnotationSession& AnnotationSession::operator=(AnnotationSession&&) noexcept = default;
AnnotationSession::~AnnotationSession() = default;

AnnotationSession AnnotationSession::Open(const std::filesystem::path& file,
                                          int length,
                                          Recovery* recovery) {
  Recovery recovered;
  if (tracking::IsFile(file) || HasJournal(file)) {
    recovered = Recover(file);
  } else {
    if (length < 0) throw tracking::DataError(file.string(), "no such annotation file");
    recovered.track = AnnotationTrack(length);
  }
  if (length >= 0 && recovered.track.Length() != length) {
    throw tracking::DataError(
        file.string(),
        "the annotation has " + std::to_string(recovered.track.Length()) +
            " frames but the sequence has " + std::to_string(length));
  }
  AnnotationSession session(recovered.track);
  // The flags are in the saved file only (the journal holds frames).
  if (tracking::IsFile(file)) session.flags_ = ReadAnnotationFile(file).flags;
  session.file_ = file;
  session.journal_ = std::make_unique<Journal>(file, session.Length());
  if (recovered.entries_replayed > 0) session.saved_at_.reset();
  if (recovery) *recovery = std::move(recovered);
  return session;
}

void AnnotationSession::CheckRange(int first, int last, const char* what) const {
  if (first < 0 || last >= Length() || first > last + 1) {
    throw std::out_of_range(std::string("AnnotationSession::") + what + ": frames " +
                            RangeText(first, last) + " outside 0-" +
                            std::to_string(Length() - 1));
  }
}

bool AnnotationSession::Commit(const std::string& label,
                               const std::vector<FrameState>& frames) {
  Edit edit{label, {}};
  for (const FrameState& state : frames) {
    CheckRange(state.index, state.index, "edit");
    if (!state.annotation.IsValid()) {
      throw std::invalid_argument(
          "AnnotationSession: frame " + std::to_string(state.index) + ": a " +
          ToString(state.annotation.visibility) + " " +
          ToString(state.annotation.provenance) + " frame " +
          (state.annotation.box ? "with an invalid box" : "without a box"));
    }
    const FrameAnnotation& before = track_.At(state.index);
    if (before != state.annotation)
      edit.changes.push_back({state.index, before, state.annotation});
  }
  if (edit.changes.empty()) return false;
  const auto [first, last] = Apply(edit, true, ChangeKind::kEdit);
  history_.resize(done_);
  if (saved_at_ && *saved_at_ > done_) saved_at_.reset();
  history_.push_back(std::move(edit));
  ++done_;
  // Listeners see the history with this edit in it (CanUndo, UndoLabel).
  Notify(first, last);
  return true;
}

std::pair<int, int> AnnotationSession::Apply(const Edit& edit, bool forward, ChangeKind kind) {
  std::vector<FrameState> states;
  states.reserve(edit.changes.size());
  int first = Length(), last = -1;
  for (const Change& change : edit.changes) {
    states.push_back({change.index, forward ? change.after : change.before});
    first = std::min(first, change.index);
    last = std::max(last, change.index);
  }
  if (journal_) journal_->Append(kind, states);  // before the change: write-ahead
  for (const FrameState& state : states) track_.Set(state.index, state.annotation);
  return {first, last};
}

void AnnotationSession::Notify(int first, int last) const {
  for (const auto& [id, listener] : listeners_) listener(first, last);
}

bool AnnotationSession::SetFrame(int index, const FrameAnnotation& annotation) {
  return Commit("Set frame " + std::to_string(index), {{index, annotation}});
}

bool AnnotationSession::SetRange(int first,
                                 const std::vector<FrameAnnotation>& frames,
                                 const std::string& label) {
  const int count = static_cast<int>(frames.size());
  CheckRange(first, first + count - 1, "SetRange");
  std::vector<FrameState> states;
  states.reserve(frames.size());
  for (int i = 0; i < count; ++i) states.push_back({first + i, frames[i]});
  return Commit(label, states);
}

bool AnnotationSession::Clear(int first, int last) {
  CheckRange(first, last, "Clear");
  std::vector<FrameState> states;
  for (int i = first; i <= last; ++i) states.push_back({i, FrameAnnotation{}});
  return Commit("Clear frames " + RangeText(first, last), states);
}

int AnnotationSession::ApplyProposals(int first, const std::vector<Proposal>& proposals) {
  const int count = static_cast<int>(proposals.size());
  CheckRange(first, first + count - 1, "ApplyProposals");
  std::vector<FrameState> states;
  for (int i = 0; i < count; ++i) {
    const FrameAnnotation& current = track_.At(first + i);
    if (current.IsConfirmed()) continue;
    const Proposal& proposal = proposals[i];
    FrameAnnotation frame;
    if (proposal.box && proposal.box->IsValid()) frame.box = proposal.box;
    frame.visibility = frame.box ? Visibility::kVisible : Visibility::kFullyOccluded;
    frame.provenance = Provenance::kUnreviewedProposal;
    frame.keyframe = current.keyframe;
    frame.confidence = proposal.confidence;
    states.push_back({first + i, frame});
  }
  if (!Commit("Tracker proposals " + RangeText(first, first + count - 1), states))
    return 0;
  return static_cast<int>(history_.back().changes.size());
}

int AnnotationSession::ApplyTrack(const AnnotationTrack& projected, const std::string& label) {
  if (projected.Length() != Length()) {
    throw std::invalid_argument("ApplyTrack: a track of " + std::to_string(projected.Length()) +
                                " frames for a session of " + std::to_string(Length()));
  }
  std::vector<FrameState> states;
  for (int i = 0; i < Length(); ++i) {
    const FrameAnnotation& current = track_.At(i);
    FrameAnnotation frame = projected.At(i);
    if (current.IsConfirmed() || !frame.IsAnnotated()) continue;
    frame.keyframe = current.keyframe;
    states.push_back({i, frame});
  }
  if (!Commit(label, states)) return 0;
  return static_cast<int>(history_.back().changes.size());
}

int AnnotationSession::AcceptProposals(int first,
                                       int last,
                                       std::optional<double> min_confidence) {
  CheckRange(first, last, "AcceptProposals");
  std::vector<FrameState> states;
  for (int i = first; i <= last; ++i) {
    FrameAnnotation frame = track_.At(i);
    if (frame.provenance != Provenance::kUnreviewedProposal) continue;
    if (min_confidence && !(frame.confidence >= *min_confidence)) continue;
    frame.provenance = Provenance::kAcceptedProposal;
    states.push_back({i, frame});
  }
  if (!Commit("Accept proposals " + RangeText(first, last), states)) return 0;
  return static_cast<int>(history_.back().changes.size());
}

std::string AnnotationSession::WhyNotInterpolate(int a, int b) const {
  if (a < 0 || b >= Length() || a >= b)
    return "frames " + RangeText(a, b) + " are not a range a < b";
  for (int end : {a, b}) {
    if (!IsConfirmedBox(track_.At(end))) {
      return "frame " + std::to_string(end) + " is not a confirmed frame with a box";
    }
  }
  for (int k = a + 1; k < b; ++k) {
    const FrameAnnotation& frame = track_.At(k);
    if (frame.IsAnnotated() && !frame.box) {
      return "frame " + std::to_string(k) + " is " + ToString(frame.visibility) +
             ": interpolation never crosses a frame without a box";
    }
  }
  return "";
}

std::vector<FrameState> AnnotationSession::InterpolatedFrames(int a, int b) const {
  std::vector<FrameState> states;
  int anchor = a;
  for (int next = a + 1; next <= b; ++next) {
    if (!IsConfirmedBox(track_.At(next))) continue;
    const FrameAnnotation& p = track_.At(anchor);
    const FrameAnnotation& q = track_.At(next);
    const bool partly = p.visibility == Visibility::kPartlyOccluded ||
                        q.visibility == Visibility::kPartlyOccluded;
    for (int k = anchor + 1; k < next; ++k) {
      FrameAnnotation frame;
      frame.box = Lerp(*p.box, *q.box, static_cast<double>(k - anchor) / (next - anchor));
      frame.visibility = partly ? Visibility::kPartlyOccluded : Visibility::kVisible;
      frame.provenance = Provenance::kInterpolated;
      states.push_back({k, frame});
    }
    anchor = next;
  }
  return states;
}

bool AnnotationSession::Interpolate(int a, int b, std::string* why_not) {
  std::string reason = WhyNotInterpolate(a, b);
  if (reason.empty() &&
      !Commit("Interpolate frames " + RangeText(a, b), InterpolatedFrames(a, b))) {
    reason = "no frame between " + std::to_string(a) + " and " + std::to_string(b) +
             " to change";
  }
  if (why_not) *why_not = reason;
  return reason.empty();
}

bool AnnotationSession::Undo() {
  if (!CanUndo()) return false;
  const auto [first, last] = Apply(history_[done_ - 1], false, ChangeKind::kUndo);
  --done_;
  Notify(first, last);
  return true;
}

bool AnnotationSession::Redo() {
  if (!CanRedo()) return false;
  const auto [first, last] = Apply(history_[done_], true, ChangeKind::kRedo);
  ++done_;
  Notify(first, last);
  return true;
}

std::string AnnotationSession::UndoLabel() const {
  return CanUndo() ? history_[done_ - 1].label : "";
}
std::string AnnotationSession::RedoLabel() const {
  return CanRedo() ? history_[done_].label : "";
}

void AnnotationSession::Save() {
  if (file_.empty())
    throw std::logic_error("AnnotationSession::Save: the session has no file");
  WriteAnnotation(file_, track_, flags_);
  if (journal_) journal_->Discard();
  saved_at_ = done_;
  flags_dirty_ = false;
}

bool AnnotationSession::SetReviewFlags(std::vector<ReviewFlag> flags) {
  for (const ReviewFlag& flag : flags) {
    if (flag.frame < 0 || flag.frame >= Length()) {
      throw std::invalid_argument("SetReviewFlags: a flag on frame " +
                                  std::to_string(flag.frame) + " outside the track");
    }
  }
  if (flags == flags_) return false;
  flags_ = std::move(flags);
  flags_dirty_ = true;
  return true;
}

bool AnnotationSession::SetFlagStatus(std::size_t index, FlagStatus status) {
  ReviewFlag& flag = flags_.at(index);
  if (flag.status == status) return false;
  flag.status = status;
  flags_dirty_ = true;
  return true;
}

void AnnotationSession::SaveAs(const std::filesystem::path& file) {
  WriteAnnotation(file, track_, flags_);
  flags_dirty_ = false;
  if (journal_) journal_->Discard();
  // A journal left beside `file` by another session describes another file.
  std::error_code ec;
  std::filesystem::remove(Journal::PathFor(file), ec);
  file_ = file;
  journal_ = std::make_unique<Journal>(file_, Length());
  saved_at_ = done_;
}

int AnnotationSession::AddChangeListener(ChangeListener listener) {
  listeners_.emplace_back(next_listener_id_, std::move(listener));
  return next_listener_id_++;
}

void AnnotationSession::RemoveChangeListener(int id) {
  listeners_.erase(std::remove_if(listeners_.begin(),
                                  listeners_.end(),
                                  [id](const auto& entry) { return entry.first == id; }),
                   listeners_.end());
}

std::optional<int> AnnotationSession::Find(int from,
                                           int step,
                                           bool (*match)(const FrameAnnotation&)) const {
  for (int k = from + step; k >= 0 && k < Length(); k += step) {
    if (match(track_.At(k))) return k;
  }
  return std::nullopt;
}

namespace {
bool IsUnreviewed(const FrameAnnotation& f) { return !f.IsConfirmed(); }
bool IsKeyframe(const FrameAnnotation& f) { return f.keyframe; }
}  // namespace

std::optional<int> AnnotationSession::NextUnreviewed(int from) const {
  return Find(std::max(from, -1), 1, IsUnreviewed);
}
std::optional<int> AnnotationSession::PrevUnreviewed(int from) const {
  return Find(std::min(from, Length()), -1, IsUnreviewed);
}
std::optional<int> AnnotationSession::NextKeyframe(int from) const {
  return Find(std::max(from, -1), 1, IsKeyframe);
}
std::optional<int> AnnotationSession::PrevKeyframe(int from) const {
  return Find(std::min(from, Length()), -1, IsKeyframe);
}

}  // namespace rgbd::annotation
