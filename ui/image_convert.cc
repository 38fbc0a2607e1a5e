#include "ui/image_convert.h"

#include <opencv2/imgproc.hpp>

namespace rgbd::ui {

QImage BgrToQImage(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  QImage image(bgr.cols, bgr.rows, QImage::Format_RGB888);
  // Convert straight into the QImage's rows (its stride may be padded).
  cv::Mat view(bgr.rows, bgr.cols, CV_8UC3, image.bits(),
               static_cast<size_t>(image.bytesPerLine()));
  cv::cvtColor(bgr, view, cv::COLOR_BGR2RGB);
  return image;
}

}  // namespace rgbd::ui
