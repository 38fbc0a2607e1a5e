#pragma once

#include <array>
#include <string_view>

namespace rgbd::tracking {

// The baseline's recovery test as data: what is known of a candidate box
// while the target is occluded, and a logistic model of "this candidate is
// the target" on features of it. The weights are fitted on a tune split
// (`rgbdtrack tune --fit-recovery`, tracking/tune/recovery_fit.h) rather
// than set by hand.

// What the recovery test knows of a candidate while occluded.
struct RecoveryEvidence {
  double detector = 0.0;          // c_d
  bool checked_depth = false;     // the frame has depth and the target a model
  bool depth_valid = false;       // a depth mode was found in the box
  double target_z = 0.0;          // |own - target mean| / target sigma
  double depth_change = 0.0;      // |own - target mean| / target mean
  bool at_occluder = false;       // own depth is the occluder's
  double occluder_z = 1e9;        // |own - occluder mean| / occluder sigma
  double visible_share = 0.0;     // box area x own mode's weight / target area
  double occluder_overlap = 0.0;  // share of the box under the occluder's box
  double distance = 0.0;          // centre to the last box's, in target sizes
  bool segmentation = false;      // from the depth segmentation, not the detector
};

inline constexpr int kRecoveryFeatures = 9;
using RecoveryFeatureVector = std::array<double, kRecoveryFeatures>;

// The model's features, bounded so that no one candidate's outlier
// dominates: c_d; 1 for a depth mode; log(1 + min(z, 50)) to the target's
// and to the occluder's Gaussian and min(depth change, 1) (0 without a
// mode); min(visible share, 3); the occluder overlap; log(1 + min(distance,
// 30)); 1 for a segmentation candidate.
RecoveryFeatureVector RecoveryFeatures(const RecoveryEvidence& e);

// The features' names, in order (for params files and logs).
std::string_view RecoveryFeatureName(int i);

// Weights of the learned recovery test on RecoveryFeatures.
struct RecoveryModel {
  double bias = 0.0;
  double detector = 0.0;
  double depth_valid = 0.0;
  double target_z = 0.0;
  double occluder_z = 0.0;
  double depth_change = 0.0;
  double visible_share = 0.0;
  double occluder_overlap = 0.0;
  double distance = 0.0;
  double segmentation = 0.0;

  RecoveryFeatureVector Weights() const;
  void SetWeights(const RecoveryFeatureVector& w);
  // The probability that the candidate is the target.
  double Probability(const RecoveryEvidence& e) const;
};

}  // namespace rgbd::tracking
