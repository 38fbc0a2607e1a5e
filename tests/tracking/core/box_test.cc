#include "tracking/core/box.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace rgbd::tracking {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(BoxTest, EdgesAreExclusiveAndAreaHasNoPlusOne) {
  const Box box{10, 20, 30, 40};
  EXPECT_DOUBLE_EQ(box.Area(), 1200.0);
  EXPECT_DOUBLE_EQ(box.Right(), 40.0);
  EXPECT_DOUBLE_EQ(box.Bottom(), 60.0);
  EXPECT_DOUBLE_EQ(box.CenterX(), 25.0);
  EXPECT_DOUBLE_EQ(box.CenterY(), 40.0);
}

TEST(BoxTest, ValidNeedsFiniteCoordinatesAndPositiveSize) {
  EXPECT_TRUE((Box{0, 0, 1, 1}).IsValid());
  EXPECT_FALSE((Box{0, 0, 0, 1}).IsValid());
  EXPECT_FALSE((Box{0, 0, 1, -1}).IsValid());
  EXPECT_FALSE((Box{kNaN, 0, 1, 1}).IsValid());
  EXPECT_FALSE((Box{0, 0, std::numeric_limits<double>::infinity(), 1}).IsValid());
}

TEST(BoxTest, IouOfPartlyOverlappingBoxes) {
  // Intersection 5x10 = 50, union 100 + 100 - 50 = 150.
  const Box a{0, 0, 10, 10};
  const Box b{5, 0, 10, 10};
  EXPECT_DOUBLE_EQ(IntersectionArea(a, b), 50.0);
  EXPECT_DOUBLE_EQ(Iou(a, b), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(Iou(a, a), 1.0);
}

TEST(BoxTest, TouchingBoxesDoNotIntersect) {
  // [0, 10) and [10, 20) share no pixel.
  EXPECT_DOUBLE_EQ(IntersectionArea(Box{0, 0, 10, 10}, Box{10, 0, 10, 10}), 0.0);
  EXPECT_DOUBLE_EQ(Iou(Box{0, 0, 10, 10}, Box{10, 0, 10, 10}), 0.0);
  EXPECT_DOUBLE_EQ(Iou(Box{0, 0, 0, 0}, Box{0, 0, 0, 0}), 0.0);
}

TEST(BoxTest, ScaledAboutCenterKeepsTheCentre) {
  const Box b = ScaledAboutCenter(Box{10, 20, 40, 30}, 2.0);
  EXPECT_DOUBLE_EQ(b.x, -10.0);
  EXPECT_DOUBLE_EQ(b.y, 5.0);
  EXPECT_DOUBLE_EQ(b.w, 80.0);
  EXPECT_DOUBLE_EQ(b.h, 60.0);
}

TEST(BoxTest, CenterDistance) {
  EXPECT_DOUBLE_EQ(CenterDistance(Box{0, 0, 10, 10}, Box{3, 4, 10, 10}), 5.0);
}

TEST(BoxTest, ClipToImage) {
  const MaybeBox clipped = ClipToImage(Box{-5, 470, 20, 20}, 640, 480);
  ASSERT_TRUE(clipped.has_value());
  EXPECT_EQ(*clipped, (Box{0, 470, 15, 10}));
  EXPECT_FALSE(ClipToImage(Box{640, 0, 10, 10}, 640, 480).has_value());
  EXPECT_FALSE(ClipToImage(Box{-20, -20, 10, 10}, 640, 480).has_value());
}

TEST(BoxTest, ToStringForMessages) {
  EXPECT_EQ(ToString(MaybeBox(Box{1, 2, 3.5, 4})), "1,2,3.5,4");
  EXPECT_EQ(ToString(MaybeBox()), "none");
}

}  // namespace
}  // namespace rgbd::tracking
