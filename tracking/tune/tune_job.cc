#include "tracking/tune/tune_job.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/text_io.h"

namespace rgbd::tracking {
namespace {

std::string Points(double fraction, int decimals) {
  if (!std::isfinite(fraction)) return "NaN";
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << 100.0 * fraction;
  return out.str();
}

}  // namespace

bool TuneJobOptions::Check() const {
  return !dataset_dir.empty() && dataset.Check() && IsBaselineVariant(variant) &&
         search.Check() && max_sequences >= 0 && num_threads >= 0 &&
         fit_recovery_rounds >= 0;
}

TuneJob::TuneJob(TuneJobOptions options) : options_(std::move(options)) {}

TuneObjective EvaluatorObjective(const ConfigEvaluator& evaluator) {
  return
      [&evaluator](
          const std::vector<BaselineOptions>& configs,
          const ProgressCallback& progress) -> std::optional<std::vector<ConfigScore>> {
        const std::optional<ConfigEvaluation> evaluation =
            evaluator.Evaluate(configs, progress);
        if (!evaluation) return std::nullopt;
        std::vector<ConfigScore> scores;
        for (const SuccessCounts& counts : evaluation->pooled) {
          scores.push_back({counts.Success(), counts.Auc()});
        }
        return scores;
      };
}

std::optional<TuneReport> TuneJob::Run(const TuneProgressCallback& progress) const {
  if (!options_.Check()) throw std::invalid_argument("TuneJob: invalid options");
  const std::string variant = ToLower(options_.variant);
  BaselineOptions start = BaselineVariant(variant);
  if (!options_.start_file.empty()) {
    const BaselineParameterFile file = ReadBaselineParameterFile(options_.start_file);
    if (file.tracker != variant) {
      LogWarning(options_.start_file.string() + ": the values were chosen for " +
                 file.tracker + "; starting " + variant + " from them");
    }
    try {
      start = ApplyBaselineParameters(start, file.parameters);
    } catch (const std::invalid_argument& e) {
      throw DataError(options_.start_file.string(), e.what());
    }
  }
  ConfigEvaluationOptions evaluation;
  evaluation.dataset_dir = options_.dataset_dir;
  evaluation.dataset = options_.dataset;
  evaluation.variant = variant;
  evaluation.max_sequences = options_.max_sequences;
  evaluation.num_threads = options_.num_threads;
  const ConfigEvaluator evaluator(evaluation);
  if (!options_.out_dir.empty()) {
    // Before the hours of work: a folder that cannot be made fails now.
    std::error_code ec;
    std::filesystem::create_directories(options_.out_dir, ec);
    if (ec)
      throw DataError(options_.out_dir.string(), "cannot create folder: " + ec.message());
  }

  const auto begin = std::chrono::steady_clock::now();
  TuneReport report;
  std::vector<RecoverySample> samples;
  for (int r = 0; r < options_.fit_recovery_rounds; ++r) {
    const auto fit_progress = [&](double fraction) {
      if (!progress) return true;
      TuneProgress p;
      p.fraction = 0.0;
      p.round = r + 1;
      p.rounds = options_.fit_recovery_rounds;
      p.step = 1;
      p.steps = 1;
      p.parameter = "recovery fit (" + Points(fraction, 0) + " %)";
      return progress(p);
    };
    std::optional<std::vector<RecoverySample>> more =
        CollectRecoverySamples(evaluator, start, {}, fit_progress);
    if (!more) return std::nullopt;
    samples.insert(samples.end(), more->begin(), more->end());
    report.recovery_fits.push_back(FitRecoveryModel(samples));
    start.recovery_model = report.recovery_fits.back().model;
    start.learned_recovery = true;
  }
  std::optional<CoordinateSearchResult> search = CoordinateSearch(
      start,
      options_.search,
      EvaluatorObjective(evaluator),
      progress,
      [this](const CoordinateSearchResult& so_far) {
        // A search of hours keeps its log when it is
        // stopped; params.json waits for the end.
        if (!options_.out_dir.empty()) {
          WriteFileAtomically(options_.out_dir / "tune_log.tsv", TuneLogTsv(so_far));
        }
      });
  if (!search) return std::nullopt;
  report.variant = variant;
  report.num_sequences = static_cast<int>(evaluator.Sequences().size());
  report.search = std::move(*search);
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (!options_.out_dir.empty()) {
    WriteBaselineParameterFile(options_.out_dir / "params.json",
                               TunedParameterFile(variant, report.search));
    WriteFileAtomically(options_.out_dir / "tune_log.tsv", TuneLogTsv(report.search));
  }
  return report;
}

std::string TuneLogTsv(const CoordinateSearchResult& result) {
  std::string text = "round\tparameter\tvalue\tsuccess\tauc\tcurrent\taccepted\n";
  for (const TuneLogRow& row : result.log) {
    text += std::to_string(row.round) + '\t' + row.parameter + '\t' +
            FormatNumber(row.value) + '\t' + Points(row.score.success, 2) + '\t' +
            Points(row.score.auc, 2) + '\t' + (row.is_current ? "1" : "0") + '\t' +
            (row.accepted ? "1" : "0") + '\n';
  }
  return text;
}

BaselineParameterFile TunedParameterFile(const std::string& variant,
                                         const CoordinateSearchResult& result) {
  return {ToLower(variant), AllBaselineParameters(result.best)};
}

std::string FormatTuneSummary(const TuneReport& report) {
  const CoordinateSearchResult& search = report.search;
  std::ostringstream out;
  out << report.variant << " on " << report.num_sequences << " sequences: success "
      << Points(search.start_score.success, 2) << " -> "
      << Points(search.best_score.success, 2) << " (AUC "
      << Points(search.start_score.auc, 2) << " -> " << Points(search.best_score.auc, 2)
      << "), " << search.passes << " passes, " << search.rounds_run << " round(s), "
      << std::fixed << std::setprecision(1) << report.seconds << " s\n";
  for (size_t r = 0; r < report.recovery_fits.size(); ++r) {
    const RecoveryFit& fit = report.recovery_fits[r];
    out << "  recovery fit " << r + 1 << ": " << fit.positives << " positives of " << fit.samples
        << " candidates, log loss " << std::fixed << std::setprecision(3) << fit.log_loss
        << ", " << fit.iterations << " Newton steps\n";
  }
  if (search.changes.empty())
    out << "no change beat the current values by the minimum gain\n";
  for (const TuneChange& change : search.changes) {
    out << "  round " << change.round << ": " << change.parameter << " "
        << FormatNumber(change.from) << " -> " << FormatNumber(change.to) << "  ("
        << Points(change.success_before, 2) << " -> " << Points(change.success_after, 2)
        << ")\n";
  }
  return out.str();
}

}  // namespace rgbd::tracking
