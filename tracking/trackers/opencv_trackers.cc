#include "tracking/trackers/opencv_trackers.h"

#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/tracking.hpp>
#include <opencv2/tracking/tracking_legacy.hpp>
#include <opencv2/video/tracking.hpp>

#include "tracking/core/logging.h"

namespace rgbd::tracking {
namespace {

bool InUnit(double value) { return value >= 0.0 && value <= 1.0; }

// The shared part of every adapter: argument checks, clipping, the
// found / lost mapping and the handling of OpenCV's exceptions.
class OpenCvTracker : public Tracker {
 public:
  explicit OpenCvTracker(std::string name) : name_(std::move(name)) {}

  std::string Name() const override { return name_; }

  void Init(const RgbdFrame& frame, const Box& box) final {
    CheckColor(frame, "Init");
    if (!box.IsValid()) {
      throw std::invalid_argument(name_ + ": invalid init box " + ToString(box));
    }
    const MaybeBox clipped = ClipToImage(box, frame.color.cols, frame.color.rows);
    if (!clipped) {
      throw std::invalid_argument(name_ + ": init box " + ToString(box) +
                                  " is outside the " + std::to_string(frame.color.cols) +
                                  "x" + std::to_string(frame.color.rows) + " image");
    }
    initialized_ = false;
    try {
      Start(frame.color, *clipped);
    } catch (const cv::Exception& e) {
      throw std::invalid_argument(name_ + ": OpenCV cannot start on box " +
                                  ToString(clipped) + ": " + e.what());
    }
    initialized_ = true;
    warned_ = false;
  }

  TrackResult Update(const RgbdFrame& frame) final {
    if (!initialized_) throw std::logic_error(name_ + ": Update before Init");
    CheckColor(frame, "Update");
    std::optional<cv::Rect2d> found;
    try {
      found = Step(frame.color);
    } catch (const cv::Exception& e) {
      // Seen after a drift to the border: a lost target, not a failed run.
      if (!warned_) {
        LogWarning(name_ + ": OpenCV failed in update (target taken as lost): " +
                   e.what());
        warned_ = true;
      }
      found.reset();
    }
    if (!found) return {std::nullopt, 0.0};
    const Box box{found->x, found->y, found->width, found->height};
    if (!box.IsValid()) return {std::nullopt, 0.0};
    const MaybeBox clipped = ClipToImage(box, frame.color.cols, frame.color.rows);
    if (!clipped) return {std::nullopt, 0.0};
    return {clipped, 1.0};
  }

 protected:
  // Starts a fresh OpenCV tracker on `box`, which lies inside the image.
  virtual void Start(const cv::Mat& image, const Box& box) = 0;
  // The box OpenCV reports, or none when it says the target is lost.
  virtual std::optional<cv::Rect2d> Step(const cv::Mat& image) = 0;

 private:
  void CheckColor(const RgbdFrame& frame, const char* where) const {
    if (frame.color.empty() || frame.color.type() != CV_8UC3) {
      throw std::invalid_argument(name_ + ": " + where +
                                  " needs a CV_8UC3 (BGR) colour image");
    }
  }

  std::string name_;
  bool initialized_ = false;
  bool warned_ = false;
};

// The 4.x API (cv::Tracker) takes integer boxes.
class ModernTracker final : public OpenCvTracker {
 public:
  ModernTracker(std::string name, std::function<cv::Ptr<cv::Tracker>()> make)
      : OpenCvTracker(std::move(name)), make_(std::move(make)) {}

 protected:
  void Start(const cv::Mat& image, const Box& box) override {
    // Rounded corners, at least one pixel, still inside the image.
    const int x0 = std::min(cvRound(box.x), image.cols - 1);
    const int y0 = std::min(cvRound(box.y), image.rows - 1);
    const int x1 = std::max(x0 + 1, cvRound(box.Right()));
    const int y1 = std::max(y0 + 1, cvRound(box.Bottom()));
    tracker_ = make_();
    tracker_->init(image, cv::Rect(x0, y0, x1 - x0, y1 - y0));
  }

  std::optional<cv::Rect2d> Step(const cv::Mat& image) override {
    cv::Rect rect;
    if (!tracker_->update(image, rect)) return std::nullopt;
    return cv::Rect2d(rect);
  }

