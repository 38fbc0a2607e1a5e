// The learned recovery test's features and probability.
#include "tracking/trackers/recovery_model.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rgbd::tracking {
namespace {

TEST(RecoveryModelTest, FeaturesAreBoundedAndZeroWithoutADepthMode) {
  RecoveryEvidence e;
  e.detector = 0.7;
  e.depth_valid = false;
  e.target_z = 3.0;  // ignored without a mode
  e.visible_share = 12.0;
  e.occluder_overlap = 0.25;
  e.distance = 1000.0;
  e.segmentation = true;
  RecoveryFeatureVector f = RecoveryFeatures(e);
  EXPECT_DOUBLE_EQ(f[0], 0.7);
  EXPECT_DOUBLE_EQ(f[1], 0.0);
  EXPECT_DOUBLE_EQ(f[2], 0.0);
  EXPECT_DOUBLE_EQ(f[3], 0.0);
  EXPECT_DOUBLE_EQ(f[4], 0.0);
  EXPECT_DOUBLE_EQ(f[5], 3.0);                   // visible share capped
  EXPECT_DOUBLE_EQ(f[6], 0.25);
  EXPECT_DOUBLE_EQ(f[7], std::log1p(30.0));      // distance capped
  EXPECT_DOUBLE_EQ(f[8], 1.0);

  e.depth_valid = true;
  e.occluder_z = 1e9;  // no occluder
  e.depth_change = 4.0;
  f = RecoveryFeatures(e);
  EXPECT_DOUBLE_EQ(f[1], 1.0);
  EXPECT_DOUBLE_EQ(f[2], std::log1p(3.0));
  EXPECT_DOUBLE_EQ(f[3], std::log1p(50.0));
  EXPECT_DOUBLE_EQ(f[4], 1.0);
  for (int i = 0; i < kRecoveryFeatures; ++i) EXPECT_FALSE(RecoveryFeatureName(i).empty());
}

TEST(RecoveryModelTest, ProbabilityIsTheLogisticOfTheWeightedFeatures) {
  RecoveryModel m;
  EXPECT_DOUBLE_EQ(m.Probability(RecoveryEvidence{}), 0.5);  // all weights 0
  RecoveryFeatureVector w{};
  for (int i = 0; i < kRecoveryFeatures; ++i) w[i] = 0.1 * (i + 1);
  m.SetWeights(w);
  EXPECT_EQ(m.Weights(), w);
  m.bias = -1.0;
  m.detector = 4.0;
  RecoveryEvidence weak, strong;
  weak.detector = 0.2;
  strong.detector = 0.9;
  EXPECT_LT(m.Probability(weak), m.Probability(strong));
  const RecoveryFeatureVector f = RecoveryFeatures(strong);
  double s = m.bias;
  const RecoveryFeatureVector weights = m.Weights();
  for (int i = 0; i < kRecoveryFeatures; ++i) s += weights[i] * f[i];
  EXPECT_NEAR(m.Probability(strong), 1.0 / (1.0 + std::exp(-s)), 1e-12);
}

}  // namespace
}  // namespace rgbd::tracking
