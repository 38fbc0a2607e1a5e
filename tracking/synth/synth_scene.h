#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracking/core/box.h"
#include "tracking/core/camera.h"
#include "tracking/core/progress.h"
#include "tracking/core/rgbd_frame.h"
#include "tracking/synth/synth_render.h"

namespace rgbd::tracking {

// Synthetic RGBD sequences with exact ground truth: a furnished room seen by
// a Kinect-like camera, a target (a walking person, a trotting quadruped or
// a rigid object) on a path, and the things that make tracking hard
// (occluders, look-alikes, clutter, camera motion, light changes). The
// scene is a pure function of its SynthSpec: the same spec and seed give
// bit-identical frames, on any thread.
//
// Room coordinates (metres): x to the right, y forward (away from the
// starting camera), z up, floor at z = 0. The camera starts near (0, 0, 1.3)
// looking along +y; the room spans x in [-3.2, 3.2], y in [-1.5, 5.5] and
// z in [0, 2.7]. Paths must stay 0.2 m inside the walls (Check()); keep
// people and animals about 0.6 m from walls or the walls hide their limbs.

// Object ids of SynthFrame::ids.
inline constexpr uint16_t kSynthNothingId = 0;
inline constexpr uint16_t kSynthTargetId = 1;
inline constexpr uint16_t kSynthRoomId = 2;  // walls, floor, ceiling, decor
inline constexpr uint16_t kSynthOccluderId = 3;
inline constexpr uint16_t kSynthDistractorId = 4;
inline constexpr uint16_t kSynthFirstClutterId = 10;  // one id per clutter object

enum class SynthTargetKind {
  kRigid,   // a box, ball, can or toy that translates and rotates
  kHuman,   // articulated: torso, head, arms and legs that swing when walking
  kAnimal,  // a quadruped (dog-like) whose legs, head, tail and body move
};

enum class SynthRigidShape { kBox, kBall, kCan, kToy };

enum class SynthOcclusion {
  kNone,
  kPartial,  // the target passes behind a low object that hides its lower half
  kFull,     // the target passes behind a tall object and is hidden for a while
  kGradual,  // a person with a bag walks slowly in front of the target and
             // covers it bit by bit (the paper's "student with bag")
};

// Where the look-alike distractor walks, relative to the target's path.
enum class SynthDistractorDepth {
  kBehind,   // farther away: it can pass behind the target, never in front
  kNear,     // 0.4 m farther: the same depth for the depth model's purposes
  kInFront,  // between the camera and the target: it crosses in front
};

// Intended values of the categories that are measured on the ground truth
// (see SynthSequenceStats); kAuto means no intention.
enum class SynthSizeClass { kAuto, kLarge, kSmall };
enum class SynthSpeedClass { kAuto, kSlow, kFast };

struct SynthCameraMotion {
  // Starting position (room coordinates, metres).
  Eigen::Vector3d position{0.0, 0.0, 1.3};
  // Starting heading (degrees, positive turns right) and look-down angle.
  double yaw_deg = 0.0;
  double pitch_deg = 8.0;
  // Side-to-side panning: yaw += amplitude * sin(2 pi t / period).
  double pan_amplitude_deg = 0.0;
  double pan_period_s = 6.0;
  // Translation: position += amplitude * sin(2 pi t / period) (metres).
  Eigen::Vector3d dolly_amplitude{0.0, 0.0, 0.0};
  double dolly_period_s = 8.0;
  // In [0, 1]: fraction of the target's bearing error the camera corrects
  // each frame (an operator following the target); 0 = not following.
  double follow = 0.0;
  // Hand-held jitter of the orientation, degrees (smooth, seeded).
  double shake_deg = 0.0;

  // True when the camera never moves (the paper's "passive" camera).
  bool IsStatic() const;
  bool Check() const;
};

struct SynthSpec {
  // Sequence name (the folder name in a suite).
  std::string name = "synth";
  // Everything random (room, furniture, colours, noise) derives from it.
  uint64_t seed = 1;
  int num_frames = 150;
  double fps = 30.0;
  // Kinect geometry by default; WithImageSize() scales it.
  Intrinsics camera;

