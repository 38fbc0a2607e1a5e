// rgbdtrack project: ground truth of a static object seen by a moving camera
// with known poses (issue 18), from boxes drawn on a few frames.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "annotation/export.h"
#include "annotation/projection_track.h"
#include "app/command.h"
#include "app/progress_bar.h"
#include "tracking/core/data_error.h"
#include "tracking/core/text_io.h"
#include "tracking/io/poses.h"
#include "tracking/io/sequence_info.h"
#include "tracking/project/project_job.h"

namespace rgbd::app {
namespace {

struct ProjectCommandOptions {
  std::string sequence;
  std::string poses;
  std::vector<std::string> boxes;  // "K:x,y,w,h"
  std::string out;
  std::string format = "ptb";
  std::optional<double> time_offset_s;
  double margin_px = 0.0;
  int threads = 0;
  bool force = false;
};

// --box's "K:x,y,w,h": frame K (0-based) and the box drawn on it.
tracking::ReferenceBox ParseBoxOption(const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    throw CLI::ValidationError("--box", "expected K:x,y,w,h (frame from 0, then the box), got \"" +
                                            tracking::Excerpt(text) + "\"");
  }
  tracking::ReferenceBox reference;
  try {
    const double frame =
        tracking::ParseNumber(tracking::Trim(text.substr(0, colon)), "--box", 0, "K");
    if (!(frame >= 0.0 && frame < 1e9) || frame != std::floor(frame)) {
      throw CLI::ValidationError("--box", "the frame K must be an integer from 0, got \"" +
                                              tracking::Excerpt(text.substr(0, colon)) + "\"");
    }
    reference.frame = static_cast<int>(frame);
    const std::vector<double> v = tracking::ParseNumberRow(
        text.substr(colon + 1), "--box", 0, 4, 4, {"x", "y", "w", "h"});
    const tracking::MaybeBox box = tracking::BoxFromXywh(v.data(), "--box", 0);
    if (!box) throw CLI::ValidationError("--box", "the box is NaN");
    reference.box = *box;
  } catch (const tracking::DataError& e) {
    throw CLI::ValidationError("--box", e.message());
  }
  return reference;
}

std::string Fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

// How the projection agrees with the ground truth the sequence already has.
void PrintAgreement(const std::vector<tracking::MaybeBox>& truth,
                    const std::vector<tracking::MaybeBox>& boxes) {
  const std::size_t n = std::min(truth.size(), boxes.size());
  double iou = 0.0;
  int both = 0;
  int differ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (truth[i] && boxes[i]) {
      iou += tracking::Iou(*truth[i], *boxes[i]);
      ++both;
    } else if (truth[i].has_value() != boxes[i].has_value()) {
      ++differ;
    }
  }
  std::cout << "against the sequence's ground truth: mean IoU "
            << (both > 0 ? Fixed(iou / both, 3) : std::string("-")) << " over " << both
            << " frames with both boxes; " << differ << " of " << n
            << " frames differ in having a box\n";
}

