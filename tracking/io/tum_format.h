#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tracking/io/sequence_info.h"

namespace rgbd::tracking {

// TUM RGB-D: rgb.txt and depth.txt ("timestamp filename" lines, '#'
// comments), or associations.txt; depth PNGs hold 5000 units per metre.
//
// associations.txt, when present, is the pairing (its columns may come in
// either order: the depth column is told by its file names, or else by which
// image is 16-bit). Otherwise colour and depth frames are paired as TUM's
// associate.py does: pairs closer than `max_difference_s`, taken greedily from
// the closest, each frame used at most once. Colour frames left without depth,
// and pairs whose image files are absent, are dropped with a warning (TUM
// frames are identified by time, not by index). Timestamps become
// microseconds from the first frame's colour timestamp. Intrinsics default to
// the Freiburg 1 calibration unless the folder has a `camera.txt` /
// `calibration.txt` "fx fy cx cy [width height]" line. Name = folder name.
SequenceInfo ReadTumSequence(const std::filesystem::path& dir,
                             double max_difference_s = 0.02);

// One line of rgb.txt or depth.txt; `timestamp_us` is the timestamp in
// microseconds (parsed exactly, not through a double).
struct TumEntry {
  int64_t timestamp_us = 0;
  std::string file;  // as written, relative to the sequence folder
};

struct TumPair {
  TumEntry color;
  TumEntry depth;
};

// Reads rgb.txt or depth.txt. Throws DataError(file, line).
std::vector<TumEntry> ReadTumList(const std::filesystem::path& file);

// The associate.py pairing described above, sorted by colour time.
std::vector<TumPair> AssociateTum(std::vector<TumEntry> color,
                                  std::vector<TumEntry> depth,
                                  double max_difference_s);

// Reads associations.txt ("t1 file1 t2 file2"), whichever column is depth.
// Throws DataError(file, line).
std::vector<TumPair> ReadTumAssociations(const std::filesystem::path& file);

// A TUM timestamp in seconds ("1305031102.175304") as whole microseconds,
// parsed exactly: a double holds only about 16 significant digits, which at
// this magnitude is a quarter of a microsecond. Throws DataError(file, line)
// when `text` is not a time in seconds.
int64_t ParseTumTimestampUs(const std::string& text,
                            const std::filesystem::path& file,
                            int line);

// The Freiburg 1 intrinsics published with the dataset.
Intrinsics TumFreiburg1Intrinsics();

}  // namespace rgbd::tracking
