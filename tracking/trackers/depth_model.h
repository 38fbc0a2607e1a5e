#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "tracking/core/box.h"

namespace rgbd::tracking {

// The baseline's depth models (paper sections 2.1 and 2.2): a Gaussian
// N(mu, sigma^2) of the target's depth, learnt from the depths inside its box
// and updated online, and one of the occluder's; the occlusion likelihood
// O_i; the re-centring of a box on the region whose depth agrees with the
// target. The annotator's depth histogram and its "tighten to depth" helper
// use the same code. Depth images are CV_16UC1 millimetres, 0 = missing.

struct DepthGaussian {
  double mean_mm = 0.0;
  double sigma_mm = 0.0;
  // Fraction of the box's pixels within fit_sigmas of the mean.
  double weight = 0.0;

  bool IsValid() const { return mean_mm > 0.0 && sigma_mm > 0.0; }
  // The density at `depth_mm` (1 / mm).
  double Density(double depth_mm) const;
};

struct DepthModelOptions {
  // Histogram bin width used to find the modes of the box's depths.
  double bin_mm = 40.0;
  // The target is the nearest mode whose mass is at least this fraction of
  // the biggest mode's ("the closest object that dominates the box").
  double mode_min_mass = 0.5;
  // The fit iterates mean and deviation over the depths within this many
  // deviations of the mean.
  double fit_sigmas = 2.5;
  // sigma never drops below min_sigma_mm plus twice the Kinect's noise at
  // the mean (a flat target would otherwise get a sigma of a few mm and
  // its own noise would read as an occluder).
  double min_sigma_mm = 30.0;
  // Online update: mean and sigma move this fraction towards a new fit.
  double learning_rate = 0.3;
  // While tracking, the new fit takes the mode nearest the model, searched
  // within this many sigmas of it (at least max_jump_mm).
  double search_sigmas = 4.0;
  double max_jump_mm = 250.0;
  // A candidate box agrees with the model when at least this fraction of
  // its pixels lie within agree_sigmas of the mean.
  double agree_sigmas = 2.5;
  double min_agreement = 0.2;
  // Re-centring: the box's centre moves this fraction of the way to the
  // centroid of the agreeing pixels of the box grown by recentre_context on
  // each side, by at most max_recentre of the box's size.
  double recentre_context = 0.25;
  double recentre_rate = 0.5;
  double max_recentre = 0.15;
  // At most this many pixels of a box are read (a regular subsample).
  int max_samples = 6000;

