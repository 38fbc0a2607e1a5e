#include "tracking/synth/synth_scene.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "tracking/core/logging.h"
#include "tracking/io/ptb_format.h"

// Measuring a generated sequence on its ground truth, and writing it.
//
// Category thresholds (synth_scene.h), and why:
// - kSynthFastSpeed = 0.3: the paper's per-sequence target speed (max over
//   frames of 1 - IoU of consecutive boxes) spans 0.057 .. 0.599 in PTB; 0.3
//   splits that range near its middle, and it is the evaluator's threshold
//   (DatasetOptions::fast_speed). Speed is measured as the paper defines it,
//   on unoccluded frames only: the evaluator's TargetSpeed, which sees only
//   the ground-truth file, also counts the slivers of a target sliding
//   behind an occluder and rates most occlusion sequences fast. At 30 fps
//   a person walking across the view 3 m away scores ~0.15-0.2 (slow), a
//   person running or a thrown ball 0.4-0.9 (fast); swinging limbs count,
//   so a small walking figure scores higher than a large one. The suite
//   test checks every built-in label against the generated ground truth,
//   with a margin of 0.04 from the threshold.
// - kSynthLargeAreaFraction = 0.04 (12288 px at 640 x 480, a ~110 px
//   square): a standing person within ~4 m or a dog within ~2 m is large, a
//   person farther away, a small animal or a hand-sized object is small.
//   It is the median over the unoccluded frames (all frames with a box when
//   there are none): the size of the target, not of its visible part.
// - kSynthOccludedBelow = 0.95: a frame counts as occluded when another
//   object hides at least 5 % of the target's image; the built-in
//   no_occlusion sequences have every frame fully (100 %) visible.

namespace rgbd::tracking {

SynthSequenceStats ComputeSynthStats(const std::vector<SynthTruth>& truth,
                                     const Intrinsics& camera) {
  SynthSequenceStats s;
  const double image_area = static_cast<double>(camera.width) * camera.height;
  std::vector<double> areas, all_areas;  // unoccluded frames, all frames with a box
  s.min_aspect = std::numeric_limits<double>::infinity();
  s.max_aspect = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const SynthTruth& g = truth[i];
    if (g.InView()) {
      s.min_visible_fraction = std::min(s.min_visible_fraction, g.visible_fraction);
      if (g.visible_fraction < kSynthOccludedBelow) ++s.occluded_frames;
    } else {
      ++s.out_of_view_frames;
    }
    if (!g.box) {
      ++s.no_box_frames;
      continue;
    }
    all_areas.push_back(g.box->Area() / image_area);
    if (g.visible_fraction >= kSynthOccludedBelow) areas.push_back(all_areas.back());
    const double aspect = g.box->w / g.box->h;
    s.min_aspect = std::min(s.min_aspect, aspect);
    s.max_aspect = std::max(s.max_aspect, aspect);
    if (i + 1 < truth.size() && truth[i + 1].box) {
      const double change = 1.0 - Iou(*g.box, *truth[i + 1].box);
      s.speed_all_boxes = std::max(s.speed_all_boxes, change);
      if (g.visible_fraction >= kSynthOccludedBelow &&
          truth[i + 1].visible_fraction >= kSynthOccludedBelow) {
        s.speed = std::max(s.speed, change);
      }
    }
  }
  if (areas.empty()) areas = all_areas;
  if (all_areas.empty()) s.min_aspect = 0.0;
  if (!areas.empty()) {
    std::sort(areas.begin(), areas.end());
    const size_t m = areas.size() / 2;
    s.median_area_fraction =
        areas.size() % 2 ? areas[m] : 0.5 * (areas[m - 1] + areas[m]);
  }
  return s;
}

std::vector<std::string> SynthCategories(const SynthSpec& spec,
                                         const SynthSequenceStats& stats) {
  std::vector<std::string> c;
  switch (spec.target) {
    case SynthTargetKind::kHuman:
      c.push_back("human");
      break;
    case SynthTargetKind::kAnimal:
      c.push_back("animal");
      break;
    case SynthTargetKind::kRigid:
      c.push_back("rigid");
      break;
  }
  c.push_back(stats.median_area_fraction >= kSynthLargeAreaFraction ? "large" : "small");
  c.push_back(stats.speed > kSynthFastSpeed ? "fast" : "slow");
  c.push_back(stats.occluded_frames > 0 ? "occlusion" : "no_occlusion");
  c.push_back(spec.camera_motion.IsStatic() ? "passive" : "active");
  return c;
}

namespace {
SynthSequenceSummary Summarize(const SynthSpec& spec,
                               const std::vector<SynthTruth>& truth) {
  SynthSequenceSummary s;
  s.name = spec.name;
  s.stats = ComputeSynthStats(truth, spec.camera);
  s.categories = SynthCategories(spec, s.stats);
  s.num_frames = static_cast<int>(truth.size());
  // Declared intentions that the ground truth contradicts are a scene
  // design error worth a warning (the suite test makes them failures).
  for (const std::string& declared : spec.Categories()) {
    if (std::find(s.categories.begin(), s.categories.end(), declared) ==
        s.categories.end()) {
      std::ostringstream m;
      m << "synthetic sequence '" << spec.name << "' is meant to be '" << declared
        << "' but measures as " << s.categories[1] << "/" << s.categories[2] << "/"
        << s.categories[3] << " (speed " << s.stats.speed << ", area "
        << s.stats.median_area_fraction << ")";
      LogWarning(m.str());
    }
  }
  return s;
}
}  // namespace

std::optional<SynthSequenceSummary> MeasureSynthScene(const SynthScene& scene,
                                                      const ProgressCallback& progress) {
  std::vector<SynthTruth> truth;
  const int n = scene.NumFrames();
  truth.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    truth.push_back(scene.RenderTruth(i));
    if (progress && !progress(static_cast<double>(i + 1) / n)) return std::nullopt;
  }
  return Summarize(scene.Spec(), truth);
}

std::optional<SynthSequenceSummary> WriteSynthSequence(const SynthSpec& spec,
                                                       const std::filesystem::path& dir,
                                                       const ProgressCallback& progress) {
  const SynthScene scene(spec);
  if (!scene.RenderTruth(0).box) {
    throw std::invalid_argument("synthetic sequence '" + spec.name +
                                "': the target is not visible in frame 0");
  }
  std::error_code ec;
  const bool existed = std::filesystem::exists(dir, ec);
  PtbSequenceWriter writer(dir, spec.camera);
  std::vector<SynthTruth> truth;
  truth.reserve(static_cast<size_t>(spec.num_frames));
  for (int i = 0; i < spec.num_frames; ++i) {
    SynthFrame frame = scene.Render(i, /*with_buffers=*/false);
    writer.Append(frame.rgbd);
    truth.push_back(frame.truth);
    if (progress && !progress(static_cast<double>(i + 1) / spec.num_frames)) {
      if (!existed) std::filesystem::remove_all(dir, ec);
      return std::nullopt;
    }
  }
  std::vector<MaybeBox> boxes;
  boxes.reserve(truth.size());
  for (const SynthTruth& g : truth) boxes.push_back(g.box);
  SynthSequenceSummary summary = Summarize(spec, truth);
  summary.name = dir.filename().string();
  writer.SetGroundTruth(boxes);
  writer.SetInitBox(*boxes.front());
  writer.SetCategories(summary.categories);
  writer.Finish();
  return summary;
}

}  // namespace rgbd::tracking
