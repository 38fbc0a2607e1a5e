#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "tracking/core/camera.h"

namespace rgbd::tracking {

// A small ray caster for synthetic RGBD scenes made of analytic primitives,
// plus a Kinect-like sensor model. Every pixel's ray is intersected exactly
// with the primitives whose projected bounding rectangle contains it, so the
// z-buffer, the object-id buffer and hence the ground truth are exact.
// All functions are pure (no shared mutable state) and safe to call from
// many threads at once.
//
// Conventions: world ("room") coordinates are right-handed, metres, with x
// to the right, y forward and z up (floor at z = 0). Camera coordinates are
// OpenCV's: x right, y down, z along the optical axis; the ray through pixel
// (u, v) is ((u - cx) / fx, (v - cy) / fy, 1), so the ray parameter of a hit
// is its depth z. Pixel centres are at integer coordinates.

// Procedural textures, evaluated in the primitive's own coordinates so that
// patterns move and turn with the object.
enum class SynthTexture {
  kPlain,    // `color` everywhere
  kChecker,  // 3-D checkerboard of `color` and `color2` with cells of `scale`
  kStripes,  // bands of `color` and `color2` along `stripe_axis`, period `scale`
  kNoise,    // smooth value noise between `color` and `color2`, blobs of ~`scale`
  kPlanks,   // floor boards `scale` wide along local y, with seams and grain
};

struct SynthMaterial {
  // Diffuse reflectance, linear RGB in [0, 1] (R, G, B order).
  Eigen::Vector3f color{0.6f, 0.6f, 0.6f};
  // Second colour of the patterned textures.
  Eigen::Vector3f color2{0.3f, 0.3f, 0.3f};
  SynthTexture texture = SynthTexture::kPlain;
  // Pattern period or feature size, metres in object coordinates.
  float scale = 0.1f;
  // Axis (object coordinates) along which kStripes alternate.
  Eigen::Vector3f stripe_axis{0.0f, 0.0f, 1.0f};
  // Light the surface gives off whatever the lighting (windows, lamp
  // shades), as a multiple of its colour.
  float emission = 0.0f;
};

enum class SynthShape {
  kEllipsoid,  // semi-axes size.x(), size.y(), size.z() along local x, y, z
  kBox,        // half-extents size
  kCapsule,    // radius size.x(), segment from local z = -size.z() to +size.z()
  kCylinder,   // radius size.x(), capped at local z = +-size.z()
  kQuad,       // rectangle in local z = 0 with half-extents size.x(), size.y()
};

struct SynthPrimitive {
  SynthShape shape = SynthShape::kBox;
  // Rigid pose of the primitive's frame in world coordinates (local to
  // world); the shape is centred at the frame's origin.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // Dimensions, see SynthShape.
  Eigen::Vector3d size{0.1, 0.1, 0.1};
  SynthMaterial material;
  // Written to the object-id buffer where this primitive is the nearest
  // surface (0 is reserved for "nothing").
  uint16_t id = 1;
};

// Shape factories (world coordinates).
SynthPrimitive SynthSphere(const Eigen::Vector3d& center,
                           double radius,
                           const SynthMaterial& material,
                           uint16_t id);
SynthPrimitive SynthEllipsoid(const Eigen::Isometry3d& pose,
                              const Eigen::Vector3d& semi_axes,
                              const SynthMaterial& material,
                              uint16_t id);
SynthPrimitive SynthBox(const Eigen::Isometry3d& pose,
                        const Eigen::Vector3d& half_extents,
                        const SynthMaterial& material,
                        uint16_t id);
// Capsule and cylinder between the centres `a` and `b` of their ends.
SynthPrimitive SynthCapsule(const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b,
                            double radius,
                            const SynthMaterial& material,
                            uint16_t id);
SynthPrimitive SynthCylinder(const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b,
                             double radius,
                             const SynthMaterial& material,
                             uint16_t id);
// Rectangle centred at `center` spanned by the unit vectors `axis_u` and
// `axis_v` (texture coordinates follow them), both sides visible.
SynthPrimitive SynthQuad(const Eigen::Vector3d& center,
                         const Eigen::Vector3d& axis_u,
                         const Eigen::Vector3d& axis_v,
                         double half_u,
                         double half_v,
                         const SynthMaterial& material,
                         uint16_t id);

// A rotation whose z axis is `z` (normalised); x and y are arbitrary but
// deterministic.
Eigen::Matrix3d SynthFrameFromZ(const Eigen::Vector3d& z);

struct SynthLighting {
  // Direction towards the key light (world; normalised by the renderer).
  Eigen::Vector3d to_light{-0.45, -0.55, 0.70};
  // Light from all directions; surfaces facing up get a little more.
  float ambient = 0.38f;
  // Strength of the directional key light (Lambert).
  float diffuse = 0.72f;
  // Global gain on all light (illumination change over time).
  float gain = 1.0f;

