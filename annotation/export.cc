#include "annotation/export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <stdexcept>

#include "annotation/annotation_io.h"
#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/text_io.h"
#include "tracking/io/ptb_format.h"
#include "tracking/io/vot_format.h"

namespace rgbd::annotation {
namespace {

using std::filesystem::path;
using tracking::Box;
using tracking::DataError;
using tracking::MaybeBox;

constexpr const char* kCsvHeader =
    "frame,x,y,w,h,visibility,provenance,keyframe,confidence";
constexpr const char* kVotFull = "full-occlusion.tag";
constexpr const char* kVotPartial = "partial-occlusion.tag";
constexpr const char* kVotOut = "out-of-frame.tag";
constexpr const char* kLasotFull = "full_occlusion.txt";
constexpr const char* kLasotOut = "out_of_view.txt";
constexpr const char* kGotAbsence = "absence.label";
constexpr const char* kGotCover = "cover.label";

// ---------- shared ----------

std::string SequenceName(const path& dir, const std::string& name) {
  if (!name.empty()) return name;
  path normal = dir.lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();
  return normal.filename().string();
}

// The frame as exported: unconfirmed frames are "not annotated" when only
// confirmed ones are wanted.
std::vector<FrameAnnotation> ExportedFrames(const AnnotationTrack& track,
                                            const ExportOptions& options) {
  std::vector<FrameAnnotation> frames = track.Frames();
  for (FrameAnnotation& frame : frames) {
    if (options.confirmed_only && !frame.IsConfirmed()) frame = FrameAnnotation{};
  }
  return frames;
}

MaybeBox ExportedBox(const FrameAnnotation& frame) {
  return frame.IsAnnotated() ? frame.box : std::nullopt;
}

std::vector<MaybeBox> Boxes(const std::vector<FrameAnnotation>& frames) {
  std::vector<MaybeBox> boxes;
  for (const FrameAnnotation& frame : frames) boxes.push_back(ExportedBox(frame));
  return boxes;
}

template <typename Predicate>
std::vector<int> Flags(const std::vector<FrameAnnotation>& frames, Predicate predicate) {
  std::vector<int> flags;
  for (const FrameAnnotation& frame : frames) flags.push_back(predicate(frame) ? 1 : 0);
  return flags;
}

bool IsVisibility(const FrameAnnotation& frame, Visibility visibility) {
  return frame.IsAnnotated() && frame.visibility == visibility;
}

std::string JoinInts(const std::vector<int>& values, char separator) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += separator;
    text += std::to_string(values[i]);
  }
  return text;
}

std::string PerLine(const std::vector<int>& values) {
  std::string text;
  for (int v : values) text += std::to_string(v) + "\n";
  return text;
}

std::string XywhLines(const std::vector<MaybeBox>& boxes, const char* absent) {
  std::string text;
  for (const MaybeBox& box : boxes) {
    if (box) tracking::RequireFiniteBox(*box, "ExportGroundTruth");
    text += box ? tracking::JoinNumbers({box->x, box->y, box->w, box->h}) : absent;
    text += '\n';
  }
  return text;
}

// A frame read from a benchmark file: manual, with or without a box.
FrameAnnotation ImportedFrame(const MaybeBox& box,
                              Visibility with_box,
                              Visibility without_box) {
  FrameAnnotation frame;
  frame.box = box;
  frame.visibility = box ? with_box : without_box;
  frame.provenance = Provenance::kManual;
  return frame;
}

void RequireArea(const MaybeBox& box, const path& file, int line) {
  if (box && !box->IsValid()) {
    throw DataError(
        file.string(),
        line,
        "a box needs a positive width and height: " + tracking::ToString(box));
  }
}

// Pads or cuts `frames` to the length asked for.
AnnotationTrack ToTrack(const std::vector<FrameAnnotation>& frames,
                        int length,
                        const path& file) {
  const int n = static_cast<int>(frames.size());
  if (length < 0) length = n;
  if (n > length) {
    tracking::LogWarning(file.string() + ": " + std::to_string(n) +
                         " frames of ground truth for a sequence of " +
                         std::to_string(length) + "; the rest is ignored");
  }
  AnnotationTrack track(length);
  for (int i = 0; i < std::min(n, length); ++i) track.Set(i, frames[i]);
  return track;
}

