// rgbdtrack eval: the benchmark's metrics for many trackers on a dataset
// (DESIGN.md sections 4 and 8), in parallel, optionally in shards that a
// later `--merge` joins.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/command.h"
#include "app/progress_bar.h"
#include "tracking/core/text_io.h"
#include "tracking/eval/eval_job.h"

#ifdef RGBD_WITH_GUI
#include <QApplication>

#include "ui/html_report.h"
#endif

namespace rgbd::app {
namespace {

struct EvalOptions {
  std::string dataset;
  std::string results;
  std::string json;
  bool frames = false;
  std::string csv;
  std::string sequences_csv;
  std::string report;
  double threshold = 0.5;
  std::string comparison = "at-least";
  std::vector<std::string> trackers;
  std::string shard;
  std::string out_shard;
  std::vector<std::string> merge;
  bool allow_missing = false;
  bool derive_speed = false;
  bool follow_links = false;
  double fast_speed = tracking::DatasetOptions().fast_speed;
  int threads = 0;
};

// Checked while parsing, so that a bad combination is one usage message.
void Validate(const EvalOptions& options) {
  if (!options.merge.empty()) {
    if (!options.dataset.empty() || !options.results.empty() || !options.shard.empty() ||
        !options.out_shard.empty()) {
      throw CLI::ValidationError(
          "--merge",
          "takes shard files instead of --dataset/--results/--shard/--out-shard");
    }
    return;
  }
  if (options.dataset.empty()) throw CLI::RequiredError("--dataset (or --merge)");
  if (options.results.empty()) throw CLI::RequiredError("--results");
  if (!options.shard.empty()) {
    const auto shard = tracking::ParseShard(options.shard);
    if (!shard) {
      throw CLI::ValidationError(
          "--shard",
          "expected i/N with 1 <= i <= N, e.g. 2/4, not \"" + options.shard + "\"");
    }
    if (shard->count > 1 && options.out_shard.empty()) {
      throw CLI::RequiredError(
          "--out-shard (a shard's results are merged from that file)");
    }
  }
  if (!options.out_shard.empty() && options.shard.empty()) {
    throw CLI::ValidationError("--out-shard", "needs --shard i/N");
  }
}

// The HTML report with its plots, drawn by Qt Charts offscreen: no display
// is needed.
void WriteReport(const tracking::EvalReport& report, const std::filesystem::path& dir) {
#ifdef RGBD_WITH_GUI
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  int argc = 1;
  char name[] = "rgbdtrack";
  char* argv[] = {name, nullptr};
  QApplication application(argc, argv);
  ui::WriteHtmlReport(report, dir);
  std::cout << "wrote the report " << (dir / "index.html").string() << "\n";
#else
  (void)report;
  throw std::runtime_error("--report " + dir.string() +
                           ": this build has no Qt (built with RGBD_BUILD_GUI=OFF)");
#endif
}

int RunEval(const EvalOptions& options) {
  tracking::EvalReport report;
  if (!options.merge.empty()) {
    std::vector<std::filesystem::path> files(options.merge.begin(), options.merge.end());
    report = tracking::MergeShardFiles(files);
  } else {
    tracking::EvalJobOptions job;
    job.dataset_dir = options.dataset;
    job.results_dir = options.results;
    job.trackers = options.trackers;
    job.evaluation.threshold = options.threshold;
    job.evaluation.comparison = *tracking::ParseSuccessComparison(options.comparison);
    job.dataset.derive_speed = options.derive_speed;
    job.dataset.fast_speed = options.fast_speed;
    job.dataset.follow_links = options.follow_links;
    if (!options.shard.empty()) job.shard = *tracking::ParseShard(options.shard);
    job.allow_missing = options.allow_missing;
    job.num_threads = options.threads;
    ProgressBar bar("eval");
    report = *tracking::EvalJob(job).Run([&bar](double fraction) {
      bar.Update(fraction);
      return true;
    });
    bar.Finish();
    if (!options.out_shard.empty()) {
      tracking::WriteReportJson(options.out_shard, report, /*include_frames=*/true);
    }
  }
  if (!options.json.empty())
    tracking::WriteReportJson(options.json, report, options.frames);
  if (!options.csv.empty()) {
    tracking::WriteFileAtomically(options.csv, tracking::CategoryTableCsv(report));
  }
  if (!options.sequences_csv.empty()) {
    tracking::WriteFileAtomically(options.sequences_csv, tracking::SequencesCsv(report));
  }
  if (!options.report.empty()) WriteReport(report, options.report);
  std::cout << tracking::FormatCategoryTable(report);
  for (const std::string* file :
       {&options.out_shard, &options.json, &options.csv, &options.sequences_csv}) {
    if (!file->empty()) std::cout << "wrote " << *file << "\n";
  }
  return 0;
}

}  // namespace

void RegisterEvalCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* sub = app.add_subcommand(
      "eval",
      "Benchmark trackers: success plots, type errors and the paper's category table");
  sub->add_option("--dataset",
                  options->dataset,
                  "Dataset folder: DIR/<seq>/ and DIR/manifest.json (or manifest.csv)");
  sub->add_option("--results",
                  options->results,
                  "Results folder: RESDIR/<tracker>/<seq>.txt (PTB results files)");
  sub->add_option("--json", options->json, "Write the report as JSON");
  sub->add_flag(
      "--frames",
      options->frames,
      "Include the per-frame overlaps, centre errors and confidences in --json");
  sub->add_option(
      "--csv", options->csv, "Write the category table as CSV (one row a tracker)");
  sub->add_option("--report",
                  options->report,
                  "Write an HTML report with success plots, error-type charts and "
                  "centre-error plots (PNG and SVG too) to this folder");
  sub->add_option("--sequences-csv",
                  options->sequences_csv,
                  "Write one CSV row per tracker and sequence");
  sub->add_option("--threshold",
                  options->threshold,
                  "Overlap threshold r_t of the success rate, type errors and table")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_option("--comparison",
                  options->comparison,
                  "Success is overlap >= r_t (at-least: the official evaluator) or > r_t "
                  "(greater: the paper's equation)")
      ->check(CLI::IsMember({"at-least", "greater"}))
      ->capture_default_str();
  sub->add_option(
         "--trackers",
         options->trackers,
         "Trackers to evaluate, comma-separated (default: every RESDIR subfolder)")
      ->delimiter(',');
  sub->add_option("--shard",
                  options->shard,
                  "Evaluate only shard i of N (1-based: 1/4 .. 4/4); needs --out-shard");
  sub->add_option(
      "--out-shard", options->out_shard, "Where a shard writes its results for --merge");
  sub->add_option(
         "--merge", options->merge, "Merge the --out-shard files of all N shards")
      ->expected(1, -1);
  sub->add_flag(
      "--allow-missing",
      options->allow_missing,
      "Score a missing results file as \"no box\" on every frame instead of failing");
  sub->add_flag("--derive-speed",
                options->derive_speed,
                "Classify slow/fast from the ground truth instead of the manifest");
  sub->add_option(
         "--fast-speed",
         options->fast_speed,
         "With --derive-speed: target speed (max 1 - IoU of consecutive boxes) above "
         "which a sequence is fast")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  AddFollowLinksFlag(sub, &options->follow_links);
  sub->add_option("--threads", options->threads, "Worker threads (0: one per core)")
      ->check(CLI::NonNegativeNumber);
  sub->callback([&action, options] {
    Validate(*options);
    action = [options] { return RunEval(*options); };
  });
}

}  // namespace rgbd::app
