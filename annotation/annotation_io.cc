#include "annotation/annotation_io.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/text_io.h"

namespace rgbd::annotation {
namespace {

using tracking::DataError;

constexpr const char* kMagic = "rgbdann";
const std::vector<std::string> kFrameKeys = {
    "visibility", "provenance", "keyframe", "box", "confidence"};

std::string FormatBox(const tracking::MaybeBox& box) {
  if (!box) return "none";
  tracking::RequireFiniteBox(*box, "FormatFrameFields");
  return tracking::JoinNumbers({box->x, box->y, box->w, box->h});
}

tracking::MaybeBox ParseBox(const std::string& text,
                            const std::filesystem::path& file,
                            int line) {
  if (text == "none") return std::nullopt;
  const std::vector<double> xywh =
      tracking::ParseNumberRow(text, file, line, 4, 4, {"x", "y", "w", "h"});
  return tracking::BoxFromXywh(xywh.data(), file, line);
}

// key=value words into a map; every word must have an '=' and each key may
// appear only once.
std::map<std::string, std::string> SplitWords(const std::vector<std::string>& words,
                                              const std::filesystem::path& file,
                                              int line) {
  std::map<std::string, std::string> values;
  for (const std::string& word : words) {
    const std::size_t eq = word.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw DataError(file.string(), line, "expected key=value, not \"" + word + "\"");
    }
    if (!values.emplace(word.substr(0, eq), word.substr(eq + 1)).second) {
      throw DataError(
          file.string(), line, "key \"" + word.substr(0, eq) + "\" given twice");
    }
  }
  return values;
}

const std::string& Required(const std::map<std::string, std::string>& values,
                            const std::string& key,
                            const std::filesystem::path& file,
                            int line) {
  const auto it = values.find(key);
  if (it == values.end())
    throw DataError(file.string(), line, "missing key \"" + key + "\"");
  return it->second;
}

void RejectUnknownKeys(const std::map<std::string, std::string>& values,
                       const std::filesystem::path& file,
                       int line) {
  for (const auto& [key, value] : values) {
    bool known = false;
    for (const std::string& k : kFrameKeys) known = known || k == key;
    if (!known) throw DataError(file.string(), line, "unknown key \"" + key + "\"");
  }
}

// The header value of line `number` ("rgbdann 1", "length 281").
int ParseHeaderInt(const tracking::NumberedLine& line,
                   const char* keyword,
                   const std::filesystem::path& file) {
  const std::vector<std::string> fields = tracking::SplitFields(line.text, ' ');
  if (fields.size() != 2 || fields[0] != keyword) {
    throw DataError(
        file.string(), line.number, std::string("expected \"") + keyword + " <number>\"");
  }
  const double value = tracking::ParseNumber(fields[1], file, line.number, keyword);
  if (!(value >= 0 && value <= kMaxTrackLength) || value != std::floor(value)) {
    throw DataError(file.string(),
                    line.number,
                    std::string(keyword) + " must be a whole number 0-" +
                        std::to_string(kMaxTrackLength));
  }
  return static_cast<int>(value);
}

std::vector<tracking::NumberedLine> DataLines(const std::string& text) {
  std::vector<tracking::NumberedLine> lines;
  std::istringstream in(text);
  std::string raw;
  for (int number = 1; std::getline(in, raw); ++number) {
    const std::string trimmed = tracking::Trim(raw);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    lines.push_back({number, trimmed});
  }
  return lines;
}

// Returns the version.
int CheckVersion(const tracking::NumberedLine& line, const std::filesystem::path& file) {
  if (line.text.rfind(kMagic, 0) != 0) {
    throw DataError(
        file.string(), line.number, "not an rgbdtrack annotation (no \"rgbdann\" line)");
  }
  const int version = ParseHeaderInt(line, kMagic, file);
  if (version < 1 || version > kAnnotationFormatVersion) {
    throw DataError(file.string(),
                    line.number,
                    "annotation format version " + std::to_string(version) +
                        " is not supported (this build reads up to " +
                        std::to_string(kAnnotationFormatVersion) + ")");
  }
  return version;
}

bool IsFlagLine(const std::string& text) { return text.rfind("flag ", 0) == 0 || text == "flag"; }

// A message on one line: line breaks become spaces; the reader trims.
std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return tracking::Trim(text);
}

