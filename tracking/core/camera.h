#pragma once

#include <Eigen/Core>

namespace rgbd::tracking {

// Pinhole intrinsics of the depth-registered colour camera, in pixels.
struct Intrinsics {
  // Defaults: the Kinect geometry that PTB's frames.json records.
  double fx = 575.8157496;
  double fy = 575.8157496;
  double cx = 320.0;
  double cy = 240.0;
  int width = 640;
  int height = 480;

  // Pixel (u, v) seen at depth z (metres) as a camera point, x right, y
  // down, z along the optical axis: ((u - cx) z / fx, (v - cy) z / fy, z).
  Eigen::Vector3d BackProject(double u, double v, double z) const {
    return {(u - cx) * z / fx, (v - cy) * z / fy, z};
  }
  // The pixel of a camera point in front of the camera (p.z() > 0).
  Eigen::Vector2d Project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
  }

  bool Check() const {
    return fx > 0.0 && fy > 0.0 && width > 0 && height > 0;
  }
  bool operator==(const Intrinsics& o) const {
    return fx == o.fx && fy == o.fy && cx == o.cx && cy == o.cy &&
           width == o.width && height == o.height;
  }
};

}  // namespace rgbd::tracking
