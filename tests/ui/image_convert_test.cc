#include "ui/image_convert.h"

#include <gtest/gtest.h>

namespace rgbd::ui {
namespace {

TEST(ImageConvertTest, SwapsChannelsAndKeepsEveryPixelAtAnOddWidth) {
  // 7 pixels wide: QImage pads RGB888 rows to 4 bytes, the Mat does not.
  cv::Mat bgr(3, 7, CV_8UC3);
  for (int r = 0; r < bgr.rows; ++r) {
    for (int c = 0; c < bgr.cols; ++c) {
      bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<uchar>(10 * c), static_cast<uchar>(50 + r),
                                          static_cast<uchar>(200 - c));
    }
  }
  const QImage image = BgrToQImage(bgr);
  ASSERT_EQ(image.width(), 7);
  ASSERT_EQ(image.height(), 3);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 7; ++c) {
      const QColor color = image.pixelColor(c, r);
      EXPECT_EQ(color.red(), 200 - c);
      EXPECT_EQ(color.green(), 50 + r);
      EXPECT_EQ(color.blue(), 10 * c);
    }
  }
}

TEST(ImageConvertTest, TheImageOwnsItsPixels) {
  cv::Mat bgr(2, 2, CV_8UC3, cv::Scalar(1, 2, 3));
  const QImage image = BgrToQImage(bgr);
  bgr.setTo(cv::Scalar(9, 9, 9));
  EXPECT_EQ(image.pixelColor(0, 0), QColor(3, 2, 1));
}

}  // namespace
}  // namespace rgbd::ui
