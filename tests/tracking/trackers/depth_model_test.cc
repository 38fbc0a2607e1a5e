#include "tracking/trackers/depth_model.h"

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "tracking/trackers/hog_features.h"

namespace rgbd::tracking {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

cv::Mat Flat(uint16_t mm) { return cv::Mat(kHeight, kWidth, CV_16UC1, cv::Scalar(mm)); }

// Adds Gaussian noise of `sigma` mm to the valid pixels.
void AddNoise(cv::Mat& depth, double sigma, uint64_t seed) {
  cv::Mat noise(depth.size(), CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  for (int y = 0; y < depth.rows; ++y) {
    for (int x = 0; x < depth.cols; ++x) {
      uint16_t& d = depth.at<uint16_t>(y, x);
      if (d > 0) d = static_cast<uint16_t>(std::lround(d + noise.at<float>(y, x)));
    }
  }
}

// A 40 x 100 target at 2000 mm standing on a floor that recedes 20 mm a
// row upwards from the target's feet (kFeet), in front of a wall at 5000 mm.
const cv::Rect kStanding(140, 80, 40, 100);
constexpr int kFeet = 180;  // kStanding's bottom

cv::Mat StandingOnAFloor() {
  cv::Mat depth = Flat(5000);
  for (int y = 120; y < kHeight; ++y) depth.row(y).setTo(2000 + 20 * (kFeet - y));
  depth(kStanding).setTo(2000);
  return depth;
}

TEST(DepthModelTest, FitsTheTargetsGaussianAndIgnoresTheBackground) {
  cv::Mat depth = Flat(4000);
  depth(cv::Rect(100, 60, 70, 100)).setTo(2000);
  AddNoise(depth, 20.0, 1);
  // The box is 30 % background on the right.
  const Box box{100, 60, 100, 100};
  const DepthGaussian g = FitTargetDepth(depth, box);
  ASSERT_TRUE(g.IsValid());
  EXPECT_NEAR(g.mean_mm, 2000.0, 5.0);
  // The measured spread, or the floor (30 mm + twice the Kinect's noise).
  const double floor = 30.0 + 2.0 * KinectDepthSigmaMm(2000.0);
  EXPECT_NEAR(g.sigma_mm, std::max(20.0, floor), 3.0);
  EXPECT_NEAR(g.weight, 0.7, 0.03);
  EXPECT_NEAR(g.Density(g.mean_mm), 1.0 / (g.sigma_mm * std::sqrt(2.0 * M_PI)), 1e-9);
}

TEST(DepthModelTest, TheTargetIsTheNearestDominantMode) {
  // 45 % of the box at 1500 mm and 55 % at 2500 mm: both dominate, the
  // nearest is the target.
  cv::Mat depth = Flat(2500);
  depth(cv::Rect(100, 60, 45, 100)).setTo(1500);
  AddNoise(depth, 10.0, 2);
  EXPECT_NEAR(FitTargetDepth(depth, Box{100, 60, 100, 100}).mean_mm, 1500.0, 10.0);
  // A sliver in front (10 %) does not dominate.
  cv::Mat sliver = Flat(2500);
  sliver(cv::Rect(100, 60, 10, 100)).setTo(1500);
  EXPECT_NEAR(FitTargetDepth(sliver, Box{100, 60, 100, 100}).mean_mm, 2500.0, 10.0);
  // No depth at all: no model.
  EXPECT_FALSE(FitTargetDepth(Flat(0), Box{100, 60, 100, 100}).IsValid());
}

// A target coming out from behind an occluder: the occluder, nearer and
// dominant, is FitTargetDepth's choice; past the occluder the target's own
// depth is found, its weight a share of the whole box.
TEST(DepthModelTest, FitPastTheOccluderFindsTheTargetBehindIt) {
  cv::Mat depth = Flat(4500);
  depth(cv::Rect(100, 60, 100, 100)).setTo(2500);  // the target
  depth(cv::Rect(100, 60, 55, 100)).setTo(1200);   // the occluder over its left half
  AddNoise(depth, 10.0, 5);
  const Box box{100, 60, 100, 100};
  EXPECT_NEAR(FitTargetDepth(depth, box).mean_mm, 1200.0, 15.0);
  DepthGaussian occluder;
  occluder.mean_mm = 1200.0;
  occluder.sigma_mm = 25.0;
  occluder.weight = 0.55;
  const DepthGaussian past = FitTargetDepthPast(depth, box, occluder, 2.5);
  ASSERT_TRUE(past.IsValid());
  EXPECT_NEAR(past.mean_mm, 2500.0, 15.0);
  EXPECT_NEAR(past.weight, 0.45, 0.03);
  // Without an occluder model it is FitTargetDepth.
  const DepthGaussian plain = FitTargetDepthPast(depth, box, DepthGaussian{}, 2.5);
  EXPECT_EQ(plain.mean_mm, FitTargetDepth(depth, box).mean_mm);
  // All of the box at the occluder's depth: nothing past it.
  EXPECT_FALSE(FitTargetDepthPast(Flat(1200), box, occluder, 2.5).IsValid());
}

TEST(DepthModelTest, OcclusionLikelihoodRisesAsAnOccluderEnters) {
  const Box box{100, 60, 80, 100};
  cv::Mat scene = Flat(4000);
  scene(cv::Rect(100, 60, 80, 100)).setTo(2500);
  const DepthGaussian target = FitTargetDepth(scene, box);
  ASSERT_NEAR(target.mean_mm, 2500.0, 1.0);
  double last = -1.0;
  for (int covered = 0; covered <= 80; covered += 10) {
    cv::Mat depth = scene.clone();
    if (covered > 0) depth(cv::Rect(100, 40, covered, 160)).setTo(1800);  // from the left
    AddNoise(depth, 15.0, static_cast<uint64_t>(covered) + 3);
    const double o = OcclusionLikelihood(depth, box, target);
    EXPECT_NEAR(o, covered / 80.0, 0.02) << covered << " columns covered";
    EXPECT_GT(o, last);
    last = o;
  }
  // The target's own noise and a slight approach are not an occluder.
  cv::Mat closer = scene.clone();
  closer(cv::Rect(100, 60, 80, 100)).setTo(2470);
  AddNoise(closer, 15.0, 99);
  EXPECT_LT(OcclusionLikelihood(closer, box, target), 0.05);
}

TEST(DepthModelTest, FitNearFollowsTheTargetNotTheOccluder) {
  const Box box{100, 60, 80, 100};
  cv::Mat depth = Flat(4000);
  depth(cv::Rect(100, 60, 80, 100)).setTo(2400);
  depth(cv::Rect(100, 60, 50, 100)).setTo(1700);  // an occluder covers 5/8
  AddNoise(depth, 15.0, 4);
  DepthGaussian prior;
  prior.mean_mm = 2450.0;
  prior.sigma_mm = 60.0;
  const DepthGaussian near = FitDepthNear(depth, box, prior);
  EXPECT_NEAR(near.mean_mm, 2400.0, 10.0);
  // The occluder's own model: the mode in front.
  const DepthGaussian occluder = FitOccluderDepth(depth, box, near);
  EXPECT_NEAR(occluder.mean_mm, 1700.0, 10.0);
  // Blending moves part of the way.
  const DepthGaussian blended = BlendDepth(prior, near, 0.5);
  EXPECT_NEAR(blended.mean_mm, 0.5 * (2450.0 + near.mean_mm), 1e-9);
  // Nothing near the prior: no fit.
  prior.mean_mm = 3300.0;
  EXPECT_FALSE(FitDepthNear(Flat(1000), box, prior).IsValid());
}

TEST(DepthModelTest, TightenFindsTheTargetAndKeepsTheFloorOut) {
  cv::Mat depth = StandingOnAFloor();
  const cv::Rect& target = kStanding;
  AddNoise(depth, 8.0, 5);
  const Box loose{130, 70, 70, 120};  // the target is in its left part
  const DepthGaussian g = FitTargetDepth(depth, Box{145, 90, 30, 80});
  const MaybeBox tight = TightenToDepth(depth, loose, g);
  ASSERT_TRUE(tight.has_value());
  EXPECT_NEAR(tight->x, target.x, 2.0);
  EXPECT_NEAR(tight->Right(), target.x + target.width, 2.0);
  EXPECT_NEAR(tight->y, target.y, 2.0);
  // The floor band at the feet's depth adds a few rows at most.
  EXPECT_GE(tight->Bottom(), target.y + target.height - 1);
  EXPECT_LE(tight->Bottom(), target.y + target.height + 16);

  // Re-centring moves the loose box towards the target's centre.
  const Box moved = RecentreOnDepth(depth, loose, g);
  EXPECT_LT(moved.CenterX(), loose.CenterX());
  EXPECT_LT(std::abs(moved.CenterX() - (target.x + 20.0)),
            std::abs(loose.CenterX() - (target.x + 20.0)));
  // Nothing at the target's depth: no box.
  EXPECT_FALSE(TightenToDepth(Flat(5000), loose, g).has_value());
}

TEST(DepthModelTest, TightenSkipsTheFloorRowsEvenAtALowFill) {
  // The tracker's fill (0.05, to keep a person's arms): without skipping
  // the floor, its band at the feet's depth puts every column on.
  cv::Mat depth = StandingOnAFloor();
  const cv::Rect& target = kStanding;
  const int bottom = kFeet;
  AddNoise(depth, 8.0, 6);
  const Box tracked{135, 75, 50, 110};
  const DepthGaussian g = FitTargetDepth(depth, Box{145, 90, 30, 80});
  ASSERT_NEAR(g.mean_mm, 2000.0, 10.0);
  const MaybeBox tight = TightenToDepth(depth, tracked, g, {}, 0.1, 0.05);
  ASSERT_TRUE(tight.has_value());
  EXPECT_NEAR(tight->x, target.x, 2.0);
  EXPECT_NEAR(tight->Right(), target.x + target.width, 2.0);
  EXPECT_NEAR(tight->y, target.y, 2.0);
  EXPECT_NEAR(tight->Bottom(), bottom, 4.0);
  const MaybeBox floored = TightenToDepth(depth, tracked, g, {}, 0.1, 0.05, false);
  ASSERT_TRUE(floored.has_value());
  EXPECT_GT(floored->w, target.width + 8);  // the band widened it
  EXPECT_GT(floored->Bottom(), bottom + 4);
}

TEST(DepthModelTest, TheVisibleTargetTouchesAllFourSidesOfItsBox) {
  // A thin figure (a head and body column, arms as a bar) at 3000 mm, its
  // legs 200 mm farther (two modes, one surface), in front of a wall at
  // 5000 mm that fills most of the figure's minimal box.
  cv::Mat depth = Flat(5000);
  depth(cv::Rect(150, 60, 12, 60)).setTo(3000);   // head and body
  depth(cv::Rect(150, 120, 12, 60)).setTo(3200);  // legs, to the bottom
  depth(cv::Rect(120, 100, 72, 8)).setTo(3000);   // arms, left to right
  AddNoise(depth, 10.0, 7);
  const Box person{120, 60, 72, 120};
  EXPECT_NEAR(FitTargetDepth(depth, person).mean_mm, 5000.0, 20.0);  // the wall
  const DepthGaussian visible = FitVisibleTargetDepth(depth, person);
  EXPECT_GT(visible.mean_mm, 2980.0);
  EXPECT_LT(visible.mean_mm, 3220.0);
  // The whole surface: torso and legs within 2.5 sigma of one Gaussian.
  const DepthGaussian whole = FitVisibleTargetDepth(depth, person, {}, true);
  EXPECT_GT(whole.mean_mm, 3020.0);
  EXPECT_LT(whole.mean_mm, 3180.0);
  EXPECT_LT(std::abs(3000.0 - whole.mean_mm), 2.5 * whole.sigma_mm);
  EXPECT_LT(std::abs(3200.0 - whole.mean_mm), 2.5 * whole.sigma_mm);

  // An animal at 3000 mm behind a crate at 1500 mm that covers the lower
  // right of its box: the crate is nearer and bigger but touches only two
  // sides.
  cv::Mat scene = Flat(5000);
  scene(cv::Rect(100, 100, 100, 60)).setTo(3000);  // the animal's visible part
  scene(cv::Rect(130, 120, 70, 80)).setTo(1500);   // crate, to below the box
  scene(cv::Rect(100, 100, 20, 20)).setTo(5000);   // a corner of wall
  AddNoise(scene, 10.0, 8);
  const Box animal{100, 100, 100, 60};
  EXPECT_NEAR(FitTargetDepth(scene, animal).mean_mm, 1500.0, 20.0);  // the crate
  EXPECT_NEAR(FitVisibleTargetDepth(scene, animal).mean_mm, 3000.0, 20.0);
}

TEST(DepthModelTest, TightenKeepsTheGroundOutBesideAnOccluder) {
  // The standing target; a crate at 1200 mm stands on the floor at the right end of the grown box, so no
  // floor row has the same depth at both ends. The target's Gaussian is
  // wide (a whole surface), so the floor near the feet agrees with it.
  cv::Mat depth = StandingOnAFloor();
  const cv::Rect& target = kStanding;
  const int bottom = kFeet;
  depth(cv::Rect(186, 150, 70, 90)).setTo(1200);  // the crate, to the image's bottom
  AddNoise(depth, 8.0, 9);
  const Box tracked{135, 75, 50, 110};
  DepthGaussian g;
  g.mean_mm = 2000.0;
  g.sigma_mm = 60.0;
  const MaybeBox tight = TightenToDepth(depth, tracked, g, {}, 0.1, 0.01);
  ASSERT_TRUE(tight.has_value());
  EXPECT_NEAR(tight->x, target.x, 2.0);
  EXPECT_NEAR(tight->Right(), target.x + target.width, 2.0);
  EXPECT_NEAR(tight->y, target.y, 2.0);
  EXPECT_NEAR(tight->Bottom(), bottom, 4.0);
  // Without skipping, the floor's band at the feet widens and lowers it.
  const MaybeBox floored = TightenToDepth(depth, tracked, g, {}, 0.1, 0.01, false);
  ASSERT_TRUE(floored.has_value());
  EXPECT_LT(floored->x, target.x - 3);
  EXPECT_GT(floored->Bottom(), bottom + 4);
}

TEST(DepthModelTest, TightenKeepsTheUpperHalfOfABall) {
  // A ball's upper half recedes going up the image as a floor does, but it
  // is surrounded by the wall, not connected to the box's sides.
  cv::Mat depth = Flat(5000);
  const cv::Point centre(160, 120);
  constexpr int kRadius = 40;  // pixels; 150 mm
  for (int y = centre.y - kRadius; y <= centre.y + kRadius; ++y) {
    for (int x = centre.x - kRadius; x <= centre.x + kRadius; ++x) {
      const double r2 = (std::pow(x - centre.x, 2) + std::pow(y - centre.y, 2)) / (kRadius * kRadius);
      if (r2 <= 1.0) depth.at<uint16_t>(y, x) = static_cast<uint16_t>(2000 - 150 * std::sqrt(1 - r2));
    }
  }
  AddNoise(depth, 5.0, 10);
  const Box ball{120, 80, 81, 81};
  const DepthGaussian g = FitTargetDepth(depth, ball);
  const MaybeBox tight = TightenToDepth(depth, Box{118, 78, 85, 85}, g, {}, 0.1, 0.01);
  ASSERT_TRUE(tight.has_value());
  EXPECT_NEAR(tight->y, ball.y, 3.0);
  EXPECT_NEAR(tight->Bottom(), ball.Bottom(), 3.0);
  EXPECT_NEAR(tight->x, ball.x, 3.0);
  EXPECT_NEAR(tight->Right(), ball.Right(), 3.0);
}

TEST(DepthModelTest, AVisibleTargetMayMissOneSide) {
  // A person at 2700 mm, a band of missing depth down their left side (the
  // sensor's shadow) and a cabinet at 1600 mm over their lower left,
  // touching the box's left and bottom; a wall at 5400 mm. The person
  // touches three sides, the cabinet two; the cabinet is the nearest mode
  // with more than half the biggest mass.
  cv::Mat depth = Flat(5400);
  depth(cv::Rect(155, 40, 45, 160)).setTo(2700);  // the person
  depth(cv::Rect(147, 40, 8, 80)).setTo(0);       // the shadow
  depth(cv::Rect(140, 120, 40, 80)).setTo(1600);  // the cabinet
  AddNoise(depth, 10.0, 11);
  const Box person{140, 40, 60, 160};
  EXPECT_NEAR(FitTargetDepth(depth, person).mean_mm, 1600.0, 20.0);
  EXPECT_NEAR(FitVisibleTargetDepth(depth, person).mean_mm, 2700.0, 20.0);
  EXPECT_NEAR(FitVisibleTargetDepth(depth, person, {}, true).mean_mm, 2700.0, 20.0);
}

TEST(DepthModelTest, Histogram) {
  cv::Mat depth = Flat(3000);
  depth(cv::Rect(100, 60, 50, 100)).setTo(1510);
  depth(cv::Rect(150, 60, 10, 100)).setTo(0);  // missing
  const DepthHistogram h = ComputeDepthHistogram(depth, Box{100, 60, 100, 100}, 50.0);
  EXPECT_EQ(h.pixels, 10000);
  EXPECT_EQ(h.valid, 9000);
  EXPECT_EQ(std::accumulate(h.counts.begin(), h.counts.end(), 0), 9000);
  EXPECT_DOUBLE_EQ(h.first_mm, 1500.0);
  EXPECT_EQ(h.counts.front(), 5000);
  EXPECT_EQ(h.counts.back(), 4000);
  EXPECT_EQ(h.counts.size(), 31u);  // 1500 .. 3000 in bins of 50
  EXPECT_THROW(ComputeDepthHistogram(depth, Box{0, 0, 10, 10}, 0.0), std::invalid_argument);
  EXPECT_THROW(FitTargetDepth(cv::Mat(10, 10, CV_32FC1), Box{0, 0, 5, 5}),
               std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
