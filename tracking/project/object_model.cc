#include "tracking/project/object_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "tracking/trackers/depth_model.h"

namespace rgbd::tracking {
namespace {

// n . p + d = 0 with |n| = 1, oriented so that the camera (the origin) is on
// the positive side: d > 0.
struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double d = 0.0;

  double Distance(const Eigen::Vector3d& p) const { return n.dot(p) + d; }
};

void RequireDepth(const cv::Mat& depth, const Intrinsics& camera, const char* who) {
  if (depth.type() != CV_16UC1) {
    throw std::invalid_argument(std::string(who) + ": depth must be CV_16UC1 millimetres");
  }
  if (depth.cols != camera.width || depth.rows != camera.height) {
    throw std::invalid_argument(std::string(who) + ": depth size differs from the intrinsics'");
  }
}

cv::Rect BoxRect(const Box& box, int width, int height) {
  if (!box.IsValid()) return {};
  const int x0 = static_cast<int>(std::floor(box.x));
  const int y0 = static_cast<int>(std::floor(box.y));
  const int x1 = static_cast<int>(std::ceil(box.Right()));
  const int y1 = static_cast<int>(std::ceil(box.Bottom()));
  return cv::Rect(x0, y0, x1 - x0, y1 - y0) & cv::Rect(0, 0, width, height);
}

int StepFor(double area, int max_samples) {
  if (max_samples <= 0 || area <= max_samples) return 1;
  return static_cast<int>(std::ceil(std::sqrt(area / max_samples)));
}

// Least-squares plane through `points` (the smallest eigenvector of their
// covariance), oriented towards the camera.
Plane FitPlane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Plane plane;
  plane.n = solver.eigenvectors().col(0).normalized();
  plane.d = -plane.n.dot(mean);
  if (plane.d < 0.0) plane.n = -plane.n, plane.d = -plane.d;
  return plane;
}

// The dominant planes of the points around the box (RANSAC, then a
// least-squares refit on the inliers), biggest first.
std::vector<Plane> FindPlanes(std::vector<Eigen::Vector3d> points,
                              const SegmentOptions& options) {
  const auto tolerance = [&](const Eigen::Vector3d& p) {
    return options.plane_tolerance_m + options.plane_tolerance_per_m2 * p.z() * p.z();
  };
  const double min_inliers = options.plane_min_share * static_cast<double>(points.size());
  std::mt19937 random(12345);  // fixed: the same box segments the same way
  std::vector<Plane> planes;
  for (int k = 0; k < options.max_planes && points.size() >= 3; ++k) {
    const auto n = static_cast<uint32_t>(points.size());
    int best_count = 0;
    Plane best;
    for (int it = 0; it < options.ransac_iterations; ++it) {
      const Eigen::Vector3d& a = points[random() % n];
      const Eigen::Vector3d& b = points[random() % n];
      const Eigen::Vector3d& c = points[random() % n];
      Eigen::Vector3d normal = (b - a).cross(c - a);
      if (normal.norm() < 1e-9) continue;
      Plane plane;
      plane.n = normal.normalized();
      plane.d = -plane.n.dot(a);
      int count = 0;
      for (const auto& p : points) count += std::fabs(plane.Distance(p)) <= tolerance(p) ? 1 : 0;
      if (count > best_count) best_count = count, best = plane;
    }
    if (best_count < std::max(3.0, min_inliers)) break;
    std::vector<Eigen::Vector3d> inliers;
    std::vector<Eigen::Vector3d> rest;
    for (const auto& p : points) {
      (std::fabs(best.Distance(p)) <= tolerance(p) ? inliers : rest).push_back(p);
    }
    planes.push_back(FitPlane(inliers));
    points = std::move(rest);
  }
  return planes;
}

// Voxel coordinates packed into one key: 21 bits each, +-2^20 voxels.
constexpr int64_t kVoxelHalfRange = int64_t{1} << 20;

uint64_t VoxelKey(int64_t x, int64_t y, int64_t z) {
  return (static_cast<uint64_t>(x + kVoxelHalfRange) << 42) |
         (static_cast<uint64_t>(y + kVoxelHalfRange) << 21) |
         static_cast<uint64_t>(z + kVoxelHalfRange);
}

}  // namespace

bool SegmentOptions::Check() const {
  return ring >= 0.0 && ring_min_px >= 1 && max_samples > 0 && max_planes >= 0 &&
         plane_min_share > 0.0 && plane_min_share <= 1.0 && plane_tolerance_m > 0.0 &&
         plane_tolerance_per_m2 >= 0.0 && ransac_iterations > 0 && band_sigmas > 0.0 &&
         min_region_share >= 0.0 && min_region_share <= 1.0 && extend_m >= 0.0 &&
         max_step_m >= 0.0 && max_step_per_m >= 0.0 && max_depth_m > 0.0;
}

