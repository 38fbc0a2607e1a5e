#include "tracking/tune/recovery_fit.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <Eigen/Dense>

#include "tracking/core/parallel_for.h"
#include "tracking/io/sequence.h"
#include "tracking/trackers/baseline_params.h"
#include "tracking/trackers/track_job.h"

namespace rgbd::tracking {
namespace {

Eigen::VectorXd Sigmoid(const Eigen::VectorXd& s) {
  return (1.0 / (1.0 + (-s.array()).exp())).matrix();
}

// Per frame: whether the target's visible box is at least
// min_visible_fraction of the largest within visible_window frames.
std::vector<bool> MostlyInSight(const std::vector<MaybeBox>& truth,
                                const RecoverySampleOptions& options) {
  const int n = static_cast<int>(truth.size());
  std::vector<bool> in_sight(static_cast<std::size_t>(n), false);
  for (int i = 0; i < n; ++i) {
    if (!truth[i]) continue;
    double largest = 0.0;
    for (int j = std::max(0, i - options.visible_window);
         j <= std::min(n - 1, i + options.visible_window); ++j) {
      if (truth[j]) largest = std::max(largest, truth[j]->Area());
    }
    in_sight[i] = truth[i]->Area() >= options.min_visible_fraction * largest;
  }
  return in_sight;
}

}  // namespace

std::optional<std::vector<RecoverySample>> CollectRecoverySamples(
    const ConfigEvaluator& evaluator,
    const BaselineOptions& config,
    const RecoverySampleOptions& options,
    const ProgressCallback& progress) {
  const std::string& variant = evaluator.Options().variant;
  CreateTunedBaselineTracker(variant, config);  // throws for bad options
  const std::vector<DatasetSequence>& sequences = evaluator.Sequences();
  const int n = static_cast<int>(sequences.size());
  std::vector<std::vector<RecoverySample>> per_sequence(n);
  const bool finished = ParallelFor(
      n,
      evaluator.Options().num_threads,
      [&](int s, const ItemProgress& item_progress) {
        std::unique_ptr<Sequence> sequence = Sequence::Open(sequences[s].dir);
        const int length = sequence->Length();
        if (length == 0) return true;
        const std::vector<MaybeBox>& truth = evaluator.Truth(s);
        const std::vector<bool> in_sight = MostlyInSight(truth, options);
        BaselineTracker tracker(config, variant);
        tracker.RecordRecoveryCandidates(true);
        ResetRunRandomness();
        tracker.Init(*sequence->Frame(0), InitBox(sequence->Info()));
        if (!item_progress(1.0 / length)) return false;
        for (int i = 1; i < length; ++i) {
          tracker.Update(*sequence->Frame(i));
          const MaybeBox& target = i < static_cast<int>(truth.size()) ? truth[i] : MaybeBox{};
          for (const BaselineTracker::RecoveryCandidate& c : tracker.RecoveryCandidates()) {
            RecoverySample sample;
            sample.features = RecoveryFeatures(c.evidence);
            sample.positive = target && in_sight[i] && Iou(c.box, *target) >= options.positive_iou;
            per_sequence[s].push_back(sample);
          }
          if (!item_progress(static_cast<double>(i + 1) / length)) return false;
        }
        return true;
      },
      progress);
  if (!finished) return std::nullopt;
  std::vector<RecoverySample> all;
  for (std::vector<RecoverySample>& samples : per_sequence) {
    all.insert(all.end(), samples.begin(), samples.end());
  }
  return all;
}

RecoveryFit FitRecoveryModel(const std::vector<RecoverySample>& samples,
                             const LogisticFitOptions& options) {
  constexpr int d = kRecoveryFeatures;
  const int n = static_cast<int>(samples.size());
  const int positives = static_cast<int>(std::count_if(
      samples.begin(), samples.end(), [](const RecoverySample& s) { return s.positive; }));
  if (positives == 0 || positives == n) {
    throw std::invalid_argument(
        "FitRecoveryModel: the samples need both a positive and a negative (" +
        std::to_string(positives) + " positives of " + std::to_string(n) + ")");
  }
  // Standardised features and an intercept column (the last).
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(d);
  Eigen::VectorXd sd = Eigen::VectorXd::Zero(d);
  for (const RecoverySample& s : samples) {
    for (int j = 0; j < d; ++j) mean[j] += s.features[j] / n;
  }
  for (const RecoverySample& s : samples) {
    for (int j = 0; j < d; ++j) sd[j] += (s.features[j] - mean[j]) * (s.features[j] - mean[j]) / n;
  }
  for (int j = 0; j < d; ++j) sd[j] = sd[j] > 1e-12 ? std::sqrt(sd[j]) : 0.0;
  Eigen::MatrixXd x(n, d + 1);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) {
      x(i, j) = sd[j] > 0.0 ? (samples[i].features[j] - mean[j]) / sd[j] : 0.0;
    }
    x(i, d) = 1.0;
    y[i] = samples[i].positive ? 1.0 : 0.0;
  }
  Eigen::VectorXd ridge = Eigen::VectorXd::Constant(d + 1, options.l2 * n);
  ridge[d] = 0.0;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(d + 1);
  RecoveryFit fit;
  for (fit.iterations = 1; fit.iterations <= options.max_iterations; ++fit.iterations) {
    const Eigen::VectorXd p = Sigmoid(x * w);
    const Eigen::VectorXd weight = (p.array() * (1.0 - p.array())).max(1e-10).matrix();
    Eigen::MatrixXd hessian = x.transpose() * weight.asDiagonal() * x;
    hessian.diagonal() += ridge;
    const Eigen::VectorXd gradient = x.transpose() * (p - y) + ridge.cwiseProduct(w);
    const Eigen::VectorXd step = hessian.ldlt().solve(gradient);
    w -= step;
    if (step.cwiseAbs().maxCoeff() < options.tolerance) break;
  }
  fit.iterations = std::min(fit.iterations, options.max_iterations);
  // Back to the raw features.
  RecoveryFeatureVector raw{};
  double bias = w[d];
  for (int j = 0; j < d; ++j) {
    raw[j] = sd[j] > 0.0 ? w[j] / sd[j] : 0.0;
    bias -= raw[j] * mean[j];
  }
  fit.model.bias = bias;
  fit.model.SetWeights(raw);
  fit.samples = n;
  fit.positives = positives;
  const Eigen::VectorXd p = Sigmoid(x * w);
  double loss = 0.0;
  for (int i = 0; i < n; ++i) {
    const double q = std::clamp(y[i] > 0.5 ? p[i] : 1.0 - p[i], 1e-12, 1.0);
    loss -= std::log(q) / n;
  }
  fit.log_loss = loss;
  return fit;
}

}  // namespace rgbd::tracking
