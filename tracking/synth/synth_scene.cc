#include "tracking/synth/synth_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "tracking/synth/synth_scene_internal.h"

// The scene: built from the spec (the parts in synth_room.cc,
// synth_camera_trajectory.cc and synth_occluders.cc), rendered per frame
// with its ground truth.

namespace rgbd::tracking {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using synth_internal::Actor;
using synth_internal::BuildRoom;
using synth_internal::Look;
using synth_internal::PathTrack;
using synth_internal::RandomLook;
using synth_internal::Rng;
using synth_internal::kDeg;
using synth_internal::kPi;

MaybeBox SynthBoxOfId(const cv::Mat& ids, uint16_t id, int* count) {
  CV_Assert(ids.type() == CV_16UC1);
  int x0 = ids.cols, y0 = ids.rows, x1 = -1, y1 = -1, n = 0;
  for (int v = 0; v < ids.rows; ++v) {
    const uint16_t* row = ids.ptr<uint16_t>(v);
    for (int u = 0; u < ids.cols; ++u) {
      if (row[u] != id) continue;
      ++n;
      x0 = std::min(x0, u);
      x1 = std::max(x1, u);
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
  }
  if (count) *count = n;
  if (n == 0) return std::nullopt;
  return Box{static_cast<double>(x0),
             static_cast<double>(y0),
             static_cast<double>(x1 - x0 + 1),
             static_cast<double>(y1 - y0 + 1)};
}

SynthScene::SynthScene(const SynthSpec& spec) {
  if (!spec.Check())
    throw std::invalid_argument("synthetic scene '" + spec.name + "': invalid spec");
  auto impl = std::make_shared<Impl>();
  impl->spec = spec;
  // Independent streams, so that switching one feature on (a distractor,
  // an occluder) leaves the room, the target and the camera as they were.
  Rng room_rng(SynthHash(spec.seed, 1)), look_rng(SynthHash(spec.seed, 2)),
      clutter_rng(SynthHash(spec.seed, 3)), occluder_rng(SynthHash(spec.seed, 4)),
      camera_rng(SynthHash(spec.seed, 5));

  BuildRoom(room_rng, &impl->statics);

  Actor& t = impl->target;
  t.kind = spec.target;
  t.shape = spec.rigid_shape;
  t.scale = spec.target_scale;
  t.look = RandomLook(look_rng, spec.textured_target);
  if (spec.dark_target) {
    const float gain = static_cast<float>(spec.dark_target_gain);
    Look& l = t.look;
    for (SynthMaterial* m : {&l.skin, &l.hair, &l.shirt, &l.sleeves, &l.trousers, &l.shoes,
                             &l.bag, &l.coat, &l.coat2, &l.dark, &l.main, &l.second}) {
      m->color *= gain;
      m->color2 *= gain;
    }
  }
  t.phase = look_rng.Uniform(0, 10);
  std::vector<Vector3d> path = spec.path;
  if (path.empty()) path = {Vector3d(-1.5, 3.0, 1.0), Vector3d(1.5, 3.0, 1.0)};
  t.path = PathTrack(path);
  t.speed = spec.target_speed;
  t.spin = spec.spin_deg_per_s * kDeg;
  t.tumble = spec.tumble_deg_per_s * kDeg;
  t.bounce_height = spec.bounce_height_m;
  t.bounce_period = spec.bounce_period_s;

  impl->horizon = spec.num_frames;
  if (t.speed > 0.0) {
    const double walk_s = t.path.Length() / t.speed + 1.0;
    impl->horizon =
        std::max(impl->horizon, static_cast<int>(std::ceil(walk_s * spec.fps)));
  }
  if (spec.occlusion != SynthOcclusion::kNone) {
    impl->horizon =
        std::max(impl->horizon, impl->OcclusionFrame() + spec.occlusion_frames + 1);
  }
  impl->horizon = std::min(impl->horizon, std::max(spec.num_frames, 20000));
  impl->BuildCamera(camera_rng);
  switch (spec.occlusion) {
    case SynthOcclusion::kNone:
      break;
    case SynthOcclusion::kPartial:
    case SynthOcclusion::kFull:
      impl->PlaceStaticOccluder(occluder_rng);
      break;
    case SynthOcclusion::kGradual:
      impl->PlaceWalker(occluder_rng);
      break;
  }
  if (spec.distractor) impl->PlaceDistractor();
  impl->PlaceClutter(clutter_rng);

  impl->gains.resize(static_cast<size_t>(spec.num_frames));
  for (int i = 0; i < spec.num_frames; ++i) {
    const double g =
        1.0 + spec.illumination_change *
                  std::sin(2 * kPi * impl->Time(i) / spec.illumination_period_s);
    impl->gains[static_cast<size_t>(i)] = static_cast<float>(std::max(0.1, g));
  }
  impl_ = std::move(impl);
}

SynthScene::~SynthScene() = default;
SynthScene::SynthScene(const SynthScene&) = default;
SynthScene& SynthScene::operator=(const SynthScene&) = default;
SynthScene::SynthScene(SynthScene&&) noexcept = default;
SynthScene& SynthScene::operator=(SynthScene&&) noexcept = default;

const SynthSpec& SynthScene::Spec() const { return impl_->spec; }
int SynthScene::NumFrames() const { return impl_->spec.num_frames; }

namespace {
void CheckIndex(int index, int n) {
  if (index < 0 || index >= n) {
    throw std::out_of_range("synthetic scene: frame " + std::to_string(index) + " of " +
                            std::to_string(n));
  }
}
}  // namespace

std::vector<SynthPrimitive> SynthScene::TargetPrimitives(int index) const {
  CheckIndex(index, NumFrames());
  std::vector<SynthPrimitive> p;
  impl_->AppendTarget(index, &p);
  return p;
}

std::vector<SynthPrimitive> SynthScene::Primitives(int index) const {
  CheckIndex(index, NumFrames());
  std::vector<SynthPrimitive> p;
  impl_->AppendTarget(index, &p);
  impl_->AppendOthers(index, &p);
  return p;
}

Eigen::Isometry3d SynthScene::CameraFromWorld(int index) const {
  CheckIndex(index, NumFrames());
  return impl_->camera_from_world[static_cast<size_t>(index)];
}

SynthLighting SynthScene::Lighting(int index) const {
  CheckIndex(index, NumFrames());
  SynthLighting l;
  l.gain = impl_->gains[static_cast<size_t>(index)];
  return l;
}

SynthFrame SynthScene::Render(int index, bool with_buffers) const {
  CheckIndex(index, NumFrames());
  const SynthSpec& spec = impl_->spec;
  std::vector<SynthPrimitive> target;
  impl_->AppendTarget(index, &target);
  std::vector<SynthPrimitive> all = target;
  impl_->AppendOthers(index, &all);
  const Isometry3d& pose = impl_->camera_from_world[static_cast<size_t>(index)];

  thread_local SynthRendering scratch;  // reused across frames (see RenderSynth)
  RenderSynth(all, spec.camera, pose, Lighting(index), SynthRenderOptions{}, &scratch);

  SynthFrame frame;
  frame.truth.box =
      SynthBoxOfId(scratch.ids, kSynthTargetId, &frame.truth.visible_pixels);
  frame.truth.unoccluded_pixels = CountSynthCoverage(target, spec.camera, pose);
  if (frame.truth.unoccluded_pixels > 0) {
    frame.truth.visible_fraction =
        static_cast<double>(frame.truth.visible_pixels) / frame.truth.unoccluded_pixels;
  }
  RgbdFrame& rgbd = frame.rgbd;
  rgbd.index = index;
  rgbd.camera = spec.camera;
  rgbd.color_timestamp_us = std::llround(index * 1e6 / spec.fps);
  rgbd.depth_timestamp_us = rgbd.color_timestamp_us;
  const cv::Mat exposed = spec.motion_blur > 0.0 && index > 0
                             ? impl_->BlurredColor(index, scratch.color)
                             : scratch.color;
  rgbd.color = SimulateSynthColor(
      exposed, spec.color_noise, SynthHash(spec.seed, 100, static_cast<uint64_t>(index)));
  rgbd.depth =
      SimulateSynthDepth(scratch,
                         spec.camera,
                         spec.depth_noise,
                         SynthHash(spec.seed, 101, static_cast<uint64_t>(index)));
  if (spec.target_depth_dropout > 0.0) {
    impl_->DropTargetDepth(index, scratch.ids, &rgbd.depth);
  }
  if (with_buffers) {
    frame.ids = scratch.ids.clone();
    frame.true_depth = scratch.depth.clone();
  }
  return frame;
}

cv::Mat SynthScene::Impl::BlurredColor(int index, const cv::Mat& sharp) const {
  // The views spread over the exposure, the frame's own first; between two
  // frames the camera's pose is interpolated (slerp, lerp).
  const int n = spec.motion_blur_samples;
  cv::Mat sum;
  sharp.convertTo(sum, CV_32FC3);
  thread_local SynthRendering view;
  SynthRenderOptions options;
  for (int k = 1; k < n; ++k) {
    const double frame = index - spec.motion_blur * k / (n - 1);
    const int a = std::max(0, static_cast<int>(std::floor(frame)));
    const int b = std::min(a + 1, index);
    const double w = std::clamp(frame - a, 0.0, 1.0);
    const Isometry3d pa = camera_from_world[static_cast<size_t>(a)].inverse();
    const Isometry3d pb = camera_from_world[static_cast<size_t>(b)].inverse();
    Isometry3d world_from_camera = Isometry3d::Identity();
    world_from_camera.linear() = Eigen::Quaterniond(pa.linear())
                                     .slerp(w, Eigen::Quaterniond(pb.linear()))
                                     .toRotationMatrix();
    world_from_camera.translation() = (1 - w) * pa.translation() + w * pb.translation();
    std::vector<SynthPrimitive> all;
    target.Append(frame / spec.fps, &all);
    AppendOthersAt(frame / spec.fps, &all);
    SynthLighting lighting;
    lighting.gain = gains[static_cast<size_t>(index)];
    RenderSynth(all, spec.camera, world_from_camera.inverse(), lighting, options, &view);
    cv::accumulate(view.color, sum);
  }
  cv::Mat mean;
  sum.convertTo(mean, CV_8UC3, 1.0 / n);
  return mean;
}

void SynthScene::Impl::DropTargetDepth(int index, const cv::Mat& ids, cv::Mat* depth) const {
  // Blobs of 8 x 8 pixels, drawn anew each frame (the sensor's reading of
  // a dark surface flickers), and single pixels in the blobs that stay.
  constexpr int kBlob = 8;
  const uint64_t frame_seed = SynthHash(spec.seed, 102, static_cast<uint64_t>(index));
  const double p = spec.target_depth_dropout;
  for (int v = 0; v < ids.rows; ++v) {
    const uint16_t* id = ids.ptr<uint16_t>(v);
    uint16_t* d = depth->ptr<uint16_t>(v);
    for (int u = 0; u < ids.cols; ++u) {
      if (id[u] != kSynthTargetId || d[u] == 0) continue;
      const uint64_t blob =
          SynthHash(frame_seed, static_cast<uint64_t>(v / kBlob) * 4096 + u / kBlob);
      const double in_blob = static_cast<double>(blob >> 11) * 0x1.0p-53;
      const uint64_t pixel = SynthHash(frame_seed, static_cast<uint64_t>(v) * 4096 + u, 1);
      const double alone = static_cast<double>(pixel >> 11) * 0x1.0p-53;
      if (in_blob < 0.85 * p || alone < 0.15 * p) d[u] = 0;
    }
  }
}

SynthTruth SynthScene::RenderTruth(int index) const {
  CheckIndex(index, NumFrames());
  const SynthSpec& spec = impl_->spec;
  std::vector<SynthPrimitive> target;
  impl_->AppendTarget(index, &target);
  const Isometry3d& pose = impl_->camera_from_world[static_cast<size_t>(index)];
  cv::Rect region;
  for (const SynthPrimitive& p : target) region |= SynthScreenRect(p, spec.camera, pose);
  SynthTruth truth;
  if (region.empty()) return truth;
  std::vector<SynthPrimitive> all = target;
  impl_->AppendOthers(index, &all);
  SynthRenderOptions options;
  options.shade = false;
  options.region = region;
  thread_local SynthRendering scratch;
  RenderSynth(all, spec.camera, pose, Lighting(index), options, &scratch);
  truth.box = SynthBoxOfId(scratch.ids(region), kSynthTargetId, &truth.visible_pixels);
  if (truth.box) {
    truth.box->x += region.x;
    truth.box->y += region.y;
  }
  truth.unoccluded_pixels = CountSynthCoverage(target, spec.camera, pose);
  if (truth.unoccluded_pixels > 0) {
    truth.visible_fraction =
        static_cast<double>(truth.visible_pixels) / truth.unoccluded_pixels;
  }
  return truth;
}

}  // namespace rgbd::tracking
