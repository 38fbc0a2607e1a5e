#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rgbd::tracking {

// An axis-aligned box in pixels with the top-left corner at (x, y). It covers
// [x, x + w) x [y, y + h): its area is w * h (the PTB protocol adds no +1).
struct Box {
  double x = 0.0;
  double y = 0.0;
  double w = 0.0;
  double h = 0.0;

  double Area() const { return w * h; }
  double Right() const { return x + w; }
  double Bottom() const { return y + h; }
  double CenterX() const { return x + 0.5 * w; }
  double CenterY() const { return y + 0.5 * h; }
  // Finite coordinates and a positive size.
  bool IsValid() const;

  bool operator==(const Box& other) const {
    return x == other.x && y == other.y && w == other.w && h == other.h;
  }
  bool operator!=(const Box& other) const { return !(*this == other); }
};

// A box, or none: the target is fully occluded, out of view, or not found.
using MaybeBox = std::optional<Box>;

// Area of the intersection of two boxes (0 when they do not overlap).
double IntersectionArea(const Box& a, const Box& b);

// Intersection over union; 0 when the union is empty.
double Iou(const Box& a, const Box& b);

// Euclidean distance between the box centres.
double CenterDistance(const Box& a, const Box& b);

// `box` scaled by `factor` about its centre (a search region around it).
Box ScaledAboutCenter(const Box& box, double factor);

// The part of `box` inside the image [0, width) x [0, height); none when empty.
MaybeBox ClipToImage(const Box& box, int width, int height);

// "x,y,w,h" or "none", for messages.
std::string ToString(const MaybeBox& box);

}  // namespace rgbd::tracking
