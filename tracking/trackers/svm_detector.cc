#include "tracking/trackers/svm_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <linear.h>

#include "tracking/core/stage_profile.h"
#include "tracking/core/thread_rand.h"

namespace rgbd::tracking {
namespace {

// liblinear prints its solver's progress to stdout unless told otherwise;
// the library must not print.
void SilentPrint(const char*) {}

struct ModelDeleter {
  void operator()(model* m) const {
    model* p = m;
    free_and_destroy_model(&p);
  }
};

// Centre `box` and scale its size.
Box Rescaled(const Box& box, double scale, double dx = 0.0, double dy = 0.0) {
  const double w = box.w * scale;
  const double h = box.h * scale;
  return Box{box.CenterX() + dx - 0.5 * w, box.CenterY() + dy - 0.5 * h, w, h};
}

// Greedy non-maximum suppression of windows sorted best first.
template <typename T, typename BoxOf>
std::vector<T> Suppress(const std::vector<T>& sorted,
                        double max_iou,
                        int max_kept,
                        BoxOf box_of) {
  std::vector<T> kept;
  for (const T& w : sorted) {
    if (static_cast<int>(kept.size()) >= max_kept) break;
    bool overlaps = false;
    for (const T& k : kept) {
      if (Iou(box_of(w), box_of(k)) > max_iou) {
        overlaps = true;
        break;
      }
    }
    if (!overlaps) kept.push_back(w);
  }
  return kept;
}

// Offset in (-0.5, 0.5) of the maximum of the parabola through (-1, a),
// (0, b), (1, c) when b is a strict peak; 0 otherwise.
double PeakOffset(double a, double b, double c) {
  const double curvature = a - 2.0 * b + c;
  if (!(b >= a && b >= c) || !(curvature < 0.0)) return 0.0;
  return std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
}

cv::Rect2d RegionAround(const Box& box, double factor) {
  const Box region = ScaledAboutCenter(box, factor);
  return cv::Rect2d(region.x, region.y, region.w, region.h);
}

}  // namespace

bool SvmDetectorOptions::Check() const {
  if (!hog.Check()) return false;
  if (min_template_cells < 1 || max_template_cells < min_template_cells ||
      max_template_cells > 32) {
    return false;
  }
  if (!(svm_c > 0.0) || !(jitter_shift_cells >= 0.0) || jitter_scales.empty())
    return false;
  for (double s : jitter_scales) {
    if (!(s > 0.0)) return false;
  }
  return positive_min_iou > 0.0 && positive_min_iou <= 1.0 && negative_max_iou >= 0.0 &&
         negative_max_iou < positive_min_iou && negative_region_factor >= 2.0 &&
         initial_negatives >= 1 && max_positives >= 1 &&
         max_negatives >= initial_negatives && hard_negatives_per_update >= 0 &&
         std::isfinite(hard_negative_min_score) && update_region_factor >= 2.0 &&
         nms_iou >= 0.0 && nms_iou <= 1.0 && max_candidates >= 1 &&
         confidence_slope > 0.0 && std::isfinite(confidence_offset);
}

SvmDetector::SvmDetector(const SvmDetectorOptions& options) : options_(options) {
  if (!options_.Check())
    throw std::invalid_argument("SvmDetector: invalid SvmDetectorOptions");
  set_print_string_function(&SilentPrint);
}

SvmDetector::~SvmDetector() = default;
SvmDetector::SvmDetector(const SvmDetector&) = default;
SvmDetector& SvmDetector::operator=(const SvmDetector&) = default;
SvmDetector::SvmDetector(SvmDetector&&) noexcept = default;
SvmDetector& SvmDetector::operator=(SvmDetector&&) noexcept = default;

SvmDetector SvmDetector::ModelCopy() const {
  SvmDetector copy(options_);
  copy.template_x_ = template_x_;
  copy.template_y_ = template_y_;
  copy.initial_box_ = initial_box_;
  copy.initial_downscale_ = initial_downscale_;
  copy.box_ = box_;
  copy.weights_ = weights_;
  copy.bias_ = bias_;
  copy.stats_ = stats_;
  return copy;
}

double SvmDetector::Confidence(double score) const {
  return 1.0 / (1.0 + std::exp(-options_.confidence_slope *
                               (score - options_.confidence_offset)));
}

double SvmDetector::DownscaleFor(const Box& box) const {
  return initial_downscale_ * std::sqrt(box.Area() / initial_box_.Area());
}

cv::Rect2d SvmDetector::WindowFor(const Box& box, double downscale) const {
  const double ppc = options_.hog.cell_size * downscale;
  const double w = template_x_ * ppc;
  const double h = template_y_ * ppc;
  return cv::Rect2d(box.CenterX() - 0.5 * w, box.CenterY() - 0.5 * h, w, h);
}

std::vector<float> SvmDetector::TemplateAt(const RgbdFrame& frame, const Box& box) const {
  const double r = DownscaleFor(box);
  HogFeatures f =
      ComputeHogScaled(frame.color, frame.depth, WindowFor(box, r), r, options_.hog);
  if (f.cells_x != template_x_ || f.cells_y != template_y_) {
    throw std::logic_error("SvmDetector: template extraction gave the wrong size");
  }
  return std::move(f.data);
}

void SvmDetector::Train(const RgbdFrame& frame, const Box& box) {
  if (!box.IsValid() || box.w < 2.0 || box.h < 2.0) {
    throw std::invalid_argument("SvmDetector::Train: invalid box " + ToString(box));
  }
  const int cs = options_.hog.cell_size;
  const double longest = std::max(box.w, box.h);
  const int cells = std::clamp(static_cast<int>(std::lround(longest / cs)),
                               options_.min_template_cells,
                               options_.max_template_cells);
  initial_downscale_ = longest / (cs * cells);
  template_x_ =
      std::max(1, static_cast<int>(std::lround(box.w / (cs * initial_downscale_))));
  template_y_ =
      std::max(1, static_cast<int>(std::lround(box.h / (cs * initial_downscale_))));
  initial_box_ = box;
  box_ = box;
  initial_positives_.clear();
  positives_.clear();
  negatives_.clear();
  weights_.clear();

  // Positives: the box and sub-cell shifts and small rescalings of it, so
  // that a target between two grid positions still scores high.
  const double step = options_.jitter_shift_cells * cs * initial_downscale_;
  for (double s : options_.jitter_scales) {
    for (int iy = -1; iy <= 1; ++iy) {
      for (int ix = -1; ix <= 1; ++ix) {
        const Box j = Rescaled(box, s, ix * step, iy * step);
        if (Iou(j, box) < options_.positive_min_iou) continue;
        initial_positives_.push_back(TemplateAt(frame, j));
      }
    }
  }
  if (initial_positives_.empty()) initial_positives_.push_back(TemplateAt(frame, box));

  // Negatives: grid windows of low overlap around the box, subsampled.
  const HogFeatures map =
      ComputeHogScaled(frame.color,
                       frame.depth,
                       RegionAround(box, options_.negative_region_factor),
                       initial_downscale_,
                       options_.hog);
  std::vector<cv::Point> low_overlap;
  for (int cy = 0; cy + template_y_ <= map.cells_y; ++cy) {
    for (int cx = 0; cx + template_x_ <= map.cells_x; ++cx) {
      const Box w{map.origin.x + cx * map.pixels_per_cell,
                  map.origin.y + cy * map.pixels_per_cell,
                  template_x_ * map.pixels_per_cell,
                  template_y_ * map.pixels_per_cell};
      const Box reported =
          Rescaled(box, 1.0, w.CenterX() - box.CenterX(), w.CenterY() - box.CenterY());
      if (Iou(reported, box) < options_.negative_max_iou)
        low_overlap.emplace_back(cx, cy);
    }
  }
  cv::RNG rng(options_.seed);
  for (size_t i = low_overlap.size(); i > 1; --i) {
    std::swap(low_overlap[i - 1],
              low_overlap[static_cast<size_t>(rng.uniform(0, static_cast<int>(i)))]);
  }
  const size_t n =
      std::min(low_overlap.size(), static_cast<size_t>(options_.initial_negatives));
  for (size_t i = 0; i < n; ++i) {
    negatives_.push_back(
        map.Crop(low_overlap[i].x, low_overlap[i].y, template_x_, template_y_).data);
  }
  if (negatives_.empty()) {
    throw std::invalid_argument("SvmDetector::Train: no negative windows around " +
                                ToString(box));
  }
  Retrain();
}

void SvmDetector::Retrain() {
  const ScopedStage stage(Stage::kSvmTrain);
  const int dims = template_x_ * template_y_ * options_.hog.Dims();
  std::vector<const std::vector<float>*> samples;
  std::vector<double> labels;
  for (const auto& p : initial_positives_) samples.push_back(&p), labels.push_back(1.0);
  for (const auto& p : positives_) samples.push_back(&p), labels.push_back(1.0);
  const size_t num_pos = samples.size();
  for (const auto& q : negatives_) samples.push_back(&q), labels.push_back(-1.0);
  const size_t num_neg = samples.size() - num_pos;

  // Dense samples in liblinear's sparse format: 1-based indices, the bias
  // feature last, an index of -1 ending each row.
  const size_t row = static_cast<size_t>(dims) + 2;
  nodes_.resize(samples.size() * row);
  std::vector<feature_node*> rows(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    feature_node* r = nodes_.data() + i * row;
    rows[i] = r;
    const std::vector<float>& s = *samples[i];
    for (int d = 0; d < dims; ++d) r[d] = feature_node{d + 1, s[static_cast<size_t>(d)]};
    r[dims] = feature_node{dims + 1, 1.0};
    r[dims + 1] = feature_node{-1, 0.0};
  }
  problem prob{};
  prob.l = static_cast<int>(samples.size());
  prob.n = dims + 1;
  prob.y = labels.data();
  prob.x = rows.data();
  prob.bias = 1.0;

  int weight_labels[2] = {1, -1};
  double class_weights[2] = {static_cast<double>(num_neg) / static_cast<double>(num_pos),
                             1.0};
  parameter param{};
  param.solver_type = L2R_L2LOSS_SVC_DUAL;
  param.eps = 0.1;
  param.C = options_.svm_c;
  param.nr_weight = 2;
  param.weight_label = weight_labels;
  param.weight = class_weights;
  param.p = 0.1;
  param.init_sol = nullptr;
  if (const char* error = check_parameter(&prob, &param)) {
    throw std::logic_error(std::string("liblinear: ") + error);
  }
  std::unique_ptr<model, ModelDeleter> m;
  // liblinear's dual coordinate descent visits the samples in an order
  // drawn from rand(): seeded here, every training gives the same model
  // whatever ran before it (the generator is per thread: thread_rand.h).
  SeedThreadRand(static_cast<unsigned>(options_.seed));
  m.reset(train(&prob, &param));
  int model_labels[2] = {0, 0};
  get_labels(m.get(), model_labels);
  const int positive_index = model_labels[0] == 1 ? 0 : 1;
  weights_.resize(static_cast<size_t>(dims));
  for (int d = 0; d < dims; ++d) {
    weights_[static_cast<size_t>(d)] =
        static_cast<float>(get_decfun_coef(m.get(), d + 1, positive_index));
  }
  bias_ = static_cast<float>(get_decfun_bias(m.get(), positive_index));

  SvmTrainingStats stats;
  stats.num_positives = static_cast<int>(num_pos);
  stats.num_negatives = static_cast<int>(num_neg);
  stats.min_positive_score = 1e30;
  stats.max_negative_score = -1e30;
  const Eigen::Map<const Eigen::VectorXf> w(weights_.data(), dims);
  int correct = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const double s =
        w.dot(Eigen::Map<const Eigen::VectorXf>(samples[i]->data(), dims)) + bias_;
    if (labels[i] > 0) {
      stats.min_positive_score = std::min(stats.min_positive_score, s);
      stats.mean_positive_score += s / static_cast<double>(num_pos);
      correct += s > 0.0;
    } else {
      stats.max_negative_score = std::max(stats.max_negative_score, s);
      stats.mean_negative_score += s / static_cast<double>(num_neg);
      correct += s <= 0.0;
    }
  }
  stats.accuracy = static_cast<double>(correct) / static_cast<double>(samples.size());
  stats_ = stats;
}

