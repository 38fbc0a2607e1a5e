#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include <opencv2/core.hpp>

#include "tracking/core/box.h"
#include "tracking/core/rgbd_frame.h"
#include "tracking/trackers/hog_features.h"

struct feature_node;  // liblinear's sample format (linear.h), used in the .cc only

namespace rgbd::tracking {

struct SvmDetectorOptions {
  // Features (HogOptions::use_depth selects the RGBD or the RGB detector).
  HogOptions hog;
  // The template spans the box in cells: the longest side gets
  // round(side / cell_size) cells clamped to [min, max]; big boxes are
  // resized down (a 100 px box with cells of 8 is 10 cells at a downscale
  // of 1.25), which bounds the cost of the correlation.
  int max_template_cells = 10;
  int min_template_cells = 4;
  // liblinear's C (L2-regularised L2-loss SVM); the classes are weighted
  // so that positives and negatives count equally.
  double svm_c = 0.1;
  // Positives: the box shifted by {-1, 0, 1} x jitter_shift_cells cells in
  // x and y at each of jitter_scales, kept when their IoU with the box is
  // at least positive_min_iou.
  double jitter_shift_cells = 0.5;
  std::vector<double> jitter_scales = {0.95, 1.0, 1.05};
  double positive_min_iou = 0.7;
  // Negatives: grid windows whose IoU with the box is below
  // negative_max_iou, from a region negative_region_factor times the box's
  // size around it; at most initial_negatives of them at Train().
  double negative_max_iou = 0.3;
  double negative_region_factor = 4.0;
  int initial_negatives = 200;
  // Pools (first in, first out). The first frame's positives are kept for
  // good (they are the only sure ones); up to max_positives later ones.
  // Hard negatives push the oldest negatives out beyond max_negatives.
  int max_positives = 30;
  int max_negatives = 400;
  // Update(): up to hard_negatives_per_update windows of low overlap that
  // score above hard_negative_min_score (-1, the margin) join the pool.
  int hard_negatives_per_update = 20;
  double hard_negative_min_score = -1.0;
  // Update() searches for hard negatives in a region this many times the
  // box's size around it (a detection's usual search region).
  double update_region_factor = 3.0;
  // Detect(): greedy non-maximum suppression at this IoU; at most
  // max_candidates returned.
  double nms_iou = 0.3;
  int max_candidates = 5;
  // c_d = 1 / (1 + exp(-confidence_slope * (score - confidence_offset))):
  // a fixed Platt-like map (no held-out data to fit one online); the SVM's
  // margin (score +1) maps to 0.88, the boundary to 0.5, -1 to 0.12.
  double confidence_slope = 2.0;
  double confidence_offset = 0.0;
  // Seed of the subsampling of the initial negatives.
  uint64_t seed = 1;

  bool Check() const;
};

// One detection candidate.
struct Detection {
  // The last box's size times `scale`, centred on the window's sub-cell
  // score peak (a parabola through the neighbouring grid scores).
  Box box;
  double score = 0.0;       // SVM decision value
  double confidence = 0.0;  // c_d in [0, 1]
  double scale = 1.0;       // relative to the box of the last Train()/Update()
};

// How well the last training separated its pools (decision values on the
// training samples themselves).
struct SvmTrainingStats {
  int num_positives = 0;
  int num_negatives = 0;
  double accuracy = 0.0;  // fraction on the right side of 0
  double min_positive_score = 0.0;
  double max_negative_score = 0.0;
  double mean_positive_score = 0.0;
  double mean_negative_score = 0.0;
};

// The paper's detector: a linear SVM on the HOG template of the target,
// run as a sliding window over a HOG pyramid by correlating its weights
// with the feature map, updated online with hard negative mining.
class SvmDetector {
 public:
  // Throws std::invalid_argument when !options.Check().
  explicit SvmDetector(const SvmDetectorOptions& options = {});
  ~SvmDetector();
  SvmDetector(const SvmDetector&);
  SvmDetector& operator=(const SvmDetector&);
  SvmDetector(SvmDetector&&) noexcept;
  SvmDetector& operator=(SvmDetector&&) noexcept;

