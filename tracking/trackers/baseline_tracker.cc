#include "tracking/trackers/baseline_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "tracking/core/stage_profile.h"
#include "tracking/core/text_io.h"

namespace rgbd::tracking {
namespace {

cv::Rect ToRect(const Box& box) {
  const int x0 = static_cast<int>(std::floor(box.x));
  const int y0 = static_cast<int>(std::floor(box.y));
  return cv::Rect(x0,
                  y0,
                  static_cast<int>(std::ceil(box.Right())) - x0,
                  static_cast<int>(std::ceil(box.Bottom())) - y0);
}

Box Shifted(const Box& box, const cv::Point2d& by) {
  return Box{box.x + by.x, box.y + by.y, box.w, box.h};
}

Box Grown(const Box& box, double margin) {
  return Box{box.x - margin, box.y - margin, box.w + 2 * margin, box.h + 2 * margin};
}

cv::Mat Grey(const cv::Mat& color) {
  const ScopedStage stage(Stage::kGrey);
  cv::Mat grey;
  cv::cvtColor(color, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

// A depth within this many of the occluder's sigmas is the occluder's.
constexpr double kOccluderSigmas = 2.5;

}  // namespace

bool BaselineOptions::Check() const {
  if (!detector.Check() || !flow.Check() || !depth.Check()) return false;
  if (scales.empty()) return false;
  for (double s : scales) {
    if (!(s > 0.0)) return false;
  }
  const auto unit = [](double v) { return v >= 0.0 && v <= 1.0; };
  return alpha >= 0.0 && search_factor >= 1.0 && unit(velocity_rate) && speed_search_margin >= 0.0 &&
         unit(min_valid_depth) && unit(min_flow_confidence) &&
         unit(update_min_confidence) && unit(follow_depth_min_confidence) && depth_velocity_gain >= 0.0 &&
         depth_velocity_gain <= 1.0 && unit(depth_velocity_decay) && update_interval >= 1 &&
         unit(update_anchor_min_confidence) && unit(occlusion_enter) &&
         unit(occlusion_max_confidence) && unit(lost_confidence) && recover_min_area >= 0.0 &&
         recover_sure_confidence >= recover_min_confidence &&
         unit(visible_part_candidate_confidence) &&
         min_agreement_share > 0.0 && min_agreement_share <= 1.0 &&
         unit(recover_max_occluder_overlap) && unit(recover_min_confidence) &&
         recovery_search_factor >= 1.0 && recovery_search_growth >= 0.0 &&
         max_recovery_search_factor >= recovery_search_factor &&
         occluded_search_growth >= 0.0 && max_occluded_search_factor >= recovery_search_factor &&
         max_correction_aspect_change >= 1.0;
}

BaselineOptions BaselineVariant(const std::string& name) {
  const std::string key = ToLower(name);
  BaselineOptions options;
  if (key == "rgb") {
    options.use_depth_features = false;
    options.handle_occlusion = false;
  } else if (key == "rgbd") {
    options.handle_occlusion = false;
  } else if (key == "rgbocc") {
    options.use_depth_features = false;
  } else if (key != "rgbdocc") {
    throw std::invalid_argument("unknown baseline variant \"" + name +
                                "\" (known: rgb, rgbd, rgbocc, rgbdocc)");
  }
  return options;
}

BaselineTracker::BaselineTracker(const BaselineOptions& options, std::string name)
    : options_(options), name_(std::move(name)) {
  if (!options_.Check()) throw std::invalid_argument("BaselineTracker: invalid options");
  options_.detector.hog.use_depth = options_.use_depth_features;
}

bool BaselineTracker::HasDepth(const RgbdFrame& frame) const {
  return !frame.depth.empty() && frame.depth.type() == CV_16UC1 &&
         frame.depth.size() == frame.color.size();
}

Box BaselineTracker::CheckedBox(const RgbdFrame& frame, const Box& box, const char* caller) const {
  const std::string where = std::string("BaselineTracker::") + caller + ": ";
  if (frame.color.empty() || frame.color.type() != CV_8UC3) {
    throw std::invalid_argument(where + "the colour image must be CV_8UC3");
  }
  if (!box.IsValid()) throw std::invalid_argument(where + "invalid box");
  const MaybeBox clipped = ClipToImage(box, frame.color.cols, frame.color.rows);
  if (!clipped || clipped->w < 4 || clipped->h < 4) {
    throw std::invalid_argument(where + "box " + ToString(box) + " is (nearly) outside the image");
  }
  return *clipped;
}

void BaselineTracker::Init(const RgbdFrame& frame, const Box& box) {
  const Box clipped = CheckedBox(frame, box, "Init");
  width_ = frame.color.cols;
  height_ = frame.color.rows;
  box_ = clipped;
  StartFrom(frame, options_.use_depth_model && HasDepth(frame)
                       ? FitTargetDepth(frame.depth, box_, options_.depth)
                       : DepthGaussian{});
  // A target the sensor barely reads (black, shiny, out of range; StartFrom
  // set sparse_depth_) gets no depth HOG: it would be noise.
  SvmDetectorOptions detector_options = options_.detector;
  detector_options.hog.use_depth = options_.use_depth_features && HasDepth(frame) && !sparse_depth_;
  detector_ = SvmDetector(detector_options);
  detector_.Train(frame, clipped);
  anchor_ = detector_.ModelCopy();
  depth_velocity_mm_ = 0.0;
  updates_ = 0;
  initialised_ = true;
}

// calibrate_extent: the share of the start box the tightened box must
// keep, and the most it may grow past it.
constexpr double kExtentCoverage = 0.9;
constexpr double kExtentMaxGrowth = 1.2;

void BaselineTracker::StartFrom(const RgbdFrame& frame, const DepthGaussian& target) {
  target_area_ = box_.Area();
  state_ = BaselineState{};
  state_.target = target;
  SetReference();
  state_.model_box = box_;
  state_.detector_confidence = 1.0;
  state_.flow_confidence = 1.0;
  occluded_frames_ = 0;
  weak_frames_ = 0;
  velocity_ = cv::Point2d();
  sparse_depth_ = HasDepth(frame) && !DepthReadable(frame, ScaledAboutCenter(box_, 0.5));
  previous_gray_ = Grey(frame.color);
  extent_sigma_mm_ = target.IsValid() ? target.sigma_mm : 0.0;
  // A target mostly hidden in the box it starts from (a person behind a
  // cabinet) agrees with its depth in little of any box around it.
  min_agreement_ = options_.depth.min_agreement;
  if (target.IsValid() && HasDepth(frame)) {
    min_agreement_ = std::min(
        min_agreement_,
        options_.min_agreement_share *
            DepthAgreement(frame.depth, box_, target, options_.depth.agree_sigmas));
  }
  if (options_.calibrate_extent && target.IsValid() && HasDepth(frame) &&
      OcclusionLikelihood(frame.depth, box_, target, options_.depth.max_samples) <=
          options_.occlusion_enter) {
    // The depth spread the reported box keeps: the least multiple of the
    // target's sigma whose tightening of the start box keeps most of it
    // (a target deep in depth, an animal facing the camera, spans more
    // than its nearest mode). Not for a target with a nearer surface over
    // its box (O_i above occlusion_enter: a person mostly behind a cabinet,
    // where a wider spread would take the cabinet), nor beyond the spread
    // at which the tightened box outgrows the start box (it takes the
    // background).
    DepthModelOptions depth_options = options_.depth;
    depth_options.min_agreement = min_agreement_;
    for (double k : {1.0, 1.5, 2.0, 3.0, 4.0}) {
      DepthGaussian extent = target;
      extent.sigma_mm = k * target.sigma_mm;
      const MaybeBox tight = TightenToDepth(frame.depth, box_, extent, depth_options,
                                            options_.tighten_context, options_.tighten_min_fill);
      if (tight && tight->Area() > kExtentMaxGrowth * box_.Area()) break;
      extent_sigma_mm_ = extent.sigma_mm;
      if (tight && IntersectionArea(*tight, box_) >= kExtentCoverage * box_.Area()) break;
    }
  }
}

bool BaselineTracker::Correct(const RgbdFrame& frame, const MaybeBox& box) {
  if (!initialised_ || frame.color.cols != width_ || frame.color.rows != height_) {
    // Nothing learnt that fits this frame: a box starts afresh.
    if (!box) return false;
    Init(frame, *box);
    return true;
  }
  if (!box) {
    // Told the target is hidden or gone: search for it from its last box.
    // Without occlusion handling (or a depth model) there is no search
    // state, and it would only propose the background: give up.
    if (state_.occluded) return true;
    if (!options_.handle_occlusion || !HasDepth(frame) || !state_.target.IsValid()) return false;
    EnterOcclusion(frame, box_);
    previous_gray_ = Grey(frame.color);
    return true;
  }
  const Box clipped = CheckedBox(frame, *box, "Correct");
  if (state_.occluded && clipped.Area() < options_.recover_min_area * target_area_) {
    // A sliver of a target that is still mostly hidden: the models stay
    // those of the whole target, and the search goes on.
    previous_gray_ = Grey(frame.color);
    return true;
  }
  // The drawn box is the minimal box around the visible target: its depth
  // is the surface touching the box's sides, not the box's nearest big mode
  // (the wall behind a person, the crate in front of an animal), and all of
  // it (an arm swung behind the body is still the target).
  DepthGaussian target = state_.target;
  if (options_.use_depth_model && HasDepth(frame)) {
    target = FitVisibleTargetDepth(frame.depth, clipped, options_.depth, /*whole_surface=*/true);
    depth_velocity_mm_ = 0.0;
  }
  // The tracked box keeps the template's shape (the detector's windows
  // have it) at the corrected box's centre and area, unless the shape
  // changed too much for the SVM.
  const double aspect = box_.w / box_.h;
  const double corrected = clipped.w / clipped.h;
  const double change = std::max(aspect / corrected, corrected / aspect);
  if (change > options_.max_correction_aspect_change) {
    detector_.Train(frame, clipped);
    box_ = clipped;
  } else {
    const double area = clipped.Area();
    const double w = std::sqrt(area * aspect), h = std::sqrt(area / aspect);
    box_ = Box{clipped.CenterX() - 0.5 * w, clipped.CenterY() - 0.5 * h, w, h};
    const MaybeBox inside = ClipToImage(box_, width_, height_);
    if (inside && inside->w >= 4 && inside->h >= 4) detector_.Update(frame, *inside);
  }
  anchor_ = detector_.ModelCopy();
  StartFrom(frame, target);
  return true;
}

TrackResult BaselineTracker::Update(const RgbdFrame& frame) {
  if (!initialised_) throw std::logic_error("BaselineTracker::Update before Init");
  if (frame.color.cols != width_ || frame.color.rows != height_ ||
      frame.color.type() != CV_8UC3) {
    throw std::invalid_argument("BaselineTracker::Update: frame " + std::to_string(frame.index) +
                                " differs in size or type from the first");
  }
  cv::Mat gray = Grey(frame.color);
  recovery_candidates_.clear();
  TrackResult result =
      state_.occluded ? SearchWhileOccluded(frame, gray) : Track(frame, gray);
  previous_gray_ = std::move(gray);
  state_.model_box = box_;
  return result;
}

TrackResult BaselineTracker::Output(const Box& box, double confidence) const {
  TrackResult result;
  result.box = ClipToImage(box, width_, height_);
  result.confidence = result.box ? std::clamp(confidence, 0.0, 1.0) : 0.0;
  return result;
}

TrackResult BaselineTracker::Track(const RgbdFrame& frame, const cv::Mat& gray) {
  const bool depth_model =
      options_.use_depth_model && HasDepth(frame) && state_.target.IsValid();
  // The prediction step of the depth's alpha-beta filter.
  if (depth_model) state_.target.mean_mm += depth_velocity_mm_;
  const FlowResult flow = TrackBoxByFlow(previous_gray_, gray, box_, options_.flow);
  state_.flow_confidence = flow.confidence;
  const bool flow_ok = flow.box && flow.confidence >= options_.min_flow_confidence;
  // Without the flow the target keeps its speed.
  const Box predicted = flow_ok ? *flow.box : Shifted(box_, velocity_);
  const double speed = std::hypot(velocity_.x, velocity_.y);

  // Detections near the prediction, then the flow's own box, fused.
  const cv::Rect image(0, 0, width_, height_);
  const cv::Rect region =
      ToRect(Grown(ScaledAboutCenter(predicted, options_.search_factor),
                   options_.speed_search_margin * speed)) &
      image;
  std::vector<Candidate> candidates;
  for (const Detection& d : detector_.Detect(frame, region, options_.scales)) {
    const double r = flow_ok ? Iou(*flow.box, d.box) : 0.0;
    candidates.push_back({d.box, d.confidence, d.confidence + options_.alpha * flow.confidence * r});
  }
  if (flow_ok) {
    const double cd = detector_.Confidence(detector_.Score(frame, *flow.box));
    candidates.push_back({*flow.box, cd, cd + options_.alpha * flow.confidence});
  }
  // A weak best detection: the target may have moved away from the flow's
  // box; search wider, more so the longer it lasts.
  double best_detector = 0.0;
  for (const Candidate& c : candidates) best_detector = std::max(best_detector, c.detector);
  if (best_detector < options_.redetect_confidence) {
    ++weak_frames_;
    const double factor = std::min(options_.max_recovery_search_factor,
                                   options_.recovery_search_factor +
                                       options_.recovery_search_growth * weak_frames_);
    const cv::Rect wide =
        ToRect(Grown(ScaledAboutCenter(predicted, factor), options_.speed_search_margin * speed)) &
        image;
    for (const Detection& d : detector_.Detect(frame, wide, options_.scales)) {
      candidates.push_back({d.box, d.confidence, d.confidence});
    }
  } else {
    weak_frames_ = 0;
  }
  // The depth model drops the candidates far from the target's depth.
  // Where the sensor barely reads the target, missing depth is no
  // evidence of an occluder: no occlusion state.
  const bool occlusion = options_.handle_occlusion && depth_model && !sparse_depth_;
  if (depth_model) {
    const ScopedStage stage(Stage::kDepthModel);
    candidates.erase(std::remove_if(candidates.begin(),
                                    candidates.end(),
                                    [&](const Candidate& c) {
                                      return DepthAgreement(frame.depth,
                                                            c.box,
                                                            state_.target,
                                                            options_.depth.agree_sigmas) <
                                             min_agreement_;
                                    }),
                     candidates.end());
  }
  state_.num_candidates = static_cast<int>(candidates.size());
  if (candidates.empty()) {
    state_.detector_confidence = 0.0;
    if (occlusion) {
      EnterOcclusion(frame, predicted);
      state_.outcome = BaselineState::Outcome::kNoCandidate;
      return WhileOccluded(frame);
    }
    box_ = predicted;
    depth_velocity_mm_ *= options_.depth_velocity_decay;
    const double c = options_.alpha * flow.confidence / (1.0 + options_.alpha);
    state_.outcome = c < options_.lost_confidence ? BaselineState::Outcome::kLost
                                                  : BaselineState::Outcome::kTracked;
    if (c < options_.lost_confidence) return TrackResult{std::nullopt, c};
    return Output(box_, c);
  }
  const Candidate best = *std::max_element(
      candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.fused < b.fused;
      });
  Box chosen = best.box;
  // The target's depth follows it before O_i is measured, so that a target
  // coming towards the camera is not its own occluder (an occluder is a
  // separate mode in front, which FitDepthNear does not take).
  DepthGaussian followed = state_.target;
  state_.occlusion_likelihood = 0.0;
  if (depth_model) {
    const ScopedStage stage(Stage::kDepthModel);
    chosen = RecentreOnDepth(frame.depth, chosen, state_.target, options_.depth);
    if (!ClipToImage(chosen, width_, height_)) chosen = predicted;
    followed = BlendDepth(state_.target,
                          FitDepthNear(frame.depth, chosen, state_.target, options_.depth),
                          options_.depth.learning_rate);
    state_.occlusion_likelihood = OcclusionLikelihood(frame.depth, chosen, followed);
  } else if (!ClipToImage(chosen, width_, height_)) {
    chosen = predicted;
  }
  state_.detector_confidence = best.detector;

  if (occlusion && best.detector < options_.occlusion_max_confidence) {
    // An unsure detector may have jumped off a target that is being
    // covered: the occluder shows at the target's last box.
    const double at_last = [&] {
      const ScopedStage stage(Stage::kDepthModel);
      return OcclusionLikelihood(frame.depth, box_, state_.target);
    }();
    if (std::max(state_.occlusion_likelihood, at_last) > options_.occlusion_enter) {
      state_.occlusion_likelihood = std::max(state_.occlusion_likelihood, at_last);
      EnterOcclusion(frame, at_last > state_.occlusion_likelihood ? box_ : chosen);
      state_.outcome = BaselineState::Outcome::kCovered;
      return WhileOccluded(frame);
    }
  }
  const double r = options_.velocity_rate;
  velocity_ = (1 - r) * velocity_ +
              r * cv::Point2d(chosen.CenterX() - box_.CenterX(), chosen.CenterY() - box_.CenterY());
  box_ = chosen;
  const Box reported = Reported(frame, box_);
  if (options_.adapt_box) {
    const double a = options_.adapt_rate;
    box_ = Box{(1 - a) * box_.x + a * reported.x, (1 - a) * box_.y + a * reported.y,
               (1 - a) * box_.w + a * reported.w, (1 - a) * box_.h + a * reported.h};
  }
  const double confidence = best.fused / (1.0 + options_.alpha);
  if (depth_model && best.detector >= options_.follow_depth_min_confidence &&
      state_.occlusion_likelihood < options_.occlusion_enter) {
    depth_velocity_mm_ += options_.depth_velocity_gain * (followed.mean_mm - state_.target.mean_mm);
    state_.target = followed;
  } else {
    depth_velocity_mm_ *= options_.depth_velocity_decay;
  }
  if (best.detector >= options_.update_min_confidence &&
      state_.occlusion_likelihood < options_.occlusion_enter) {
    UpdateModels(frame, followed);
  }
  state_.outcome = confidence < options_.lost_confidence ? BaselineState::Outcome::kLost
                                                         : BaselineState::Outcome::kTracked;
  if (confidence < options_.lost_confidence) return TrackResult{std::nullopt, confidence};
  return Output(reported, confidence);
}

Box BaselineTracker::Reported(const RgbdFrame& frame, const Box& box) const {
  if (!options_.tighten_output || !options_.use_depth_model || !HasDepth(frame) ||
      !state_.target.IsValid()) {
    return box;
  }
  const ScopedStage stage(Stage::kTighten);
  DepthModelOptions depth_options = options_.depth;
  depth_options.min_agreement = min_agreement_;
  // Following the depth narrows the Gaussian to the target's nearest
  // part; the reported box keeps the depth extent the target started with.
  DepthGaussian extent = state_.target;
  extent.sigma_mm = std::max(extent.sigma_mm, extent_sigma_mm_);
  const MaybeBox tight = TightenToDepth(
      frame.depth, box, extent, depth_options, options_.tighten_context,
      options_.tighten_min_fill);
  if (!tight || Iou(*tight, box) < 0.3) return box;
  return *tight;
}

void BaselineTracker::UpdateModels(const RgbdFrame& frame, const DepthGaussian& followed) {
  if (options_.use_depth_model && HasDepth(frame) && state_.target.IsValid()) {
    state_.target = followed;
    if (options_.scale_from_depth && reference_depth_mm_ > 0.0) {
      // The size a rigid target would have at its new depth pulls the box's
      // size (the detector and the flow already follow the size; this keeps
      // their small errors from adding up).
      const double expected = reference_depth_mm_ / state_.target.mean_mm;
      const double k = options_.depth_scale_rate;
      const double w = (1 - k) * box_.w + k * reference_size_.width * expected;
      const double h = (1 - k) * box_.h + k * reference_size_.height * expected;
      box_ = Box{box_.CenterX() - 0.5 * w, box_.CenterY() - 0.5 * h, w, h};
    }
  }
  target_area_ = box_.Area();
  // Hard negative mining is the costly part; a clean view (little in front
  // of the target) every update_interval frames is enough.
  if (++updates_ % options_.update_interval != 0) return;
  if (state_.occlusion_likelihood > 0.5 * options_.occlusion_enter) return;
  const MaybeBox inside = ClipToImage(box_, width_, height_);
  if (!inside || inside->w < 4 || inside->h < 4) return;
  if (options_.update_anchor_min_confidence > 0.0 &&
      anchor_.Confidence(anchor_.Score(frame, *inside)) < options_.update_anchor_min_confidence) {
    return;
  }
  detector_.Update(frame, *inside);
}

bool BaselineTracker::DepthReadable(const RgbdFrame& frame, const Box& box) const {
  return ValidDepthFraction(frame.depth, box, options_.depth.max_samples) >=
         options_.min_valid_depth;
}

bool BaselineTracker::IsOccluderDepth(double depth_mm) const {
  const DepthGaussian& o = state_.occluder;
  return std::abs(depth_mm - o.mean_mm) < kOccluderSigmas * o.sigma_mm;
}

void BaselineTracker::EnterOcclusion(const RgbdFrame& frame, const Box& box) {
  state_.occluded = true;
  occluded_frames_ = 0;
  depth_velocity_mm_ = 0.0;
  velocity_ = cv::Point2d();
  const ScopedStage stage(Stage::kDepthModel);
  const Box grown = ScaledAboutCenter(box, 1.5);
  state_.occluder = FitOccluderDepth(frame.depth, grown, state_.target, options_.depth);
  // The occluder's whole extent near the target: the target reappears at
  // its sides.
  state_.occluder_box =
      state_.occluder.IsValid()
          ? TightenToDepth(frame.depth, grown, state_.occluder, options_.depth, 1.5)
          : std::nullopt;
}

std::vector<BaselineTracker::Candidate> BaselineTracker::SegmentationCandidates(
    const RgbdFrame& frame, const cv::Rect& region) const {
  std::vector<Candidate> out;
  if (region.area() == 0) return out;
  const ScopedStage stage(Stage::kSegmentation);
  // A quarter-resolution mask of the pixels at the target's depth and not at
  // the occluder's.
  constexpr int kStep = 4;
  const cv::Mat depth = frame.depth(region);
  const int w = (region.width + kStep - 1) / kStep;
  const int h = (region.height + kStep - 1) / kStep;
  cv::Mat mask(h, w, CV_8UC1, cv::Scalar(0));
  const DepthGaussian& t = state_.target;
  const DepthGaussian& o = state_.occluder;
  const double reach = options_.depth.agree_sigmas * t.sigma_mm;
  for (int y = 0; y < h; ++y) {
    const uint16_t* row = depth.ptr<uint16_t>(y * kStep);
    uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      const double d = row[x * kStep];
      if (d <= 0.0 || std::abs(d - t.mean_mm) > reach) continue;
      if (o.IsValid() && IsOccluderDepth(d)) continue;
      m[x] = 255;
    }
  }
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::Mat::ones(3, 3, CV_8UC1));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const double cell = static_cast<double>(kStep) * kStep;
  for (int i = 1; i < n; ++i) {
    const double pixels = stats.at<int>(i, cv::CC_STAT_AREA) * cell;
    const Box box{region.x + static_cast<double>(stats.at<int>(i, cv::CC_STAT_LEFT)) * kStep,
                  region.y + static_cast<double>(stats.at<int>(i, cv::CC_STAT_TOP)) * kStep,
                  static_cast<double>(stats.at<int>(i, cv::CC_STAT_WIDTH)) * kStep,
                  static_cast<double>(stats.at<int>(i, cv::CC_STAT_HEIGHT)) * kStep};
    if (pixels < options_.recover_min_area * target_area_ || box.Area() > 3.0 * target_area_) {
      continue;
    }
    out.push_back({box, 0.0, 0.0});
  }
  return out;
}