std::vector<SvmDetector::Window> SvmDetector::ScoreMap(const HogFeatures& map,
                                                       double scale) const {
  const ScopedStage stage(Stage::kSvmScore);
  std::vector<Window> out;
  if (map.cells_x < template_x_ || map.cells_y < template_y_) return out;
  const int dims = map.dims;
  const int row_len = template_x_ * dims;
  const int nx = map.cells_x - template_x_ + 1;
  const int ny = map.cells_y - template_y_ + 1;
  // The correlation as dot products of whole template rows (row_len
  // contiguous floats in both the template and the HWC map), vectorised by
  // Eigen; measured faster than cv::filter2D per channel (62 filters of
  // 10 x 10 over a map of 30 x 30 cells).
  std::vector<float> scores(static_cast<size_t>(nx) * ny, bias_);
  for (int ty = 0; ty < template_y_; ++ty) {
    const Eigen::Map<const Eigen::VectorXf> w(
        weights_.data() + static_cast<size_t>(ty) * row_len, row_len);
    for (int cy = 0; cy < ny; ++cy) {
      for (int cx = 0; cx < nx; ++cx) {
        scores[static_cast<size_t>(cy) * nx + cx] +=
            w.dot(Eigen::Map<const Eigen::VectorXf>(map.Cell(cy + ty, cx), row_len));
      }
    }
  }
  out.reserve(scores.size());
  const double ppc = map.pixels_per_cell;
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      Window w;
      w.window = Box{map.origin.x + cx * ppc,
                     map.origin.y + cy * ppc,
                     template_x_ * ppc,
                     template_y_ * ppc};
      // Sub-cell position of a peak: the vertex of the parabola through
      // the score and its two neighbours (x and y separately); a target
      // between two grid positions would otherwise be off by up to half a
      // cell.
      const auto at = [&](int x, int y) {
        return scores[static_cast<size_t>(y) * nx + x];
      };
      const double shift_x = cx > 0 && cx + 1 < nx
                                 ? PeakOffset(at(cx - 1, cy), at(cx, cy), at(cx + 1, cy))
                                 : 0.0;
      const double shift_y = cy > 0 && cy + 1 < ny
                                 ? PeakOffset(at(cx, cy - 1), at(cx, cy), at(cx, cy + 1))
                                 : 0.0;
      w.box = Rescaled(box_,
                       scale,
                       w.window.CenterX() + shift_x * ppc - box_.CenterX(),
                       w.window.CenterY() + shift_y * ppc - box_.CenterY());
      w.score = at(cx, cy);
      w.scale = scale;
      out.push_back(w);
    }
  }
  return out;
}