  const SvmDetectorOptions& Options() const { return options_; }
  bool IsTrained() const { return !weights_.empty(); }

  // Learns a new model from `box` of `frame` (forgetting the old one).
  // Throws std::invalid_argument for an invalid box or bad images.
  void Train(const RgbdFrame& frame, const Box& box);

  // Sliding window over `search_region` (image pixels; may extend past the
  // image, the border is replicated) at each scale (relative to the last
  // box): the best max_candidates windows after non-maximum suppression,
  // best first. Empty when the region is smaller than the template.
  // Throws std::logic_error before Train().
  std::vector<Detection> Detect(const RgbdFrame& frame,
                                const cv::Rect& search_region,
                                const std::vector<double>& scales = {
                                    0.95, 1.0, 1.05}) const;

  // The SVM decision value of the window at `box` (its centre and the
  // template's aspect at the box's scale), e.g. to judge a candidate.
  double Score(const RgbdFrame& frame, const Box& box) const;

  // Online update at the confirmed `box`: adds it to the positive pool,
  // mines hard negatives around it, retrains when the box or a hard
  // negative lies inside the margin (otherwise the optimum is unchanged).
  void Update(const RgbdFrame& frame, const Box& box);

  // The model alone (template, weights, bias) without the sample pools:
  // it detects and scores as this one does now, at a fraction of the
  // memory (the pools and liblinear's copy of them are megabytes), e.g. to
  // keep a model as it was. It is not meant to be updated.
  SvmDetector ModelCopy() const;

  // c_d of an SVM score (see SvmDetectorOptions::confidence_slope).
  double Confidence(double score) const;

  // The box of the last Train() / Update().
  const Box& ModelBox() const { return box_; }
  const SvmTrainingStats& TrainingStats() const { return stats_; }
  // Samples in the pools (first-frame positives included).
  int NumPositives() const {
    return static_cast<int>(initial_positives_.size() + positives_.size());
  }
  int NumNegatives() const { return static_cast<int>(negatives_.size()); }
  // Whether the last Update() retrained the SVM.
  bool LastUpdateRetrained() const { return last_update_retrained_; }
  int TemplateCellsX() const { return template_x_; }
  int TemplateCellsY() const { return template_y_; }

 private:
  struct Window {
    Box window;  // the template's footprint in the image
    Box box;     // the reported box
    double score = 0.0;
    double scale = 1.0;
  };

  // Downscale that maps `box` onto the template.
  double DownscaleFor(const Box& box) const;
  // The template's footprint centred on `box` at downscale r.
  cv::Rect2d WindowFor(const Box& box, double downscale) const;
  std::vector<float> TemplateAt(const RgbdFrame& frame, const Box& box) const;
  // Every window of the map with its score; the reported boxes get the
  // size of box_ times `scale`.
  std::vector<Window> ScoreMap(const HogFeatures& map, double scale) const;
  void Retrain();

  SvmDetectorOptions options_;
  int template_x_ = 0;
  int template_y_ = 0;
  Box initial_box_;
  double initial_downscale_ = 1.0;
  Box box_;
  std::vector<std::vector<float>> initial_positives_;
  std::deque<std::vector<float>> positives_;
  std::deque<std::vector<float>> negatives_;
  std::vector<float> weights_;  // template_y_ x template_x_ x dims
  float bias_ = 0.0f;
  SvmTrainingStats stats_;
  bool last_update_retrained_ = false;
  // liblinear's copy of the pools, kept between retrainings so that its
  // ~20 MB are not allocated (and page-faulted in) again at every Update().
  std::vector<feature_node> nodes_;
};

}  // namespace rgbd::tracking