// Rows of "x,y,w,h": none for NaN rows and, when `zero_is_absent`, for 0,0,0,0.
std::vector<MaybeBox> ReadXywhRows(const path& file, bool zero_is_absent) {
  const std::vector<std::string> lines = tracking::ReadFrameLines(file);
  std::vector<MaybeBox> boxes;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = static_cast<int>(i + 1);
    const std::vector<double> v =
        tracking::ParseNumberRow(lines[i], file, line, 4, 4, {"x", "y", "w", "h"});
    const bool zero = v[0] == 0 && v[1] == 0 && v[2] == 0 && v[3] == 0;
    boxes.push_back(zero_is_absent && zero ? std::nullopt
                                           : tracking::BoxFromXywh(v.data(), file, line));
    RequireArea(boxes.back(), file, line);
  }
  return boxes;
}

// Per-frame integer labels, one a line, or (`comma_line`) all on one line;
// an absent file is all zero. Values outside [0, max_value] are DataError.
std::vector<int> ReadLabels(const path& file, bool comma_line, int max_value) {
  std::vector<int> labels;
  if (!tracking::IsFile(file)) return labels;
  const std::vector<std::string> lines = tracking::ReadFrameLines(file);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = static_cast<int>(i + 1);
    const std::vector<std::string> fields = comma_line
                                                ? tracking::SplitFields(lines[i], ',')
                                                : std::vector<std::string>{lines[i]};
    for (const std::string& field : fields) {
      const double value = tracking::ParseNumber(field, file, line, "label");
      if (!(value >= 0 && value <= max_value) || value != std::floor(value)) {
        throw DataError(file.string(),
                        line,
                        "a label here is a whole number 0-" + std::to_string(max_value) +
                            ", not " + field);
      }
      labels.push_back(static_cast<int>(value));
    }
  }
  return labels;
}

int LabelAt(const std::vector<int>& labels, std::size_t i, int missing = 0) {
  return i < labels.size() ? labels[i] : missing;
}

void WarnOnLengthMismatch(const path& file, std::size_t labels, std::size_t frames) {
  if (labels != 0 && labels != frames) {
    tracking::LogWarning(file.string() + ": " + std::to_string(labels) + " values for " +
                         std::to_string(frames) + " frames of ground truth");
  }
}

// ---------- formats ----------

std::vector<path> ExportPtb(const std::vector<FrameAnnotation>& frames,
                            const path& dir,
                            const std::string& name) {
  const path file = dir / (name + ".txt");
  tracking::WritePtbGroundTruth(file, Boxes(frames));
  return {file};
}

AnnotationTrack ImportPtb(const path& dir, const ImportOptions& options) {
  const path file = dir / (SequenceName(dir, options.sequence_name) + ".txt");
  const std::vector<MaybeBox> boxes = tracking::ReadPtbGroundTruth(file);
  std::vector<FrameAnnotation> frames;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    RequireArea(boxes[i], file, static_cast<int>(i + 1));
    frames.push_back(
        ImportedFrame(boxes[i], Visibility::kVisible, Visibility::kFullyOccluded));
  }
  return ToTrack(frames, options.length, file);
}

std::vector<path> ExportVot(const std::vector<FrameAnnotation>& frames, const path& dir) {
  tracking::WriteVotGroundTruth(dir / "groundtruth.txt", Boxes(frames));
  const std::pair<const char*, Visibility> tags[] = {
      {kVotFull, Visibility::kFullyOccluded},
      {kVotPartial, Visibility::kPartlyOccluded},
      {kVotOut, Visibility::kOutOfView}};
  std::vector<path> files = {dir / "groundtruth.txt"};
  for (const auto& [tag, visibility] : tags) {
    const auto flags = Flags(frames, [v = visibility](const FrameAnnotation& f) {
      return IsVisibility(f, v);
    });
    tracking::WriteFileAtomically(dir / tag, PerLine(flags));
    files.push_back(dir / tag);
  }
  return files;
}