std::vector<Detection> SvmDetector::Detect(const RgbdFrame& frame,
                                           const cv::Rect& search_region,
                                           const std::vector<double>& scales) const {
  if (!IsTrained()) throw std::logic_error("SvmDetector::Detect before Train");
  if (search_region.width <= 0 || search_region.height <= 0) return {};
  std::vector<Window> all;
  const double base = DownscaleFor(box_);
  for (double s : scales) {
    if (!(s > 0.0))
      throw std::invalid_argument("SvmDetector::Detect: scales must be positive");
    const HogFeatures map = ComputeHogScaled(
        frame.color, frame.depth, cv::Rect2d(search_region), base * s, options_.hog);
    std::vector<Window> level = ScoreMap(map, s);
    all.insert(all.end(), level.begin(), level.end());
  }
  const ScopedStage stage(Stage::kSvmScore);
  std::sort(all.begin(), all.end(), [](const Window& a, const Window& b) {
    return a.score > b.score;
  });
  const std::vector<Window> kept =
      Suppress(all, options_.nms_iou, options_.max_candidates, [](const Window& w) {
        return w.box;
      });
  std::vector<Detection> out;
  out.reserve(kept.size());
  for (const Window& w : kept) {
    out.push_back(Detection{w.box, w.score, Confidence(w.score), w.scale});
  }
  return out;
}

