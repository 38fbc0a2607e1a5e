#include "tracking/eval/eval_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iomanip>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/parallel_for.h"
#include "tracking/core/text_io.h"
#include "tracking/io/json_file.h"

namespace rgbd::tracking {
namespace {

using ordered_json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Names the file format, so that a merge refuses other JSON files.
constexpr const char* kReportFormat = "rgbdtrack-eval";
constexpr int kReportVersion = 1;

ordered_json Number(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

double NumberOr(const ordered_json& value, double fallback) {
  return value.is_number() ? value.get<double>() : fallback;
}

ordered_json TypeErrorsJson(const TypeErrors& errors) {
  return {{"I", Number(errors.type1)},
          {"II", Number(errors.type2)},
          {"III", Number(errors.type3)}};
}

ordered_json CurveJson(const std::vector<double>& curve) {
  ordered_json out = ordered_json::array();
  for (double v : curve) out.push_back(Number(v));
  return out;
}

char CaseLetter(FrameCase c) {
  switch (c) {
    case FrameCase::kBoth:
      return 'B';
    case FrameCase::kNeither:
      return 'N';
    case FrameCase::kTrackerOnly:
      return 'T';
    case FrameCase::kTruthOnly:
      return 'G';
  }
  return '?';
}

std::optional<FrameCase> CaseFromLetter(char letter) {
  switch (letter) {
    case 'B':
      return FrameCase::kBoth;
    case 'N':
      return FrameCase::kNeither;
    case 'T':
      return FrameCase::kTrackerOnly;
    case 'G':
      return FrameCase::kTruthOnly;
    default:
      return std::nullopt;
  }
}

// For CSV: empty for NaN, else the shortest text that reads back exactly.
std::string CsvNumber(double value) {
  return std::isfinite(value) ? FormatNumber(value) : "";
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Short column titles for the terminal, as the paper's Table 1 heads them.
std::string ColumnTitle(const std::string& category) {
  if (category == "occlusion") return "occ";
  if (category == "no_occlusion") return "no occ";
  return category;
}

std::string Fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

std::string Pad(const std::string& text, std::size_t width, bool left_align) {
  if (text.size() >= width) return text;
  const std::string fill(width - text.size(), ' ');
  return left_align ? text + fill : fill + text;
}

}  // namespace

bool EvalSequence::HasCategory(const std::string& category) const {
  return std::find(categories.begin(), categories.end(), category) != categories.end();
}

const SuccessCounts& TrackerEvaluation::Category(const std::string& category) const {
  const auto& words = TableCategories();
  const auto it = std::find(words.begin(), words.end(), category);
  if (it == words.end() || categories.size() != words.size()) {
    throw std::invalid_argument(
        "TrackerEvaluation::Category: not a table category (or the "
        "report is not summarised): " +
        category);
  }
  return categories[it - words.begin()];
}

const TrackerEvaluation* EvalReport::FindTracker(const std::string& name) const {
  for (const TrackerEvaluation& tracker : trackers) {
    if (tracker.name == name) return &tracker;
  }
  return nullptr;
}

int EvalReport::FindSequence(const std::string& name) const {
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    if (sequences[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void Summarize(EvalReport* report) {
  const std::vector<std::string>& words = TableCategories();
  CategoryTable& table = report->table;
  table = CategoryTable();
  table.categories = words;
  table.sequences.assign(words.size(), 0);
  for (const EvalSequence& sequence : report->sequences) {
    for (std::size_t c = 0; c < words.size(); ++c) {
      if (sequence.HasCategory(words[c])) ++table.sequences[c];
    }
  }
  for (TrackerEvaluation& tracker : report->trackers) {
    if (tracker.sequences.size() != report->sequences.size()) {
      throw std::invalid_argument("Summarize: tracker " + tracker.name + " has " +
                                  std::to_string(tracker.sequences.size()) +
                                  " sequences, the report " +
                                  std::to_string(report->sequences.size()));
    }
    tracker.all = SuccessCounts();
    tracker.categories.assign(words.size(), SuccessCounts());
    std::vector<const FrameScores*> frames;
    double error_sum = 0.0;
    int64_t error_frames = 0;
    for (std::size_t s = 0; s < tracker.sequences.size(); ++s) {
      SequenceEvaluation& evaluation = tracker.sequences[s];
      evaluation.counts = CountSuccesses(evaluation.frames, report->options);
      tracker.all += evaluation.counts;
      for (std::size_t c = 0; c < words.size(); ++c) {
        if (report->sequences[s].HasCategory(words[c]))
          tracker.categories[c] += evaluation.counts;
      }
      for (double e : evaluation.frames.center_errors) {
        if (std::isfinite(e)) {
          error_sum += e;
          ++error_frames;
        }
      }
      frames.push_back(&evaluation.frames);
    }
    tracker.mean_center_error =
        error_frames > 0 ? error_sum / static_cast<double>(error_frames) : kNaN;
    tracker.long_term = EvaluateLongTerm(frames);

    table.trackers.push_back(tracker.name);
    std::vector<double> row(words.size());
    for (std::size_t c = 0; c < words.size(); ++c)
      row[c] = tracker.categories[c].Success();
    table.success.push_back(std::move(row));
  }
  RankTable(&table);
}

bool EvalJobOptions::Check() const {
  return !dataset_dir.empty() && !results_dir.empty() && evaluation.Check() &&
         dataset.Check() && shard.Check() && num_threads >= 0;
}

EvalJob::EvalJob(EvalJobOptions options) : options_(std::move(options)) {}

std::optional<EvalReport> EvalJob::Run(const ProgressCallback& progress) const {
  if (!options_.Check()) throw std::invalid_argument("EvalJob: invalid EvalJobOptions");
  const Dataset dataset = ReadDataset(options_.dataset_dir, options_.dataset);
  std::vector<std::string> trackers =
      options_.trackers.empty() ? ListTrackers(options_.results_dir) : options_.trackers;
  if (trackers.empty()) {
    throw DataError(options_.results_dir.string(),
                    "no tracker folders (expected RESDIR/<tracker>/<seq>.txt)");
  }
  std::set<std::string> seen;
  for (const std::string& tracker : trackers) {
    if (!seen.insert(tracker).second) {
      throw std::invalid_argument("tracker \"" + tracker + "\" is given twice");
    }
    if (!IsFolder(options_.results_dir / tracker)) {
      throw DataError((options_.results_dir / tracker).string(),
                      "no such tracker folder in the results folder");
    }
  }

  EvalReport report;
  report.options = options_.evaluation;
  report.shard = options_.shard;
  for (std::size_t i = 0; i < dataset.sequences.size(); ++i) {
    if (!options_.shard.Contains(static_cast<int>(i))) continue;
    const DatasetSequence& sequence = dataset.sequences[i];
    report.sequences.push_back(
        {sequence.name, sequence.categories, static_cast<int>(i), sequence.speed});
  }
  if (report.sequences.empty()) {
    LogWarning("shard " + ToString(options_.shard) + " of " + dataset.dir.string() +
               " holds no sequence");
  }
  const int num_sequences = static_cast<int>(report.sequences.size());
  const int num_trackers = static_cast<int>(trackers.size());

  // All missing results files in one message: a user fixes them at once.
  std::vector<std::string> missing;
  for (const std::string& tracker : trackers) {
    for (const EvalSequence& sequence : report.sequences) {
      const auto file = ResultsFile(options_.results_dir, tracker, sequence.name);
      RequireFileIfPresent(file);  // a FIFO or folder is not a missing file
      if (!IsFile(file)) missing.push_back(file.string());
    }
  }
  if (!missing.empty()) {
    if (!options_.allow_missing) {
      std::string list;
      for (std::size_t i = 0; i < missing.size() && i < 5; ++i)
        list += "\n  " + missing[i];
      if (missing.size() > 5)
        list += "\n  ... and " + std::to_string(missing.size() - 5) + " more";
      throw DataError(options_.results_dir.string(),
                      std::to_string(missing.size()) +
                          " results files not found (every tracker needs one for every "
                          "sequence; --allow-missing scores them as \"no box\"):" +
                          list);
    }
    for (const std::string& file : missing) {
      LogWarning(file + ": results file not found; every frame is scored as \"no box\"");
    }
  }

  // Reading a ground truth costs about as much as reading a results file.
  const double total = static_cast<double>(num_sequences) * (1 + num_trackers);
  // Each step's fraction, placed in the whole: `before` items already done,
  // `items` in this step.
  const auto step_progress = [&](double before, double items) -> ProgressCallback {
    if (!progress) return {};
    return [&progress, before, items, total](double f) {
      return progress((before + f * items) / total);
    };
  };

  std::vector<std::vector<MaybeBox>> truth(num_sequences);
  const bool read = ParallelFor(
      num_sequences,
      options_.num_threads,
      [&](int s, const ItemProgress&) {
        const std::filesystem::path dir = dataset.dir / report.sequences[s].name;
        truth[s] = ReadGroundTruth(dir);
        if (truth[s].empty()) {
          // Said once, of the ground truth, not once a tracker of its results.
          LogWarning(GroundTruthFile(dir).string() +
                     ": no ground-truth frames; the sequence adds nothing to any rate");
        }
        return true;
      },
      step_progress(0.0, num_sequences));
  if (!read) return std::nullopt;

  report.trackers.resize(num_trackers);
  for (int t = 0; t < num_trackers; ++t) {
    report.trackers[t].name = trackers[t];
    report.trackers[t].sequences.resize(num_sequences);
  }
  const bool evaluated = ParallelFor(
      num_sequences * num_trackers,
      options_.num_threads,
      [&](int item, const ItemProgress&) {
        const int t = item / num_sequences;
        const int s = item % num_sequences;
        const auto file =
            ResultsFile(options_.results_dir, trackers[t], report.sequences[s].name);
        SequenceEvaluation& evaluation = report.trackers[t].sequences[s];
        std::vector<TrackResult> results;
        if (IsFile(file)) {
          results = ReadTrackerResults(file);
        } else {
          results.resize(truth[s].size());
          evaluation.missing_results = true;
        }
        if (truth[s].empty()) results.clear();  // warned about above
        evaluation.frames = ScoreFrames(results, truth[s], file.string());
        return true;
      },
      step_progress(num_sequences, static_cast<double>(num_sequences) * num_trackers));
  if (!evaluated) return std::nullopt;
  Summarize(&report);
  return report;
}

std::string ReportToJson(const EvalReport& report, bool include_frames) {
  const std::vector<std::string>& words = TableCategories();
  ordered_json doc;
  doc["format"] = kReportFormat;
  doc["version"] = kReportVersion;
  doc["options"] = {{"threshold", report.options.threshold},
                    {"comparison", ToString(report.options.comparison)}};
  doc["shard"] = ToString(report.shard);

  ordered_json sequences = ordered_json::array();
  for (const EvalSequence& sequence : report.sequences) {
    ordered_json item = {{"name", sequence.name},
                         {"categories", sequence.categories},
                         {"index", sequence.index}};
    if (sequence.speed) item["speed"] = Number(*sequence.speed);
    sequences.push_back(std::move(item));
  }
  doc["sequences"] = std::move(sequences);
  ordered_json categories = ordered_json::object();
  for (std::size_t c = 0; c < words.size(); ++c) {
    categories[words[c]] = {{"sequences", report.table.sequences.at(c)}};
  }
  doc["categories"] = std::move(categories);

  ordered_json trackers = ordered_json::object();
  for (std::size_t t = 0; t < report.trackers.size(); ++t) {
    const TrackerEvaluation& tracker = report.trackers[t];
    ordered_json out;
    out["success_curve"] = CurveJson(tracker.all.SuccessCurve());
    out["success"] = Number(tracker.all.Success());
    out["auc"] = Number(tracker.all.Auc());
    out["type_errors"] = TypeErrorsJson(tracker.all.Errors());
    out["frames"] = tracker.all.frames;
    out["mean_center_error"] = Number(tracker.mean_center_error);
    ordered_json by_category = ordered_json::object();
    ordered_json ranks = ordered_json::object();
    ordered_json subsets = ordered_json::object();
    for (std::size_t c = 0; c < words.size(); ++c) {
      const SuccessCounts& counts = tracker.categories[c];
      by_category[words[c]] = Number(counts.Success());
      const int rank = report.table.ranks[t][c];
      ranks[words[c]] = rank > 0 ? ordered_json(rank) : ordered_json(nullptr);
      if (report.table.sequences[c] > 0) {
        subsets[words[c]] = {{"sequences", report.table.sequences[c]},
                             {"frames", counts.frames},
                             {"success_curve", CurveJson(counts.SuccessCurve())},
                             {"success", Number(counts.Success())},
                             {"auc", Number(counts.Auc())},
                             {"type_errors", TypeErrorsJson(counts.Errors())}};
      }
    }
    out["categories"] = std::move(by_category);
    out["ranks"] = std::move(ranks);
    out["avg_rank"] = Number(report.table.avg_ranks[t]);
    out["subsets"] = std::move(subsets);
    out["long_term"] = {{"precision", Number(tracker.long_term.precision)},
                        {"recall", Number(tracker.long_term.recall)},
                        {"f_score", Number(tracker.long_term.f_score)},
                        {"threshold", Number(tracker.long_term.threshold)}};
    ordered_json per_sequence = ordered_json::object();
    for (std::size_t s = 0; s < tracker.sequences.size(); ++s) {
      const SequenceEvaluation& evaluation = tracker.sequences[s];
      const SuccessCounts& counts = evaluation.counts;
      ordered_json item;
      item["success"] = Number(counts.Success());
      item["frames"] = counts.frames;
      item["auc"] = Number(counts.Auc());
      item["type_errors"] = TypeErrorsJson(counts.Errors());
      item["mean_center_error"] = Number(MeanCenterError(evaluation.frames));
      if (evaluation.missing_results) item["missing_results"] = true;
      if (include_frames) {
        const FrameScores& frames = evaluation.frames;
        std::string cases;
        for (FrameCase c : frames.cases) cases += CaseLetter(c);
        item["cases"] = cases;
        item["overlaps"] = CurveJson(frames.overlaps);
        item["center_errors"] = CurveJson(frames.center_errors);
        item["confidences"] = CurveJson(frames.confidences);
      }
      per_sequence[report.sequences[s].name] = std::move(item);
    }
    out["sequences"] = std::move(per_sequence);
    trackers[tracker.name] = std::move(out);
  }
  doc["trackers"] = std::move(trackers);
  return doc.dump(1) + "\n";
}

void WriteReportJson(const std::filesystem::path& file,
                     const EvalReport& report,
                     bool include_frames) {
  WriteFileAtomically(file, ReportToJson(report, include_frames));
}

EvalReport ReadReportJson(const std::filesystem::path& file) {
  const std::string name = file.string();
  const ordered_json doc = ReadJsonFile(file);
  const auto format = doc.find("format");
  if (!doc.is_object() || format == doc.end() || !format->is_string() ||
      format->get_ref<const std::string&>() != kReportFormat) {
    throw DataError(name,
                    "not an rgbdtrack eval report (no \"format\": \"rgbdtrack-eval\")");
  }
  // Not doc.value(): it throws nlohmann's raw type_error for a value of
  // another type.
  const auto version = doc.find("version");
  if (version == doc.end() || !version->is_number_integer() ||
      version->get<int64_t>() != kReportVersion) {
    throw DataError(
        name,
        "report version " + (version != doc.end() ? DescribeJson(*version) : "none") +
            " is not supported (expected " + std::to_string(kReportVersion) + ")");
  }
  EvalReport report;
  try {
    const ordered_json& options = doc.at("options");
    report.options.threshold = options.at("threshold").get<double>();
    const auto comparison =
        ParseSuccessComparison(options.at("comparison").get<std::string>());
    if (!comparison || !report.options.Check())
      throw DataError(name, "invalid \"options\"");
    report.options.comparison = *comparison;
    const auto shard = ParseShard(doc.at("shard").get<std::string>());
    if (!shard) throw DataError(name, "invalid \"shard\" (expected \"i/N\")");
    report.shard = *shard;
    for (const ordered_json& item : doc.at("sequences")) {
      EvalSequence sequence;
      sequence.name = item.at("name").get<std::string>();
      // Merged reports name results files by it.
      if (!IsPlainName(sequence.name)) {
        throw DataError(name,
                        "sequence name \"" + Excerpt(sequence.name) +
                            "\" is not a folder name; refused");
      }
      sequence.categories = item.at("categories").get<std::vector<std::string>>();
      sequence.index = item.at("index").get<int>();
      if (item.contains("speed") && item["speed"].is_number()) {
        sequence.speed = item["speed"].get<double>();
      }
      report.sequences.push_back(std::move(sequence));
    }
    for (const auto& [tracker_name, item] : doc.at("trackers").items()) {
      TrackerEvaluation tracker;
      tracker.name = tracker_name;
      const ordered_json& sequences = item.at("sequences");
      for (const EvalSequence& sequence : report.sequences) {
        const std::string where =
            "tracker \"" + tracker_name + "\", sequence \"" + sequence.name + "\": ";
        if (!sequences.contains(sequence.name)) throw DataError(name, where + "missing");
        const ordered_json& entry = sequences.at(sequence.name);
        if (!entry.contains("cases")) {
          throw DataError(name,
                          where +
                              "no per-frame data (write shards with --out-shard, "
                              "or the report with --frames)");
        }
        SequenceEvaluation evaluation;
        evaluation.missing_results = entry.value("missing_results", false);
        const std::string cases = entry.at("cases").get<std::string>();
        const ordered_json& overlaps = entry.at("overlaps");
        const ordered_json& errors = entry.at("center_errors");
        const ordered_json& confidences = entry.at("confidences");
        if (overlaps.size() != cases.size() || errors.size() != cases.size() ||
            confidences.size() != cases.size()) {
          throw DataError(name, where + "per-frame arrays of different lengths");
        }
        FrameScores& frames = evaluation.frames;
        for (std::size_t i = 0; i < cases.size(); ++i) {
          const auto c = CaseFromLetter(cases[i]);
          if (!c || !overlaps[i].is_number()) {
            throw DataError(
                name, where + "bad per-frame data at frame " + std::to_string(i + 1));
          }
          frames.cases.push_back(*c);
          frames.overlaps.push_back(overlaps[i].get<double>());
          frames.center_errors.push_back(NumberOr(errors[i], kNaN));
          frames.confidences.push_back(NumberOr(confidences[i], kNaN));
        }
        tracker.sequences.push_back(std::move(evaluation));
      }
      report.trackers.push_back(std::move(tracker));
    }
  } catch (const nlohmann::json::exception& e) {
    throw DataError(name, std::string("malformed report: ") + e.what());
  }
  Summarize(&report);
  return report;
}

EvalReport MergeShards(const std::vector<EvalReport>& shards,
                       const std::vector<std::string>& sources) {
  const auto source = [&](std::size_t i) {
    return i < sources.size() ? sources[i] : "shard report " + std::to_string(i + 1);
  };
  if (shards.empty()) throw std::invalid_argument("MergeShards: no shard reports");
  const EvalReport& first = shards.front();
  const int count = first.shard.count;
  std::vector<int> given_by(count, -1);
  std::vector<std::string> trackers;
  for (const TrackerEvaluation& tracker : first.trackers)
    trackers.push_back(tracker.name);
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const EvalReport& shard = shards[i];
    if (shard.shard.count != count) {
      throw DataError(source(i),
                      "is shard " + ToString(shard.shard) + ", but " + source(0) +
                          " is one of " + std::to_string(count));
    }
    if (shard.options.threshold != first.options.threshold ||
        shard.options.comparison != first.options.comparison) {
      throw DataError(source(i), "was evaluated with other options than " + source(0));
    }
    std::vector<std::string> names;
    for (const TrackerEvaluation& tracker : shard.trackers) names.push_back(tracker.name);
    if (names != trackers) {
      throw DataError(source(i), "evaluates other trackers than " + source(0));
    }
    int& slot = given_by[shard.shard.index];
    if (slot >= 0) {
      throw DataError(source(i),
                      "shard " + ToString(shard.shard) + " is also given as " +
                          source(static_cast<std::size_t>(slot)));
    }
    slot = static_cast<int>(i);
  }
  for (int s = 0; s < count; ++s) {
    if (given_by[s] < 0) {
      throw DataError(
          source(0), "shard " + ToString(Shard{s, count}) + " is missing from the merge");
    }
  }

  // Every (shard, sequence) in dataset order.
  std::vector<std::pair<std::size_t, std::size_t>> order;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    for (std::size_t s = 0; s < shards[i].sequences.size(); ++s) order.emplace_back(i, s);
  }
  std::sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
    return shards[a.first].sequences[a.second].index <
           shards[b.first].sequences[b.second].index;
  });
  EvalReport merged;
  merged.options = first.options;
  merged.trackers.resize(trackers.size());
  for (std::size_t t = 0; t < trackers.size(); ++t) merged.trackers[t].name = trackers[t];
  std::set<std::string> names;
  for (const auto& [i, s] : order) {
    const EvalSequence& sequence = shards[i].sequences[s];
    if (!merged.sequences.empty() && merged.sequences.back().index == sequence.index) {
      throw DataError(
          source(i),
          "sequence index " + std::to_string(sequence.index) + " is in two shards");
    }
    if (!names.insert(sequence.name).second) {
      throw DataError(source(i), "sequence \"" + sequence.name + "\" is in two shards");
    }
    merged.sequences.push_back(sequence);
    for (std::size_t t = 0; t < trackers.size(); ++t) {
      merged.trackers[t].sequences.push_back(shards[i].trackers[t].sequences[s]);
    }
  }
  Summarize(&merged);
  return merged;
}

EvalReport MergeShardFiles(const std::vector<std::filesystem::path>& files) {
  std::vector<EvalReport> shards;
  std::vector<std::string> sources;
  for (const auto& file : files) {
    shards.push_back(ReadReportJson(file));
    sources.push_back(file.string());
  }
  if (shards.empty()) throw std::invalid_argument("MergeShardFiles: no files");
  return MergeShards(shards, sources);
}

std::string CategoryTableCsv(const EvalReport& report) {
  const CategoryTable& table = report.table;
  std::string out = "tracker,avg_rank,success,auc,type_i,type_ii,type_iii,frames";
  for (const std::string& c : table.categories) out += "," + c;
  for (const std::string& c : table.categories) out += "," + c + "_rank";
  out += '\n';
  for (std::size_t t = 0; t < report.trackers.size(); ++t) {
    const TrackerEvaluation& tracker = report.trackers[t];
    const TypeErrors errors = tracker.all.Errors();
    out += CsvField(tracker.name) + "," + CsvNumber(table.avg_ranks[t]) + "," +
           CsvNumber(tracker.all.Success()) + "," + CsvNumber(tracker.all.Auc()) + "," +
           CsvNumber(errors.type1) + "," + CsvNumber(errors.type2) + "," +
           CsvNumber(errors.type3) + "," + std::to_string(tracker.all.frames);
    for (double v : table.success[t]) out += "," + CsvNumber(v);
    for (int rank : table.ranks[t]) out += "," + (rank > 0 ? std::to_string(rank) : "");
    out += '\n';
  }
  return out;
}

std::string SequencesCsv(const EvalReport& report) {
  std::string out =
      "tracker,sequence,frames,success,auc,type_i,type_ii,type_iii,mean_center_error,"
      "missing_results,categories\n";
  for (const TrackerEvaluation& tracker : report.trackers) {
    for (std::size_t s = 0; s < tracker.sequences.size(); ++s) {
      const SequenceEvaluation& evaluation = tracker.sequences[s];
      const SuccessCounts& counts = evaluation.counts;
      const TypeErrors errors = counts.Errors();
      std::string categories;
      for (const std::string& c : report.sequences[s].categories) {
        categories += (categories.empty() ? "" : " ") + c;
      }
      out += CsvField(tracker.name) + "," + CsvField(report.sequences[s].name) + "," +
             std::to_string(counts.frames) + "," + CsvNumber(counts.Success()) + "," +
             CsvNumber(counts.Auc()) + "," + CsvNumber(errors.type1) + "," +
             CsvNumber(errors.type2) + "," + CsvNumber(errors.type3) + "," +
             CsvNumber(MeanCenterError(evaluation.frames)) + "," +
             (evaluation.missing_results ? "1" : "0") + "," + CsvField(categories) + "\n";
    }
  }
  return out;
}

std::string FormatCategoryTable(const EvalReport& report) {
  const CategoryTable& table = report.table;
  std::vector<std::size_t> rows(report.trackers.size());
  std::iota(rows.begin(), rows.end(), 0);
  // By average rank (unranked last); ties keep the report's order.
  std::stable_sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) {
    const double ra = table.avg_ranks[a];
    const double rb = table.avg_ranks[b];
    if (std::isnan(ra) || std::isnan(rb)) return !std::isnan(ra) && std::isnan(rb);
    return ra < rb;
  });

  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> header = {"algorithm", "avg.rank"};
  std::vector<std::string> counts = {"(sequences)", ""};
  for (std::size_t c = 0; c < table.categories.size(); ++c) {
    header.push_back(ColumnTitle(table.categories[c]));
    counts.push_back(std::to_string(table.sequences[c]));
  }
  header.insert(header.end(), {"success", "AUC"});
  counts.insert(counts.end(), {std::to_string(report.sequences.size()), ""});
  cells.push_back(header);
  cells.push_back(counts);
  for (std::size_t t : rows) {
    const TrackerEvaluation& tracker = report.trackers[t];
    std::vector<std::string> row = {tracker.name, Fixed(table.avg_ranks[t], 2)};
    for (std::size_t c = 0; c < table.categories.size(); ++c) {
      const double v = table.success[t][c];
      row.push_back(std::isfinite(v) ? Fixed(100.0 * v, 1) + "(" +
                                           std::to_string(table.ranks[t][c]) + ")"
                                     : "-");
    }
    row.push_back(Fixed(100.0 * tracker.all.Success(), 1));
    row.push_back(Fixed(100.0 * tracker.all.Auc(), 1));
    cells.push_back(std::move(row));
  }
  std::vector<std::size_t> widths(header.size(), 0);
  for (const auto& row : cells) {
    for (std::size_t c = 0; c < row.size(); ++c)
      widths[c] = std::max(widths[c], row[c].size());
  }
  std::string out;
  for (const auto& row : cells) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c > 0) line += "  ";
      line += Pad(row[c], widths[c], c == 0);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + '\n';
  }
  const char* comparison =
      report.options.comparison == SuccessComparison::kAtLeast ? ">=" : ">";
  out += "success rate % (rank) at overlap " + std::string(comparison) + " " +
         FormatNumber(report.options.threshold) +
         ", pooled over the frames of each column's " +
         "sequences; AUC of the success curve in %";
  if (report.shard.count > 1) out += "; shard " + ToString(report.shard) + " only";
  out += '\n';
  return out;
}

}  // namespace rgbd::tracking
