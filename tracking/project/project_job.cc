#include "tracking/project/project_job.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tracking/core/data_error.h"
#include "tracking/core/parallel_for.h"
#include "tracking/io/frame_loader.h"

namespace rgbd::tracking {
namespace {

int64_t DepthTime(const SequenceInfo& info, int i) {
  return info.frames[static_cast<std::size_t>(i)].depth_timestamp_us + info.clock_origin_us;
}

int64_t ColorTime(const SequenceInfo& info, int i) {
  return info.frames[static_cast<std::size_t>(i)].color_timestamp_us + info.clock_origin_us;
}

// Up to `count` first frames of pairs `gap` apart, spread evenly.
std::vector<int> PairStarts(int length, int count, int gap) {
  std::vector<int> starts;
  const int last = length - 1 - gap;
  if (last < 0 || count <= 0) return starts;
  const int n = std::min(count, last + 1);
  for (int k = 0; k < n; ++k) {
    const int i = n == 1 ? 0 : static_cast<int>(static_cast<long long>(k) * last / (n - 1));
    if (starts.empty() || starts.back() != i) starts.push_back(i);
  }
  return starts;
}

}  // namespace

bool ProjectJobOptions::Check() const {
  return (!time_offset_s || (std::isfinite(*time_offset_s) && std::fabs(*time_offset_s) < 1e5)) &&
         offset.Check() && offset_pairs >= 1 && offset_gap >= 1 && interpolation.Check() &&
         segment.Check() && model.Check() && projection.Check();
}

std::optional<ProjectJobResult> RunProjectJob(const SequenceInfo& info,
                                              const CameraTrajectory& trajectory,
                                              const std::vector<ReferenceBox>& references,
                                              const ProjectJobOptions& options,
                                              const ProgressCallback& progress) {
  if (!options.Check()) throw std::invalid_argument("RunProjectJob: invalid options");
  if (references.empty()) throw std::invalid_argument("RunProjectJob: no reference box");
  for (const ReferenceBox& r : references) {
    if (r.frame < 0 || r.frame >= info.Length()) {
      throw std::invalid_argument("RunProjectJob: reference frame " + std::to_string(r.frame) +
                                  " (from 0) is outside the sequence's " + std::to_string(info.Length()) +
                                  " frames");
    }
    if (!r.box.IsValid()) throw std::invalid_argument("RunProjectJob: invalid reference box");
  }
  const auto report = [&](double f) { return !progress || progress(f); };
  ProjectJobResult result;

  // 1. The time offset (10 % of the work).
  if (options.time_offset_s || !trajectory.IsTimed()) {
    result.time_offset_s = options.time_offset_s.value_or(0.0);
  } else {
    const std::vector<int> starts = PairStarts(info.Length(), options.offset_pairs, options.offset_gap);
    std::vector<std::pair<TimedDepth, TimedDepth>> pairs(starts.size());
    const bool done = ParallelFor(
        static_cast<int>(starts.size()), options.threads,
        [&](int k, const ItemProgress&) {
          const int i = starts[static_cast<std::size_t>(k)];
          const int j = i + options.offset_gap;
          pairs[static_cast<std::size_t>(k)] = {{LoadDepth(info, i), DepthTime(info, i)},
                                                {LoadDepth(info, j), DepthTime(info, j)}};
          return true;
        },
        [&](double f) { return report(0.1 * f); });
    if (!done) return std::nullopt;
    TimeOffsetOptions offset = options.offset;
    offset.interpolation = options.interpolation;
    TimeOffsetEstimate estimate = EstimateTimeOffset(pairs, trajectory.timed, info.camera, offset);
    if (estimate.found) result.time_offset_s = estimate.offset_s;
    result.estimate = std::move(estimate);
  }
  PoseInterpolationOptions interpolation = options.interpolation;
  interpolation.time_offset_s = result.time_offset_s;

  // 2. The object model from the reference boxes.
  std::vector<ReferenceView> views;
  for (const ReferenceBox& r : references) {
    const std::optional<Eigen::Isometry3d> pose =
        PoseOfFrame(trajectory, r.frame, DepthTime(info, r.frame), interpolation);
    if (!pose) {
      throw DataError(info.dir.string(), "reference frame " + std::to_string(r.frame) +
                                             " has no camera pose (outside the trajectory, or "
                                             "in a gap)");
    }
    ReferenceView view;
    view.depth = LoadDepth(info, r.frame);
    view.mask = SegmentObjectInBox(view.depth, r.box, info.camera, options.segment);
    view.world_from_camera = *pose;
    const int pixels = cv::countNonZero(view.mask);
    if (pixels == 0) {
      throw DataError(info.dir.string(), "reference frame " + std::to_string(r.frame) +
                                             ": the box " + ToString(MaybeBox(r.box)) +
                                             " holds no depth of an object");
    }
    result.reference_pixels.push_back(pixels);
    views.push_back(std::move(view));
  }
  const ObjectModel model = BuildObjectModel(views, info.camera, options.model);
  result.model_points = model.Size();
  if (!report(0.15)) return std::nullopt;

  // 3. Every frame.
  const int n = info.Length();
  result.frames.assign(static_cast<std::size_t>(n), {});
  result.poses.assign(static_cast<std::size_t>(n), std::nullopt);
  const bool done = ParallelFor(
      n, options.threads,
      [&](int i, const ItemProgress&) {
        const std::optional<Eigen::Isometry3d> pose =
            PoseOfFrame(trajectory, i, ColorTime(info, i), interpolation);
        if (!pose) {
          result.frames[static_cast<std::size_t>(i)].model_points = model.Size();
          return true;
        }
        result.poses[static_cast<std::size_t>(i)] = pose;
        result.frames[static_cast<std::size_t>(i)] =
            ProjectObject(model, LoadDepth(info, i), *pose, info.camera, options.projection);
        return true;
      },
      [&](double f) { return report(0.15 + 0.85 * f); });
  if (!done) return std::nullopt;
  return result;
}

}  // namespace rgbd::tracking