  // The target.
  SynthTargetKind target = SynthTargetKind::kHuman;
  SynthRigidShape rigid_shape = SynthRigidShape::kBox;  // for kRigid
  // Size relative to the kind's natural size: a 1.75 m person, a 0.85 m
  // long dog, a ~0.35 m object.
  double target_scale = 1.0;
  // Patterned surface: striped shirt, patched coat, checkered object.
  bool textured_target = false;
  // Path of the target's reference point (room coordinates): people and
  // animals walk on the floor (z ignored), rigid objects float with their
  // centre at z. Traversed once, smoothly (Catmull-Rom), at target_speed;
  // afterwards the target stays at the last point (and idles). Empty: a
  // walk across the view 3 m away. One point: standing still.
  std::vector<Eigen::Vector3d> path;
  double target_speed = 1.0;  // metres per second along the path
  // Rigid targets: rotation about the vertical axis and about a horizontal
  // one (degrees per second), and hops of `bounce_height_m` every
  // `bounce_period_s` seconds (0 = none).
  double spin_deg_per_s = 0.0;
  double tumble_deg_per_s = 0.0;
  double bounce_height_m = 0.0;
  double bounce_period_s = 0.8;

  // Occlusion.
  SynthOcclusion occlusion = SynthOcclusion::kNone;
  // When the occluder is centred on the target, in seconds from the start.
  // The scene does not depend on num_frames: a shortened sequence shows the
  // same room, paths and occluders, and ends before the occlusion if this
  // is later than its end.
  double occlusion_time_s = 2.5;
  // How long the occlusion lasts, in frames: kFull: the target is fully
  // hidden for at least this long (partly hidden before and after);
  // kPartial: its middle is behind the occluder for about this long;
  // kGradual: from first contact to fully visible again, about.
  int occlusion_frames = 20;
  // The occluder has the target's colours.
  bool occluder_like_target = false;
  // A black or shiny target: its colours darkened to dark_target_gain, and
  // target_depth_dropout of its surface unread by the depth sensor (in
  // blobs), as a Kinect reads little on black cloth or glossy plastic.
  bool dark_target = false;
  double dark_target_gain = 0.2;
  double target_depth_dropout = 0.0;
  // Motion blur of the colour image: the exposure as a fraction of the
  // frame interval (0 = none), rendered as the mean of motion_blur_samples
  // views spread over it (camera and every actor move). Depth and ground
  // truth are those of the frame's time.
  double motion_blur = 0.0;
  int motion_blur_samples = 4;

  // Scene.
  int clutter = 6;          // furniture and objects placed around the room
  bool distractor = false;  // a look-alike of the target
  SynthDistractorDepth distractor_depth = SynthDistractorDepth::kBehind;
  // Global light gain 1 + amplitude * sin(2 pi t / period); 0 = constant.
  double illumination_change = 0.0;
  double illumination_period_s = 5.0;
  SynthCameraMotion camera_motion;
  SynthDepthNoise depth_noise;
  SynthColorNoise color_noise;

  // What the size and speed categories are meant to be; WriteSynthSequence
  // warns when the generated ground truth disagrees, the suite test fails.
  SynthSizeClass expected_size = SynthSizeClass::kAuto;
  SynthSpeedClass expected_speed = SynthSpeedClass::kAuto;

  bool Check() const;
  // The declared categories: target type, the expected size and speed when
  // set, occlusion or no_occlusion, passive or active. The categories that
  // WriteSynthSequence records are measured (SynthCategories).
  std::vector<std::string> Categories() const;
  // The same scene at another image size (intrinsics scaled; geometry and
  // ground truth scale with it).
  SynthSpec WithImageSize(int width, int height) const;
};

// Exact ground truth of one frame.
struct SynthTruth {
  // Minimal box around the visible target pixels (after z-buffering,
  // before depth holes), clipped to the image; none when no target pixel is
  // visible. Integer: x = min column, w = max - min + 1, likewise y, h.
  MaybeBox box;
  int visible_pixels = 0;     // target pixels in the rendered frame
  int unoccluded_pixels = 0;  // target pixels in the image if nothing hid it
  // visible / unoccluded pixels; 0 when the target is out of view.
  double visible_fraction = 0.0;

  bool InView() const { return unoccluded_pixels > 0; }
};

struct SynthFrame {
  RgbdFrame rgbd;  // noisy colour and Kinect-like depth, timestamps
  SynthTruth truth;
  // Filled when Render() is asked for the buffers:
  cv::Mat ids;         // CV_16UC1 object ids (kSynthTargetId, ...)
  cv::Mat true_depth;  // CV_32FC1 exact depth in metres, 0 = nothing
};

// The minimal box of the pixels of `ids` equal to `id`, and their number.
MaybeBox SynthBoxOfId(const cv::Mat& ids, uint16_t id, int* count = nullptr);

class SynthScene {
 public:
  // Builds the room, furniture, paths and camera trajectory. Throws
  // std::invalid_argument when !spec.Check().
  explicit SynthScene(const SynthSpec& spec);
  ~SynthScene();
  SynthScene(const SynthScene&);
  SynthScene& operator=(const SynthScene&);
  SynthScene(SynthScene&&) noexcept;
  SynthScene& operator=(SynthScene&&) noexcept;

