// Fitting the learned recovery test: the logistic regression on samples
// of known law, and the samples a run of the baseline over a tiny tune
// split gives.
#include "tracking/tune/recovery_fit.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/tracking/tune/tune_fixtures.h"
#include "tracking/trackers/baseline_params.h"

namespace rgbd::tracking {
namespace {

// Samples drawn from a known logistic law on two features: the fit finds
// its weights back (to a few hundredths with 20000 samples and a light
// ridge), and a feature that does not vary gets weight 0.
TEST(RecoveryFitTest, FindsTheWeightsOfALogisticLaw) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<RecoverySample> samples;
  for (int i = 0; i < 20000; ++i) {
    RecoverySample s;
    s.features[0] = unit(rng);        // detector
    s.features[6] = unit(rng);        // occluder overlap
    s.features[8] = 1.0;              // always a segmentation candidate: no information
    const double z = -2.0 + 6.0 * s.features[0] - 3.0 * s.features[6];
    s.positive = unit(rng) < 1.0 / (1.0 + std::exp(-z));
    samples.push_back(s);
  }
  LogisticFitOptions options;
  options.l2 = 1e-6;
  const RecoveryFit fit = FitRecoveryModel(samples, options);
  EXPECT_EQ(fit.samples, 20000);
  EXPECT_GT(fit.positives, 5000);
  EXPECT_LT(fit.iterations, options.max_iterations);
  EXPECT_NEAR(fit.model.detector, 6.0, 0.3);
  EXPECT_NEAR(fit.model.occluder_overlap, -3.0, 0.3);
  EXPECT_NEAR(fit.model.bias, -2.0, 0.3);
  EXPECT_DOUBLE_EQ(fit.model.segmentation, 0.0);
  EXPECT_NEAR(fit.model.distance, 0.0, 0.2);
  // Below the loss of always saying the base rate.
  const double rate = static_cast<double>(fit.positives) / fit.samples;
  EXPECT_LT(fit.log_loss, -(rate * std::log(rate) + (1 - rate) * std::log(1 - rate)));
}

TEST(RecoveryFitTest, NeedsBothLabels) {
  std::vector<RecoverySample> samples(10);
  EXPECT_THROW(FitRecoveryModel(samples), std::invalid_argument);
  samples[3].positive = true;
  EXPECT_NO_THROW(FitRecoveryModel(samples));
}

// The tiny split's person walks behind a full and a partial occluder: the
// occlusion state is entered and its candidates are collected, with the
// target's return among the positives; the same samples with 1 and 2
// threads.
TEST(RecoveryFitTest, CollectsTheCandidatesOfTheOcclusionState) {
  test::TempDir dir("rgbdtrack_recovery_fit");
  ASSERT_TRUE(testing::WriteTinyTuneSplit(dir.path()));
  ConfigEvaluationOptions options;
  options.dataset_dir = dir.path();
  options.num_threads = 1;
  const ConfigEvaluator one(options);
  options.num_threads = 2;
  const ConfigEvaluator two(options);
  const BaselineOptions config = BaselineVariant("rgbdocc");
  const std::optional<std::vector<RecoverySample>> a = CollectRecoverySamples(one, config);
  const std::optional<std::vector<RecoverySample>> b = CollectRecoverySamples(two, config);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->size(), b->size());
  int positives = 0;
  for (size_t i = 0; i < a->size(); ++i) {
    EXPECT_EQ((*a)[i].features, (*b)[i].features);
    EXPECT_EQ((*a)[i].positive, (*b)[i].positive);
    positives += (*a)[i].positive;
  }
  std::printf("%zu candidates, %d positives\n", a->size(), positives);
  EXPECT_GT(a->size(), 10u);
  EXPECT_GT(positives, 0);
  EXPECT_LT(positives, static_cast<int>(a->size()));
  // Cancelled: none.
  EXPECT_FALSE(CollectRecoverySamples(one, config, {}, [](double) { return false; }));
}

}  // namespace
}  // namespace rgbd::tracking