TrackResult BaselineTracker::SearchWhileOccluded(const RgbdFrame& frame, const cv::Mat& gray) {
  ++occluded_frames_;
  const bool depth = HasDepth(frame);
  // The occluder moves with its flow; its depth model follows it.
  if (state_.occluder_box) {
    const FlowResult flow =
        TrackBoxByFlow(previous_gray_, gray, *state_.occluder_box, options_.flow);
    if (flow.box) state_.occluder_box = ClipToImage(*flow.box, width_, height_);
    if (state_.occluder_box && depth && state_.occluder.IsValid()) {
      state_.occluder = BlendDepth(
          state_.occluder,
          FitDepthNear(frame.depth, *state_.occluder_box, state_.occluder, options_.depth),
          options_.depth.learning_rate);
    }
  }
  const double factor = std::min(options_.max_occluded_search_factor,
                                 options_.recovery_search_factor +
                                     options_.occluded_search_growth * occluded_frames_);
  const cv::Rect image(0, 0, width_, height_);
  cv::Rect region = ToRect(ScaledAboutCenter(box_, factor));
  if (state_.occluder_box) {
    region |= ToRect(Box{state_.occluder_box->x - box_.w,
                         state_.occluder_box->y - box_.h,
                         state_.occluder_box->w + 2 * box_.w,
                         state_.occluder_box->h + 2 * box_.h});
  }
  region &= image;

  std::vector<Candidate> candidates;
  for (const Detection& d : detector_.Detect(frame, region, {0.9, 1.0, 1.1})) {
    candidates.push_back({d.box, d.confidence, d.confidence});
  }
  const size_t num_detections = candidates.size();
  if (depth && state_.target.IsValid()) {
    for (Candidate c : SegmentationCandidates(frame, region)) {
      c.detector = detector_.Confidence(detector_.Score(frame, c.box));
      c.fused = c.detector;
      candidates.push_back(c);
    }
  }
  state_.num_candidates = static_cast<int>(candidates.size());

  // The recovery test of section 2.2.
  const Candidate* recovered = nullptr;
  const Candidate* hint = nullptr;
  DepthGaussian recovered_depth;
  double recovered_score = 0.0;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    // The hand-set test rejects a weak detection before its depth is fitted.
    if (!options_.learned_recovery && !record_recovery_candidates_ &&
        c.detector < (options_.visible_part_follows_candidates
                          ? std::min(options_.recover_min_confidence,
                                     options_.visible_part_candidate_confidence)
                          : options_.recover_min_confidence)) {
      continue;
    }
    DepthGaussian own;
    const RecoveryEvidence e = Evidence(frame, c, i >= num_detections, &own);
    if (record_recovery_candidates_) recovery_candidates_.push_back({c.box, e});
    if (options_.learned_recovery) {
      const double p = options_.recovery_model.Probability(e);
      if (p < options_.recover_min_probability || (recovered && p <= recovered_score)) continue;
      recovered = &c;
      recovered_depth = own;
      recovered_score = p;
      continue;
    }
    // The candidate around which the visible part is sought if none recovers.
    if (options_.visible_part_follows_candidates &&
        e.detector >= options_.visible_part_candidate_confidence && AtTargetsOwnDepth(options_, e) &&
        (!hint || c.detector > hint->detector)) {
      hint = &c;
    }
    if (!PassesRecoveryTest(e)) continue;
    if (!recovered || c.detector > recovered->detector) {
      recovered = &c;
      recovered_depth = own;
    }
  }
  if (!recovered) {
    state_.detector_confidence = 0.0;
    state_.outcome = BaselineState::Outcome::kOccluded;
    return WhileOccluded(frame, hint ? &hint->box : nullptr);
  }
  state_.occluded = false;
  state_.outcome = BaselineState::Outcome::kRecovered;
  state_.occluder = DepthGaussian{};
  state_.occluder_box.reset();
  state_.detector_confidence = recovered->detector;
  box_ = recovered->box;
  if (recovered_depth.IsValid()) state_.target = recovered_depth;
  SetReference();
  if (depth && state_.target.IsValid()) {
    state_.occlusion_likelihood = OcclusionLikelihood(frame.depth, box_, state_.target);
  }
  return Output(Reported(frame, box_), recovered->detector);
}

