// CT (compressive tracking) on hand-made frames with an exact ground truth:
// a textured square translating over a textured background.
#include "tracking/trackers/ct_tracker.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/tracking/trackers/square_scene.h"
#include "tracking/core/box.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::tracking {
namespace {

using Scene = test::SquareScene;
constexpr int kWidth = Scene::kWidth;
constexpr int kHeight = Scene::kHeight;
constexpr int kSide = Scene::kSide;

// The square at frame i: known, uneven steps of up to 6 px a frame (inside
// the search radius of 20 px), first right and down, then back left.
Box TruthAt(int i) {
  const int dx[] = {0, 3, 6, 4, 5, 2, 6, 3, 5, 4, 6, 1, -3, -5, -6, -2, -4, -6, -3, -5,
                    -1, 0, 2, 5, 6};
  const int dy[] = {0, 1, 2, -1, 3, 0, 2, 1, -2, 2, 3, 1, 0, -2, -3, 1, 2, 0, -1, -2,
                    3, 4, 2, 1, 0};
  double x = 60.0;
  double y = 70.0;
  for (int k = 1; k <= i; ++k) {
    x += dx[k % 25];
    y += dy[k % 25];
  }
  return Box{x, y, kSide, kSide};
}

std::vector<TrackResult> Track(Tracker& tracker, int frames) {
  const Scene scene;
  tracker.Init(scene.Render(TruthAt(0), 0), TruthAt(0));
  std::vector<TrackResult> out;
  for (int i = 1; i < frames; ++i) out.push_back(tracker.Update(scene.Render(TruthAt(i), i)));
  return out;
}

TEST(CtTrackerTest, FollowsAKnownTranslation) {
  CtTracker tracker;
  const std::vector<TrackResult> results = Track(tracker, 25);
  double worst = 0.0;
  for (size_t k = 0; k < results.size(); ++k) {
    const int i = static_cast<int>(k) + 1;
    ASSERT_TRUE(results[k].box) << "CT always outputs a box; frame " << i;
    EXPECT_EQ(results[k].box->w, kSide);
    EXPECT_EQ(results[k].box->h, kSide);
    EXPECT_GT(results[k].confidence, 0.5) << "frame " << i;
    EXPECT_LT(results[k].confidence, 1.0 + 1e-12) << "frame " << i;
    const double error = CenterDistance(*results[k].box, TruthAt(i));
    worst = std::max(worst, error);
    EXPECT_LT(error, 3.0) << "frame " << i;
  }
  RecordProperty("worst_center_error", std::to_string(worst));
  // The square ends far from where it started: a stuck box would fail above.
  EXPECT_GT(CenterDistance(TruthAt(0), TruthAt(12)), 40.0);
}

TEST(CtTrackerTest, TheClassifierSeparatesTargetFromBackgroundAfterInit) {
  CtTracker tracker;
  const Scene scene;
  const RgbdFrame frame = scene.Render(TruthAt(0), 0);
  tracker.Init(frame, TruthAt(0));
  const cv::Point at(static_cast<int>(TruthAt(0).x), static_cast<int>(TruthAt(0).y));
  EXPECT_EQ(tracker.CurrentBox(), cv::Rect(at.x, at.y, kSide, kSide));
  EXPECT_GT(tracker.Response(frame, at), 0.0);
  // Positive nearby, inside the positive radius.
  EXPECT_GT(tracker.Response(frame, at + cv::Point(2, -2)), 0.0);
  // Negative in the negative annulus, and far away.
  for (const cv::Point& offset : {cv::Point(20, 0), cv::Point(0, -20), cv::Point(-15, 15),
                                  cv::Point(150, 100), cv::Point(-60, 120)}) {
    EXPECT_LT(tracker.Response(frame, at + offset), 0.0) << offset;
  }
}

TEST(CtTrackerTest, FeaturesAreDeterministicForASeed) {
  const Scene scene;
  const RgbdFrame frame = scene.Render(TruthAt(0), 0);
  CtTracker a;
  CtTracker b;
  a.Init(frame, TruthAt(0));
  b.Init(frame, TruthAt(0));
  ASSERT_EQ(a.FeatureRects().size(), 50u);
  for (size_t i = 0; i < a.FeatureRects().size(); ++i) {
    const std::vector<CtRect>& ra = a.FeatureRects()[i];
    const std::vector<CtRect>& rb = b.FeatureRects()[i];
    ASSERT_EQ(ra.size(), rb.size());
    EXPECT_GE(ra.size(), 2u);
    EXPECT_LE(ra.size(), 4u);
    for (size_t r = 0; r < ra.size(); ++r) {
      EXPECT_EQ(ra[r].rect, rb[r].rect);
      EXPECT_EQ(ra[r].weight, rb[r].weight);
      EXPECT_FLOAT_EQ(std::abs(ra[r].weight), 1.0f / std::sqrt(static_cast<float>(ra.size())));
      // Inside the box.
      EXPECT_EQ(ra[r].rect & cv::Rect(0, 0, kSide, kSide), ra[r].rect);
      EXPECT_GT(ra[r].rect.area(), 0);
    }
  }
  EXPECT_EQ(a.Features(frame, {60, 70}), b.Features(frame, {60, 70}));

  // The whole run repeats; re-Init reseeds, so history does not matter.
  const std::vector<TrackResult> first = Track(a, 12);
  const std::vector<TrackResult> second = Track(b, 12);
  const std::vector<TrackResult> again = Track(a, 12);
  ASSERT_EQ(first.size(), second.size());
  for (size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].box, second[k].box);
    EXPECT_EQ(first[k].confidence, second[k].confidence);
    EXPECT_EQ(first[k].box, again[k].box);
    EXPECT_EQ(first[k].confidence, again[k].confidence);
  }

  // Another seed, another matrix.
  CtOptions other;
  other.seed = 12345;
  CtTracker c(other);
  c.Init(frame, TruthAt(0));
  int same = 0;
  for (size_t i = 0; i < a.FeatureRects().size(); ++i) {
    if (a.FeatureRects()[i].size() == c.FeatureRects()[i].size() &&
        a.FeatureRects()[i][0].rect == c.FeatureRects()[i][0].rect) {
      ++same;
    }
  }
  EXPECT_LT(same, 5);
}