AnnotationTrack ImportVot(const path& dir, const ImportOptions& options) {
  const path file = dir / "groundtruth.txt";
  const std::vector<MaybeBox> boxes = tracking::ReadVotGroundTruth(file);
  const std::vector<int> partial = ReadLabels(dir / kVotPartial, false, 1);
  const std::vector<int> out = ReadLabels(dir / kVotOut, false, 1);
  WarnOnLengthMismatch(dir / kVotPartial, partial.size(), boxes.size());
  WarnOnLengthMismatch(dir / kVotOut, out.size(), boxes.size());
  std::vector<FrameAnnotation> frames;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    RequireArea(boxes[i], file, static_cast<int>(i + 1));
    frames.push_back(ImportedFrame(
        boxes[i],
        LabelAt(partial, i) ? Visibility::kPartlyOccluded : Visibility::kVisible,
        LabelAt(out, i) ? Visibility::kOutOfView : Visibility::kFullyOccluded));
  }
  return ToTrack(frames, options.length, file);
}

std::vector<path> ExportLasot(const std::vector<FrameAnnotation>& frames,
                              const path& dir) {
  const path gt = dir / "groundtruth.txt";
  tracking::WriteFileAtomically(gt, XywhLines(Boxes(frames), "0,0,0,0"));
  const auto full = Flags(frames, [](const FrameAnnotation& f) {
    return IsVisibility(f, Visibility::kFullyOccluded);
  });
  const auto out = Flags(frames, [](const FrameAnnotation& f) {
    return IsVisibility(f, Visibility::kOutOfView);
  });
  tracking::WriteFileAtomically(dir / kLasotFull, JoinInts(full, ',') + "\n");
  tracking::WriteFileAtomically(dir / kLasotOut, JoinInts(out, ',') + "\n");
  return {gt, dir / kLasotFull, dir / kLasotOut};
}

AnnotationTrack ImportLasot(const path& dir, const ImportOptions& options) {
  const path file = dir / "groundtruth.txt";
  const std::vector<MaybeBox> boxes = ReadXywhRows(file, true);
  const std::vector<int> out = ReadLabels(dir / kLasotOut, true, 1);
  WarnOnLengthMismatch(dir / kLasotOut, out.size(), boxes.size());
  std::vector<FrameAnnotation> frames;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    frames.push_back(ImportedFrame(
        boxes[i],
        Visibility::kVisible,
        LabelAt(out, i) ? Visibility::kOutOfView : Visibility::kFullyOccluded));
  }
  return ToTrack(frames, options.length, file);
}

int GotCover(const FrameAnnotation& frame) {
  if (!ExportedBox(frame)) return 0;
  return frame.visibility == Visibility::kPartlyOccluded ? kGotPartlyOccludedCover : 8;
}

std::vector<path> ExportGot10k(const std::vector<FrameAnnotation>& frames,
                               const path& dir) {
  const path gt = dir / "groundtruth.txt";
  tracking::WriteFileAtomically(gt, XywhLines(Boxes(frames), "NaN,NaN,NaN,NaN"));
  std::vector<int> absence, cover;
  for (const FrameAnnotation& frame : frames) {
    absence.push_back(ExportedBox(frame) ? 0 : 1);
    cover.push_back(GotCover(frame));
  }
  tracking::WriteFileAtomically(dir / kGotAbsence, PerLine(absence));
  tracking::WriteFileAtomically(dir / kGotCover, PerLine(cover));
  return {gt, dir / kGotAbsence, dir / kGotCover};
}