RecoveryEvidence BaselineTracker::Evidence(const RgbdFrame& frame,
                                           const Candidate& c,
                                           bool segmentation,
                                           DepthGaussian* own) const {
  const ScopedStage stage(Stage::kRecovery);
  RecoveryEvidence e;
  e.detector = c.detector;
  e.segmentation = segmentation;
  const double target_area = std::max(target_area_, 1.0);
  e.distance = std::hypot(c.box.CenterX() - box_.CenterX(), c.box.CenterY() - box_.CenterY()) /
               std::sqrt(target_area);
  if (state_.occluder_box) {
    e.occluder_overlap = IntersectionArea(c.box, *state_.occluder_box) / c.box.Area();
  }
  double visible = c.box.Area();
  if (HasDepth(frame) && state_.target.IsValid()) {
    // FitTargetDepthPast is FitTargetDepth when there is no occluder model.
    *own = options_.recover_depth_past_occluder
               ? FitTargetDepthPast(frame.depth, c.box, state_.occluder, kOccluderSigmas,
                                    options_.depth)
               : FitTargetDepth(frame.depth, c.box, options_.depth);
    e.depth_valid = own->IsValid();
    if (e.depth_valid) {
      const DepthGaussian& t = state_.target;
      e.target_z = std::abs(own->mean_mm - t.mean_mm) / t.sigma_mm;
      e.depth_change = std::abs(own->mean_mm - t.mean_mm) / t.mean_mm;
      e.at_occluder = state_.occluder.IsValid() && IsOccluderDepth(own->mean_mm);
      if (state_.occluder.IsValid()) {
        e.occluder_z = std::abs(own->mean_mm - state_.occluder.mean_mm) / state_.occluder.sigma_mm;
      }
      visible = c.box.Area() * own->weight;
    }
    e.checked_depth = true;
  }
  e.visible_share = visible / target_area;
  return e;
}