 private:
  std::function<cv::Ptr<cv::Tracker>()> make_;
  cv::Ptr<cv::Tracker> tracker_;
};

// cv::legacy takes boxes in doubles; its init() refuses a second call, so
// every Init creates a new one.
class LegacyTracker final : public OpenCvTracker {
 public:
  LegacyTracker(std::string name, std::function<cv::Ptr<cv::legacy::Tracker>()> make)
      : OpenCvTracker(std::move(name)), make_(std::move(make)) {}

 protected:
  void Start(const cv::Mat& image, const Box& box) override {
    tracker_ = make_();
    if (!tracker_->init(image, cv::Rect2d(box.x, box.y, box.w, box.h))) {
      throw std::invalid_argument(Name() + ": OpenCV refused the init box " +
                                  ToString(box));
    }
  }

  std::optional<cv::Rect2d> Step(const cv::Mat& image) override {
    cv::Rect2d rect;
    if (!tracker_->update(image, rect)) return std::nullopt;
    return rect;
  }

 private:
  std::function<cv::Ptr<cv::legacy::Tracker>()> make_;
  cv::Ptr<cv::legacy::Tracker> tracker_;
};

template <typename Options>
void RequireValid(const Options& options, const std::string& name) {
  if (!options.Check()) throw std::invalid_argument(name + ": invalid options");
}

}  // namespace

bool KcfOptions::Check() const {
  return detect_thresh >= 0.0 && sigma > 0.0 && lambda > 0.0 && InUnit(interp_factor) &&
         output_sigma_factor > 0.0 && InUnit(pca_learning_rate) && max_patch_size > 0 &&
         compressed_size > 0;
}

bool CsrtOptions::Check() const {
  const bool window = window_function == "hann" || window_function == "cheb" ||
                      window_function == "kaiser";
  return window && padding > 0.0 && template_size > 0.0 && InUnit(filter_lr) &&
         InUnit(weights_lr) && admm_iterations > 0 && histogram_bins > 0 &&
         number_of_scales > 0 && scale_step > 1.0 && psr_threshold >= 0.0 &&
         (use_hog || use_color_names || use_gray || use_rgb);
}

bool MilOptions::Check() const {
  return sampler_init_in_radius > 0.0 && sampler_init_max_neg_num > 0 &&
         sampler_search_win_size > 0.0 && sampler_track_in_radius > 0.0 &&
         sampler_track_max_pos_num > 0 && sampler_track_max_neg_num > 0 &&
         feature_set_num_features > 0;
}

bool BoostingOptions::Check() const {
  return num_classifiers > 0 && sampler_overlap > 0.0 && sampler_overlap <= 1.0 &&
         sampler_search_factor > 1.0 && iteration_init > 0 &&
         feature_set_num_features > 0;
}

bool MedianFlowOptions::Check() const {
  return points_in_grid > 0 && win_size > 0 && max_level >= 0 && term_max_count > 0 &&
         term_epsilon > 0.0 && win_size_ncc > 0 &&
         max_median_length_of_displacement_difference > 0.0;
}

std::unique_ptr<Tracker> CreateKcfTracker(const KcfOptions& options,
                                          const std::string& name) {
  RequireValid(options, name);
  cv::TrackerKCF::Params params;
  params.detect_thresh = static_cast<float>(options.detect_thresh);
  params.sigma = static_cast<float>(options.sigma);
  params.lambda = static_cast<float>(options.lambda);
  params.interp_factor = static_cast<float>(options.interp_factor);
  params.output_sigma_factor = static_cast<float>(options.output_sigma_factor);
  params.pca_learning_rate = static_cast<float>(options.pca_learning_rate);
  params.resize = options.resize;
  params.split_coeff = options.split_coeff;
  params.wrap_kernel = options.wrap_kernel;
  params.compress_feature = options.compress_feature;
  params.max_patch_size = options.max_patch_size;
  params.compressed_size = options.compressed_size;
  return std::make_unique<ModernTracker>(
      name, [params] { return cv::Ptr<cv::Tracker>(cv::TrackerKCF::create(params)); });
}

std::unique_ptr<Tracker> CreateCsrtTracker(const CsrtOptions& options,
                                           const std::string& name) {
  RequireValid(options, name);
  cv::TrackerCSRT::Params params;
  params.use_hog = options.use_hog;
  params.use_color_names = options.use_color_names;
  params.use_gray = options.use_gray;
  params.use_rgb = options.use_rgb;
  params.use_channel_weights = options.use_channel_weights;
  params.use_segmentation = options.use_segmentation;
  params.window_function = options.window_function;
  params.padding = static_cast<float>(options.padding);
  params.template_size = static_cast<float>(options.template_size);
  params.filter_lr = static_cast<float>(options.filter_lr);
  params.weights_lr = static_cast<float>(options.weights_lr);
  params.admm_iterations = options.admm_iterations;
  params.histogram_bins = options.histogram_bins;
  params.number_of_scales = options.number_of_scales;
  params.scale_step = static_cast<float>(options.scale_step);
  params.psr_threshold = static_cast<float>(options.psr_threshold);
  return std::make_unique<ModernTracker>(
      name, [params] { return cv::Ptr<cv::Tracker>(cv::TrackerCSRT::create(params)); });
}

std::unique_ptr<Tracker> CreateMilTracker(const MilOptions& options,
                                          const std::string& name) {
  RequireValid(options, name);
  cv::TrackerMIL::Params params;
  params.samplerInitInRadius = static_cast<float>(options.sampler_init_in_radius);
  params.samplerInitMaxNegNum = options.sampler_init_max_neg_num;
  params.samplerSearchWinSize = static_cast<float>(options.sampler_search_win_size);
  params.samplerTrackInRadius = static_cast<float>(options.sampler_track_in_radius);
  params.samplerTrackMaxPosNum = options.sampler_track_max_pos_num;
  params.samplerTrackMaxNegNum = options.sampler_track_max_neg_num;
  params.featureSetNumFeatures = options.feature_set_num_features;
  return std::make_unique<ModernTracker>(
      name, [params] { return cv::Ptr<cv::Tracker>(cv::TrackerMIL::create(params)); });
}

std::unique_ptr<Tracker> CreateTldTracker(const TldOptions& options,
                                          const std::string& name) {
  RequireValid(options, name);
  return std::make_unique<LegacyTracker>(name, [] {
    return cv::Ptr<cv::legacy::Tracker>(cv::legacy::TrackerTLD::create());
  });
}

std::unique_ptr<Tracker> CreateBoostingTracker(const BoostingOptions& options,
                                               const std::string& name) {
  RequireValid(options, name);
  cv::legacy::TrackerBoosting::Params params;
  params.numClassifiers = options.num_classifiers;
  params.samplerOverlap = static_cast<float>(options.sampler_overlap);
  params.samplerSearchFactor = static_cast<float>(options.sampler_search_factor);
  params.iterationInit = options.iteration_init;
  params.featureSetNumFeatures = options.feature_set_num_features;
  return std::make_unique<LegacyTracker>(name, [params] {
    return cv::Ptr<cv::legacy::Tracker>(cv::legacy::TrackerBoosting::create(params));
  });
}

std::unique_ptr<Tracker> CreateMedianFlowTracker(const MedianFlowOptions& options,
                                                 const std::string& name) {
  RequireValid(options, name);
  cv::legacy::TrackerMedianFlow::Params params;
  params.pointsInGrid = options.points_in_grid;
  params.winSize = cv::Size(options.win_size, options.win_size);
  params.maxLevel = options.max_level;
  params.termCriteria = cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                         options.term_max_count,
                                         options.term_epsilon);
  params.winSizeNCC = cv::Size(options.win_size_ncc, options.win_size_ncc);
  params.maxMedianLengthOfDisplacementDifference =
      options.max_median_length_of_displacement_difference;
  return std::make_unique<LegacyTracker>(name, [params] {
    return cv::Ptr<cv::legacy::Tracker>(cv::legacy::TrackerMedianFlow::create(params));
  });
}

std::unique_ptr<Tracker> CreateMosseTracker(const MosseOptions& options,
                                            const std::string& name) {
  RequireValid(options, name);
  return std::make_unique<LegacyTracker>(name, [] {
    return cv::Ptr<cv::legacy::Tracker>(cv::legacy::TrackerMOSSE::create());
  });
}

}  // namespace rgbd::tracking
