#include "tracking/trackers/flow_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "tracking/core/stage_profile.h"

namespace rgbd::tracking {
namespace {

cv::Point2f SampleFlow(const cv::Mat& flow, cv::Point2f p) {
  const float x = std::clamp(p.x, 0.0f, static_cast<float>(flow.cols - 1));
  const float y = std::clamp(p.y, 0.0f, static_cast<float>(flow.rows - 1));
  const int x0 = std::min(static_cast<int>(x), flow.cols - 2 < 0 ? 0 : flow.cols - 2);
  const int y0 = std::min(static_cast<int>(y), flow.rows - 2 < 0 ? 0 : flow.rows - 2);
  const int x1 = std::min(x0 + 1, flow.cols - 1);
  const int y1 = std::min(y0 + 1, flow.rows - 1);
  const float fx = x - static_cast<float>(x0);
  const float fy = y - static_cast<float>(y0);
  const auto& a = flow.at<cv::Point2f>(y0, x0);
  const auto& b = flow.at<cv::Point2f>(y0, x1);
  const auto& c = flow.at<cv::Point2f>(y1, x0);
  const auto& d = flow.at<cv::Point2f>(y1, x1);
  return (1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * c + fx * d);
}

double SampleGrey(const cv::Mat& grey, cv::Point2f p) {
  const int x = std::clamp(static_cast<int>(std::lround(p.x)), 0, grey.cols - 1);
  const int y = std::clamp(static_cast<int>(std::lround(p.y)), 0, grey.rows - 1);
  return grey.at<uint8_t>(y, x);
}

double Median(std::vector<double>& values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

bool FlowTrackerOptions::Check() const {
  return context >= 0.0 && context <= 4.0 && max_crop_side >= 16 && grid_points >= 3 &&
         grid_points <= 40 && max_fb_error > 0.0 && max_grey_change > 0.0 && max_scale_step >= 1.0 &&
         dis_preset >= 0 && dis_preset <= 2;
}

FlowResult TrackBoxByFlow(const cv::Mat& previous,
                          const cv::Mat& next,
                          const Box& box,
                          const FlowTrackerOptions& options) {
  if (!options.Check()) throw std::invalid_argument("TrackBoxByFlow: invalid options");
  if (previous.type() != CV_8UC1 || next.type() != CV_8UC1 || previous.size() != next.size() ||
      previous.empty()) {
    throw std::invalid_argument("TrackBoxByFlow: needs two grey images of the same size");
  }
  if (!box.IsValid()) throw std::invalid_argument("TrackBoxByFlow: invalid box");
  const ScopedStage stage(Stage::kFlow);

  FlowResult result;
  const cv::Rect image(0, 0, previous.cols, previous.rows);
  // The crop: the box with its context, at least kMinCropSide pixels each
  // way (DIS's pyramid needs that much), inside the image.
  constexpr int kMinCropSide = 32;
  const double crop_w = std::max<double>(kMinCropSide, box.w * (1 + 2 * options.context));
  const double crop_h = std::max<double>(kMinCropSide, box.h * (1 + 2 * options.context));
  const cv::Rect crop =
      cv::Rect(static_cast<int>(std::floor(box.CenterX() - 0.5 * crop_w)),
               static_cast<int>(std::floor(box.CenterY() - 0.5 * crop_h)),
               static_cast<int>(std::ceil(crop_w)) + 1,
               static_cast<int>(std::ceil(crop_h)) + 1) &
      image;
  const cv::Rect inside = cv::Rect(static_cast<int>(std::floor(box.x)),
                                   static_cast<int>(std::floor(box.y)),
                                   static_cast<int>(std::ceil(box.w)),
                                   static_cast<int>(std::ceil(box.h))) &
                          image;
  if (crop.width < kMinCropSide || crop.height < kMinCropSide || inside.area() == 0) {
    return result;
  }

  // Resize so that the longest side is at most max_crop_side, the shortest
  // at least kMinCropSide.
  const double factor = std::min(
      1.0,
      std::max(static_cast<double>(options.max_crop_side) / std::max(crop.width, crop.height),
               static_cast<double>(kMinCropSide) / std::min(crop.width, crop.height)));
  cv::Mat a, b;
  if (factor < 1.0) {
    const cv::Size size(std::max(kMinCropSide, static_cast<int>(std::lround(crop.width * factor))),
                        std::max(kMinCropSide, static_cast<int>(std::lround(crop.height * factor))));
    cv::resize(previous(crop), a, size, 0, 0, cv::INTER_AREA);
    cv::resize(next(crop), b, size, 0, 0, cv::INTER_AREA);
  } else {
    a = previous(crop).clone();
    b = next(crop).clone();
  }
  const double sx = static_cast<double>(a.cols) / crop.width;
  const double sy = static_cast<double>(a.rows) / crop.height;

  cv::Mat smooth_a, smooth_b;
  cv::blur(a, smooth_a, cv::Size(3, 3));
  cv::blur(b, smooth_b, cv::Size(3, 3));
  cv::Mat forward, backward;
  // A fresh DIS for every box: an instance keeps state between calls (its
  // buffers and refinement stages), so a shared one made the flow depend on
  // the boxes tracked before, on this thread, in other sequences.
  const cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(options.dis_preset);
  dis->calc(a, b, forward);
  dis->calc(b, a, backward);

  // Grid points inside the box (the part in the image), in crop pixels.
  const int n = options.grid_points;
  std::vector<cv::Point2f> from, to;
  from.reserve(static_cast<size_t>(n * n));
  to.reserve(from.capacity());
  const double tolerance =
      std::max(1.0, options.max_fb_error * std::min(inside.width * sx, inside.height * sy));
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = inside.x + (i + 0.5) * inside.width / n;
      const double y = inside.y + (j + 0.5) * inside.height / n;
      const cv::Point2f p(static_cast<float>((x - crop.x) * sx),
                          static_cast<float>((y - crop.y) * sy));
      const cv::Point2f q = p + SampleFlow(forward, p);
      const cv::Point2f back = q + SampleFlow(backward, q);
      ++result.num_points;
      if (cv::norm(back - p) > tolerance) continue;
      // Forward-backward consistency alone passes a target replaced by a
      // still occluder (no motion either way); the point must also look
      // the same where the flow took it.
      if (std::abs(SampleGrey(smooth_a, p) - SampleGrey(smooth_b, q)) > options.max_grey_change) {
        continue;
      }
      from.push_back(p);
      to.push_back(q);
    }
  }
  result.num_reliable = static_cast<int>(from.size());
  result.confidence = static_cast<double>(result.num_reliable) / result.num_points;
  if (result.num_reliable < 3) return result;