bool BaselineTracker::PassesRecoveryTest(const RecoveryEvidence& e) const {
  return PassesHandSetRecoveryTest(options_, e);
}

bool AtTargetsOwnDepth(const BaselineOptions& options, const RecoveryEvidence& e) {
  return e.checked_depth && e.depth_valid && !e.at_occluder &&
         e.depth_change < options.recover_overlap_waiver_depth_change;
}

bool PassesHandSetRecoveryTest(const BaselineOptions& options, const RecoveryEvidence& e) {
  if (e.detector < options.recover_min_confidence) return false;
  // The candidate's own depth: the target may have moved in depth while
  // hidden, but it is not the occluder.
  if (e.checked_depth && (!e.depth_valid || e.depth_change > 0.35 || e.at_occluder)) return false;
  // At the target's own depth: not the occluder, whatever its overlap with
  // the occluder's (loose) box.
  const bool own_depth = AtTargetsOwnDepth(options, e);
  // A sure detection there is the target coming out from behind the
  // occluder, however little of it shows yet.
  constexpr double kMinSureShare = 0.1;
  if (own_depth && e.detector >= options.recover_sure_confidence &&
      e.visible_share >= kMinSureShare) {
    return true;
  }
  if (e.visible_share < options.recover_min_area) return false;
  return own_depth || e.occluder_overlap <= options.recover_max_occluder_overlap;
}