  const SynthSpec& Spec() const;
  int NumFrames() const;

  // Renders frame `index` in [0, NumFrames()): colour, Kinect-like depth,
  // ground truth and, when `with_buffers`, the id buffer and exact depth.
  // Thread-safe. Throws std::out_of_range for a bad index.
  SynthFrame Render(int index, bool with_buffers = true) const;
  // Only the ground truth, much faster (no shading or sensor model, only the
  // target's image region). Identical to Render(index).truth.
  SynthTruth RenderTruth(int index) const;

  // The scene at frame `index`, for custom rendering and tests.
  std::vector<SynthPrimitive> Primitives(int index) const;  // target first
  std::vector<SynthPrimitive> TargetPrimitives(int index) const;
  Eigen::Isometry3d CameraFromWorld(int index) const;
  SynthLighting Lighting(int index) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;  // immutable after construction
};

// Thresholds of the measured categories (documented in synth_scene.cc).
// Target speed (SynthSequenceStats::speed) above this is "fast": the value
// and comparison of the evaluator's DatasetOptions::fast_speed.
inline constexpr double kSynthFastSpeed = 0.3;
// A median ground-truth box area (unoccluded frames) at or above this
// fraction of the image area is "large".
inline constexpr double kSynthLargeAreaFraction = 0.04;
// A frame with the target in view but less than this fraction of it visible
// is occluded (partly or fully).
inline constexpr double kSynthOccludedBelow = 0.95;

// Properties of a generated sequence, measured on its ground truth.
struct SynthSequenceStats {
  // The paper's target speed (section 3.2, "when no occlusion occurs"):
  // max of 1 - IoU(G_i, G_i+1) over consecutive frames that both have a box
  // and are both unoccluded; 0 with no such pair. Decides slow / fast.
  double speed = 0.0;
  // The same over all consecutive frames that both have a box, as
  // TargetSpeed (dataset.h) computes it from a ground-truth file alone. A
  // target sliding behind an edge leaves slivers whose boxes change a lot
  // from frame to frame, so on occlusion sequences this is much larger.
  double speed_all_boxes = 0.0;
  // Median ground-truth box area / image area over the unoccluded frames
  // (over all frames with a box when none is unoccluded).
  double median_area_fraction = 0.0;
  // Over frames with the target in view.
  double min_visible_fraction = 1.0;
  int occluded_frames = 0;  // in view and visible fraction < kSynthOccludedBelow
  int no_box_frames = 0;    // no ground-truth box (fully occluded or out of view)
  int out_of_view_frames = 0;
  // Range of the box aspect ratio w / h over frames with a box (the target
  // deforms, turns or is cut by occluders).
  double min_aspect = 0.0;
  double max_aspect = 0.0;
};

SynthSequenceStats ComputeSynthStats(const std::vector<SynthTruth>& truth,
                                     const Intrinsics& camera);

// The categories of a generated sequence: the target type and camera motion
// from the spec; size, speed and occlusion measured from `stats`.
std::vector<std::string> SynthCategories(const SynthSpec& spec,
                                         const SynthSequenceStats& stats);

// A generated sequence as recorded.
struct SynthSequenceSummary {
  std::string name;
  std::vector<std::string> categories;  // measured (SynthCategories)
  SynthSequenceStats stats;
  int num_frames = 0;
};

// Renders only the ground truth of every frame and measures it (no files;
// fast). Returns std::nullopt when `progress` cancels.
std::optional<SynthSequenceSummary> MeasureSynthScene(
    const SynthScene& scene, const ProgressCallback& progress = {});

// Renders `spec` and writes a PTB sequence to `dir` through
// PtbSequenceWriter: rgb/, depth/, frames.json (30 fps timestamps in us
// from 0), init.txt (the box of frame 0), the ground truth <name>.txt
// named after the folder, and the measured categories. Reports progress
// after each frame; returns std::nullopt when cancelled (the folder then
// lacks frames.json, so it is not mistaken for a sequence). Throws
// std::invalid_argument for an invalid spec or when the target is not
// visible in frame 0, and DataError when a file cannot be written.
std::optional<SynthSequenceSummary> WriteSynthSequence(
    const SynthSpec& spec,
    const std::filesystem::path& dir,
    const ProgressCallback& progress = {});

}  // namespace rgbd::tracking
