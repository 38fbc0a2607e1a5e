#include "annotation/review.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "tracking/core/box.h"
#include "tracking/core/text_io.h"
#include "tracking/trackers/depth_model.h"

namespace rgbd::annotation {
namespace {

constexpr FlagKind kAllKinds[] = {FlagKind::kOverlapJump,
                                  FlagKind::kSizeSpike,
                                  FlagKind::kMissingDepth,
                                  FlagKind::kDepthDisagreement,
                                  FlagKind::kInconsistent,
                                  FlagKind::kProjectionDepth,
                                  FlagKind::kFastCamera};
static_assert(sizeof(kAllKinds) / sizeof(kAllKinds[0]) == kFlagKindCount);
constexpr FlagStatus kAllStatuses[] = {
    FlagStatus::kOpen, FlagStatus::kResolved, FlagStatus::kDismissed};

double Median(std::vector<double> values) {
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  double median = values[mid];
  if (values.size() % 2 == 0) {
    median = 0.5 * (median + *std::max_element(values.begin(), values.begin() + mid));
  }
  return median;
}

// The frames with a box within `window` of `frame` (not `frame` itself).
std::vector<int> Neighbours(const AnnotationTrack& track, int frame, int window) {
  std::vector<int> frames;
  const int first = std::max(0, frame - window);
  const int last = std::min(track.Length() - 1, frame + window);
  for (int i = first; i <= last; ++i) {
    if (i != frame && track.At(i).box) frames.push_back(i);
  }
  return frames;
}

// The worst of width, height and aspect against the neighbours' medians;
// empty when all are within the factor.
std::string SizeSpike(const tracking::Box& box,
                      const std::vector<tracking::Box>& neighbours,
                      double factor) {
  std::vector<double> w;
  std::vector<double> h;
  std::vector<double> aspect;
  for (const tracking::Box& n : neighbours) {
    w.push_back(n.w);
    h.push_back(n.h);
    aspect.push_back(n.w / n.h);
  }
  const struct {
    const char* name;
    double value;
    double median;
  } measures[] = {{"width", box.w, Median(w)},
                  {"height", box.h, Median(h)},
                  {"aspect", box.w / box.h, Median(aspect)}};
  std::string worst;
  double worst_ratio = factor;
  for (const auto& m : measures) {
    const double ratio = std::max(m.value / m.median, m.median / m.value);
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = std::string(m.name) +
              tracking::FormatDoubles(" %.2fx the neighbours' median (%.3g vs %.3g)",
                                      m.value / m.median,
                                      m.value,
                                      m.median);
    }
  }
  return worst;
}

// Fraction of the box's pixels inside the image that have a depth (every
// pixel read); none for a box outside the image.
std::optional<double> DepthFractionInImage(const cv::Mat& depth, const tracking::Box& box) {
  if (!tracking::ClipToImage(box, depth.cols, depth.rows)) return std::nullopt;
  return tracking::ValidDepthFraction(depth, box, /*max_samples=*/0);
}

// The track itself cannot say "visible" without a box (AnnotationTrack::Set
// refuses it), so the visibility is compared with the sequence's tags.
std::string Inconsistency(const FrameAnnotation& frame, std::optional<Visibility> tagged) {
  if (!tagged) return {};
  if (HasBox(*tagged) && !frame.box) {
    return std::string("tagged ") + ToString(*tagged) + " but annotated " +
           ToString(frame.visibility) + " without a box";
  }
  if (!HasBox(*tagged) && frame.box) {
    return std::string("tagged ") + ToString(*tagged) + " but annotated with a box";
  }
  return {};
}

}  // namespace

const char* ToString(FlagKind kind) {
  switch (kind) {
    case FlagKind::kOverlapJump:
      return "overlap jump";
    case FlagKind::kSizeSpike:
      return "size spike";
    case FlagKind::kMissingDepth:
      return "missing depth";
    case FlagKind::kDepthDisagreement:
      return "depth disagrees";
    case FlagKind::kInconsistent:
      return "inconsistent";
    case FlagKind::kProjectionDepth:
      return "projection off the depth";
    case FlagKind::kFastCamera:
      return "fast camera";
  }
  return "?";
}

const char* ToString(FlagStatus status) {
  switch (status) {
    case FlagStatus::kOpen:
      return "open";
    case FlagStatus::kResolved:
      return "resolved";
    case FlagStatus::kDismissed:
      return "dismissed";
  }
  return "?";
}

