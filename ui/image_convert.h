#pragma once

#include <QImage>
#include <opencv2/core.hpp>

namespace rgbd::ui {

// A deep copy of a BGR CV_8UC3 image as a QImage (RGB888).
QImage BgrToQImage(const cv::Mat& bgr);

}  // namespace rgbd::ui