AnnotationTrack ImportGot10k(const path& dir, const ImportOptions& options) {
  const path file = dir / "groundtruth.txt";
  const std::vector<MaybeBox> boxes = ReadXywhRows(file, false);
  const std::vector<int> absence = ReadLabels(dir / kGotAbsence, false, 1);
  const std::vector<int> cover = ReadLabels(dir / kGotCover, false, 8);
  WarnOnLengthMismatch(dir / kGotAbsence, absence.size(), boxes.size());
  WarnOnLengthMismatch(dir / kGotCover, cover.size(), boxes.size());
  std::vector<FrameAnnotation> frames;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    // The absence label wins over a box (GOT-10k may keep one on absent frames).
    const MaybeBox box = LabelAt(absence, i) ? std::nullopt : boxes[i];
    const Visibility with_box =
        LabelAt(cover, i, 8) < 8 ? Visibility::kPartlyOccluded : Visibility::kVisible;
    frames.push_back(ImportedFrame(box, with_box, Visibility::kFullyOccluded));
  }
  return ToTrack(frames, options.length, file);
}

path MotFile(const path& dir) { return dir / "gt" / "gt.txt"; }
path MotSeqInfo(const path& dir) { return dir / "seqinfo.ini"; }

// A seqinfo.ini line's key, when it is a "key=value" line.
std::string IniKey(const std::string& line) {
  const std::size_t eq = line.find('=');
  if (eq == std::string::npos) return "";
  std::string key = tracking::Trim(line.substr(0, eq));
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) {
    return std::tolower(c);
  });
  return key;
}

// seqinfo.ini's seqLength (MOTChallenge: the sequence's frames, so that
// absent frames after the last row are not lost); none without the file or
// the key. Throws DataError(file, line) for a value that is not a whole
// number from 0 to kMaxTrackLength.
std::optional<int> ReadMotSeqLength(const path& file) {
  tracking::RequireFileIfPresent(file);
  if (!tracking::IsFile(file)) return std::nullopt;
  std::optional<int> length;
  for (const tracking::NumberedLine& line : tracking::ReadDataLines(file)) {
    if (IniKey(line.text) != "seqlength") continue;
    const std::string value = tracking::Trim(line.text.substr(line.text.find('=') + 1));
    const bool digits = !value.empty() && value.size() <= 9 &&
                        std::all_of(value.begin(), value.end(),
                                    [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || std::stoi(value) > kMaxTrackLength) {
      throw DataError(file.string(), line.number,
                      "seqLength is a whole number of frames from 0 to " +
                          std::to_string(kMaxTrackLength));
    }
    length = std::stoi(value);
  }
  return length;
}

// Writes seqLength into seqinfo.ini: into the file that is there (a MOT
// sequence folder's, with its imDir, frameRate, ...), replacing its
// seqLength or adding one under [Sequence]; else a new file with the name
// and the length.
void WriteMotSeqInfo(const path& dir, const std::string& name, std::size_t length) {
  const path file = MotSeqInfo(dir);
  const std::string entry = "seqLength=" + std::to_string(length);
  tracking::RequireFileIfPresent(file);
  if (!tracking::IsFile(file)) {
    tracking::WriteFileAtomically(file, "[Sequence]\nname=" + name + "\n" + entry + "\n");
    return;
  }
  std::vector<std::string> lines = tracking::ReadLines(file);
  bool replaced = false;
  for (std::string& line : lines) {
    if (IniKey(line) == "seqlength") {
      line = entry;
      replaced = true;
    }
  }
  if (!replaced) {
    const auto section = std::find_if(lines.begin(), lines.end(), [](const std::string& l) {
      return tracking::Trim(l) == "[Sequence]";
    });
    if (section == lines.end()) {
      lines.push_back("[Sequence]");
      lines.push_back(entry);
    } else {
      lines.insert(section + 1, entry);
    }
  }
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  tracking::WriteFileAtomically(file, text);
}

std::vector<path> ExportMot(const std::vector<FrameAnnotation>& frames,
                            const path& dir,
                            const std::string& name,
                            const ExportOptions& options) {
  std::string text;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const MaybeBox box = ExportedBox(frames[i]);
    if (!box) continue;
    tracking::RequireFiniteBox(*box, "ExportGroundTruth");
    const double visibility = frames[i].visibility == Visibility::kPartlyOccluded
                                  ? kMotPartlyOccludedVisibility
                                  : 1.0;
    text += tracking::JoinNumbers({static_cast<double>(i + 1),
                                   static_cast<double>(options.mot_id),
                                   box->x,
                                   box->y,
                                   box->w,
                                   box->h,
                                   1.0,
                                   static_cast<double>(options.mot_class),
                                   visibility}) +
            "\n";
  }
  std::error_code ec;
  std::filesystem::create_directories(dir / "gt", ec);
  if (ec)
    throw DataError((dir / "gt").string(), "cannot create the folder: " + ec.message());
  tracking::WriteFileAtomically(MotFile(dir), text);
  WriteMotSeqInfo(dir, name, frames.size());
  return {MotFile(dir), MotSeqInfo(dir)};
}