  std::vector<double> dx, dy;
  for (size_t k = 0; k < from.size(); ++k) {
    dx.push_back((to[k].x - from[k].x) / sx);
    dy.push_back((to[k].y - from[k].y) / sy);
  }
  // Scale: the median ratio of pairwise distances (a deterministic subset
  // of the pairs bounds the cost for dense grids).
  std::vector<double> ratios;
  const size_t m = from.size();
  const size_t stride = std::max<size_t>(1, m * (m - 1) / 2 / 2000);
  size_t pair = 0;
  for (size_t i = 0; i < m; ++i) {
    for (size_t k = i + 1; k < m; ++k, ++pair) {
      if (pair % stride != 0) continue;
      const double before = cv::norm(from[i] - from[k]);
      if (before < 2.0) continue;
      ratios.push_back(cv::norm(to[i] - to[k]) / before);
    }
  }
  double scale = ratios.empty() ? 1.0 : Median(ratios);
  scale = std::clamp(scale, 1.0 / options.max_scale_step, options.max_scale_step);
  result.scale = scale;
  result.shift = cv::Point2d(Median(dx), Median(dy));

  const double w = box.w * scale;
  const double h = box.h * scale;
  const Box moved{box.CenterX() + result.shift.x - 0.5 * w,
                  box.CenterY() + result.shift.y - 0.5 * h,
                  w,
                  h};
  if (ClipToImage(moved, previous.cols, previous.rows)) result.box = moved;
  return result;
}

}  // namespace rgbd::tracking
