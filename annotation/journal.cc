#include "annotation/journal.h"

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "annotation/annotation_io.h"
#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/text_io.h"

namespace rgbd::annotation {
namespace {

using tracking::DataError;

constexpr const char* kMagic = "rgbdann-journal";
constexpr int kJournalVersion = 1;
constexpr const char* kCrcKey = " crc=";

uint32_t Crc32(const std::string& text) {
  uint32_t crc = 0xFFFFFFFFu;
  for (const unsigned char c : text) {
    crc ^= c;
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string WithCrc(const std::string& body) {
  char hex[9];
  std::snprintf(hex, sizeof(hex), "%08" PRIx32, Crc32(body));
  return body + kCrcKey + hex + "\n";
}

std::string ErrnoText() { return std::strerror(errno); }

// Whether a file, folder, FIFO, device or symlink (dangling too) is there:
// a journal that is not a regular file is refused, not taken for none.
bool AnythingAt(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::exists(std::filesystem::symlink_status(path, ec));
}

// A journal as read from disk.
struct ParsedJournal {
  int length = -1;  // -1: no (complete) header line
  std::vector<std::vector<FrameState>> entries;
  int64_t last_sequence = 0;
  std::size_t committed_bytes = 0;  // up to the end of the last complete entry
  int damaged_line = 0;             // the first damaged line before the end; 0: none
  std::vector<std::string> warnings;
};

// Reads journal lines one by one, keeping the entry being assembled.
class JournalParser {
 public:
  explicit JournalParser(const std::filesystem::path& file) : file_(file) {}

  // Parses the line's text (without "\n"); throws DataError for a bad line.
  // Returns true when the line closed an entry (or was the header).
  bool ParseLine(const std::string& line, int number) {
    const std::vector<std::string> words =
        tracking::SplitFields(CheckCrc(line, number), ' ');
    if (parsed_.length < 0) return ParseHeader(words, number);
    if (words.size() < 3) Fail(number, "expected \"<sequence> set|end ...\"");
    const int64_t sequence = ParseInteger(words[0], number, "sequence number");
    if (sequence != parsed_.last_sequence + 1) {
      Fail(number,
           "sequence number " + words[0] + " out of order (expected " +
               std::to_string(parsed_.last_sequence + 1) + ")");
    }
    if (words[1] == "set") return ParseSet(words, number);
    if (words[1] == "end") return ParseEnd(words, number);
    Fail(number, "expected \"set\" or \"end\", not \"" + words[1] + "\"");
    return false;
  }

  ParsedJournal& parsed() { return parsed_; }
  bool HasPendingEntry() const { return !pending_.empty(); }

 private:
  [[noreturn]] void Fail(int number, const std::string& message) const {
    throw DataError(file_.string(), number, message);
  }

  std::string CheckCrc(const std::string& line, int number) const {
    const std::size_t at = line.rfind(kCrcKey);
    if (at == std::string::npos)
      Fail(number, "no checksum (crc=) at the end of the line");
    const std::string body = line.substr(0, at);
    if (WithCrc(body) != line + "\n") Fail(number, "checksum mismatch (damaged line)");
    return body;
  }

  int64_t ParseInteger(const std::string& text, int number, const char* what) const {
    const double value = tracking::ParseNumber(text, file_, number, what);
    // Whole numbers up to 2^53 are exact in a double.
    if (!(value >= 0 && value <= 9007199254740992.0) || value != std::floor(value)) {
      Fail(number, std::string(what) + " must be a whole number, not " + text);
    }
    return static_cast<int64_t>(value);
  }

  bool ParseHeader(const std::vector<std::string>& words, int number) {
    if (words.size() != 3 || words[0] != kMagic || words[2].rfind("length=", 0) != 0) {
      Fail(number, "not an rgbdtrack journal (expected \"rgbdann-journal 1 length=N\")");
    }
    if (words[1] != std::to_string(kJournalVersion)) {
      Fail(number, "journal version " + words[1] + " is not supported");
    }
    const int64_t length = ParseInteger(words[2].substr(7), number, "length");
    if (length > kMaxTrackLength)
      Fail(number, "length " + words[2].substr(7) + " is too large");
    parsed_.length = static_cast<int>(length);
    return true;
  }

  bool ParseSet(const std::vector<std::string>& words, int number) {
    FrameState state;
    const int64_t index = ParseInteger(words[2], number, "frame index");
    if (index >= parsed_.length) {
      Fail(number,
           "frame " + words[2] + " is past the length " + std::to_string(parsed_.length));
    }
    state.index = static_cast<int>(index);
    state.annotation = ParseFrameFields({words.begin() + 3, words.end()}, file_, number);
    pending_.push_back(state);
    return false;
  }

  bool ParseEnd(const std::vector<std::string>& words, int number) {
    if (words.size() != 4 || words[3].rfind("frames=", 0) != 0) {
      Fail(number, "expected \"<sequence> end <kind> frames=N\"");
    }
    if (words[2] != "edit" && words[2] != "undo" && words[2] != "redo") {
      Fail(number, "unknown change \"" + words[2] + "\"");
    }
    const int64_t frames = ParseInteger(words[3].substr(7), number, "frames");
    if (frames != static_cast<int64_t>(pending_.size())) {
      Fail(number,
           "the entry has " + std::to_string(pending_.size()) + " frame lines, not " +
               words[3].substr(7));
    }
    parsed_.entries.push_back(std::move(pending_));
    pending_.clear();
    ++parsed_.last_sequence;
    return true;
  }

  std::filesystem::path file_;
  ParsedJournal parsed_;
  std::vector<FrameState> pending_;
};

// A torn (or damaged) last line is what a kill in the middle of a write
// leaves, so it is dropped with a warning; a bad line before it is damage.
ParsedJournal ParseJournal(const std::string& text, const std::filesystem::path& file) {
  JournalParser parser(file);
  std::size_t begin = 0;
  for (int number = 1; begin < text.size(); ++number) {
    const std::size_t newline = text.find('\n', begin);
    const std::string where = file.string() + ":" + std::to_string(number);
    if (newline == std::string::npos) {
      parser.parsed().warnings.push_back(where + ": incomplete last line dropped");
      break;
    }
    const bool last = newline + 1 == text.size();
    try {
      if (parser.ParseLine(text.substr(begin, newline - begin), number)) {
        parser.parsed().committed_bytes = newline + 1;
      }
    } catch (const DataError& error) {
      if (last) {
        parser.parsed().warnings.push_back(error.what() + std::string("; last line dropped"));
      } else if (parser.parsed().length < 0) {
        throw;  // no header: nothing to trust
      } else {
        // The longest valid prefix: every complete entry before the damage.
        parser.parsed().damaged_line = number;
        parser.parsed().warnings.push_back(
            error.what() + std::string("; the replay stops there (") +
            std::to_string(parser.parsed().entries.size()) +
            " complete change(s) before it are recovered, the lines from it on are not)");
        return std::move(parser.parsed());
      }
    }
    begin = newline + 1;
  }
  if (parser.HasPendingEntry()) {
    parser.parsed().warnings.push_back(
        file.string() + ": the last change was not complete and is dropped");
  }
  return std::move(parser.parsed());
}

bool WriteAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

off_t FileSize(int fd) {
  struct stat st {};
  return ::fstat(fd, &st) == 0 ? st.st_size : -1;
}

// `file` + `suffix`, or + suffix + ".2", ".3", ... when taken: a name for
// a journal kept aside that overwrites nothing.
std::filesystem::path FreeSiblingName(const std::filesystem::path& file,
                                      const std::string& suffix) {
  std::filesystem::path name = file;
  name += suffix;
  for (int n = 2; std::filesystem::exists(name); ++n) {
    name = file;
    name += suffix + "." + std::to_string(n);
  }
  return name;
}

}  // namespace

const char* ToToken(ChangeKind kind) {
  switch (kind) {
    case ChangeKind::kEdit:
      return "edit";
    case ChangeKind::kUndo:
      return "undo";
    case ChangeKind::kRedo:
      return "redo";
  }
  return "?";
}

std::filesystem::path Journal::PathFor(const std::filesystem::path& annotation_file) {
  std::filesystem::path path = annotation_file;
  path += ".journal";
  return path;
}

Journal::Journal(const std::filesystem::path& annotation_file, int length)
    : path_(PathFor(annotation_file)), length_(length) {
  if (length < 0) throw std::invalid_argument("Journal: negative length");
  if (!AnythingAt(path_)) return;
  // A FIFO, a device or a dangling link where the journal goes is refused
  // (ReadTextFile says which) rather than read or appended to.
  const std::string text = tracking::ReadTextFile(path_);
  ParsedJournal parsed = ParseJournal(text, path_);
  if (parsed.length >= 0 && parsed.length != length) {
    throw DataError(path_.string(),
                    1,
                    "the journal is for " + std::to_string(parsed.length) +
                        " frames, not " + std::to_string(length));
  }
  last_sequence_ = parsed.last_sequence;
  if (parsed.damaged_line > 0) {
    // The damaged journal is kept whole beside it before the damage is cut
    // off, so that appends follow the recovered changes.
    const std::filesystem::path copy = FreeSiblingName(path_, ".damaged");
    tracking::WriteFileAtomically(copy, text);
    tracking::LogWarning(path_.string() + ": damaged at line " +
                         std::to_string(parsed.damaged_line) + "; kept whole as " +
                         copy.string() + ", continued after the changes before the damage");
  }
  std::error_code ec;
  if (parsed.entries.empty()) {
    std::filesystem::remove(path_, ec);
  } else if (parsed.committed_bytes < text.size()) {
    std::filesystem::resize_file(path_, parsed.committed_bytes, ec);
  }
  if (ec)
    throw DataError(path_.string(),
                    "cannot cut off the incomplete or damaged end: " + ec.message());
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::OpenForAppend() {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw DataError(path_.string(), "cannot open the journal: " + ErrnoText());
  if (FileSize(fd_) == 0) {
    const std::string header =
        WithCrc(std::string(kMagic) + " " + std::to_string(kJournalVersion) +
                " length=" + std::to_string(length_));
    if (!WriteAll(fd_, header) || ::fsync(fd_) != 0) {
      const std::string error = ErrnoText();
      ::close(fd_);
      fd_ = -1;
      std::error_code ec;
      std::filesystem::remove(path_, ec);
      throw DataError(path_.string(), "cannot write the journal: " + error);
    }
    SyncFolder(path_.parent_path());
  }
}

void Journal::Append(ChangeKind kind, const std::vector<FrameState>& states) {
  if (states.empty()) return;
  const int64_t sequence = last_sequence_ + 1;
  const std::string prefix = std::to_string(sequence) + " ";
  std::string text;
  for (const FrameState& state : states) {
    if (state.index < 0 || state.index >= length_) {
      throw std::out_of_range("Journal::Append: frame " + std::to_string(state.index));
    }
    text += WithCrc(prefix + "set " + std::to_string(state.index) + " " +
                    FormatFrameFields(state.annotation));
  }
  text += WithCrc(prefix + "end " + ToToken(kind) +
                  " frames=" + std::to_string(states.size()));

  if (fd_ < 0) OpenForAppend();
  const off_t size_before = FileSize(fd_);
  if (!WriteAll(fd_, text) || ::fsync(fd_) != 0) {
    const std::string error = ErrnoText();
    // Take back a partial entry so that later entries stay readable.
    if (size_before >= 0 && ::ftruncate(fd_, size_before) != 0) {
      tracking::LogWarning(path_.string() +
                           ": cannot take back a failed write: " + ErrnoText());
    }
    throw DataError(path_.string(), "cannot write the journal: " + error);
  }
  last_sequence_ = sequence;
}

void Journal::Discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  if (std::filesystem::remove(path_, ec)) SyncFolder(path_.parent_path());
  if (ec) throw DataError(path_.string(), "cannot remove the journal: " + ec.message());
  last_sequence_ = 0;
}

bool HasJournal(const std::filesystem::path& annotation_file) {
  return AnythingAt(Journal::PathFor(annotation_file));
}

std::optional<std::filesystem::path> SetJournalAside(
    const std::filesystem::path& annotation_file) {
  const std::filesystem::path journal = Journal::PathFor(annotation_file);
  if (!AnythingAt(journal)) return std::nullopt;
  const std::filesystem::path aside = FreeSiblingName(journal, ".set-aside");
  std::error_code ec;
  std::filesystem::rename(journal, aside, ec);
  if (ec) throw DataError(journal.string(), "cannot rename the journal: " + ec.message());
  SyncFolder(journal.parent_path());
  return aside;
}

Recovery Recover(const std::filesystem::path& annotation_file) {
  const std::filesystem::path journal = Journal::PathFor(annotation_file);
  const bool saved = tracking::IsFile(annotation_file);
  Recovery recovery;
  if (!AnythingAt(journal)) {
    if (!saved)
      throw DataError(annotation_file.string(), "no annotation file and no journal");
    recovery.track = ReadAnnotation(annotation_file);
    return recovery;
  }
  recovery.journal_found = true;
  ParsedJournal parsed = ParseJournal(tracking::ReadTextFile(journal), journal);
  if (saved) {
    recovery.track = ReadAnnotation(annotation_file);
  } else if (parsed.length >= 0) {
    recovery.track = AnnotationTrack(parsed.length);
  } else {
    throw DataError(journal.string(),
                    1,
                    "the journal has no header and there is no saved annotation");
  }
  if (parsed.length >= 0 && parsed.length != recovery.track.Length()) {
    throw DataError(journal.string(),
                    1,
                    "the journal is for " + std::to_string(parsed.length) +
                        " frames but " + annotation_file.string() + " has " +
                        std::to_string(recovery.track.Length()));
  }
  for (const std::vector<FrameState>& entry : parsed.entries) {
    for (const FrameState& state : entry)
      recovery.track.Set(state.index, state.annotation);
    recovery.frames_replayed += static_cast<int>(entry.size());
  }
  recovery.entries_replayed = static_cast<int>(parsed.entries.size());
  for (const std::string& warning : parsed.warnings) tracking::LogWarning(warning);
  recovery.warnings = std::move(parsed.warnings);
  return recovery;
}

}  // namespace rgbd::annotation