// "flag frame=12 kind=size_spike status=open message=width 2.00x ...".
ReviewFlag ParseFlagLine(const tracking::NumberedLine& line,
                         int length,
                         const std::filesystem::path& file) {
  std::string head = line.text.substr(4);
  std::string message;
  const std::size_t at = head.find(" message=");
  if (at == std::string::npos) {
    throw DataError(file.string(), line.number, "flag: missing key \"message\" (it comes last)");
  }
  message = tracking::Trim(head.substr(at + 9));
  head = head.substr(0, at);
  const auto values = SplitWords(tracking::SplitFields(tracking::Trim(head), ' '), file, line.number);
  for (const auto& [key, value] : values) {
    if (key != "frame" && key != "kind" && key != "status") {
      throw DataError(file.string(), line.number, "flag: unknown key \"" + key + "\"");
    }
  }
  ReviewFlag flag;
  const std::string& frame = Required(values, "frame", file, line.number);
  const double index = tracking::ParseNumber(frame, file, line.number, "flag frame");
  if (!(index >= 0 && index < length) || index != std::floor(index)) {
    throw DataError(file.string(),
                    line.number,
                    "flag: frame " + frame + " is not a frame of the track (0-" +
                        std::to_string(length - 1) + ")");
  }
  flag.frame = static_cast<int>(index);
  const std::string& kind = Required(values, "kind", file, line.number);
  const auto parsed_kind = ParseFlagKind(kind);
  if (!parsed_kind) throw DataError(file.string(), line.number, "flag: unknown kind \"" + kind + "\"");
  flag.kind = *parsed_kind;
  const std::string& status = Required(values, "status", file, line.number);
  const auto parsed_status = ParseFlagStatus(status);
  if (!parsed_status) {
    throw DataError(file.string(), line.number, "flag: unknown status \"" + status + "\"");
  }
  flag.status = *parsed_status;
  flag.message = message;
  return flag;
}

}  // namespace

const char* ToToken(Visibility visibility) {
  switch (visibility) {
    case Visibility::kVisible:
      return "visible";
    case Visibility::kPartlyOccluded:
      return "partly_occluded";
    case Visibility::kFullyOccluded:
      return "fully_occluded";
    case Visibility::kOutOfView:
      return "out_of_view";
  }
  return "?";
}

const char* ToToken(Provenance provenance) {
  switch (provenance) {
    case Provenance::kNone:
      return "none";
    case Provenance::kManual:
      return "manual";
    case Provenance::kAcceptedProposal:
      return "accepted";
    case Provenance::kUnreviewedProposal:
      return "unreviewed";
    case Provenance::kInterpolated:
      return "interpolated";
  }
  return "?";
}

std::optional<Visibility> ParseVisibility(const std::string& token) {
  for (Visibility v : {Visibility::kVisible,
                       Visibility::kPartlyOccluded,
                       Visibility::kFullyOccluded,
                       Visibility::kOutOfView}) {
    if (token == ToToken(v)) return v;
  }
  return std::nullopt;
}

std::optional<Provenance> ParseProvenance(const std::string& token) {
  for (Provenance p : {Provenance::kNone,
                       Provenance::kManual,
                       Provenance::kAcceptedProposal,
                       Provenance::kUnreviewedProposal,
                       Provenance::kInterpolated}) {
    if (token == ToToken(p)) return p;
  }
  return std::nullopt;
}

std::string FormatFrameFields(const FrameAnnotation& frame) {
  std::string text = std::string("visibility=") + ToToken(frame.visibility) +
                     " provenance=" + ToToken(frame.provenance) +
                     " keyframe=" + (frame.keyframe ? "1" : "0") +
                     " box=" + FormatBox(frame.box) + " confidence=";
  text += frame.HasConfidence() ? tracking::FormatNumber(frame.confidence) : "none";
  return text;
}

FrameAnnotation ParseFrameFields(const std::vector<std::string>& words,
                                 const std::filesystem::path& file,
                                 int line) {
  const auto values = SplitWords(words, file, line);
  RejectUnknownKeys(values, file, line);
  FrameAnnotation frame;
  const std::string& visibility = Required(values, "visibility", file, line);
  const std::string& provenance = Required(values, "provenance", file, line);
  const std::string& keyframe = Required(values, "keyframe", file, line);
  const std::string& confidence = Required(values, "confidence", file, line);
  const auto parsed_visibility = ParseVisibility(visibility);
  if (!parsed_visibility)
    throw DataError(file.string(), line, "unknown visibility \"" + visibility + "\"");
  const auto parsed_provenance = ParseProvenance(provenance);
  if (!parsed_provenance)
    throw DataError(file.string(), line, "unknown provenance \"" + provenance + "\"");
  if (keyframe != "0" && keyframe != "1") {
    throw DataError(file.string(), line, "keyframe is 0 or 1, not \"" + keyframe + "\"");
  }
  frame.visibility = *parsed_visibility;
  frame.provenance = *parsed_provenance;
  frame.keyframe = keyframe == "1";
  frame.box = ParseBox(Required(values, "box", file, line), file, line);
  frame.confidence = confidence == "none"
                         ? kNoConfidence
                         : tracking::ParseNumber(confidence, file, line, "confidence");
  if (!frame.IsValid()) {
    throw DataError(file.string(),
                    line,
                    std::string("a ") + ToString(frame.visibility) +
                        (frame.box ? " frame with a box that is not valid here"
                                   : " frame without a box"));
  }
  return frame;
}

