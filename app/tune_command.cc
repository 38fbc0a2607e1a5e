// rgbdtrack tune: chooses the baseline's values on a tune split by
// coordinate search (tracking/tune), writing OUT/params.json for
// `rgbdtrack track --params` and OUT/tune_log.tsv.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/command.h"
#include "app/progress_bar.h"
#include "tracking/core/text_io.h"
#include "tracking/trackers/baseline_params.h"
#include "tracking/tune/tune_job.h"

namespace rgbd::app {
namespace {

struct TuneOptions {
  std::string dataset;
  std::string out;
  std::string tracker = "rgbdocc";
  std::vector<std::string> params;
  std::string start;
  int rounds = tracking::CoordinateSearchOptions().rounds;
  double min_gain = tracking::CoordinateSearchOptions().min_gain;
  int sequences = 0;
  int threads = 2;
  int fit_recovery = 0;
  bool follow_links = false;
  bool list = false;
};

// Ctrl-C stops the search after the current frame, keeping the log of the
// passes done, instead of killing it mid-write.
std::atomic<bool> g_interrupted{false};

extern "C" void OnInterrupt(int) { g_interrupted = true; }

void Validate(const TuneOptions& options) {
  if (options.list) return;
  if (options.dataset.empty()) throw CLI::RequiredError("--dataset");
  if (options.out.empty()) throw CLI::RequiredError("--out");
  if (!tracking::IsBaselineVariant(options.tracker)) {
    throw CLI::ValidationError(
        "--tracker",
        "a baseline variant: rgb, rgbd, rgbocc or rgbdocc, not \"" + options.tracker +
            "\"");
  }
  for (std::size_t i = 0; i < options.params.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (options.params[i] == options.params[j]) {
        throw CLI::ValidationError("--params", options.params[i] + " is given twice");
      }
    }
  }
}

int ListParameters() {
  const tracking::BaselineOptions defaults = tracking::BaselineVariant("rgbdocc");
  const std::vector<std::string> chosen = tracking::DefaultTuneParameters();
  std::cout << "name\tdefault\trange\tkind\tdescription  (* searched by default)\n";
  for (const tracking::BaselineParameter& p : tracking::BaselineParameters()) {
    const bool searched = std::find(chosen.begin(), chosen.end(), p.name) != chosen.end();
    const char* kind = p.kind == tracking::ParameterKind::kBool      ? "bool"
                       : p.kind == tracking::ParameterKind::kInteger ? "int"
                                                                     : "real";
    std::cout << (searched ? "*" : "") << p.name << '\t'
              << tracking::FormatNumber(p.get(defaults)) << "\t["
              << tracking::FormatNumber(p.lo) << ", " << tracking::FormatNumber(p.hi)
              << "]\t" << kind << '\t' << p.description << '\n';
  }
  return 0;
}

int Run(const TuneOptions& options) {
  if (options.list) return ListParameters();
  tracking::TuneJobOptions job;
  job.dataset_dir = options.dataset;
  job.dataset.follow_links = options.follow_links;
  job.variant = options.tracker;
  job.start_file = options.start;
  job.search.parameters = options.params;
  job.search.rounds = options.rounds;
  job.search.min_gain = options.min_gain;
  job.max_sequences = options.sequences;
  job.num_threads = options.threads;
  job.out_dir = options.out;
  job.fit_recovery_rounds = options.fit_recovery;
  // Names are checked here, with the registry's message, not as "invalid
  // options".
  for (const std::string& name : options.params) tracking::FindBaselineParameter(name);

  g_interrupted = false;
  const auto previous = std::signal(SIGINT, OnInterrupt);
  ProgressBar bar("tune " + tracking::ToLower(options.tracker));
  std::optional<tracking::TuneReport> report;
  try {
    report = tracking::TuneJob(job).Run([&bar](const tracking::TuneProgress& p) {
      std::ostringstream detail;
      if (!p.parameter.empty()) {
        detail << "round " << p.round << "/" << p.rounds << ", " << p.parameter << " ("
               << p.step << "/" << p.steps << ")";
      }
      bar.Update(p.fraction, detail.str());
      return !g_interrupted;
    });
  } catch (...) {
    std::signal(SIGINT, previous);
    throw;
  }
  std::signal(SIGINT, previous);
  if (!report) {
    std::cerr << "rgbdtrack: tune: interrupted; params.json not written ("
              << (std::filesystem::path(options.out) / "tune_log.tsv").string()
              << " holds the passes done)\n";
    return 130;
  }
  bar.Finish();
  std::cout << tracking::FormatTuneSummary(*report);
  const std::filesystem::path out = options.out;
  std::cout << "wrote " << (out / "params.json").string() << " and "
            << (out / "tune_log.tsv").string() << "\n";
  return 0;
}

}  // namespace

void RegisterTuneCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* sub = app.add_subcommand(
      "tune",
      "Choose the baseline's values on a tune split by coordinate search; writes "
      "OUT/params.json (for `track --params`) and OUT/tune_log.tsv");
  sub->footer(
      "The dataset must be a tune split (e.g. `rgbdtrack synth --split tune`), never the "
      "data\n"
      "you report: values chosen on a test split measure nothing. Each parameter of "
      "--params\n"
      "in turn: its value times 0.5, 0.7, 1.4 and 2 (thresholds and rates in [0, 1] "
      "also\n"
      "+-0.1 and +-0.2, values that may be 0 also 0, a 0 also 5, 10 and 25 % of its\n"
      "range, small integers +-1, switches flipped), clamped to its range, all\n"
      "tracked in one pass over the frames beside the current value; the best replaces "
      "the\n"
      "current one only when its success (overlap >= 0.5, all frames pooled, as `eval`) "
      "is\n"
      "higher by --min-gain points. --list-params shows the parameters and their "
      "ranges.");
  sub->add_option("--dataset",
                  options->dataset,
                  "The tune split: DIR/<seq>/ and DIR/manifest.json (or manifest.csv)");
  AddFollowLinksFlag(sub, &options->follow_links);
  sub->add_option("--out", options->out, "Folder for params.json and tune_log.tsv");
  sub->add_option("--tracker",
                  options->tracker,
                  "The baseline variant to tune: rgb, rgbd, rgbocc or rgbdocc")
      ->capture_default_str();
  std::string defaults;
  for (const std::string& name : tracking::DefaultTuneParameters()) {
    defaults += (defaults.empty() ? "" : ",") + name;
  }
  sub->add_option("--params",
                  options->params,
                  "Parameters to search, comma-separated, in this order (default: " +
                      defaults + ")")
      ->delimiter(',');
  sub->add_option(
         "--start",
         options->start,
         "A parameter file whose values replace the variant's defaults at the start")
      ->check(CLI::ExistingFile);
  sub->add_option(
         "--rounds",
         options->rounds,
         "Passes over the parameters; a pass that changes nothing ends the search")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option(
         "--min-gain",
         options->min_gain,
         "Points of success a value must gain over the current one to replace it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option(
         "--sequences",
         options->sequences,
         "Use only the first N sequences of the dataset (0: all), for quick runs")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option(
         "--threads",
         options->threads,
         "Sequences tracked in parallel (0: one per core); each holds one tracker per "
         "value tried")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option(
         "--fit-recovery",
         options->fit_recovery,
         "Before the search, fit the learned recovery test on the dataset in this many "
         "rounds (each collects the candidates of the current values; the fit switches "
         "learned_recovery on); 0: none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_flag("--list-params",
                options->list,
                "List the tunable parameters (default, range, kind) and exit");
  sub->callback([&action, options] {
    Validate(*options);
    action = [options] { return Run(*options); };
  });
}

}  // namespace rgbd::app