// MOT rows of one object: frame (1-based) -> frame annotation.
std::map<int, FrameAnnotation> ReadMotRows(const path& file, int wanted_id) {
  const std::vector<tracking::NumberedLine> lines = tracking::ReadDataLines(file);
  std::map<int, FrameAnnotation> rows;
  int only_id = -1;
  for (const tracking::NumberedLine& line : lines) {
    const std::vector<double> v = tracking::ParseNumberRow(
        line.text,
        file,
        line.number,
        6,
        10,
        {"frame", "id", "x", "y", "w", "h", "conf", "class", "visibility"});
    if (!(v[0] >= 1 && v[0] <= kMaxTrackLength) || v[0] != std::floor(v[0])) {
      throw DataError(file.string(), line.number, "frames are whole numbers from 1");
    }
    if (!(std::fabs(v[1]) < 1e9) || v[1] != std::floor(v[1])) {
      throw DataError(file.string(), line.number, "the id is a whole number");
    }
    const int id = static_cast<int>(v[1]);
    if (wanted_id >= 0 && id != wanted_id) continue;
    if (wanted_id < 0 && only_id >= 0 && id != only_id) {
      throw DataError(
          file.string(), line.number, "more than one object id; say which one to read");
    }
    only_id = id;
    const MaybeBox box = tracking::BoxFromXywh(&v[2], file, line.number);
    RequireArea(box, file, line.number);
    if (!box) throw DataError(file.string(), line.number, "a MOT row needs a box");
    const bool partly = v.size() >= 9 && v[8] >= 0 && v[8] < 1.0;
    FrameAnnotation frame =
        ImportedFrame(box,
                      partly ? Visibility::kPartlyOccluded : Visibility::kVisible,
                      Visibility::kFullyOccluded);
    if (!rows.emplace(static_cast<int>(v[0]), frame).second) {
      throw DataError(file.string(),
                      line.number,
                      "frame " + tracking::FormatNumber(v[0]) + " given twice");
    }
  }
  return rows;
}

AnnotationTrack ImportMot(const path& dir, const ImportOptions& options) {
  const path file = MotFile(dir);
  const std::map<int, FrameAnnotation> rows = ReadMotRows(file, options.mot_id);
  const int last = rows.empty() ? 0 : rows.rbegin()->first;
  // The sequence's length: given, else seqinfo.ini's seqLength, else the
  // last row's frame. Frames without a row are absent, up to its end.
  const int length =
      options.length >= 0 ? options.length : ReadMotSeqLength(MotSeqInfo(dir)).value_or(-1);
  const int count = std::max(last, length);
  std::vector<FrameAnnotation> frames(
      static_cast<std::size_t>(count),
      ImportedFrame(std::nullopt, Visibility::kVisible, Visibility::kFullyOccluded));
  for (const auto& [frame, annotation] : rows) frames[frame - 1] = annotation;
  return ToTrack(frames, length, file);
}

