#include "tracking/trackers/point_cloud.h"

#include <cmath>
#include <stdexcept>

namespace rgbd::tracking {

bool PointCloudOptions::Check() const {
  return stride >= 1 && max_depth_mm > 0.0 && target_sigmas > 0.0;
}

PointCloud BuildPointCloud(const RgbdFrame& frame,
                           const Intrinsics& camera,
                           const std::optional<Box>& box,
                           const std::optional<DepthGaussian>& target,
                           const PointCloudOptions& options) {
  if (!options.Check()) throw std::invalid_argument("BuildPointCloud: invalid options");
  if (!camera.Check()) throw std::invalid_argument("BuildPointCloud: invalid intrinsics");
  const cv::Mat& depth = frame.depth;
  PointCloud cloud;
  if (depth.empty()) return cloud;
  if (depth.type() != CV_16UC1) {
    throw std::invalid_argument("BuildPointCloud: depth must be CV_16UC1 millimetres");
  }
  const bool has_color = !frame.color.empty();
  if (has_color && (frame.color.type() != CV_8UC3 || frame.color.size() != depth.size())) {
    throw std::invalid_argument("BuildPointCloud: colour must be CV_8UC3 of the depth's size");
  }

  // The box's pixels, as depth_model.cc reads them.
  const bool labelled = box && box->IsValid() && target && target->IsValid();
  int bx0 = 0, by0 = 0, bx1 = 0, by1 = 0;
  if (labelled) {
    bx0 = static_cast<int>(std::floor(box->x));
    by0 = static_cast<int>(std::floor(box->y));
    bx1 = static_cast<int>(std::ceil(box->Right()));
    by1 = static_cast<int>(std::ceil(box->Bottom()));
  }
  const double occluder_below = labelled ? target->mean_mm - target->sigma_mm : 0.0;
  const double target_reach = labelled ? options.target_sigmas * target->sigma_mm : 0.0;
  const double target_mean = labelled ? target->mean_mm : 0.0;

  const int stride = options.stride;
  const size_t capacity = static_cast<size_t>((depth.cols + stride - 1) / stride) *
                          static_cast<size_t>((depth.rows + stride - 1) / stride);
  cloud.xyz.reserve(capacity);
  cloud.rgb.reserve(capacity);
  cloud.labels.reserve(capacity);
  const float inv_fx = static_cast<float>(1.0 / camera.fx);
  const float inv_fy = static_cast<float>(1.0 / camera.fy);
  const float cx = static_cast<float>(camera.cx);
  const float cy = static_cast<float>(camera.cy);
  for (int v = 0; v < depth.rows; v += stride) {
    const uint16_t* drow = depth.ptr<uint16_t>(v);
    const cv::Vec3b* crow = has_color ? frame.color.ptr<cv::Vec3b>(v) : nullptr;
    const bool row_in_box = labelled && v >= by0 && v < by1;
    const float y_per_z = (static_cast<float>(v) - cy) * inv_fy;
    for (int u = 0; u < depth.cols; u += stride) {
      const uint16_t d = drow[u];
      const bool in_box = row_in_box && u >= bx0 && u < bx1;
      cloud.box_samples += in_box ? 1 : 0;
      if (d == 0 || d > options.max_depth_mm) continue;
      PointLabel label = PointLabel::kScene;
      if (in_box) {
        if (d < occluder_below) {
          label = PointLabel::kOccluder;
        } else if (std::abs(d - target_mean) <= target_reach) {
          label = PointLabel::kTarget;
        }
      }
      const float z = static_cast<float>(d) * 0.001f;
      cloud.xyz.emplace_back((static_cast<float>(u) - cx) * inv_fx * z, y_per_z * z, z);
      if (crow) {
        const cv::Vec3b& bgr = crow[u];
        cloud.rgb.push_back({bgr[2], bgr[1], bgr[0]});
      } else {
        cloud.rgb.push_back({128, 128, 128});
      }
      cloud.labels.push_back(label);
      ++cloud.counts[static_cast<size_t>(label)];
    }
  }
  return cloud;
}

std::array<Eigen::Vector3d, 8> BoxFrustum(const Box& box,
                                          const Intrinsics& camera,
                                          double near_m,
                                          double far_m) {
  if (!camera.Check()) throw std::invalid_argument("BoxFrustum: invalid intrinsics");
  if (!(near_m > 0.0 && far_m >= near_m)) {
    throw std::invalid_argument("BoxFrustum: need 0 < near_m <= far_m");
  }
  const double us[4] = {box.x, box.Right(), box.Right(), box.x};
  const double vs[4] = {box.y, box.y, box.Bottom(), box.Bottom()};
  std::array<Eigen::Vector3d, 8> corners;
  for (int plane = 0; plane < 2; ++plane) {
    const double z = plane == 0 ? near_m : far_m;
    for (int i = 0; i < 4; ++i) {
      corners[static_cast<size_t>(plane * 4 + i)] = camera.BackProject(us[i], vs[i], z);
    }
  }
  return corners;
}

}  // namespace rgbd::tracking
