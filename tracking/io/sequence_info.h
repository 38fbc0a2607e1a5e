#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/core/camera.h"

namespace rgbd::tracking {

enum class SequenceFormat { kPtb, kTum, kVot };

// How the 16-bit values of a depth PNG map to millimetres.
enum class DepthEncoding {
  kMillimetres,  // the value is the depth in mm (VOT-RGBD, CDTB, DepthTrack)
  kPtbRotated,   // PTB: mm rotated left by 3 bits
  kTum,          // TUM RGB-D: 5000 units per metre
};

// Where frame i of a sequence lives on disk.
struct FrameFiles {
  std::filesystem::path color;
  std::filesystem::path depth;
  int64_t color_timestamp_us = 0;
  int64_t depth_timestamp_us = 0;
};

// The most frames a sequence may have: 1.9 hours at 30 Hz (the longest
// VOT-RGBD and TUM recordings have ~20,000). A list of more is refused by
// every reader before its frames are looked for: what a reader keeps of a
// frame while it reads its list is ~1 KB, and a million-line TUM list took
// 1 GB.
inline constexpr int kMaxSequenceFrames = 200'000;

// Throws DataError(file, line) when `count` frames are more than
// kMaxSequenceFrames (line 0: no line, e.g. frames found on disk).
void CheckFrameCount(std::size_t count, const std::filesystem::path& file, int line = 0);

// Everything known about a sequence except its pixels: cheap to read, so
// that a 10,000-frame sequence opens at once.
struct SequenceInfo {
  std::string name;
  std::filesystem::path dir;
  SequenceFormat format = SequenceFormat::kPtb;
  DepthEncoding depth_encoding = DepthEncoding::kPtbRotated;
  Intrinsics camera;
  std::vector<FrameFiles> frames;
  // The recording's clock at timestamp 0 (microseconds): the frames'
  // timestamps plus this are the times their files were stamped with, which
  // a camera trajectory (poses.h) is stamped with too. 0 where the format
  // keeps its timestamps as recorded (PTB, VOT); the first colour
  // timestamp for TUM, whose times start from 0 here.
  int64_t clock_origin_us = 0;

  // init.txt (PTB's "x,y,w,h", read in every format), else the first
  // ground-truth box; none for a TUM recording without init.txt.
  MaybeBox init_box;
  // One entry per frame from the first; may be shorter than `frames`, and is
  // empty when the sequence has no ground truth.
  std::vector<MaybeBox> ground_truth;
  // Per-frame 0/1 tags (VOT tag files: "full-occlusion", "out-of-frame", ...).
  std::map<std::string, std::vector<bool>> tags;
  // The paper's category words ("human", "occlusion", "active", ...).
  std::vector<std::string> categories;

  int Length() const { return static_cast<int>(frames.size()); }
};

// "ptb", "tum" or "vot": stable words for messages, files and the command line.
const char* ToString(SequenceFormat format);

// The name of the sequence in `dir`: the folder's name, also for "seq/" and
// "." (which name the folder they stand for).
std::string SequenceNameOf(const std::filesystem::path& dir);

// Reads the metadata of the sequence in `dir`, choosing the reader by what the
// folder contains: frames.json (PTB), rgb.txt + depth.txt or associations.txt
// (TUM), a `sequence` file or color/ + depth/ + groundtruth.txt (VOT-RGBD).
// An init.txt gives the init box whatever the format. Throws DataError naming the file (and line) when the folder is none of
// these or a file is malformed.
SequenceInfo ReadSequenceInfo(const std::filesystem::path& dir);

}  // namespace rgbd::tracking