std::vector<path> ExportCsv(const std::vector<FrameAnnotation>& frames,
                            const path& dir,
                            const std::string& name) {
  std::string text = std::string(kCsvHeader) + "\n";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameAnnotation& f = frames[i];
    const Box box = f.box.value_or(Box{NAN, NAN, NAN, NAN});
    text += std::to_string(i) + "," +
            tracking::JoinNumbers({box.x, box.y, box.w, box.h}) + "," +
            ToToken(f.visibility) + "," + ToToken(f.provenance) + "," +
            (f.keyframe ? "1" : "0") + "," + tracking::FormatNumber(f.confidence) + "\n";
  }
  const path file = dir / (name + ".csv");
  tracking::WriteFileAtomically(file, text);
  return {file};
}

FrameAnnotation ParseCsvRow(const std::vector<std::string>& fields,
                            const path& file,
                            int line) {
  FrameAnnotation frame;
  double xywh[4];
  for (int k = 0; k < 4; ++k)
    xywh[k] = tracking::ParseNumber(fields[1 + k], file, line, "box");
  frame.box = tracking::BoxFromXywh(xywh, file, line);
  const auto visibility = ParseVisibility(fields[5]);
  const auto provenance = ParseProvenance(fields[6]);
  if (!visibility)
    throw DataError(file.string(), line, "unknown visibility \"" + fields[5] + "\"");
  if (!provenance)
    throw DataError(file.string(), line, "unknown provenance \"" + fields[6] + "\"");
  if (fields[7] != "0" && fields[7] != "1")
    throw DataError(file.string(), line, "keyframe is 0 or 1");
  frame.visibility = *visibility;
  frame.provenance = *provenance;
  frame.keyframe = fields[7] == "1";
  frame.confidence = tracking::ParseNumber(fields[8], file, line, "confidence");
  if (!frame.IsValid()) {
    throw DataError(
        file.string(),
        line,
        std::string("a ") + ToString(frame.visibility) + " frame " +
            (frame.box ? "with a box that is not valid here" : "without a box"));
  }
  return frame;
}

AnnotationTrack ImportCsv(const path& dir, const ImportOptions& options) {
  const path file = dir / (SequenceName(dir, options.sequence_name) + ".csv");
  const std::vector<std::string> lines = tracking::ReadFrameLines(file);
  if (lines.empty() || tracking::Trim(lines[0]) != kCsvHeader) {
    throw DataError(file.string(), 1, std::string("expected the header ") + kCsvHeader);
  }
  std::vector<FrameAnnotation> frames;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const int line = static_cast<int>(i + 1);
    const std::vector<std::string> fields = tracking::SplitFields(lines[i], ',');
    if (fields.size() != 9)
      throw DataError(file.string(),
                      line,
                      "expected 9 fields, found " + std::to_string(fields.size()));
    if (fields[0] != std::to_string(i - 1)) {
      throw DataError(file.string(),
                      line,
                      "expected frame " + std::to_string(i - 1) + ", found " + fields[0]);
    }
    frames.push_back(ParseCsvRow(fields, file, line));
  }
  return ToTrack(frames, options.length, file);
}

}  // namespace

const char* ToString(GroundTruthFormat format) {
  switch (format) {
    case GroundTruthFormat::kPtb:
      return "ptb";
    case GroundTruthFormat::kVot:
      return "vot";
    case GroundTruthFormat::kLasot:
      return "lasot";
    case GroundTruthFormat::kGot10k:
      return "got10k";
    case GroundTruthFormat::kMot:
      return "mot";
    case GroundTruthFormat::kCsv:
      return "csv";
  }
  return "?";
}

std::vector<GroundTruthFormat> AllGroundTruthFormats() {
  return {GroundTruthFormat::kPtb,
          GroundTruthFormat::kVot,
          GroundTruthFormat::kLasot,
          GroundTruthFormat::kGot10k,
          GroundTruthFormat::kMot,
          GroundTruthFormat::kCsv};
}

std::optional<GroundTruthFormat> ParseGroundTruthFormat(const std::string& name) {
  std::string lower = tracking::Trim(name);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) {
    return std::tolower(c);
  });
  for (GroundTruthFormat format : AllGroundTruthFormats()) {
    if (lower == ToString(format)) return format;
  }
  return std::nullopt;
}

