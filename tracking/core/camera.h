#pragma once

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

  bool Check() const {
    return fx > 0.0 && fy > 0.0 && width > 0 && height > 0;
  }
  bool operator==(const Intrinsics& o) const {
    return fx == o.fx && fy == o.fy && cx == o.cx && cy == o.cy &&
           width == o.width && height == o.height;
  }
};

}  // namespace rgbd::tracking
