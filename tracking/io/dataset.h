#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::tracking {

// A benchmark dataset: a folder of sequences DIR/<seq>/ and a manifest that
// lists them with the paper's category words (DESIGN.md section 8):
//   DIR/manifest.json: {"sequences": [{"name": "<seq>",
//                        "categories": ["rigid", "small", "fast", ...]}, ...]}
// or DIR/manifest.csv, one sequence a line: "name,category,category,...", an
// optional header line starting with "name", '#' comments. Category words are
// those of TableCategories() (human animal rigid large small slow fast
// occlusion no_occlusion passive active); they are read case-insensitively
// with '-' and ' ' read as '_' ("No occlusion" is no_occlusion). Other words
// are kept (with a warning) but are in no column of the table.

struct ManifestEntry {
  std::string name;
  std::vector<std::string> categories;

  bool operator==(const ManifestEntry& other) const {
    return name == other.name && categories == other.categories;
  }
};

// Reads a JSON manifest (a .json file, or any file that starts with '{') or a
// CSV one. Throws DataError naming the file (and the line for CSV) when it is
// malformed, a name is empty or listed twice.
std::vector<ManifestEntry> ReadManifest(const std::filesystem::path& file);

// Writes a JSON manifest (CSV when the file name ends in .csv), atomically.
void WriteManifest(const std::filesystem::path& file,
                   const std::vector<ManifestEntry>& entries);

// The 11 category words of the paper's Table 1, in its column order:
// human animal rigid large small slow fast occlusion no_occlusion passive active.
const std::vector<std::string>& TableCategories();

// "No-Occlusion" -> "no_occlusion".
std::string NormalizeCategory(const std::string& word);

struct DatasetOptions {
  // Replace the manifest's slow/fast by the target speed measured on the
  // ground truth (TargetSpeed).
  bool derive_speed = false;
  // A sequence whose target speed exceeds this is "fast", otherwise "slow".
  // The paper gives no threshold (its per-sequence speeds range from 0.057 to
  // 0.599); 0.3 is our choice, near the middle of that range.
  double fast_speed = 0.3;
  // Read sequence folders that are symlinks to folders outside the dataset
  // folder (how splits are assembled from links). Off by default: a dataset
  // downloaded from elsewhere must not make the tool read outside the folder
  // the user chose. Files inside each sequence are checked against that
  // sequence's own (resolved) folder either way.
  bool follow_links = false;

  // fast_speed in (0, 1).
  bool Check() const;
};

struct DatasetSequence {
  std::string name;
  std::filesystem::path dir;
  std::vector<std::string> categories;
  // TargetSpeed of the ground truth, when derive_speed measured it.
  std::optional<double> speed;

  bool HasCategory(const std::string& category) const;
};

struct Dataset {
  std::filesystem::path dir;
  // The manifest the sequences came from; empty when they were found by
  // listing the folder.
  std::filesystem::path manifest;
  std::vector<DatasetSequence> sequences;
};

// Reads DIR/manifest.json, else DIR/manifest.csv, else DIR/list.txt (VOT: one
// name a line), else takes every subfolder that holds a ground truth, by
// name. Without a manifest, categories come from <seq>/attributes.json (as
// the PTB writer stores them) when present. Throws DataError when DIR is not
// a folder, a listed sequence has no folder, or no sequence is found; and,
// unless options.follow_links, when a sequence folder (listed, or found by
// listing) is a symlink that resolves outside DIR: the whole read is refused,
// as for a missing sequence, before any file of that sequence is opened.
Dataset ReadDataset(const std::filesystem::path& dir, const DatasetOptions& options = {});

// The ground-truth file of a sequence folder: <seq>/<seq>.txt (PTB) or
// <seq>/groundtruth.txt (VOT-RGBD, CDTB, DepthTrack). Throws DataError naming
// the folder when it has neither.
std::filesystem::path GroundTruthFile(const std::filesystem::path& sequence_dir);

// Reads the ground truth of a sequence folder without its frames (frames.json
// and the images are not needed). Throws DataError, also when the file is a
// symlink that lies outside the sequence folder.
std::vector<MaybeBox> ReadGroundTruth(const std::filesystem::path& sequence_dir);

// The paper's target speed (section 4.2): the maximum over consecutive
// frames i, i + 1 that both have a box of 1 - IoU(G_i, G_i+1). None when no
// two consecutive frames have a box.
std::optional<double> TargetSpeed(const std::vector<MaybeBox>& truth);

// A results folder holds RESDIR/<tracker>/<seq>.txt (PTB results files).
// Throws DataError naming the folder when a name is not plain (IsPlainName).
std::filesystem::path ResultsFile(const std::filesystem::path& results_dir,
                                  const std::string& tracker,
                                  const std::string& sequence);

// The subfolders of `results_dir` (hidden ones excepted), by name. Throws
// DataError when it is not a folder.
std::vector<std::string> ListTrackers(const std::filesystem::path& results_dir);

// A folder listed without a manifest is read entry by entry; one with more
// than this many entries (a download's million files) is refused, naming
// it, before its names are kept or looked at.
inline constexpr std::size_t kMaxListedEntries = 1'000'000;

// The names of the non-hidden subfolders of `dir` for which `keep` is true,
// sorted. Throws DataError naming `dir` when it holds more than
// `max_entries` entries of any kind.
std::vector<std::string> ListSubfolders(
    const std::filesystem::path& dir,
    const std::function<bool(const std::filesystem::path&)>& keep,
    std::size_t max_entries = kMaxListedEntries);

// Reads a PTB results file. The confidence comes from its 6th column or,
// when a sibling <seq>.conf exists (one value a line, as many lines as the
// results), from that file, which wins. Without either it is 1. Throws
// DataError naming the file and line.
std::vector<TrackResult> ReadTrackerResults(const std::filesystem::path& results_file);

}  // namespace rgbd::tracking