std::vector<path> GroundTruthFiles(GroundTruthFormat format,
                                   const path& dir,
                                   const std::string& sequence_name) {
  const std::string name = SequenceName(dir, sequence_name);
  switch (format) {
    case GroundTruthFormat::kPtb:
      return {dir / (name + ".txt")};
    case GroundTruthFormat::kVot:
      return {dir / "groundtruth.txt", dir / kVotFull, dir / kVotPartial, dir / kVotOut};
    case GroundTruthFormat::kLasot:
      return {dir / "groundtruth.txt", dir / kLasotFull, dir / kLasotOut};
    case GroundTruthFormat::kGot10k:
      return {dir / "groundtruth.txt", dir / kGotAbsence, dir / kGotCover};
    case GroundTruthFormat::kMot:
      return {MotFile(dir), MotSeqInfo(dir)};
    case GroundTruthFormat::kCsv:
      return {dir / (name + ".csv")};
  }
  return {};
}

std::optional<GroundTruthFormat> DetectGroundTruthFormat(
    const path& dir, const std::string& sequence_name) {
  const std::string name = SequenceName(dir, sequence_name);
  if (tracking::IsFile(dir / (name + ".txt"))) return GroundTruthFormat::kPtb;
  if (tracking::IsFile(dir / "groundtruth.txt")) {
    if (tracking::IsFile(dir / kGotAbsence) || tracking::IsFile(dir / kGotCover))
      return GroundTruthFormat::kGot10k;
    if (tracking::IsFile(dir / kLasotFull) || tracking::IsFile(dir / kLasotOut))
      return GroundTruthFormat::kLasot;
    return GroundTruthFormat::kVot;
  }
  if (tracking::IsFile(dir / (name + ".csv"))) return GroundTruthFormat::kCsv;
  if (tracking::IsFile(MotFile(dir))) return GroundTruthFormat::kMot;
  return std::nullopt;
}

std::vector<path> ExportGroundTruth(const AnnotationTrack& track,
                                    GroundTruthFormat format,
                                    const path& dir,
                                    const ExportOptions& options) {
  if (!options.Check())
    throw std::invalid_argument("ExportGroundTruth: negative MOT id or class");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw DataError(dir.string(), "cannot create the folder: " + ec.message());
  const std::vector<FrameAnnotation> frames = ExportedFrames(track, options);
  const std::string name = SequenceName(dir, options.sequence_name);
  switch (format) {
    case GroundTruthFormat::kPtb:
      return ExportPtb(frames, dir, name);
    case GroundTruthFormat::kVot:
      return ExportVot(frames, dir);
    case GroundTruthFormat::kLasot:
      return ExportLasot(frames, dir);
    case GroundTruthFormat::kGot10k:
      return ExportGot10k(frames, dir);
    case GroundTruthFormat::kMot:
      return ExportMot(frames, dir, name, options);
    case GroundTruthFormat::kCsv:
      return ExportCsv(frames, dir, name);
  }
  return {};
}

AnnotationTrack ImportGroundTruth(GroundTruthFormat format,
                                  const path& dir,
                                  const ImportOptions& options) {
  if (!options.Check())
    throw std::invalid_argument("ImportGroundTruth: length or MOT id below -1");
  switch (format) {
    case GroundTruthFormat::kPtb:
      return ImportPtb(dir, options);
    case GroundTruthFormat::kVot:
      return ImportVot(dir, options);
    case GroundTruthFormat::kLasot:
      return ImportLasot(dir, options);
    case GroundTruthFormat::kGot10k:
      return ImportGot10k(dir, options);
    case GroundTruthFormat::kMot:
      return ImportMot(dir, options);
    case GroundTruthFormat::kCsv:
      return ImportCsv(dir, options);
  }
  throw std::invalid_argument("ImportGroundTruth: unknown format");
}

}  // namespace rgbd::annotation
