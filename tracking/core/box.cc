#include "tracking/core/box.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rgbd::tracking {

bool Box::IsValid() const {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(w) &&
         std::isfinite(h) && w > 0.0 && h > 0.0;
}

double IntersectionArea(const Box& a, const Box& b) {
  const double iw = std::min(a.Right(), b.Right()) - std::max(a.x, b.x);
  const double ih = std::min(a.Bottom(), b.Bottom()) - std::max(a.y, b.y);
  if (iw <= 0.0 || ih <= 0.0) return 0.0;
  return iw * ih;
}

double Iou(const Box& a, const Box& b) {
  const double inter = IntersectionArea(a, b);
  const double uni = a.Area() + b.Area() - inter;
  if (uni <= 0.0) return 0.0;
  return inter / uni;
}

double CenterDistance(const Box& a, const Box& b) {
  return std::hypot(a.CenterX() - b.CenterX(), a.CenterY() - b.CenterY());
}

Box ScaledAboutCenter(const Box& box, double factor) {
  const double w = box.w * factor;
  const double h = box.h * factor;
  return Box{box.CenterX() - 0.5 * w, box.CenterY() - 0.5 * h, w, h};
}

MaybeBox ClipToImage(const Box& box, int width, int height) {
  const double x0 = std::max(box.x, 0.0);
  const double y0 = std::max(box.y, 0.0);
  const double x1 = std::min(box.Right(), static_cast<double>(width));
  const double y1 = std::min(box.Bottom(), static_cast<double>(height));
  if (x1 <= x0 || y1 <= y0) return std::nullopt;
  return Box{x0, y0, x1 - x0, y1 - y0};
}

std::string ToString(const MaybeBox& box) {
  if (!box) return "none";
  std::ostringstream out;
  out << box->x << ',' << box->y << ',' << box->w << ',' << box->h;
  return out.str();
}

}  // namespace rgbd::tracking
