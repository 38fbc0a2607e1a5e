#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tracking/trackers/tracker.h"

namespace rgbd::tracking {

// CT, real-time compressive tracking (K. Zhang, L. Zhang, M.-H. Yang,
// ECCV 2012), a peer of the paper's baseline, from the paper's description.
//
// - Features: a very sparse random measurement matrix. Each of the
//   num_features features is a weighted sum of 2-4 random rectangles inside
//   the target box, weights +-1/sqrt(k) for k rectangles, computed with an
//   integral image of the grey image. Rectangles are drawn in box-relative
//   coordinates (fractions of the box), so they scale with it.
// - Learning: positives are the boxes whose top-left corner lies within
//   positive_radius of the target's, negatives those in the annulus
//   negative_inner_radius < r < negative_outer_radius, subsampled to
//   max_negatives. A naive Bayes classifier with Gaussian class conditionals
//   per feature, H(v) = sum_i log(p(v_i|1) / p(v_i|0)), updated online with
//   learning rate lambda (the paper's equation 6). The first update (at
//   Init) takes the samples' statistics as they are.
// - Detection: the box with the highest H among all positions within
//   search_radius of the previous one (every search_step pixels); then the
//   classifier learns from samples around it, in the same frame.
// - The box keeps its size (CT has no scale) and sits on integer pixels;
//   it never leaves the image (positions are limited to those where the box
//   fits), so the target is never reported lost: CT always outputs a box.
// - Confidence: logistic(H / (num_features * confidence_scale)) of the best
//   position, in (0, 1): 0.5 where positives and negatives are equally
//   likely, above it where the classifier prefers the target.
// - Colour only, like the OpenCV peers: a CV_8UC3 (BGR) image, turned grey;
//   depth is ignored. Init clips the box to the image; an invalid box, one
//   outside the image or another image type throws std::invalid_argument.
//   Update before Init throws std::logic_error.
// - Deterministic for a seed: Init reseeds the generator that draws the
//   features and the negative subsamples.
struct CtOptions {
  // Features (rows of the measurement matrix); the paper's n = 50.
  int num_features = 50;
  // Rectangles per feature, drawn uniformly in [min_rects, max_rects].
  int min_rects = 2;
  int max_rects = 4;
  // Positive samples: corners within this distance (pixels), alpha = 4.
  double positive_radius = 4.0;
  // Negative samples: corners in this annulus (pixels), zeta = 8, beta = 30.
  double negative_inner_radius = 8.0;
  double negative_outer_radius = 30.0;
  // Negatives kept from the annulus per update (random subset).
  int max_negatives = 50;
  // Detection: corners within this distance of the previous one, gamma = 20.
  double search_radius = 20.0;
  // Detection grid step (pixels); 1 searches every position.
  int search_step = 1;
  // Learning rate lambda: the weight of the old model in an update.
  double learning_rate = 0.85;
  // Divides the mean log-likelihood ratio per feature before the logistic
  // that makes the confidence.
  double confidence_scale = 1.0;
  // Seed of the features and of the negative subsampling.
  uint64_t seed = 0;

  // Positive counts, 1 <= min_rects <= max_rects, 0 < positive_radius <=
  // negative_inner_radius < negative_outer_radius, positive search radius,
  // step and confidence scale, learning rate in [0, 1).
  bool Check() const;
};

// One rectangle of a feature, in pixels relative to the box's top-left.
struct CtRect {
  cv::Rect rect;
  float weight = 0.0f;
};

// The tracker; exposed (rather than only through CreateCtTracker) so that
// tests can look at its features and classifier.
class CtTracker final : public Tracker {
 public:
  // Throws std::invalid_argument when the options fail Check().
  explicit CtTracker(const CtOptions& options = {}, std::string name = "ct");

  std::string Name() const override { return name_; }
  void Init(const RgbdFrame& frame, const Box& box) override;
  TrackResult Update(const RgbdFrame& frame) override;

  // The features' rectangles for the box of the last Init (empty before).
  const std::vector<std::vector<CtRect>>& FeatureRects() const { return rects_; }
  // The features of the box of the current size at `top_left` in `frame`,
  // which must fit in the image. Throws std::logic_error before Init.
  std::vector<double> Features(const RgbdFrame& frame, cv::Point top_left) const;
  // The classifier's H(v) for those features.
  double Response(const RgbdFrame& frame, cv::Point top_left) const;
  // The current box (integer position and size).
  cv::Rect CurrentBox() const { return box_; }

 private:
  struct Offsets {
    int tl, tr, bl, br;  // corners in the integral image, from the box's corner
    double weight;
  };

  void CheckColor(const RgbdFrame& frame, const char* where) const;
  // The integral image (CV_64F) of the frame's grey image.
  cv::Mat Integral(const RgbdFrame& frame) const;
  // Corner offsets of the rectangles for an integral image of `step` doubles a row.
  void PrepareOffsets(size_t step);
  void ComputeFeatures(const cv::Mat& integral, cv::Point top_left, double* out) const;
  double Score(const double* v) const;
  // Learns from samples around the current box.
  void Learn(const cv::Mat& integral);
  // Corners of the box positions within `radius` (strictly, above `inner`)
  // of the current box's, where the box fits in the image.
  std::vector<cv::Point> Positions(double inner, double radius, int step) const;

  CtOptions options_;
  std::string name_;
  std::mt19937_64 rng_;
  bool initialized_ = false;
  cv::Rect box_;
  cv::Size image_size_;
  std::vector<std::vector<CtRect>> rects_;
  std::vector<std::vector<Offsets>> offsets_;
  size_t offsets_step_ = 0;
  // Gaussian class conditionals per feature, positives then negatives;
  // a class without samples yet is N(0, 1).
  struct ClassModel {
    bool trained = false;
    std::vector<double> mu, sigma;
  };
  ClassModel pos_, neg_;
};

// The factory of the registry. Throws std::invalid_argument when the options
// fail Check().
std::unique_ptr<Tracker> CreateCtTracker(const CtOptions& options = {},
                                         const std::string& name = "ct");

}  // namespace rgbd::tracking