int RunProject(const ProjectCommandOptions& options) {
  const std::optional<annotation::GroundTruthFormat> format =
      annotation::ParseGroundTruthFormat(options.format);
  if (!format) throw std::invalid_argument("--format: unknown format \"" + options.format + "\"");
  std::vector<tracking::ReferenceBox> references;
  for (const std::string& text : options.boxes) references.push_back(ParseBoxOption(text));

  const tracking::SequenceInfo info = tracking::ReadSequenceInfo(options.sequence);
  annotation::ExportOptions export_options;
  export_options.sequence_name = info.name;
  if (!options.force) {
    for (const auto& file : annotation::GroundTruthFiles(*format, options.out, info.name)) {
      if (std::filesystem::exists(std::filesystem::symlink_status(file))) {
        throw tracking::DataError(file.string(), "exists; give --force to overwrite it");
      }
    }
  }
  for (const tracking::ReferenceBox& r : references) {
    if (r.frame >= info.Length()) {
      throw std::invalid_argument("--box: frame " + std::to_string(r.frame) +
                                  " is beyond the sequence's last frame, " +
                                  std::to_string(info.Length() - 1));
    }
  }
  const tracking::CameraTrajectory trajectory =
      tracking::ReadTrajectory(options.poses, info.Length());

  tracking::ProjectJobOptions job;
  job.time_offset_s = options.time_offset_s;
  job.projection.margin_px = options.margin_px;
  job.threads = options.threads;
  ProgressBar bar("project");
  const std::optional<tracking::ProjectJobResult> result = tracking::RunProjectJob(
      info, trajectory, references, job, [&bar](double fraction) {
        bar.Update(fraction);
        return true;
      });
  bar.Finish();

  if (!trajectory.IsTimed()) {
    std::cout << "time offset: none (one pose per frame)\n";
  } else if (result->estimate) {
    if (!result->estimate->found) {
      throw tracking::DataError(options.poses,
                                "no pair of frames has poses over the offsets tried; give "
                                "--time-offset");
    }
    std::cout << "time offset: " << Fixed(result->time_offset_s, 4)
              << " s (estimated from depth consistency over " << result->estimate->pairs_used
              << " frame pairs; pose time = frame time + offset)\n";
  } else {
    std::cout << "time offset: " << Fixed(result->time_offset_s, 4) << " s (given)\n";
  }
  const annotation::AnnotationTrack track =
      annotation::TrackFromProjection(*result, references, job.projection);
  int with_box = 0;
  int partly = 0;
  int no_pose = 0;
  for (int i = 0; i < track.Length(); ++i) {
    const annotation::FrameAnnotation& a = track.At(i);
    with_box += a.box ? 1 : 0;
    partly += a.visibility == annotation::Visibility::kPartlyOccluded ? 1 : 0;
    no_pose += a.IsAnnotated() ? 0 : 1;
  }
  std::cout << "object model: " << result->model_points << " points (5 mm voxels) from "
            << references.size() << " reference box" << (references.size() == 1 ? "" : "es")
            << "\n";
  if (no_pose > 0) std::cout << no_pose << " frames have no camera pose and no box\n";
  if (!info.ground_truth.empty()) PrintAgreement(info.ground_truth, track.Boxes());
  const std::vector<std::filesystem::path> written =
      annotation::ExportGroundTruth(track, *format, options.out, export_options);
  for (const auto& file : written) std::cout << "wrote " << file.string() << "\n";
  std::cout << "frames with a box: " << with_box << " of " << track.Length() << " (" << partly
            << " partly occluded)\n";
  return 0;
}

}  // namespace

void RegisterProjectCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<ProjectCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "project",
      "Ground truth of a static object from camera poses: boxes drawn on a few frames, the "
      "object's 3D points projected into every frame with a depth test for visibility");
  cmd->add_option("--sequence", options->sequence, "A sequence folder (PTB, TUM RGB-D or VOT-RGBD)")
      ->required();
  cmd->add_option("--poses", options->poses,
                  "Camera-to-world poses: a TUM trajectory file (\"timestamp tx ty tz qx qy qz "
                  "qw\") or a folder of 4x4 matrices, <n>.txt for frame n from 0 (ScanNet)")
      ->required();
  cmd->add_option("--box", options->boxes,
                  "K:x,y,w,h: the object's box on frame K (from 0); give it on 1-3 frames seen "
                  "from different sides")
      ->required();
  cmd->add_option("--out", options->out, "Folder the ground truth is written into")->required();
  cmd->add_option("--format", options->format,
                  "Ground-truth format: ptb, vot, lasot, got10k, mot or csv")
      ->capture_default_str();
  cmd->add_option("--time-offset", options->time_offset_s,
                  "Pose time = frame time + this, in seconds (default: estimated from the depth)");
  cmd->add_option("--margin", options->margin_px, "Pixels added on each side of every box")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--threads", options->threads, "Worker threads (0: one per core)")
      ->check(CLI::Range(0, 256));
  cmd->add_flag("--force", options->force, "Overwrite existing ground-truth files");
  cmd->callback([options, &action] {
    for (const std::string& text : options->boxes) ParseBoxOption(text);  // a usage error now
    action = [options] { return RunProject(*options); };
  });
}

}  // namespace rgbd::app