TEST(CtTrackerTest, FeaturesScaleWithTheBox) {
  const Scene scene;
  const RgbdFrame frame = scene.Render(TruthAt(0), 0);
  CtTracker small;
  CtTracker large;
  small.Init(frame, Box{20, 30, 40, 30});
  large.Init(frame, Box{100, 80, 120, 90});  // three times as large
  ASSERT_EQ(small.FeatureRects().size(), large.FeatureRects().size());
  for (size_t i = 0; i < small.FeatureRects().size(); ++i) {
    const std::vector<CtRect>& rs = small.FeatureRects()[i];
    const std::vector<CtRect>& rl = large.FeatureRects()[i];
    ASSERT_EQ(rs.size(), rl.size());
    for (size_t r = 0; r < rs.size(); ++r) {
      // Rounding to pixels: within 3 px (one pixel of the small box).
      EXPECT_NEAR(rl[r].rect.x, 3 * rs[r].rect.x, 3) << i;
      EXPECT_NEAR(rl[r].rect.y, 3 * rs[r].rect.y, 3) << i;
      EXPECT_NEAR(rl[r].rect.width, 3 * rs[r].rect.width, 3) << i;
      EXPECT_NEAR(rl[r].rect.height, 3 * rs[r].rect.height, 3) << i;
      EXPECT_EQ(rl[r].weight, rs[r].weight);
      EXPECT_EQ(rl[r].rect & cv::Rect(0, 0, 120, 90), rl[r].rect);
    }
  }

  // On the image scaled by 3 about the origin, a box scaled with it sees
  // the same features times 9 (sums over 9 times the pixels), up to the
  // pixel rounding of the rectangles and the resampling.
  RgbdFrame big = frame;
  cv::resize(frame.color, big.color, cv::Size(), 3.0, 3.0, cv::INTER_NEAREST);
  small.Init(frame, Box{60, 70, 40, 40});
  large.Init(big, Box{180, 210, 120, 120});
  const std::vector<double> vs = small.Features(frame, {60, 70});
  const std::vector<double> vl = large.Features(big, {180, 210});
  double diff = 0.0;
  double norm = 0.0;
  for (size_t i = 0; i < vs.size(); ++i) {
    diff += (vl[i] - 9.0 * vs[i]) * (vl[i] - 9.0 * vs[i]);
    norm += vl[i] * vl[i];
  }
  EXPECT_LT(std::sqrt(diff / norm), 0.05);
}

TEST(CtTrackerTest, BoxesStayInsideTheImage) {
  CtTracker tracker;
  const Scene scene;
  // Clipped at Init.
  const Box left{-16.0, 90.0, kSide, kSide};
  tracker.Init(scene.Render(left, 0), left);
  EXPECT_EQ(tracker.CurrentBox(), cv::Rect(0, 90, kSide - 16, kSide));
  // Leaving through the right border at 8 px a frame.
  const auto at = [](int i) { return Box{220.0 + 8.0 * i, 90.0, kSide, kSide}; };
  tracker.Init(scene.Render(at(0), 0), at(0));
  for (int i = 1; at(i).x < kWidth + 8; ++i) {
    const TrackResult result = tracker.Update(scene.Render(at(i), i));
    ASSERT_TRUE(result.box) << i;
    EXPECT_GE(result.box->x, 0.0);
    EXPECT_GE(result.box->y, 0.0);
    EXPECT_LE(result.box->Right(), kWidth);
    EXPECT_LE(result.box->Bottom(), kHeight);
    EXPECT_GT(result.confidence, 0.0);
    EXPECT_LT(result.confidence, 1.0 + 1e-12);
  }
}

