#pragma once

#include <memory>
#include <string>

#include "tracking/trackers/tracker.h"

namespace rgbd::tracking {

// OpenCV's trackers behind our Tracker interface: the peers the paper's
// baseline is compared with (KCF, CSRT and MIL of the 4.x API; TLD, online
// Boosting, MedianFlow and MOSSE of cv::legacy).
//
// Common behaviour:
// - They see the colour image only (CV_8UC3 BGR); depth is ignored.
// - Confidence: OpenCV 4.6 exposes no score for any of them (update() only
//   says found / not found), so a found target has confidence 1 and a lost
//   one (update() false) is a result without a box (confidence 0).
// - Init clips the box to the image; a box that is invalid (non-finite or
//   not positive in size) or entirely outside the image throws
//   std::invalid_argument, as does a frame that is not CV_8UC3. Init may be
//   called again: it starts a fresh OpenCV tracker (the legacy ones refuse a
//   second init()).
// - A box reported by OpenCV that leaves the image is clipped to it; one
//   that has no part inside is a result without a box.
// - An exception OpenCV throws inside update() (some trackers assert on
//   degenerate boxes after drifting away) is a lost target for that frame,
//   logged once per Init, not an error of the run.
// - Update before Init throws std::logic_error.
// Defaults are OpenCV's own (tests check them against OpenCV's Params()).

struct KcfOptions {
  // Detection confidence threshold (of the correlation peak).
  double detect_thresh = 0.5;
  // Gaussian kernel bandwidth.
  double sigma = 0.2;
  // Regularisation of the ridge regression.
  double lambda = 0.0001;
  // Linear interpolation factor of the model update.
  double interp_factor = 0.075;
  // Spatial bandwidth of the desired response, relative to the target.
  double output_sigma_factor = 1.0 / 16.0;
  // Learning rate of the PCA compression.
  double pca_learning_rate = 0.15;
  // Downscale large targets for speed.
  bool resize = true;
  // Split the training coefficients into two matrices.
  bool split_coeff = true;
  // Wrap the kernel values around.
  bool wrap_kernel = false;
  // Compress the features with PCA.
  bool compress_feature = true;
  // Area (pixels) above which the patch is resized.
  int max_patch_size = 80 * 80;
  // Feature size after compression.
  int compressed_size = 2;

  // Positive sigma, lambda, output_sigma_factor and sizes; factors in [0, 1].
  bool Check() const;
};

struct CsrtOptions {
  // Feature channels.
  bool use_hog = true;
  bool use_color_names = true;
  bool use_gray = true;
  bool use_rgb = false;
  // Weight channels by their reliability.
  bool use_channel_weights = true;
  // Spatial reliability map from a colour segmentation.
  bool use_segmentation = true;
  // Window function: "hann", "cheb" or "kaiser".
  std::string window_function = "hann";
  // Search region padding, relative to the target.
  double padding = 3.0;
  // Template size in pixels (the target is resized to about it).
  double template_size = 200.0;
  // Learning rates of the filter and of the channel weights.
  double filter_lr = 0.02;
  double weights_lr = 0.02;
  // Iterations of the ADMM filter optimisation.
  int admm_iterations = 4;
  // Colour histogram bins of the segmentation.
  int histogram_bins = 16;
  // Number of scales and the step between them.
  int number_of_scales = 33;
  double scale_step = 1.02;
  // The target is lost when the peak-to-sidelobe ratio is below this.
  double psr_threshold = 0.035;

  // A known window function, positive sizes, learning rates in [0, 1],
  // scale_step > 1.
  bool Check() const;
};

struct MilOptions {
  // Radius for gathering positive instances during init.
  double sampler_init_in_radius = 3.0;
  // Negative samples during init.
  int sampler_init_max_neg_num = 65;
  // Size of the search window.
  double sampler_search_win_size = 25.0;
  // Radius for gathering positive instances during tracking.
  double sampler_track_in_radius = 4.0;
  // Positive and negative samples during tracking.
  int sampler_track_max_pos_num = 100000;
  int sampler_track_max_neg_num = 65;
  // Haar features in the pool.
  int feature_set_num_features = 250;

  // Positive radii, window and counts.
  bool Check() const;
};

struct TldOptions {
  // OpenCV's legacy TLD has no parameters.
  bool Check() const { return true; }
};

struct BoostingOptions {
  // Weak classifiers of the online boosting.
  int num_classifiers = 100;
  // Search region parameters.
  double sampler_overlap = 0.99;
  double sampler_search_factor = 1.8;
  // Boosting iterations at init.
  int iteration_init = 50;
  // Haar features in the pool; OpenCV's default is
  // num_classifiers * 10 + iteration_init.
  int feature_set_num_features = 100 * 10 + 50;

  // Positive counts, overlap in (0, 1], search factor > 1.
  bool Check() const;
};

struct MedianFlowOptions {
  // Square root of the number of points tracked.
  int points_in_grid = 10;
  // Lucas-Kanade window (square) and pyramid levels.
  int win_size = 3;
  int max_level = 5;
  // Lucas-Kanade termination: iterations and epsilon.
  int term_max_count = 20;
  double term_epsilon = 0.3;
  // Window of the normalised cross-correlation check (square).
  int win_size_ncc = 30;
  // The target is lost when the median displacement difference exceeds
  // this (pixels).
  double max_median_length_of_displacement_difference = 10.0;

  // Positive sizes and counts, max_level >= 0.
  bool Check() const;
};

struct MosseOptions {
  // OpenCV's legacy MOSSE has no parameters.
  bool Check() const { return true; }
};

// Factories: `name` is what Name() returns (the registry passes its own).
// Throw std::invalid_argument when the options fail Check().
std::unique_ptr<Tracker> CreateKcfTracker(const KcfOptions& options = {},
                                          const std::string& name = "kcf");
std::unique_ptr<Tracker> CreateCsrtTracker(const CsrtOptions& options = {},
                                           const std::string& name = "csrt");
std::unique_ptr<Tracker> CreateMilTracker(const MilOptions& options = {},
                                          const std::string& name = "mil");
std::unique_ptr<Tracker> CreateTldTracker(const TldOptions& options = {},
                                          const std::string& name = "tld");
std::unique_ptr<Tracker> CreateBoostingTracker(const BoostingOptions& options = {},
                                               const std::string& name = "boosting");
std::unique_ptr<Tracker> CreateMedianFlowTracker(
    const MedianFlowOptions& options = {}, const std::string& name = "medianflow");
std::unique_ptr<Tracker> CreateMosseTracker(const MosseOptions& options = {},
                                            const std::string& name = "mosse");

}  // namespace rgbd::tracking