const char* ToToken(FlagKind kind) {
  switch (kind) {
    case FlagKind::kOverlapJump:
      return "overlap_jump";
    case FlagKind::kSizeSpike:
      return "size_spike";
    case FlagKind::kMissingDepth:
      return "missing_depth";
    case FlagKind::kDepthDisagreement:
      return "depth_disagreement";
    case FlagKind::kInconsistent:
      return "inconsistent";
    case FlagKind::kProjectionDepth:
      return "projection_depth";
    case FlagKind::kFastCamera:
      return "fast_camera";
  }
  return "?";
}

const char* ToToken(FlagStatus status) { return ToString(status); }

std::optional<FlagKind> ParseFlagKind(const std::string& token) {
  for (FlagKind kind : kAllKinds) {
    if (token == ToToken(kind)) return kind;
  }
  return std::nullopt;
}

std::optional<FlagStatus> ParseFlagStatus(const std::string& token) {
  for (FlagStatus status : kAllStatuses) {
    if (token == ToToken(status)) return status;
  }
  return std::nullopt;
}

bool ReviewOptions::Check() const {
  return min_neighbour_iou >= 0.0 && min_neighbour_iou <= 1.0 && window >= 1 &&
         min_neighbours >= 1 && min_neighbours <= 2 * window && max_size_factor > 1.0 &&
         min_valid_depth >= 0.0 && min_valid_depth <= 1.0 && depth_sigmas > 0.0 &&
         depth_relative >= 0.0;
}

std::vector<std::optional<Visibility>> VisibilityFromTags(
    const std::map<std::string, std::vector<bool>>& tags, int length) {
  std::vector<std::optional<Visibility>> tagged(std::max(0, length));
  // Later entries win: a frame tagged both partly and fully occluded is fully.
  const std::pair<const char*, Visibility> kTags[] = {
      {"partial-occlusion", Visibility::kPartlyOccluded},
      {"out-of-view", Visibility::kOutOfView},
      {"out-of-frame", Visibility::kOutOfView},
      {"full-occlusion", Visibility::kFullyOccluded}};
  for (const auto& [name, visibility] : kTags) {
    const auto it = tags.find(name);
    if (it == tags.end()) continue;
    const int n = std::min(length, static_cast<int>(it->second.size()));
    for (int i = 0; i < n; ++i) {
      if (it->second[i]) tagged[i] = visibility;
    }
  }
  return tagged;
}