TrackResult BaselineTracker::WhileOccluded(const RgbdFrame& frame, const Box* around) const {
  if (options_.report_visible_part && HasDepth(frame) && state_.target.IsValid()) {
    // A low confidence: depth alone found it, the detector did not.
    constexpr double kVisiblePartConfidence = 0.1;
    if (const MaybeBox part = VisiblePart(frame, around ? *around : box_)) {
      return Output(*part, kVisiblePartConfidence);
    }
  }
  return TrackResult{std::nullopt, 0.0};
}

MaybeBox BaselineTracker::VisiblePart(const RgbdFrame& frame, const Box& around) const {
  const ScopedStage stage(Stage::kTighten);
  DepthModelOptions depth_options = options_.depth;
  depth_options.min_agreement = options_.visible_part_min_agreement;
  DepthGaussian extent = state_.target;
  extent.sigma_mm = std::max(extent.sigma_mm, extent_sigma_mm_);
  // An occluder close behind the target's depth would read as the target.
  if (state_.occluder.IsValid() &&
      std::abs(state_.occluder.mean_mm - extent.mean_mm) <
          options_.depth.agree_sigmas * extent.sigma_mm) {
    return std::nullopt;
  }
  const MaybeBox part = TightenToDepth(frame.depth, around, extent, depth_options,
                                       options_.tighten_context, options_.tighten_min_fill);
  if (!part) return std::nullopt;
  if (state_.occluder_box && IntersectionArea(*part, *state_.occluder_box) > 0.9 * part->Area()) {
    return std::nullopt;  // all of it under the occluder: its edge, not the target
  }
  return part;
}

