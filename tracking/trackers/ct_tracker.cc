#include "tracking/trackers/ct_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace rgbd::tracking {
namespace {

// Floor of the class conditionals' deviations: a feature that is constant
// over the samples (a flat region) would otherwise divide by zero.
constexpr double kMinSigma = 1e-3;

// Mean and (population) standard deviation of column `i` of `samples`
// (one row of features per sample).
std::pair<double, double> ColumnStats(const std::vector<double>& samples, int count,
                                      int num_features, int i) {
  double sum = 0.0;
  for (int s = 0; s < count; ++s) sum += samples[s * num_features + i];
  const double mean = sum / count;
  double squares = 0.0;
  for (int s = 0; s < count; ++s) {
    const double d = samples[s * num_features + i] - mean;
    squares += d * d;
  }
  return {mean, std::sqrt(squares / count)};
}

}  // namespace

bool CtOptions::Check() const {
  return num_features > 0 && min_rects >= 1 && min_rects <= max_rects &&
         positive_radius > 0.0 && positive_radius <= negative_inner_radius &&
         negative_inner_radius < negative_outer_radius && max_negatives > 0 &&
         search_radius > 0.0 && search_step > 0 && learning_rate >= 0.0 &&
         learning_rate < 1.0 && confidence_scale > 0.0 && std::isfinite(positive_radius) &&
         std::isfinite(negative_outer_radius) && std::isfinite(search_radius) &&
         std::isfinite(confidence_scale);
}

CtTracker::CtTracker(const CtOptions& options, std::string name)
    : options_(options), name_(std::move(name)) {
  if (!options_.Check()) throw std::invalid_argument(name_ + ": invalid options");
}

void CtTracker::CheckColor(const RgbdFrame& frame, const char* where) const {
  if (frame.color.empty() || frame.color.type() != CV_8UC3) {
    throw std::invalid_argument(name_ + ": " + where +
                                " needs a CV_8UC3 (BGR) colour image");
  }
}

cv::Mat CtTracker::Integral(const RgbdFrame& frame) const {
  cv::Mat grey;
  cv::cvtColor(frame.color, grey, cv::COLOR_BGR2GRAY);
  cv::Mat integral;
  // Doubles: int32 sums overflow beyond about 8 megapixels of white.
  cv::integral(grey, integral, CV_64F);
  return integral;
}

void CtTracker::Init(const RgbdFrame& frame, const Box& box) {
  CheckColor(frame, "Init");
  if (!box.IsValid()) {
    throw std::invalid_argument(name_ + ": invalid init box " + ToString(box));
  }
  const int width = frame.color.cols;
  const int height = frame.color.rows;
  const MaybeBox clipped = ClipToImage(box, width, height);
  if (!clipped) {
    throw std::invalid_argument(name_ + ": init box " + ToString(box) + " is outside the " +
                                std::to_string(width) + "x" + std::to_string(height) +
                                " image");
  }
  // Integer corners, at least one pixel, inside the image.
  const int x0 = std::clamp(static_cast<int>(std::lround(clipped->x)), 0, width - 1);
  const int y0 = std::clamp(static_cast<int>(std::lround(clipped->y)), 0, height - 1);
  const int x1 = std::clamp(static_cast<int>(std::lround(clipped->Right())), x0 + 1, width);
  const int y1 = std::clamp(static_cast<int>(std::lround(clipped->Bottom())), y0 + 1, height);
  box_ = cv::Rect(x0, y0, x1 - x0, y1 - y0);
  image_size_ = frame.color.size();

  // The measurement matrix, drawn in box-relative coordinates as in the
  // authors' code: a corner anywhere in the box, a size up to the far edge.
  rng_.seed(options_.seed);
  std::uniform_int_distribution<int> count(options_.min_rects, options_.max_rects);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::bernoulli_distribution sign(0.5);
  rects_.assign(options_.num_features, {});
  for (std::vector<CtRect>& feature : rects_) {
    const int k = count(rng_);
    const float magnitude = static_cast<float>(1.0 / std::sqrt(static_cast<double>(k)));
    for (int r = 0; r < k; ++r) {
      const double fx = unit(rng_);
      const double fy = unit(rng_);
      const double fw = (1.0 - fx) * unit(rng_);
      const double fh = (1.0 - fy) * unit(rng_);
      const float weight = sign(rng_) ? magnitude : -magnitude;
      const int x = std::min(static_cast<int>(fx * box_.width), box_.width - 1);
      const int y = std::min(static_cast<int>(fy * box_.height), box_.height - 1);
      const int w = std::clamp(static_cast<int>(std::lround(fw * box_.width)), 1,
                               box_.width - x);
      const int h = std::clamp(static_cast<int>(std::lround(fh * box_.height)), 1,
                               box_.height - y);
      feature.push_back({cv::Rect(x, y, w, h), weight});
    }
  }
  offsets_step_ = 0;
  pos_ = {};
  neg_ = {};
  initialized_ = true;
  Learn(Integral(frame));
}

