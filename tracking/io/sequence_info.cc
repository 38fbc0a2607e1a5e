#include "tracking/io/sequence_info.h"

#include <system_error>

#include "tracking/core/data_error.h"
#include "tracking/core/text_io.h"
#include "tracking/io/frame_loader.h"
#include "tracking/io/ptb_format.h"
#include "tracking/io/tum_format.h"
#include "tracking/io/vot_format.h"

namespace rgbd::tracking {

void CheckFrameCount(std::size_t count, const std::filesystem::path& file, int line) {
  if (count <= static_cast<std::size_t>(kMaxSequenceFrames)) return;
  throw DataError(file.string(), line,
                  "more than " + std::to_string(kMaxSequenceFrames) +
                      " frames, more than a sequence may have; refused");
}
const char* ToString(SequenceFormat format) {
  switch (format) {
    case SequenceFormat::kPtb:
      return "ptb";
    case SequenceFormat::kTum:
      return "tum";
    case SequenceFormat::kVot:
      return "vot";
  }
  return "unknown";
}

std::string SequenceNameOf(const std::filesystem::path& dir) {
  // Lexical, not canonical: a link keeps the name the user gave it.
  std::error_code ec;
  std::filesystem::path path = std::filesystem::absolute(dir, ec);
  if (ec) path = dir;
  path = path.lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  return path.filename().string();
}

namespace {

// init.txt, PTB's "x,y,w,h" line, gives the init box in every format (a TUM
// recording has no ground truth to start from; in a VOT folder it wins over
// the first ground-truth box, as in PTB).
SequenceInfo WithInitFile(SequenceInfo info) {
  const std::filesystem::path init = info.dir / "init.txt";
  if (IsFile(init)) {
    RequireInSequence(init, info.dir);
    info.init_box = ReadPtbInit(init);
  }
  return info;
}

// Every file of the folder the readers may open by its name (the frames'
// paths are checked as they are read): a symlink among them that leads out
// of the folder is refused before anything is read, so that a sequence from
// the internet cannot make the tool read, or quote in a message, a file of
// the user's like /etc/passwd.
void RequireMetadataInSequence(const std::filesystem::path& dir) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::filesystem::path& path = it->path();
    const std::string name = path.filename().string();
    const std::string extension = path.extension().string();
    const bool metadata = extension == ".txt" || extension == ".json" ||
                          extension == ".tag" || extension == ".csv" ||
                          extension == ".conf" || name == "sequence";
    if (metadata && it->is_symlink(ec)) RequireInSequence(path, dir);
  }
}

}  // namespace

SequenceInfo ReadSequenceInfo(const std::filesystem::path& dir) {
  if (!IsFolder(dir)) throw DataError(dir.string(), "no such folder");
  RequireMetadataInSequence(dir);
  // A FIFO or a folder where a format's file belongs is refused by name, not
  // passed over (the sequence would read as another format, or none).
  for (const char* name : {"frames.json", "associations.txt", "rgb.txt", "depth.txt",
                           "sequence", "groundtruth.txt", "init.txt"}) {
    RequireFileIfPresent(dir / name);
  }
  if (IsFile(dir / "frames.json")) return ReadPtbSequence(dir);
  if (IsFile(dir / "associations.txt") ||
      (IsFile(dir / "rgb.txt") && IsFile(dir / "depth.txt"))) {
    return WithInitFile(ReadTumSequence(dir));
  }
  if (IsFile(dir / "sequence") || (IsFolder(dir / "color") && IsFolder(dir / "depth") &&
                                   IsFile(dir / "groundtruth.txt"))) {
    return WithInitFile(ReadVotSequence(dir));
  }
  // A PTB folder without its frames.json (as the published validation ground
  // truth comes) is the likeliest case; name the file that is missing.
  if (IsFile(dir / "init.txt") || IsFolder(dir / "rgb")) {
    throw DataError((dir / "frames.json").string(),
                    "file not found: a PTB sequence needs frames.json to name its "
                    "frames");
  }
  throw DataError(dir.string(),
                  "not an RGBD sequence: expected frames.json (PTB), rgb.txt + "
                  "depth.txt or associations.txt (TUM RGB-D), or a `sequence` "
                  "file (VOT-RGBD)");
}

}  // namespace rgbd::tracking