std::optional<std::vector<ReviewFlag>> RunReview(const ReviewInput& input,
                                                 const ReviewOptions& options,
                                                 const tracking::ProgressCallback& progress) {
  if (!input.track) throw std::invalid_argument("RunReview: no track");
  if (!options.Check()) throw std::invalid_argument("RunReview: invalid ReviewOptions");
  const AnnotationTrack& track = *input.track;
  const int n = track.Length();
  std::vector<ReviewFlag> flags;
  const auto flag = [&flags](int frame, FlagKind kind, std::string message) {
    flags.push_back({frame, kind, std::move(message), FlagStatus::kOpen});
  };

  // Depth modes first (one read of each boxed frame), as the disagreement
  // check compares a frame with frames after it.
  std::vector<tracking::DepthGaussian> modes(n);
  std::vector<std::optional<double>> valid(n);
  for (int i = 0; i < n; ++i) {
    if (progress && !progress(input.depth ? 0.9 * i / std::max(1, n) : 0.0)) return std::nullopt;
    if (!input.depth || !track.At(i).box) continue;
    const cv::Mat depth = input.depth(i);
    if (depth.empty()) continue;
    if (depth.type() != CV_16UC1) throw std::invalid_argument("RunReview: depth is not CV_16UC1");
    valid[i] = DepthFractionInImage(depth, *track.At(i).box);
    modes[i] = tracking::FitTargetDepth(depth, *track.At(i).box);
  }

  for (int i = 0; i < n; ++i) {
    const FrameAnnotation& frame = track.At(i);
    if (!frame.IsAnnotated()) continue;
    const std::optional<Visibility> tagged =
        i < static_cast<int>(input.tagged.size()) ? input.tagged[i] : std::nullopt;
    if (const std::string why = Inconsistency(frame, tagged); !why.empty()) {
      flag(i, FlagKind::kInconsistent, why);
    }
    if (!frame.box || !frame.box->IsValid()) continue;
    const tracking::Box& box = *frame.box;

    if (i > 0 && track.At(i - 1).box) {
      const double iou = tracking::Iou(*track.At(i - 1).box, box);
      if (iou < options.min_neighbour_iou) {
        flag(i,
             FlagKind::kOverlapJump,
             tracking::FormatDoubles("IoU %.3f with the previous frame", iou));
      }
    }

    const std::vector<int> near = Neighbours(track, i, options.window);
    if (static_cast<int>(near.size()) >= options.min_neighbours) {
      std::vector<tracking::Box> boxes;
      for (int j : near) boxes.push_back(*track.At(j).box);
      if (std::string why = SizeSpike(box, boxes, options.max_size_factor); !why.empty()) {
        flag(i, FlagKind::kSizeSpike, std::move(why));
      }
    }

    if (valid[i] && *valid[i] < options.min_valid_depth) {
      flag(
          i,
          FlagKind::kMissingDepth,
          tracking::FormatDoubles("only %.0f%% of the box has depth", 100.0 * *valid[i]));
    }

    if (modes[i].IsValid()) {
      std::vector<double> means;
      for (int j : near) {
        if (modes[j].IsValid()) means.push_back(modes[j].mean_mm);
      }
      if (static_cast<int>(means.size()) >= options.min_neighbours) {
        const double median = Median(means);
        const double diff = std::abs(modes[i].mean_mm - median);
        if (diff > options.depth_sigmas * modes[i].sigma_mm &&
            diff > options.depth_relative * median) {
          flag(i,
               FlagKind::kDepthDisagreement,
               tracking::FormatDoubles(
                   "depth %.0f mm, the neighbours' %.0f mm (sigma %.0f)",
                   modes[i].mean_mm,
                   median,
                   modes[i].sigma_mm));
        }
      }
    }
  }
  if (progress && !progress(1.0)) return std::nullopt;
  std::stable_sort(flags.begin(), flags.end(), [](const ReviewFlag& a, const ReviewFlag& b) {
    return a.frame < b.frame;
  });
  return flags;
}

std::vector<ReviewFlag> MergeReview(std::vector<ReviewFlag> fresh,
                                    const std::vector<ReviewFlag>& previous) {
  std::map<std::pair<int, FlagKind>, FlagStatus> kept;
  for (const ReviewFlag& f : previous) kept[{f.frame, f.kind}] = f.status;
  for (ReviewFlag& f : fresh) {
    const auto it = kept.find({f.frame, f.kind});
    if (it != kept.end()) f.status = it->second;
  }
  return fresh;
}

std::set<FlagKind> ReviewCheckKinds() {
  return {FlagKind::kOverlapJump, FlagKind::kSizeSpike, FlagKind::kMissingDepth,
          FlagKind::kDepthDisagreement, FlagKind::kInconsistent};
}

std::set<FlagKind> ProjectionFlagKinds() {
  return {FlagKind::kProjectionDepth, FlagKind::kFastCamera};
}

std::vector<ReviewFlag> MergeReviewOfKinds(std::vector<ReviewFlag> fresh,
                                           const std::vector<ReviewFlag>& previous,
                                           const std::set<FlagKind>& kinds) {
  std::vector<ReviewFlag> merged = MergeReview(std::move(fresh), previous);
  for (const ReviewFlag& f : previous) {
    if (!kinds.count(f.kind)) merged.push_back(f);
  }
  std::stable_sort(merged.begin(), merged.end(), [](const ReviewFlag& a, const ReviewFlag& b) {
    return a.frame != b.frame ? a.frame < b.frame : a.kind < b.kind;
  });
  return merged;
}

std::set<int> OpenFlagFrames(const std::vector<ReviewFlag>& flags) {
  std::set<int> frames;
  for (const ReviewFlag& f : flags) {
    if (f.status == FlagStatus::kOpen) frames.insert(f.frame);
  }
  return frames;
}

int CountOpen(const std::vector<ReviewFlag>& flags) {
  return static_cast<int>(std::count_if(flags.begin(), flags.end(), [](const ReviewFlag& f) {
    return f.status == FlagStatus::kOpen;
  }));
}

}  // namespace rgbd::annotation