void CtTracker::PrepareOffsets(size_t step) {
  if (step == offsets_step_) return;
  const int s = static_cast<int>(step);
  offsets_.assign(rects_.size(), {});
  for (size_t i = 0; i < rects_.size(); ++i) {
    for (const CtRect& r : rects_[i]) {
      const cv::Rect& q = r.rect;
      offsets_[i].push_back({q.y * s + q.x,
                             q.y * s + q.x + q.width,
                             (q.y + q.height) * s + q.x,
                             (q.y + q.height) * s + q.x + q.width,
                             r.weight});
    }
  }
  offsets_step_ = step;
}

void CtTracker::ComputeFeatures(const cv::Mat& integral, cv::Point top_left,
                                double* out) const {
  const double* base = integral.ptr<double>(top_left.y) + top_left.x;
  for (size_t i = 0; i < offsets_.size(); ++i) {
    double value = 0.0;
    for (const Offsets& o : offsets_[i]) {
      value += o.weight * (base[o.br] - base[o.tr] - base[o.bl] + base[o.tl]);
    }
    out[i] = value;
  }
}

double CtTracker::Score(const double* v) const {
  // log N(v; mu1, s1) - log N(v; mu0, s0), summed over the features.
  double h = 0.0;
  for (size_t i = 0; i < pos_.mu.size(); ++i) {
    const double dp = (v[i] - pos_.mu[i]) / pos_.sigma[i];
    const double dn = (v[i] - neg_.mu[i]) / neg_.sigma[i];
    h += std::log(neg_.sigma[i] / pos_.sigma[i]) + 0.5 * (dn * dn - dp * dp);
  }
  return h;
}

std::vector<cv::Point> CtTracker::Positions(double inner, double radius, int step) const {
  std::vector<cv::Point> out;
  // A multiple of the step, so that the grid goes through the current corner.
  const int r = static_cast<int>(std::ceil(radius)) / step * step;
  const int max_x = image_size_.width - box_.width;
  const int max_y = image_size_.height - box_.height;
  const double inner2 = inner < 0.0 ? -1.0 : inner * inner;
  const double radius2 = radius * radius;
  for (int dy = -r; dy <= r; dy += step) {
    const int y = box_.y + dy;
    if (y < 0 || y > max_y) continue;
    for (int dx = -r; dx <= r; dx += step) {
      const int x = box_.x + dx;
      if (x < 0 || x > max_x) continue;
      const double d2 = static_cast<double>(dx * dx + dy * dy);
      if (d2 < radius2 && d2 > inner2) out.emplace_back(x, y);
    }
  }
  return out;
}