const char* OutcomeName(BaselineState::Outcome outcome) {
  switch (outcome) {
    case BaselineState::Outcome::kStarted:
      return "started";
    case BaselineState::Outcome::kTracked:
      return "tracked";
    case BaselineState::Outcome::kLost:
      return "lost";
    case BaselineState::Outcome::kNoCandidate:
      return "no_candidate";
    case BaselineState::Outcome::kCovered:
      return "covered";
    case BaselineState::Outcome::kOccluded:
      return "occluded";
    case BaselineState::Outcome::kRecovered:
      return "recovered";
  }
  return "?";
}

std::vector<Tracker::TraceField> BaselineTracker::Trace() const {
  const auto number = [](double v) { return FormatNumber(v); };
  const auto depth = [&](const DepthGaussian& g, bool sigma) {
    return number(g.IsValid() ? (sigma ? g.sigma_mm : g.mean_mm) : 0.0);
  };
  const BaselineState& s = state_;
  const Box& m = s.model_box ? *s.model_box : box_;
  return {{"outcome", OutcomeName(s.outcome)},
          {"occluded", s.occluded ? "1" : "0"},
          {"occlusion", number(s.occlusion_likelihood)},
          {"detector", number(s.detector_confidence)},
          {"flow", number(s.flow_confidence)},
          {"candidates", std::to_string(s.num_candidates)},
          {"target_mm", depth(s.target, false)},
          {"target_sigma_mm", depth(s.target, true)},
          {"occluder_mm", depth(s.occluder, false)},
          {"occluder_sigma_mm", depth(s.occluder, true)},
          {"model_x", number(m.x)},
          {"model_y", number(m.y)},
          {"model_w", number(m.w)},
          {"model_h", number(m.h)}};
}

void BaselineTracker::SetReference() {
  reference_size_ = cv::Size2d(box_.w, box_.h);
  reference_depth_mm_ = state_.target.IsValid() ? state_.target.mean_mm : 0.0;
}

std::unique_ptr<Tracker> CreateBaselineTracker(const std::string& variant) {
  return std::make_unique<BaselineTracker>(BaselineVariant(variant), ToLower(variant));
}

}  // namespace rgbd::tracking