bool ObjectModelOptions::Check() const {
  return voxel_m > 0.0 && min_neighbours >= 0 && min_neighbours <= 26 && pixel_stride >= 1;
}

bool ProjectionOptions::Check() const {
  return visibility_tolerance_m >= 0.0 && visibility_tolerance_per_m >= 0.0 &&
         self_cell_px >= 1 && self_tolerance_m > 0.0 && min_visible_share >= 0.0 &&
         min_visible_share <= 1.0 && min_box_px >= 0.0 && margin_px >= 0.0 &&
         partly_occluded_below >= 0.0 && partly_occluded_below <= 1.0 && min_depth_m > 0.0;
}

cv::Mat SegmentObjectInBox(const cv::Mat& depth,
                           const Box& box,
                           const Intrinsics& camera,
                           const SegmentOptions& options) {
  if (!options.Check()) throw std::invalid_argument("SegmentObjectInBox: invalid options");
  RequireDepth(depth, camera, "SegmentObjectInBox");
  cv::Mat mask = cv::Mat::zeros(depth.size(), CV_8UC1);
  const cv::Rect rect = BoxRect(box, depth.cols, depth.rows);
  if (rect.area() <= 0) return mask;
  const double max_mm = options.max_depth_m * 1000.0;

  // The background planes, from the ring around the box.
  const int grow = std::max(options.ring_min_px,
                            static_cast<int>(std::lround(
                                options.ring * std::max(rect.width, rect.height))));
  const cv::Rect grown =
      cv::Rect(rect.x - grow, rect.y - grow, rect.width + 2 * grow, rect.height + 2 * grow) &
      cv::Rect(0, 0, depth.cols, depth.rows);
  const int ring_step =
      StepFor(static_cast<double>(grown.area() - rect.area()), options.max_samples / 4);
  std::vector<Eigen::Vector3d> ring;
  for (int v = grown.y; v < grown.y + grown.height; v += ring_step) {
    const uint16_t* row = depth.ptr<uint16_t>(v);
    for (int u = grown.x; u < grown.x + grown.width; u += ring_step) {
      if (rect.contains(cv::Point(u, v)) || row[u] == 0 || row[u] > max_mm) continue;
      ring.push_back(camera.BackProject(u, v, row[u] / 1000.0));
    }
  }
  const std::vector<Plane> planes = FindPlanes(std::move(ring), options);

  // The box's depths without the planes' pixels (and what lies behind them).
  cv::Mat kept = cv::Mat::zeros(depth.size(), CV_16UC1);
  for (int v = rect.y; v < rect.y + rect.height; ++v) {
    const uint16_t* row = depth.ptr<uint16_t>(v);
    uint16_t* out = kept.ptr<uint16_t>(v);
    for (int u = rect.x; u < rect.x + rect.width; ++u) {
      if (row[u] == 0 || row[u] > max_mm) continue;
      const Eigen::Vector3d p = camera.BackProject(u, v, row[u] / 1000.0);
      const double tolerance =
          options.plane_tolerance_m + options.plane_tolerance_per_m2 * p.z() * p.z();
      bool background = false;
      for (const Plane& plane : planes) background = background || plane.Distance(p) <= tolerance;
      if (!background) out[u] = row[u];
    }
  }

  // The surface the box bounds, and its connected regions.
  DepthModelOptions depth_options;
  depth_options.max_samples = options.max_samples;
  const DepthGaussian surface = FitVisibleTargetDepth(kept, box, depth_options, true);
  if (!surface.IsValid()) return mask;
  // Seeds: the pixels within the band of that surface. The object is the
  // depth-continuous regions around them (a box seen from above has a top
  // face receding far behind its front): neighbours join when their depths
  // differ by at most max_step_m + max_step_per_m * z, out to extend_m
  // beyond the band.
  const double low = surface.mean_mm - options.band_sigmas * surface.sigma_mm;
  const double high = surface.mean_mm + options.band_sigmas * surface.sigma_mm;
  const double wide_low = low - options.extend_m * 1000.0;
  const double wide_high = high + options.extend_m * 1000.0;
  const int w = rect.width;
  const int h = rect.height;
  std::vector<int> parent(static_cast<std::size_t>(w) * h, -1);  // -1: not a candidate
  const auto depth_at = [&](int i) { return kept.at<uint16_t>(rect.y + i / w, rect.x + i % w); };
  for (int i = 0; i < w * h; ++i) {
    const uint16_t d = depth_at(i);
    if (d != 0 && d >= wide_low && d <= wide_high) parent[static_cast<std::size_t>(i)] = i;
  }
  const auto find = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      parent[static_cast<std::size_t>(i)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
      i = parent[static_cast<std::size_t>(i)];
    }
    return i;
  };
  const auto joins = [&](int a, int b) {
    const double za = depth_at(a);
    const double zb = depth_at(b);
    const double step = 1000.0 * options.max_step_m + options.max_step_per_m * std::max(za, zb);
    return std::fabs(za - zb) <= step;
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int i = y * w + x;
      if (parent[static_cast<std::size_t>(i)] < 0) continue;
      // Right, below, and the two diagonals below (8-connected).
      const int neighbours[4][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};
      for (const auto& n : neighbours) {
        const int nx = x + n[0];
        const int ny = y + n[1];
        if (nx < 0 || nx >= w || ny >= h) continue;
        const int j = ny * w + nx;
        if (parent[static_cast<std::size_t>(j)] < 0 || !joins(i, j)) continue;
        const int ri = find(i);
        const int rj = find(j);
        if (ri != rj) parent[static_cast<std::size_t>(std::max(ri, rj))] = std::min(ri, rj);
      }
    }
  }
  // Regions by their number of seeds.
  std::unordered_map<int, int> seeds;
  for (int i = 0; i < w * h; ++i) {
    if (parent[static_cast<std::size_t>(i)] < 0) continue;
    const uint16_t d = depth_at(i);
    if (d >= low && d <= high) ++seeds[find(i)];
  }
  int biggest = 0;
  for (const auto& [root, count] : seeds) biggest = std::max(biggest, count);
  if (biggest == 0) return mask;
  for (int i = 0; i < w * h; ++i) {
    if (parent[static_cast<std::size_t>(i)] < 0) continue;
    const auto it = seeds.find(find(i));
    if (it != seeds.end() && it->second >= options.min_region_share * biggest) {
      mask.at<uint8_t>(rect.y + i / w, rect.x + i % w) = 255;
    }
  }
  return mask;
}

