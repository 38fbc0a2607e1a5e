#include "tracking/io/dataset.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>

#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/text_io.h"
#include "tracking/io/frame_loader.h"
#include "tracking/io/json_file.h"
#include "tracking/io/sequence_info.h"
#include "tracking/io/vot_format.h"

namespace rgbd::tracking {
namespace {

using ordered_json = nlohmann::ordered_json;

bool IsJson(const std::filesystem::path& file, const std::vector<std::string>& lines) {
  if (ToLower(file.extension().string()) == ".json") return true;
  for (const std::string& line : lines) {
    const std::string text = Trim(line);
    if (!text.empty()) return text[0] == '{';
  }
  return false;
}

// Adds `word` (normalised) to `categories` unless it is there already; warns
// once per file about words outside the table.
void AddCategory(const std::string& word,
                 const std::filesystem::path& file,
                 std::set<std::string>* warned,
                 std::vector<std::string>* categories) {
  const std::string category = NormalizeCategory(word);
  if (category.empty()) return;
  const auto& known = TableCategories();
  // Five words named a file; a binary file would name thousands.
  constexpr std::size_t kMaxNamedWords = 5;
  if (std::find(known.begin(), known.end(), category) == known.end() &&
      warned->size() <= kMaxNamedWords && warned->insert(category).second) {
    if (warned->size() <= kMaxNamedWords) {
      LogWarning(file.string() + ": \"" + Excerpt(category) +
                 "\" is not a category of the table (human animal rigid large small slow "
                 "fast occlusion no_occlusion passive active); it is kept but shown in no "
                 "column");
    } else {
      LogWarning(file.string() + ": more words that are not categories of the table; "
                 "they are kept but shown in no column, and not listed");
    }
  }
  if (std::find(categories->begin(), categories->end(), category) == categories->end()) {
    categories->push_back(category);
  }
}

// A dataset lists at most this many sequences (the PTB benchmark has 100):
// more is a file meant to exhaust memory and time, each name being a folder
// to look at.
constexpr std::size_t kMaxSequences = 100'000;

void CheckSequenceCount(std::size_t count, const std::filesystem::path& file, int line = 0) {
  if (count <= kMaxSequences) return;
  const std::string what = "more than " + std::to_string(kMaxSequences) +
                           " sequences, more than a dataset of this tool may list; refused";
  if (line > 0) throw DataError(file.string(), line, what);
  throw DataError(file.string(), what);
}

std::vector<ManifestEntry> ReadJsonManifest(const std::filesystem::path& file,
                                            const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + '\n';
  const ordered_json doc = ParseJsonText(text, file);
  if (!doc.is_object() || !doc.contains("sequences") || !doc["sequences"].is_array()) {
    throw DataError(
        file.string(),
        "expected {\"sequences\": [{\"name\": ..., \"categories\": [...]}, ...]}");
  }
  std::vector<ManifestEntry> entries;
  std::set<std::string> warned;
  const ordered_json& sequences = doc["sequences"];
  CheckSequenceCount(sequences.size(), file);
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    const ordered_json& item = sequences[i];
    const std::string where = "sequences[" + std::to_string(i) + "]: ";
    if (!item.is_object() || !item.contains("name") || !item["name"].is_string()) {
      throw DataError(file.string(), where + "needs a \"name\" string");
    }
    ManifestEntry entry;
    entry.name = Trim(item["name"].get<std::string>());
    if (item.contains("categories")) {
      const ordered_json& categories = item["categories"];
      if (!categories.is_array()) {
        throw DataError(file.string(), where + "\"categories\" must be a list of words");
      }
      for (const ordered_json& word : categories) {
        if (!word.is_string()) {
          throw DataError(file.string(),
                          where + "\"categories\" must be a list of words");
        }
        AddCategory(word.get<std::string>(), file, &warned, &entry.categories);
      }
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

std::vector<ManifestEntry> ReadCsvManifest(const std::filesystem::path& file,
                                           std::vector<std::string> lines) {
  std::vector<ManifestEntry> entries;
  std::set<std::string> warned;
  bool first = true;
  for (const NumberedLine& line : DataLines(std::move(lines))) {
    const std::vector<std::string> fields = SplitFields(line.text, ',');
    const bool header = first && ToLower(fields.front()) == "name";
    first = false;
    if (header) continue;
    CheckSequenceCount(entries.size() + 1, file, line.number);
    ManifestEntry entry;
    entry.name = fields.front();
    if (entry.name.empty())
      throw DataError(file.string(), line.number, "empty sequence name");
    // A field may hold several words ("name,human large slow").
    for (std::size_t i = 1; i < fields.size(); ++i) {
      std::string field = fields[i];
      std::replace(field.begin(), field.end(), ';', ' ');
      for (const std::string& word : SplitFields(field, ' ')) {
        AddCategory(word, file, &warned, &entry.categories);
      }
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

// Names must be unique and non-empty: a name listed twice would count its
// frames twice in every pooled rate.
void CheckNames(const std::vector<ManifestEntry>& entries,
                const std::filesystem::path& file) {
  std::set<std::string> seen;
  for (const ManifestEntry& entry : entries) {
    if (entry.name.empty())
      throw DataError(file.string(), "a sequence has an empty name");
    // The name becomes a folder to read and a results file to write:
    // "../x" or "/tmp/x" would take both outside the folders the user chose.
    if (!IsPlainName(entry.name)) {
      throw DataError(file.string(),
                      "sequence name \"" + Excerpt(entry.name) +
                          "\" is not a folder name (it must not be \".\" or \"..\" "
                          "or hold '/' or '\\'); refused");
    }
    if (!seen.insert(entry.name).second) {
      throw DataError(file.string(), "sequence \"" + entry.name + "\" is listed twice");
    }
  }
}

std::vector<std::string> ReadAttributes(const std::filesystem::path& file) {
  const ordered_json doc = ReadJsonFile(file);
  std::vector<std::string> categories;
  std::set<std::string> warned;
  if (doc.is_object() && doc.contains("categories") && doc["categories"].is_array()) {
    for (const ordered_json& word : doc["categories"]) {
      if (word.is_string())
        AddCategory(word.get<std::string>(), file, &warned, &categories);
    }
  }
  return categories;
}

bool HasGroundTruth(const std::filesystem::path& dir) {
  return IsFile(dir / (SequenceNameOf(dir) + ".txt")) || IsFile(dir / "groundtruth.txt");
}

// Refuses a sequence folder DIR/<name> that is a symlink resolving outside
// DIR, unless links are followed. Only the link itself is looked at (lstat
// and the resolution of its path): nothing inside it is opened.
void CheckSequenceLink(const std::filesystem::path& dataset_dir,
                       const std::filesystem::path& sequence_dir,
                       const DatasetOptions& options) {
  if (options.follow_links) return;
  std::error_code ec;
  // A plain name that is no symlink is a child of the dataset folder.
  if (!std::filesystem::is_symlink(sequence_dir, ec)) return;
  const std::filesystem::path target =
      std::filesystem::weakly_canonical(sequence_dir, ec);
  // A loop does not resolve: the caller says it is not a folder.
  if (ec || IsInsideFolder(sequence_dir, dataset_dir)) return;
  throw DataError(sequence_dir.string(),
                  "a symlink to " + Excerpt(target.string(), 200) +
                      ", outside the dataset folder " + dataset_dir.string() +
                      "; refused (pass --follow-links to read sequences linked from "
                      "elsewhere)");
}

}  // namespace

const std::vector<std::string>& TableCategories() {
  static const std::vector<std::string> kCategories = {"human",
                                                       "animal",
                                                       "rigid",
                                                       "large",
                                                       "small",
                                                       "slow",
                                                       "fast",
                                                       "occlusion",
                                                       "no_occlusion",
                                                       "passive",
                                                       "active"};
  return kCategories;
}

std::string NormalizeCategory(const std::string& word) {
  std::string out = ToLower(Trim(word));
  for (char& c : out) {
    if (c == '-' || c == ' ') c = '_';
  }
  return out;
}

std::vector<ManifestEntry> ReadManifest(const std::filesystem::path& file) {
  std::vector<std::string> lines = ReadLines(file);
  std::vector<ManifestEntry> entries = IsJson(file, lines)
                                           ? ReadJsonManifest(file, lines)
                                           : ReadCsvManifest(file, std::move(lines));
  CheckNames(entries, file);
  return entries;
}

void WriteManifest(const std::filesystem::path& file,
                   const std::vector<ManifestEntry>& entries) {
  CheckNames(entries, file);
  std::string text;
  if (ToLower(file.extension().string()) == ".csv") {
    text = "name,categories\n";
    for (const ManifestEntry& entry : entries) {
      text += entry.name;
      for (const std::string& category : entry.categories) text += "," + category;
      text += '\n';
    }
  } else {
    ordered_json sequences = ordered_json::array();
    for (const ManifestEntry& entry : entries) {
      sequences.push_back({{"name", entry.name}, {"categories", entry.categories}});
    }
    text = ordered_json{{"sequences", sequences}}.dump(2) + "\n";
  }
  WriteFileAtomically(file, text);
}

bool DatasetOptions::Check() const { return fast_speed > 0.0 && fast_speed < 1.0; }

bool DatasetSequence::HasCategory(const std::string& category) const {
  return std::find(categories.begin(), categories.end(), category) != categories.end();
}

Dataset ReadDataset(const std::filesystem::path& dir, const DatasetOptions& options) {
  if (!options.Check())
    throw std::invalid_argument("ReadDataset: invalid DatasetOptions");
  if (!IsFolder(dir)) throw DataError(dir.string(), "no such dataset folder");
  Dataset dataset;
  dataset.dir = dir;
  std::vector<ManifestEntry> entries;
  bool from_listing = false;
  for (const char* name : {"manifest.json", "manifest.csv", "list.txt"}) {
    RequireFileIfPresent(dir / name);
    // A dataset's list is its own: a symlink out of the folder is refused
    // before it is read, as a sequence's metadata files are. (Its sequence
    // folders may be symlinks out, the way splits are assembled, when
    // options.follow_links says so: CheckSequenceLink.)
    std::error_code ec;
    if (std::filesystem::is_symlink(dir / name, ec) && !IsInsideFolder(dir / name, dir)) {
      throw DataError((dir / name).string(),
                      "lies outside the dataset folder " + dir.string() +
                          " once symlinks are resolved; refused");
    }
  }
  if (IsFile(dir / "manifest.json")) {
    dataset.manifest = dir / "manifest.json";
  } else if (IsFile(dir / "manifest.csv")) {
    dataset.manifest = dir / "manifest.csv";
  }
  if (!dataset.manifest.empty()) {
    entries = ReadManifest(dataset.manifest);
  } else if (IsFile(dir / "list.txt")) {
    from_listing = true;
    for (const NumberedLine& line : ReadDataLines(dir / "list.txt")) {
      CheckSequenceCount(entries.size() + 1, dir / "list.txt", line.number);
      entries.push_back({line.text, {}});
    }
    CheckNames(entries, dir / "list.txt");
  } else {
    from_listing = true;
    std::vector<std::string> names = ListSubfolders(
        dir, [](const std::filesystem::path& sub) { return HasGroundTruth(sub); });
    CheckSequenceCount(names.size(), dir);
    for (std::string& name : names) entries.push_back({std::move(name), {}});
  }
  if (entries.empty()) {
    throw DataError(dir.string(),
                    "no sequences: expected manifest.json, manifest.csv or list.txt, or "
                    "sequence folders with a ground truth (<seq>/<seq>.txt or "
                    "<seq>/groundtruth.txt)");
  }

  const std::filesystem::path listed_in =
      dataset.manifest.empty() ? dir / "list.txt" : dataset.manifest;
  for (ManifestEntry& entry : entries) {
    DatasetSequence sequence;
    sequence.name = entry.name;
    sequence.dir = dir / entry.name;
    // Before the folder is looked into: a sequence linked from outside the
    // dataset fails the whole read, as a missing one does.
    CheckSequenceLink(dir, sequence.dir, options);
    if (!IsFolder(sequence.dir)) {
      throw DataError(listed_in.string(),
                      "sequence \"" + entry.name + "\" is listed but " +
                          sequence.dir.string() + " is not a folder");
    }
    sequence.categories = std::move(entry.categories);
    if (from_listing && IsFile(sequence.dir / "attributes.json")) {
      // Read here, not through ReadSequenceInfo: confined to the sequence.
      RequireInSequence(sequence.dir / "attributes.json", sequence.dir);
      sequence.categories = ReadAttributes(sequence.dir / "attributes.json");
    }
    if (options.derive_speed) {
      sequence.speed = TargetSpeed(ReadGroundTruth(sequence.dir));
      auto& categories = sequence.categories;
      categories.erase(
          std::remove_if(categories.begin(),
                         categories.end(),
                         [](const std::string& c) { return c == "slow" || c == "fast"; }),
          categories.end());
      if (sequence.speed) {
        categories.push_back(*sequence.speed > options.fast_speed ? "fast" : "slow");
      } else {
        LogWarning(GroundTruthFile(sequence.dir).string() +
                   ": no two consecutive frames with a box; the target speed is "
                   "unknown, so the sequence is neither slow nor fast");
      }
    }
    dataset.sequences.push_back(std::move(sequence));
  }
  return dataset;
}

std::filesystem::path GroundTruthFile(const std::filesystem::path& sequence_dir) {
  std::filesystem::path ptb =
      sequence_dir / (SequenceNameOf(sequence_dir) + ".txt");
  if (IsFile(ptb)) return ptb;
  std::filesystem::path vot = sequence_dir / "groundtruth.txt";
  if (IsFile(vot)) return vot;
  throw DataError(sequence_dir.string(),
                  "no ground truth: expected " + ptb.filename().string() +
                      " (PTB) or groundtruth.txt (VOT-RGBD)");
}

std::vector<MaybeBox> ReadGroundTruth(const std::filesystem::path& sequence_dir) {
  const std::filesystem::path file = GroundTruthFile(sequence_dir);
  // Read without ReadSequenceInfo's checks: a symlink out is refused here.
  RequireInSequence(file, sequence_dir);
  if (file.filename() == "groundtruth.txt") return ReadVotGroundTruth(file);
  return ReadPtbGroundTruth(file);
}

std::optional<double> TargetSpeed(const std::vector<MaybeBox>& truth) {
  std::optional<double> speed;
  for (std::size_t i = 0; i + 1 < truth.size(); ++i) {
    if (!truth[i] || !truth[i + 1]) continue;
    const double s = 1.0 - Iou(*truth[i], *truth[i + 1]);
    if (!speed || s > *speed) speed = s;
  }
  return speed;
}

std::filesystem::path ResultsFile(const std::filesystem::path& results_dir,
                                  const std::string& tracker,
                                  const std::string& sequence) {
  // Names from a command line or a manifest become path components: one that
  // is "..", absolute or has a '/' would read or write outside the folder.
  for (const std::string* name : {&tracker, &sequence}) {
    if (!IsPlainName(*name)) {
      throw DataError(results_dir.string(),
                      "\"" + Excerpt(*name, 80) + "\" is not a plain " +
                          (name == &tracker ? "tracker" : "sequence") +
                          " name (a folder name without '/', '.' or '..')");
    }
  }
  return results_dir / tracker / (sequence + ".txt");
}

std::vector<std::string> ListTrackers(const std::filesystem::path& results_dir) {
  if (!IsFolder(results_dir))
    throw DataError(results_dir.string(), "no such results folder");
  return ListSubfolders(results_dir, [](const std::filesystem::path&) { return true; });
}

std::vector<std::string> ListSubfolders(
    const std::filesystem::path& dir,
    const std::function<bool(const std::filesystem::path&)>& keep,
    std::size_t max_entries) {
  std::vector<std::string> names;
  std::size_t seen = 0;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec);
       !ec && it != std::filesystem::directory_iterator();
       it.increment(ec)) {
    if (++seen > max_entries) {
      throw DataError(dir.string(),
                      "more than " + std::to_string(max_entries) +
                          " entries, more than a folder listed without a manifest may hold; "
                          "refused (list its sequences in manifest.json, manifest.csv or "
                          "list.txt)");
    }
    const std::string name = it->path().filename().string();
    if (!name.empty() && name[0] != '.' && IsFolder(it->path()) && keep(it->path())) {
      names.push_back(name);
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<TrackResult> ReadTrackerResults(const std::filesystem::path& results_file) {
  std::vector<TrackResult> results = ReadPtbResults(results_file);
  std::filesystem::path conf = results_file;
  conf.replace_extension(".conf");
  if (!IsFile(conf)) return results;
  const std::vector<std::string> lines = ReadFrameLines(conf);
  if (lines.size() != results.size()) {
    throw DataError(conf.string(),
                    std::to_string(lines.size()) + " confidences for " +
                        std::to_string(results.size()) + " lines in " +
                        results_file.string() + " (one value a line, one line a frame)");
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    results[i].confidence =
        ParseNumber(Trim(lines[i]), conf, static_cast<int>(i + 1), "confidence");
  }
  return results;
}

}  // namespace rgbd::tracking