std::string FormatAnnotation(const AnnotationTrack& track,
                             const std::vector<ReviewFlag>& flags) {
  std::string text =
      std::string(kMagic) + " " + std::to_string(kAnnotationFormatVersion) + "\n";
  text += "length " + std::to_string(track.Length()) + "\n";
  for (int i = 0; i < track.Length(); ++i) {
    text += std::to_string(i) + " " + FormatFrameFields(track.At(i)) + "\n";
  }
  for (const ReviewFlag& flag : flags) {
    if (flag.frame < 0 || flag.frame >= track.Length()) {
      throw std::invalid_argument("FormatAnnotation: a flag on frame " +
                                  std::to_string(flag.frame) + " outside the track");
    }
    text += "flag frame=" + std::to_string(flag.frame) + " kind=" + ToToken(flag.kind) +
            " status=" + ToToken(flag.status) + " message=" + OneLine(flag.message) + "\n";
  }
  return text;
}

AnnotationFile ParseAnnotationFile(const std::string& text,
                                   const std::filesystem::path& file) {
  const std::vector<tracking::NumberedLine> lines = DataLines(text);
  if (lines.empty())
    throw DataError(file.string(), "empty file; expected an rgbdtrack annotation");
  const int version = CheckVersion(lines[0], file);
  if (lines.size() < 2)
    throw DataError(file.string(), lines[0].number + 1, "missing \"length\" line");
  const int length = ParseHeaderInt(lines[1], "length", file);
  std::size_t frame_lines = 0;
  while (frame_lines + 2 < lines.size() && !IsFlagLine(lines[frame_lines + 2].text)) {
    ++frame_lines;
  }
  if (frame_lines < static_cast<std::size_t>(length)) {
    throw DataError(file.string(),
                    "the file ends after " + std::to_string(frame_lines) + " of " +
                        std::to_string(length) + " frames (truncated?)");
  }
  AnnotationFile result;
  result.track = AnnotationTrack(length);
  std::size_t next = 2;
  for (int i = 0; i < length; ++i, ++next) {
    const tracking::NumberedLine& line = lines[next];
    std::vector<std::string> words = tracking::SplitFields(line.text, ' ');
    if (words[0] != std::to_string(i)) {
      throw DataError(
          file.string(),
          line.number,
          "expected frame " + std::to_string(i) + ", found \"" + words[0] + "\"");
    }
    words.erase(words.begin());
    result.track.Set(i, ParseFrameFields(words, file, line.number));
  }
  if (next < lines.size() && !IsFlagLine(lines[next].text)) {
    throw DataError(file.string(),
                    lines[next].number,
                    "more frames than the length " + std::to_string(length));
  }
  for (; next < lines.size(); ++next) {
    if (version < 2) {
      throw DataError(file.string(),
                      lines[next].number,
                      "review flags need annotation format version 2 (the file says " +
                          std::to_string(version) + ")");
    }
    if (!IsFlagLine(lines[next].text)) {
      throw DataError(file.string(), lines[next].number, "expected a \"flag\" line after the flags");
    }
    result.flags.push_back(ParseFlagLine(lines[next], length, file));
  }
  return result;
}

AnnotationTrack ParseAnnotation(const std::string& text,
                                const std::filesystem::path& file) {
  return ParseAnnotationFile(text, file).track;
}

AnnotationFile ReadAnnotationFile(const std::filesystem::path& file) {
  const std::vector<std::string> lines = tracking::ReadLines(file);
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return ParseAnnotationFile(text, file);
}

AnnotationTrack ReadAnnotation(const std::filesystem::path& file) {
  return ReadAnnotationFile(file).track;
}

void WriteAnnotation(const std::filesystem::path& file,
                     const AnnotationTrack& track,
                     const std::vector<ReviewFlag>& flags) {
  tracking::WriteFileAtomically(file, FormatAnnotation(track, flags));
  SyncFolder(file.parent_path());
}

void SyncFolder(const std::filesystem::path& folder) {
  const std::filesystem::path dir = folder.empty() ? "." : folder;
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    tracking::LogWarning("cannot flush folder " + dir.string() + ": " +
                         std::strerror(errno));
  }
  if (fd >= 0) ::close(fd);
}

}  // namespace rgbd::annotation