ObjectModel BuildObjectModel(const std::vector<ReferenceView>& views,
                             const Intrinsics& camera,
                             const ObjectModelOptions& options) {
  if (!options.Check()) throw std::invalid_argument("BuildObjectModel: invalid options");
  struct Sum {
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
    int count = 0;
  };
  std::unordered_map<uint64_t, Sum> voxels;
  const double inv = 1.0 / options.voxel_m;
  for (const ReferenceView& view : views) {
    RequireDepth(view.depth, camera, "BuildObjectModel");
    if (view.mask.type() != CV_8UC1 || view.mask.size() != view.depth.size()) {
      throw std::invalid_argument("BuildObjectModel: the mask must be CV_8UC1 of the depth's size");
    }
    for (int v = 0; v < view.depth.rows; v += options.pixel_stride) {
      const uint16_t* row = view.depth.ptr<uint16_t>(v);
      const uint8_t* in = view.mask.ptr<uint8_t>(v);
      for (int u = 0; u < view.depth.cols; u += options.pixel_stride) {
        if (in[u] == 0 || row[u] == 0) continue;
        const Eigen::Vector3d p = view.world_from_camera * camera.BackProject(u, v, row[u] / 1000.0);
        const Eigen::Vector3d cell = (p * inv).array().floor();
        if ((cell.cwiseAbs().array() >= static_cast<double>(kVoxelHalfRange - 1)).any()) continue;
        Sum& sum = voxels[VoxelKey(static_cast<int64_t>(cell.x()), static_cast<int64_t>(cell.y()),
                                   static_cast<int64_t>(cell.z()))];
        sum.xyz += p;
        ++sum.count;
      }
    }
  }
  std::vector<std::pair<uint64_t, Eigen::Vector3f>> kept;
  kept.reserve(voxels.size());
  for (const auto& [key, sum] : voxels) {
    const int64_t x = static_cast<int64_t>(key >> 42) - kVoxelHalfRange;
    const int64_t y = static_cast<int64_t>((key >> 21) & ((uint64_t{1} << 21) - 1)) - kVoxelHalfRange;
    const int64_t z = static_cast<int64_t>(key & ((uint64_t{1} << 21) - 1)) - kVoxelHalfRange;
    int neighbours = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          if ((dx || dy || dz) && voxels.count(VoxelKey(x + dx, y + dy, z + dz))) ++neighbours;
        }
      }
    }
    if (neighbours < options.min_neighbours) continue;
    kept.emplace_back(key, (sum.xyz / sum.count).cast<float>());
  }
  // In key order: the same views give the same model on any platform.
  std::sort(kept.begin(), kept.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  ObjectModel model;
  model.voxel_m = options.voxel_m;
  model.points.reserve(kept.size());
  for (const auto& [key, point] : kept) model.points.push_back(point);
  return model;
}