void CtTracker::Learn(const cv::Mat& integral) {
  PrepareOffsets(integral.step1());
  const int n = options_.num_features;
  std::vector<cv::Point> positives = Positions(-1.0, options_.positive_radius, 1);
  std::vector<cv::Point> negatives = Positions(options_.negative_inner_radius,
                                               options_.negative_outer_radius, 1);
  // A random subset of the annulus (a partial Fisher-Yates shuffle).
  const size_t keep = std::min(negatives.size(), static_cast<size_t>(options_.max_negatives));
  for (size_t i = 0; i < keep; ++i) {
    std::uniform_int_distribution<size_t> pick(i, negatives.size() - 1);
    std::swap(negatives[i], negatives[pick(rng_)]);
  }
  negatives.resize(keep);

  const double lambda = options_.learning_rate;
  std::vector<double> samples;
  const auto update = [&](const std::vector<cv::Point>& corners, ClassModel& model) {
    if (corners.empty()) return;  // none fits in the image: keep the model
    const int count = static_cast<int>(corners.size());
    samples.resize(static_cast<size_t>(count) * n);
    for (int s = 0; s < count; ++s) ComputeFeatures(integral, corners[s], &samples[s * n]);
    if (model.mu.empty()) {
      model.mu.assign(n, 0.0);
      model.sigma.assign(n, 1.0);
    }
    for (int i = 0; i < n; ++i) {
      const auto [mu_new, sigma_new] = ColumnStats(samples, count, n, i);
      double& mu = model.mu[i];
      double& sigma = model.sigma[i];
      if (!model.trained) {
        mu = mu_new;
        sigma = sigma_new;
      } else {
        const double d = mu - mu_new;
        sigma = std::sqrt(lambda * sigma * sigma + (1.0 - lambda) * sigma_new * sigma_new +
                          lambda * (1.0 - lambda) * d * d);
        mu = lambda * mu + (1.0 - lambda) * mu_new;
      }
      sigma = std::max(sigma, kMinSigma);
    }
    model.trained = true;
  };
  update(positives, pos_);
  update(negatives, neg_);
  // A class never seen (a box as large as the image has no negatives) is
  // N(0, 1), so H stays defined.
  for (ClassModel* model : {&pos_, &neg_}) {
    if (model->mu.empty()) {
      model->mu.assign(n, 0.0);
      model->sigma.assign(n, 1.0);
    }
  }
}

TrackResult CtTracker::Update(const RgbdFrame& frame) {
  if (!initialized_) throw std::logic_error(name_ + ": Update before Init");
  CheckColor(frame, "Update");
  if (frame.color.size() != image_size_) {
    // A new image size: keep the box inside the new image.
    image_size_ = frame.color.size();
    box_.width = std::min(box_.width, image_size_.width);
    box_.height = std::min(box_.height, image_size_.height);
    box_.x = std::clamp(box_.x, 0, image_size_.width - box_.width);
    box_.y = std::clamp(box_.y, 0, image_size_.height - box_.height);
  }
  const cv::Mat integral = Integral(frame);
  PrepareOffsets(integral.step1());
  std::vector<cv::Point> candidates =
      Positions(-1.0, options_.search_radius, options_.search_step);
  if (candidates.empty()) candidates.push_back(box_.tl());  // cannot happen: r = 0 fits
  std::vector<double> v(options_.num_features);
  double best = -std::numeric_limits<double>::infinity();
  cv::Point best_corner = box_.tl();
  for (const cv::Point& corner : candidates) {
    ComputeFeatures(integral, corner, v.data());
    const double h = Score(v.data());
    if (h > best) {
      best = h;
      best_corner = corner;
    }
  }
  box_.x = best_corner.x;
  box_.y = best_corner.y;
  Learn(integral);
  const double mean_ratio = best / (options_.num_features * options_.confidence_scale);
  const double confidence = 1.0 / (1.0 + std::exp(-mean_ratio));
  const Box out{static_cast<double>(box_.x), static_cast<double>(box_.y),
                static_cast<double>(box_.width), static_cast<double>(box_.height)};
  return {out, confidence};
}

std::vector<double> CtTracker::Features(const RgbdFrame& frame, cv::Point top_left) const {
  if (!initialized_) throw std::logic_error(name_ + ": Features before Init");
  CheckColor(frame, "Features");
  if (top_left.x < 0 || top_left.y < 0 || top_left.x + box_.width > frame.color.cols ||
      top_left.y + box_.height > frame.color.rows) {
    throw std::invalid_argument(name_ + ": the box does not fit in the image there");
  }
  const cv::Mat integral = Integral(frame);
  // Offsets for this integral image (the tracker's own stay as they are).
  CtTracker copy = *this;
  copy.PrepareOffsets(integral.step1());
  std::vector<double> v(options_.num_features);
  copy.ComputeFeatures(integral, top_left, v.data());
  return v;
}

double CtTracker::Response(const RgbdFrame& frame, cv::Point top_left) const {
  const std::vector<double> v = Features(frame, top_left);
  return Score(v.data());
}

std::unique_ptr<Tracker> CreateCtTracker(const CtOptions& options, const std::string& name) {
  return std::make_unique<CtTracker>(options, name);
}

}  // namespace rgbd::tracking