  bool Check() const { return ambient >= 0.0f && diffuse >= 0.0f && gain >= 0.0f; }
};

struct SynthRenderOptions {
  // Compute colour and incidence; off for depth/id-only passes (ground truth).
  bool shade = true;
  // Surfaces nearer than this (metres) are not drawn.
  double near_m = 0.05;
  // Pixels to render; empty = the whole image. Pixels outside stay empty
  // (depth 0, id 0, black). Results inside do not depend on the region.
  cv::Rect region;

  bool Check() const { return near_m > 0.0; }
};

// The exact images of one view.
struct SynthRendering {
  cv::Mat depth;      // CV_32FC1: depth z of the nearest surface, metres; 0 = none
  cv::Mat ids;        // CV_16UC1: SynthPrimitive::id of the nearest surface; 0 = none
  cv::Mat color;      // CV_8UC3 BGR, noiseless (empty unless shaded)
  cv::Mat incidence;  // CV_32FC1 |cos| of ray to surface normal (empty unless shaded)
};

// Renders `primitives` seen by a camera with intrinsics `camera` and pose
// `camera_from_world` (world to camera coordinates). Throws
// std::invalid_argument for invalid options or intrinsics.
SynthRendering RenderSynth(const std::vector<SynthPrimitive>& primitives,
                           const Intrinsics& camera,
                           const Eigen::Isometry3d& camera_from_world,
                           const SynthLighting& lighting,
                           const SynthRenderOptions& options = {});
// The same into `out`, reusing its images when they have the right size and
// type (the caller must not share them elsewhere): for loops over frames.
void RenderSynth(const std::vector<SynthPrimitive>& primitives,
                 const Intrinsics& camera,
                 const Eigen::Isometry3d& camera_from_world,
                 const SynthLighting& lighting,
                 const SynthRenderOptions& options,
                 SynthRendering* out);

// Number of pixels whose ray hits at least one of `primitives` (in front of
// the near plane), ignoring everything else: the image area of an object
// when nothing hides it.
int CountSynthCoverage(const std::vector<SynthPrimitive>& primitives,
                       const Intrinsics& camera,
                       const Eigen::Isometry3d& camera_from_world,
                       double near_m = 0.05);

// A conservative pixel rectangle, clipped to the image, that contains the
// projection of `primitive` (empty when it is behind the camera or outside).
cv::Rect SynthScreenRect(const SynthPrimitive& primitive,
                         const Intrinsics& camera,
                         const Eigen::Isometry3d& camera_from_world,
                         double near_m = 0.05);

// Kinect v1-like depth measurement.
struct SynthDepthNoise {
  // False: exact depth, only rounded to mm and limited to the range.
  bool enabled = true;
  // Valid range in metres; depths outside read as 0 (missing).
  double min_range_m = 0.5;
  double max_range_m = 6.0;
  // Axial noise sigma(z) = coefficient * z^2 (metres; Khoshelham and
  // Elberink 2012: 1.4 mm at 1 m, 23 mm at 4 m).
  double noise_coefficient = 1.425e-3;
  // Projector to IR camera offset along +x (metres). Background that the
  // projector cannot see past a nearer object reads 0: a shadow band on
  // the left of near objects, as in Kinect footage. 0 = no shadows.
  double projector_baseline_m = 0.075;
  // A depth step larger than max(jump_m, jump_relative * z) between
  // 4-neighbours is a discontinuity ...
  double edge_jump_m = 0.04;
  double edge_jump_relative = 0.03;
  // ... and pixels within this many pixels of one drop out with
  // `edge_hole_probability`, which gives ragged object outlines.
  int edge_hole_radius = 1;
  double edge_hole_probability = 0.55;
  // Independent random dropouts.
  double dropout_probability = 0.002;
  // Surfaces seen at a grazing angle (|cos| below this) return nothing.
  double grazing_cos = 0.08;

  bool Check() const;
};

// Turns exact depth (rendering.depth, and rendering.incidence when present)
// into a Kinect-like CV_16UC1 depth image in mm with 0 = missing. The same
// inputs and seed give the same image.
cv::Mat SimulateSynthDepth(const SynthRendering& rendering,
                           const Intrinsics& camera,
                           const SynthDepthNoise& noise,
                           uint64_t seed);

// Colour camera imperfections.
struct SynthColorNoise {
  // Gaussian sensor noise per channel, in 8-bit levels (0 = none).
  double sigma = 2.0;
  // Optical blur sigma in pixels (0 = none); softens the ray caster's
  // aliased edges as a real lens does.
  double blur_sigma = 0.6;

  bool Check() const { return sigma >= 0.0 && blur_sigma >= 0.0; }
};

// Adds blur and noise to a CV_8UC3 image; same inputs and seed, same output.
cv::Mat SimulateSynthColor(const cv::Mat& bgr,
                           const SynthColorNoise& noise,
                           uint64_t seed);

// A well-mixed 64-bit hash of (seed, a, b): the per-frame and per-stream
// seeds of the generator.
uint64_t SynthHash(uint64_t seed, uint64_t a, uint64_t b = 0);

}  // namespace rgbd::tracking