double SvmDetector::Score(const RgbdFrame& frame, const Box& box) const {
  if (!IsTrained()) throw std::logic_error("SvmDetector::Score before Train");
  if (!box.IsValid()) throw std::invalid_argument("SvmDetector::Score: invalid box");
  const std::vector<float> t = TemplateAt(frame, box);
  const ScopedStage stage(Stage::kSvmScore);
  const Eigen::Map<const Eigen::VectorXf> w(weights_.data(),
                                            static_cast<Eigen::Index>(weights_.size()));
  return w.dot(Eigen::Map<const Eigen::VectorXf>(t.data(),
                                                 static_cast<Eigen::Index>(t.size()))) +
         bias_;
}

void SvmDetector::Update(const RgbdFrame& frame, const Box& box) {
  if (!IsTrained()) throw std::logic_error("SvmDetector::Update before Train");
  if (!box.IsValid()) throw std::invalid_argument("SvmDetector::Update: invalid box");
  const ScopedStage stage(Stage::kHardNegatives);
  box_ = box;
  std::vector<float> positive = TemplateAt(frame, box);
  const Eigen::Map<const Eigen::VectorXf> weights(
      weights_.data(), static_cast<Eigen::Index>(weights_.size()));
  const double positive_score =
      weights.dot(Eigen::Map<const Eigen::VectorXf>(
          positive.data(), static_cast<Eigen::Index>(positive.size()))) +
      bias_;
  positives_.push_back(std::move(positive));
  while (static_cast<int>(positives_.size()) > options_.max_positives)
    positives_.pop_front();

  // Hard negatives: the windows of low overlap that the current model does
  // not reject with margin, one per local maximum (suppressed).
  const double r = DownscaleFor(box);
  const HogFeatures map =
      ComputeHogScaled(frame.color,
                       frame.depth,
                       RegionAround(box, options_.update_region_factor),
                       r,
                       options_.hog);
  std::vector<Window> windows = ScoreMap(map, 1.0);
  std::vector<std::pair<Window, cv::Point>> hard;
  const double ppc = map.pixels_per_cell;
  for (const Window& w : windows) {
    if (w.score <= options_.hard_negative_min_score) continue;
    if (Iou(w.box, box) >= options_.negative_max_iou) continue;
    const cv::Point cell(
        static_cast<int>(std::lround((w.window.x - map.origin.x) / ppc)),
        static_cast<int>(std::lround((w.window.y - map.origin.y) / ppc)));
    hard.emplace_back(w, cell);
  }
  std::sort(hard.begin(), hard.end(), [](const auto& a, const auto& b) {
    return a.first.score > b.first.score;
  });
  hard = Suppress(
      hard, options_.nms_iou, options_.hard_negatives_per_update, [](const auto& h) {
        return h.first.box;
      });
  for (const auto& h : hard) {
    negatives_.push_back(map.Crop(h.second.x, h.second.y, template_x_, template_y_).data);
  }
  while (static_cast<int>(negatives_.size()) > options_.max_negatives)
    negatives_.pop_front();
  // Samples beyond the margin (positives scoring >= 1; negatives <= -1,
  // which is why only those above -1 were mined) have zero L2 hinge loss
  // and do not move the optimum, so the costly retraining is skipped when
  // nothing new lies inside the margin. (Samples that left the pools may
  // have been support vectors; the next retraining accounts for them.)
  last_update_retrained_ = positive_score < 1.0 || !hard.empty();
  if (last_update_retrained_) Retrain();
}

}  // namespace rgbd::tracking