ProjectedObject ProjectObject(const ObjectModel& model,
                              const cv::Mat& depth,
                              const Eigen::Isometry3d& world_from_camera,
                              const Intrinsics& camera,
                              const ProjectionOptions& options) {
  if (!options.Check()) throw std::invalid_argument("ProjectObject: invalid options");
  if (!depth.empty()) RequireDepth(depth, camera, "ProjectObject");
  ProjectedObject result;
  result.model_points = model.Size();
  if (model.points.empty()) return result;
  const Eigen::Isometry3d camera_from_world = world_from_camera.inverse();
  const int width = camera.width;
  const int height = camera.height;

  // The model's own z-buffer over the image and half its size around it.
  const int cell = options.self_cell_px;
  const double canvas_x0 = -0.5 * width;
  const double canvas_y0 = -0.5 * height;
  const int cells_x = (2 * width + cell - 1) / cell;
  const int cells_y = (2 * height + cell - 1) / cell;
  std::vector<float> nearest(static_cast<std::size_t>(cells_x) * cells_y,
                             std::numeric_limits<float>::infinity());
  struct Projected {
    double u, v, z;
    int cell;  // -1 off the canvas
  };
  std::vector<Projected> projected;
  projected.reserve(model.points.size());
  for (const Eigen::Vector3f& point : model.points) {
    const Eigen::Vector3d p = camera_from_world * point.cast<double>();
    if (p.z() < options.min_depth_m) continue;
    const Eigen::Vector2d uv = camera.Project(p);
    Projected q{uv.x(), uv.y(), p.z(), -1};
    const double cu = std::floor((q.u - canvas_x0) / cell);
    const double cv = std::floor((q.v - canvas_y0) / cell);
    if (cu >= 0 && cv >= 0 && cu < cells_x && cv < cells_y) {
      q.cell = static_cast<int>(cv) * cells_x + static_cast<int>(cu);
      float& z = nearest[static_cast<std::size_t>(q.cell)];
      z = std::min(z, static_cast<float>(q.z));
    }
    projected.push_back(q);
  }

  double left = std::numeric_limits<double>::infinity();
  double top = left;
  double right = -left;
  double bottom = -left;
  const double half_voxel = 0.5 * model.voxel_m;
  for (const Projected& q : projected) {
    if (q.cell >= 0 && q.z > nearest[static_cast<std::size_t>(q.cell)] + options.self_tolerance_m) {
      continue;  // the object's own far side
    }
    ++result.unoccluded_points;
    const long col = std::lround(q.u);
    const long row = std::lround(q.v);
    if (col < 0 || row < 0 || col >= width || row >= height) continue;
    ++result.in_image_points;
    if (!depth.empty()) {
      const uint16_t d = depth.at<uint16_t>(static_cast<int>(row), static_cast<int>(col));
      const double tolerance =
          options.visibility_tolerance_m + options.visibility_tolerance_per_m * q.z;
      if (d != 0 && d / 1000.0 < q.z - tolerance) continue;  // something nearer hides it
      if (d != 0) {
        ++result.measured_points;
        if (d / 1000.0 > q.z + tolerance) ++result.behind_points;
      }
    }
    ++result.visible_points;
    // A pixel's centre is at +0.5; a point covers half a voxel around it.
    const double rx = std::max(0.5, camera.fx * half_voxel / q.z);
    const double ry = std::max(0.5, camera.fy * half_voxel / q.z);
    left = std::min(left, q.u + 0.5 - rx);
    right = std::max(right, q.u + 0.5 + rx);
    top = std::min(top, q.v + 0.5 - ry);
    bottom = std::max(bottom, q.v + 0.5 + ry);
  }
  result.visible_share = static_cast<double>(result.visible_points) / result.model_points;
  result.unoccluded_visible_share =
      result.unoccluded_points > 0
          ? static_cast<double>(result.visible_points) / result.unoccluded_points
          : 0.0;
  if (result.visible_points == 0 || result.visible_share < options.min_visible_share) {
    return result;
  }
  // Whole pixels, as ground truth is written: the pixels the points cover.
  const double x0 = std::floor(left - options.margin_px + 1e-6);
  const double y0 = std::floor(top - options.margin_px + 1e-6);
  const double x1 = std::ceil(right + options.margin_px - 1e-6);
  const double y1 = std::ceil(bottom + options.margin_px - 1e-6);
  const Box raw{x0, y0, x1 - x0, y1 - y0};
  const MaybeBox clipped = ClipToImage(raw, width, height);
  if (!clipped || clipped->w < options.min_box_px || clipped->h < options.min_box_px) {
    return result;
  }
  result.box = clipped;
  result.partly_occluded = result.unoccluded_visible_share < options.partly_occluded_below;
  return result;
}

}  // namespace rgbd::tracking