TEST(CtTrackerTest, RejectsInvalidInitBoxesAndImages) {
  CtTracker tracker;
  const RgbdFrame frame = Scene().Render(TruthAt(0), 0);
  const double nan = std::nan("");
  EXPECT_THROW(tracker.Init(frame, Box{nan, 10, 20, 20}), std::invalid_argument);
  EXPECT_THROW(tracker.Init(frame, Box{10, 10, 0, 20}), std::invalid_argument);
  EXPECT_THROW(tracker.Init(frame, Box{10, 10, 20, -5}), std::invalid_argument);
  EXPECT_THROW(tracker.Init(frame, Box{kWidth, 10, 20, 20}), std::invalid_argument);
  EXPECT_THROW(tracker.Init(frame, Box{10, -30, 20, 20}), std::invalid_argument);
  RgbdFrame grey = frame;
  cv::cvtColor(frame.color, grey.color, cv::COLOR_BGR2GRAY);
  EXPECT_THROW(tracker.Init(grey, TruthAt(0)), std::invalid_argument);
  RgbdFrame empty = frame;
  empty.color = cv::Mat();
  EXPECT_THROW(tracker.Init(empty, TruthAt(0)), std::invalid_argument);
  // Not started yet: a bug of the caller.
  EXPECT_THROW(tracker.Update(frame), std::logic_error);
  EXPECT_THROW(tracker.Response(frame, {0, 0}), std::logic_error);
  tracker.Init(frame, TruthAt(0));
  EXPECT_THROW(tracker.Update(grey), std::invalid_argument);
  EXPECT_THROW(tracker.Features(frame, {kWidth - 10, 0}), std::invalid_argument);
}

TEST(CtTrackerTest, InvalidOptionsAreRejected) {
  EXPECT_TRUE(CtOptions().Check());
  const auto invalid = [](auto change) {
    CtOptions options;
    change(options);
    EXPECT_FALSE(options.Check());
    EXPECT_THROW(CreateCtTracker(options), std::invalid_argument);
    EXPECT_THROW(CtTracker{options}, std::invalid_argument);
  };
  invalid([](CtOptions& o) { o.num_features = 0; });
  invalid([](CtOptions& o) { o.min_rects = 0; });
  invalid([](CtOptions& o) { o.min_rects = 5; });  // above max_rects
  invalid([](CtOptions& o) { o.positive_radius = 0.0; });
  invalid([](CtOptions& o) { o.positive_radius = 10.0; });  // beyond the annulus' inside
  invalid([](CtOptions& o) { o.negative_outer_radius = 8.0; });
  invalid([](CtOptions& o) { o.max_negatives = 0; });
  invalid([](CtOptions& o) { o.search_radius = -1.0; });
  invalid([](CtOptions& o) { o.search_step = 0; });
  invalid([](CtOptions& o) { o.learning_rate = 1.0; });
  invalid([](CtOptions& o) { o.learning_rate = -0.1; });
  invalid([](CtOptions& o) { o.confidence_scale = 0.0; });
  invalid([](CtOptions& o) { o.search_radius = std::nan(""); });
}

TEST(CtTrackerTest, CoarseSearchStillFollows) {
  CtOptions options;
  options.search_step = 2;
  CtTracker tracker(options, "ct-coarse");
  EXPECT_EQ(tracker.Name(), "ct-coarse");
  const std::vector<TrackResult> results = Track(tracker, 25);
  for (size_t k = 0; k < results.size(); ++k) {
    ASSERT_TRUE(results[k].box);
    // The grid moves in steps of 2 from the previous box: up to ~1.5 px off.
    EXPECT_LT(CenterDistance(*results[k].box, TruthAt(static_cast<int>(k) + 1)), 3.0) << k;
  }
}

TEST(CtTrackerTest, RegisteredAsCt) {
  const std::vector<std::string> names = TrackerNames();
  const auto ct = std::find(names.begin(), names.end(), "ct");
  ASSERT_NE(ct, names.end());
  // After the OpenCV peers.
  const auto mosse = std::find(names.begin(), names.end(), "mosse");
  ASSERT_NE(mosse, names.end());
  EXPECT_GT(ct - names.begin(), mosse - names.begin());
  std::unique_ptr<Tracker> tracker = CreateTracker("CT");
  ASSERT_NE(tracker, nullptr);
  EXPECT_EQ(tracker->Name(), "ct");
  // It is a CtTracker with default options: the same run as one made here.
  CtTracker direct;
  const std::vector<TrackResult> a = Track(*tracker, 6);
  const std::vector<TrackResult> b = Track(direct, 6);
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].box, b[k].box);
    EXPECT_EQ(a[k].confidence, b[k].confidence);
  }
}

}  // namespace
}  // namespace rgbd::tracking
