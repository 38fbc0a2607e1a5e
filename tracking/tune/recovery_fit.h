#pragma once

#include <optional>
#include <vector>

#include "tracking/core/progress.h"
#include "tracking/trackers/baseline_tracker.h"
#include "tracking/trackers/recovery_model.h"
#include "tracking/tune/config_evaluation.h"

namespace rgbd::tracking {

// The learned recovery test of the baseline (BaselineOptions::
// learned_recovery), fitted on a tune split: the baseline runs over every
// sequence, and each candidate its recovery test weighs while occluded is
// a sample, positive when it overlaps the ground truth by positive_iou
// (none while the target is hidden: every candidate then is a negative).
// A logistic regression of the labels on RecoveryFeatures gives the model.

struct RecoverySample {
  RecoveryFeatureVector features{};
  bool positive = false;
};

struct RecoverySampleOptions {
  double positive_iou = 0.5;
  // A positive also needs the target mostly in sight: its ground-truth box
  // at least this share of the largest one within visible_window frames
  // either side (the box is the visible part). Recovering onto a
  // half-hidden target was what the first fit learned, and the tracker
  // resumed badly from it (tuneB 61.0 % against 66.5 for the hand-set
  // test); 0 turns the condition off.
  double min_visible_fraction = 0.5;
  int visible_window = 30;
};

// Every recovery candidate of `config` (an options set of the evaluator's
// variant) over the evaluator's sequences, in sequence then frame order
// whatever the threads. None when `progress` returns false. Throws as
// ConfigEvaluator::Evaluate.
std::optional<std::vector<RecoverySample>> CollectRecoverySamples(
    const ConfigEvaluator& evaluator,
    const BaselineOptions& config,
    const RecoverySampleOptions& options = {},
    const ProgressCallback& progress = {});

struct LogisticFitOptions {
  // Ridge on the weights of the standardised features (not the bias).
  double l2 = 1e-2;
  int max_iterations = 50;
  double tolerance = 1e-8;  // on the largest Newton step
};

struct RecoveryFit {
  RecoveryModel model;
  int samples = 0;
  int positives = 0;
  double log_loss = 0.0;  // mean, on the samples fitted
  int iterations = 0;
};

// Newton's method (iteratively reweighted least squares) on standardised
// features; the weights are returned on the raw features. Throws
// std::invalid_argument without both a positive and a negative sample.
RecoveryFit FitRecoveryModel(const std::vector<RecoverySample>& samples,
                             const LogisticFitOptions& options = {});

}  // namespace rgbd::tracking