  bool Check() const;
};

// A histogram of the valid depths inside a box (for the annotator's panel).
struct DepthHistogram {
  double first_mm = 0.0;  // lower edge of bin 0
  double bin_mm = 0.0;
  std::vector<int> counts;
  int valid = 0;    // pixels with a depth
  int pixels = 0;   // pixels of the box inside the image
};

// Valid depths of the pixels of `box` inside the image, subsampled to at
// most `max_samples` (a regular grid).
std::vector<float> DepthsInBox(const cv::Mat& depth, const Box& box, int max_samples);

DepthHistogram ComputeDepthHistogram(const cv::Mat& depth,
                                     const Box& box,
                                     double bin_mm,
                                     int max_samples = 1 << 30);

// The target's Gaussian from scratch: the nearest dominant mode of the
// box's depths, refined. Invalid when the box holds no depth.
DepthGaussian FitTargetDepth(const cv::Mat& depth,
                             const Box& box,
                             const DepthModelOptions& options = {});

// FitTargetDepth past an occluder: the pixels within `occluder_sigmas` of
// `occluder`'s mean left out (a target partly behind it: the occluder is
// then the box's nearest dominant mode). The weight stays a share of the
// whole box. As FitTargetDepth when `occluder` is invalid.
DepthGaussian FitTargetDepthPast(const cv::Mat& depth,
                                 const Box& box,
                                 const DepthGaussian& occluder,
                                 double occluder_sigmas,
                                 const DepthModelOptions& options = {});

// The target's Gaussian for a box that is the minimal box around the
// visible target (a box a person drew): the nearest surface (depth modes
// less than 300 mm apart, spanning at most 700 mm: a person's torso and
// legs) whose pixels touch all four sides of the box, as the target's do,
// where an occluder in front usually does not and the wall behind comes
// later (a person can fill only 15 % of their box, the wall more). When
// none touches four, one touching three (a depth shadow down one side, an
// arm swung back): FitTargetDepth's choice if it is one of them (an
// occluder over a whole side touches three too), else the nearest; with
// none, FitTargetDepth's choice. The Gaussian is refined around the
// surface's biggest mode (a tighter model), or with whole_surface spans all
// of it (the Depth dock's and Correct's: a walking person's torso and legs
// are one target).
DepthGaussian FitVisibleTargetDepth(const cv::Mat& depth,
                                    const Box& box,
                                    const DepthModelOptions& options = {},
                                    bool whole_surface = false);

// The target's Gaussian while tracking: the mode of the box's depths
// nearest `prior` (within search_sigmas), refined. Invalid when no depth of
// the box is near the prior.
DepthGaussian FitDepthNear(const cv::Mat& depth,
                           const Box& box,
                           const DepthGaussian& prior,
                           const DepthModelOptions& options = {});

// The occluder's Gaussian: the nearest dominant mode of the box's depths in
// front of the target (below mu - sigma). Invalid when there are none.
DepthGaussian FitOccluderDepth(const cv::Mat& depth,
                               const Box& box,
                               const DepthGaussian& target,
                               const DepthModelOptions& options = {});

// `model` moved `rate` of the way to `fit` (a valid fit; `model` invalid
// means start from `fit`).
DepthGaussian BlendDepth(const DepthGaussian& model, const DepthGaussian& fit, double rate);

// O_i: the fraction of the box's pixels (inside the image) whose depth is
// valid and below mu - sigma of the target (paper eq. 3).
double OcclusionLikelihood(const cv::Mat& depth,
                           const Box& box,
                           const DepthGaussian& target,
                           int max_samples = 6000);

// The fraction of the box's pixels (inside the image) with a depth: low on
// black or shiny surfaces, beyond the sensor's range and in depth shadows,
// where the depth of a box says little about what is in it.
double ValidDepthFraction(const cv::Mat& depth, const Box& box, int max_samples = 6000);

// The fraction of the box's pixels within `sigmas` deviations of the mean.
double DepthAgreement(const cv::Mat& depth,
                      const Box& box,
                      const DepthGaussian& target,
                      double sigmas,
                      int max_samples = 6000);

// The box moved towards the centre of the nearby region whose depth agrees
// with the target (TightenToDepth with recentre_context; unchanged when
// there is none).
Box RecentreOnDepth(const cv::Mat& depth,
                    const Box& box,
                    const DepthGaussian& target,
                    const DepthModelOptions& options = {});

// The region near `box` (grown by `context` of its size on each side)
// whose depth agrees with the target, as a box: the run of columns around
// the box's centre holding at least `min_fill` of the fullest column's
// agreeing pixels, then the same for the rows within those columns. The
// projections keep out what merely touches the target at its depth (the
// floor under a person's feet adds a few full rows but only short columns).
// With skip_planes, pixels are left out on rows whose two ends lie on one
// plane at their depth, and on the ground: depth falling steadily down the
// image (a floor, a table top) connected to the grown box's sides or bottom.
// None when fewer than min_agreement of the box's pixels agree. Also the
// annotator's "tighten" helper.
MaybeBox TightenToDepth(const cv::Mat& depth,
                        const Box& box,
                        const DepthGaussian& target,
                        const DepthModelOptions& options = {},
                        double context = 0.1,
                        double min_fill = 0.2,
                        bool skip_planes = true);

}  // namespace rgbd::tracking
