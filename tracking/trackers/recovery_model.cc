#include "tracking/trackers/recovery_model.h"

#include <algorithm>
#include <cmath>

namespace rgbd::tracking {

RecoveryFeatureVector RecoveryFeatures(const RecoveryEvidence& e) {
  RecoveryFeatureVector f{};
  f[0] = e.detector;
  if (e.depth_valid) {
    f[1] = 1.0;
    f[2] = std::log1p(std::min(e.target_z, 50.0));
    f[3] = std::log1p(std::min(e.occluder_z, 50.0));
    f[4] = std::min(e.depth_change, 1.0);
  }
  f[5] = std::min(e.visible_share, 3.0);
  f[6] = e.occluder_overlap;
  f[7] = std::log1p(std::min(e.distance, 30.0));
  f[8] = e.segmentation ? 1.0 : 0.0;
  return f;
}

std::string_view RecoveryFeatureName(int i) {
  static constexpr std::string_view kNames[kRecoveryFeatures] = {
      "detector",      "depth_valid",      "target_z", "occluder_z",  "depth_change",
      "visible_share", "occluder_overlap", "distance", "segmentation"};
  return kNames[i];
}

RecoveryFeatureVector RecoveryModel::Weights() const {
  return {detector,      depth_valid,      target_z, occluder_z,  depth_change,
          visible_share, occluder_overlap, distance, segmentation};
}

void RecoveryModel::SetWeights(const RecoveryFeatureVector& w) {
  detector = w[0];
  depth_valid = w[1];
  target_z = w[2];
  occluder_z = w[3];
  depth_change = w[4];
  visible_share = w[5];
  occluder_overlap = w[6];
  distance = w[7];
  segmentation = w[8];
}

double RecoveryModel::Probability(const RecoveryEvidence& e) const {
  const RecoveryFeatureVector f = RecoveryFeatures(e);
  const RecoveryFeatureVector w = Weights();
  double s = bias;
  for (int i = 0; i < kRecoveryFeatures; ++i) s += w[i] * f[i];
  return 1.0 / (1.0 + std::exp(-s));
}

}  // namespace rgbd::tracking
