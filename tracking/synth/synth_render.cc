#include "tracking/synth/synth_render.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tracking/synth/synth_render_internal.h"

// The ray caster: screen rectangles, exact ray-primitive hits, z-buffer, and
// shading with the procedural textures (evaluated here, inlined into the
// shading loop, because they run for every pixel). Also SynthHash, from which
// the noise table, the sensor model and the scene draw their seeds.

namespace rgbd::tracking {
namespace synth_internal {

void CheckCamera(const Intrinsics& camera) {
  if (!camera.Check())
    throw std::invalid_argument("synthetic render: invalid intrinsics");
}

}  // namespace synth_internal

using synth_internal::CheckCamera;
using synth_internal::kInf;
using synth_internal::Mix64;

namespace {

// floor() for floats of moderate size, inline: the x86-64 baseline has no
// rounding instruction and std::floor becomes a library call, which would
// dominate texture evaluation.
inline int FloorInt(float x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i) ? 1 : 0);
}

// A 256 x 256 tileable fractal value-noise table in [0, 1], built once from
// a fixed seed (function-local static: thread-safe initialisation, read-only
// afterwards). Textures sample it instead of evaluating noise per pixel,
// which keeps full-frame noise textures within the frame-time budget.
constexpr int kNoiseSize = 256;
constexpr float kNoiseCellsPerScale = 32.0f;  // texels per base lattice cell

std::vector<float> BuildNoiseTable() {
  std::vector<float> table(kNoiseSize * kNoiseSize, 0.0f);
  const int spacings[] = {32, 16, 8, 4};
  const float weights[] = {0.5f, 0.27f, 0.15f, 0.08f};
  for (int o = 0; o < 4; ++o) {
    const int sp = spacings[o];
    const int cells = kNoiseSize / sp;
    auto lattice = [&](int i, int j) {
      const uint64_t h = SynthHash(
          0x5EEDull + o, (i % cells + cells) % cells, (j % cells + cells) % cells);
      return static_cast<float>(h >> 40) / static_cast<float>(1 << 24);
    };
    for (int y = 0; y < kNoiseSize; ++y) {
      const int j = y / sp;
      float fy = static_cast<float>(y % sp) / sp;
      fy = fy * fy * (3.0f - 2.0f * fy);
      for (int x = 0; x < kNoiseSize; ++x) {
        const int i = x / sp;
        float fx = static_cast<float>(x % sp) / sp;
        fx = fx * fx * (3.0f - 2.0f * fx);
        const float a = lattice(i, j) + (lattice(i + 1, j) - lattice(i, j)) * fx;
        const float b =
            lattice(i, j + 1) + (lattice(i + 1, j + 1) - lattice(i, j + 1)) * fx;
        table[y * kNoiseSize + x] += weights[o] * (a + (b - a) * fy);
      }
    }
  }
  const auto [lo, hi] = std::minmax_element(table.begin(), table.end());
  const float min = *lo, range = *hi - *lo;
  for (float& v : table) v = (v - min) / range;
  return table;
}

const float* NoiseTable() {
  static const std::vector<float> table = BuildNoiseTable();
  return table.data();
}

// Bilinear sample of the noise table; (x, y) in base-lattice cells.
inline float Noise2(const float* table, float x, float y) {
  x *= kNoiseCellsPerScale;
  y *= kNoiseCellsPerScale;
  const int x0 = FloorInt(x), y0 = FloorInt(y);
  const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
  const int ix = x0 & (kNoiseSize - 1), iy = y0 & (kNoiseSize - 1);
  const int ix1 = (ix + 1) & (kNoiseSize - 1), iy1 = (iy + 1) & (kNoiseSize - 1);
  const float a = table[iy * kNoiseSize + ix], b = table[iy * kNoiseSize + ix1];
  const float c = table[iy1 * kNoiseSize + ix], d = table[iy1 * kNoiseSize + ix1];
  const float top = a + (b - a) * fx, bottom = c + (d - c) * fx;
  return top + (bottom - top) * fy;
}

// Offset of the checker and stripe lattices, so that faces lying exactly on
// a multiple of the period (a box of half-extent 0.1 with cells of 0.1) do
// not flicker between two cells from rounding.
constexpr float kPatternOffset = 0.2371f;

Eigen::Vector3f Albedo(const SynthMaterial& m,
                       const Eigen::Vector3f& p,
                       const float* noise) {
  switch (m.texture) {
    case SynthTexture::kPlain:
      return m.color;
    case SynthTexture::kChecker: {
      const float s = 1.0f / m.scale;
      const int k = FloorInt(p.x() * s + kPatternOffset) +
                    FloorInt(p.y() * s + kPatternOffset) +
                    FloorInt(p.z() * s + kPatternOffset);
      return (k & 1) ? m.color2 : m.color;
    }
    case SynthTexture::kStripes: {
      const float w = p.dot(m.stripe_axis) / m.scale + kPatternOffset;
      return (FloorInt(w) & 1) ? m.color2 : m.color;
    }
    case SynthTexture::kNoise: {
      const float s = 1.0f / m.scale;
      const float n =
          Noise2(noise, (p.x() + 0.43f * p.z()) * s, (p.y() + 0.71f * p.z()) * s);
      return m.color + (m.color2 - m.color) * n;
    }
    case SynthTexture::kPlanks: {
      const float x = p.x() / m.scale;
      const int kx = FloorInt(x);
      const float fx = x - static_cast<float>(kx);
      const float length = 8.0f * m.scale;
      const uint64_t hk = Mix64(0x91A4ull ^ static_cast<uint64_t>(kx));
      const float offset = static_cast<float>(hk & 0xFFFF) / 65536.0f * length;
      const float y = (p.y() + offset) / length;
      const int ky = FloorInt(y);
      const float fy = y - static_cast<float>(ky);
      const uint64_t h = Mix64(hk ^ static_cast<uint64_t>(ky));
      const float tint = 0.82f + 0.3f * static_cast<float>((h >> 16) & 0xFFFF) / 65536.0f;
      const float grain = Noise2(
          noise, x * 0.6f + static_cast<float>(kx) * 3.1f, p.y() / (6.0f * m.scale));
      Eigen::Vector3f c = (m.color + (m.color2 - m.color) * grain) * tint;
      if (fx < 0.03f || fx > 0.97f || fy < 0.004f) c *= 0.55f;  // seams
      return c;
    }
  }
  return m.color;
}

// Local half-extents of the box that bounds each shape.
Eigen::Vector3d BoundingHalfExtents(const SynthPrimitive& p) {
  switch (p.shape) {
    case SynthShape::kEllipsoid:
    case SynthShape::kBox:
      return p.size;
    case SynthShape::kCapsule:
      return {p.size.x(), p.size.x(), p.size.z() + p.size.x()};
    case SynthShape::kCylinder:
      return {p.size.x(), p.size.x(), p.size.z()};
    case SynthShape::kQuad:
      return {p.size.x(), p.size.y(), 0.0};
  }
  return p.size;
}

cv::Rect ImageRect(const Intrinsics& k) { return {0, 0, k.width, k.height}; }

cv::Rect ScreenRect(const SynthPrimitive& prim,
                    const Eigen::Isometry3d& camera_from_local,
                    const Intrinsics& k,
                    double near_m) {
  const Eigen::Vector3d e = BoundingHalfExtents(prim);
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local(
        (i & 1) ? e.x() : -e.x(), (i & 2) ? e.y() : -e.y(), (i & 4) ? e.z() : -e.z());
    c[i] = camera_from_local * local;
  }
  double u0 = std::numeric_limits<double>::infinity(), v0 = u0;
  double u1 = -u0, v1 = -u0;
  bool any = false;
  auto add = [&](const Eigen::Vector3d& q) {
    const double u = k.fx * q.x() / q.z() + k.cx;
    const double v = k.fy * q.y() / q.z() + k.cy;
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
    any = true;
  };
  for (int i = 0; i < 8; ++i) {
    if (c[i].z() >= near_m) add(c[i]);
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit) continue;
      const Eigen::Vector3d& a = c[i];
      const Eigen::Vector3d& b = c[i | bit];
      if ((a.z() >= near_m) != (b.z() >= near_m)) {
        const double s = (near_m - a.z()) / (b.z() - a.z());
        Eigen::Vector3d q = a + s * (b - a);
        q.z() = near_m;
        add(q);
      }
    }
  }
  if (!any) return {};
  const double big = 1e7;
  const int x0 = static_cast<int>(std::floor(std::clamp(u0, -big, big)));
  const int x1 = static_cast<int>(std::ceil(std::clamp(u1, -big, big)));
  const int y0 = static_cast<int>(std::floor(std::clamp(v0, -big, big)));
  const int y1 = static_cast<int>(std::ceil(std::clamp(v1, -big, big)));
  if (x1 < x0 || y1 < y0) return {};
  return cv::Rect(cv::Point(x0, y0), cv::Point(x1 + 1, y1 + 1)) & ImageRect(k);
}

// A primitive prepared for one view: the ray through pixel (u, v) in the
// primitive's coordinates is origin + t * (ray0 + u * ray_u + v * ray_v),
// and t is the depth of the point.
struct Prepared {
  SynthShape shape = SynthShape::kBox;
  Eigen::Vector3f origin, ray0, ray_u, ray_v;
  Eigen::Vector3f size;
  // Ellipsoid: everything scaled to the unit sphere.
  Eigen::Vector3f s_origin, s_ray0, s_ray_u, s_ray_v;
  float s_c = 0.0f;
  Eigen::Vector3f light, up;  // in primitive coordinates
  const SynthMaterial* material = nullptr;
  uint16_t id = 0;
  cv::Rect rect;
};

Prepared Prepare(const SynthPrimitive& prim,
                 const Intrinsics& k,
                 const Eigen::Isometry3d& camera_from_world,
                 const Eigen::Vector3d& to_light,
                 double near_m) {
  Prepared p;
  p.shape = prim.shape;
  const Eigen::Isometry3d camera_from_local = camera_from_world * prim.pose;
  p.rect = ScreenRect(prim, camera_from_local, k, near_m);
  const Eigen::Isometry3d local_from_camera = camera_from_local.inverse();
  const Eigen::Matrix3d r = local_from_camera.linear();
  const double ax = -k.cx / k.fx, ay = -k.cy / k.fy;
  p.origin = local_from_camera.translation().cast<float>();
  p.ray0 = (r.col(0) * ax + r.col(1) * ay + r.col(2)).cast<float>();
  p.ray_u = (r.col(0) / k.fx).cast<float>();
  p.ray_v = (r.col(1) / k.fy).cast<float>();
  p.size = prim.size.cast<float>();
  if (prim.shape == SynthShape::kEllipsoid) {
    const Eigen::Vector3f inv = p.size.cwiseInverse();
    p.s_origin = p.origin.cwiseProduct(inv);
    p.s_ray0 = p.ray0.cwiseProduct(inv);
    p.s_ray_u = p.ray_u.cwiseProduct(inv);
    p.s_ray_v = p.ray_v.cwiseProduct(inv);
    p.s_c = p.s_origin.squaredNorm() - 1.0f;
  }
  const Eigen::Matrix3d local_from_world = prim.pose.linear().transpose();
  p.light = (local_from_world * to_light).cast<float>();
  p.up = (local_from_world * Eigen::Vector3d::UnitZ()).cast<float>();
  p.material = &prim.material;
  p.id = prim.id;
  return p;
}

// Calls sink(u, v, t) for every pixel of `rect` whose ray hits, with t the
// nearest hit in front of the near plane. The direction is computed from
// (u, v) directly, never accumulated, so a pixel's result does not depend
// on the rectangle it is visited in.
template <typename HitFn, typename SinkFn>
void Raster(const cv::Rect& rect,
            const Eigen::Vector3f& ray0,
            const Eigen::Vector3f& ray_u,
            const Eigen::Vector3f& ray_v,
            HitFn&& hit,
            SinkFn&& sink) {
  for (int v = rect.y; v < rect.y + rect.height; ++v) {
    const Eigen::Vector3f row = ray0 + static_cast<float>(v) * ray_v;
    for (int u = rect.x; u < rect.x + rect.width; ++u) {
      const Eigen::Vector3f d = row + static_cast<float>(u) * ray_u;
      const float t = hit(d);
      if (t < kInf) sink(u, v, t);
    }
  }
}

template <typename SinkFn>
void RasterPrimitive(const Prepared& p, const cv::Rect& rect, float near, SinkFn&& sink) {
  if (rect.empty()) return;
  const Eigen::Vector3f o = p.origin;
  const Eigen::Vector3f e = p.size;
  switch (p.shape) {
    case SynthShape::kEllipsoid: {
      const Eigen::Vector3f so = p.s_origin;
      const float c = p.s_c;
      if (c <= 0.0f) return;  // camera inside: not drawn
      Raster(
          rect,
          p.s_ray0,
          p.s_ray_u,
          p.s_ray_v,
          [&](const Eigen::Vector3f& d) {
            const float a = d.squaredNorm();
            const float b = so.dot(d);
            const float disc = b * b - a * c;
            if (disc < 0.0f) return kInf;
            const float t = (-b - std::sqrt(disc)) / a;
            return t >= near ? t : kInf;
          },
          sink);
      break;
    }
    case SynthShape::kBox:
      Raster(
          rect,
          p.ray0,
          p.ray_u,
          p.ray_v,
          [&](const Eigen::Vector3f& d) {
            float t0 = -kInf, t1 = kInf;
            for (int i = 0; i < 3; ++i) {
              const float inv = 1.0f / d[i];
              float a = (-e[i] - o[i]) * inv;
              float b = (e[i] - o[i]) * inv;
              if (a > b) std::swap(a, b);
              t0 = std::max(t0, a);
              t1 = std::min(t1, b);
            }
            return (t0 <= t1 && t0 >= near) ? t0 : kInf;
          },
          sink);
      break;
    case SynthShape::kCapsule: {
      const float r = e.x(), hl = e.z();
      const float c = o.x() * o.x() + o.y() * o.y() - r * r;
      Raster(
          rect,
          p.ray0,
          p.ray_u,
          p.ray_v,
          [&](const Eigen::Vector3f& d) {
            const float a = d.x() * d.x() + d.y() * d.y();
            if (a > 1e-12f && c >= 0.0f) {
              const float b = o.x() * d.x() + o.y() * d.y();
              const float disc = b * b - a * c;
              if (disc < 0.0f) return kInf;  // misses the bounding cylinder
              const float t = (-b - std::sqrt(disc)) / a;
              // Entering the infinite cylinder within the segment is the
              // first hit of the whole capsule.
              if (std::abs(o.z() + t * d.z()) <= hl) return t >= near ? t : kInf;
            }
            float best = kInf;
            const float dd = d.squaredNorm();
            for (const float zc : {-hl, hl}) {
              const Eigen::Vector3f oc(o.x(), o.y(), o.z() - zc);
              const float b = oc.dot(d);
              const float disc = b * b - dd * (oc.squaredNorm() - r * r);
              if (disc < 0.0f) continue;
              const float t = (-b - std::sqrt(disc)) / dd;
              if (t >= near) best = std::min(best, t);
            }
            return best;
          },
          sink);
      break;
    }
    case SynthShape::kCylinder: {
      const float r = e.x(), hl = e.z();
      const float c = o.x() * o.x() + o.y() * o.y() - r * r;
      Raster(
          rect,
          p.ray0,
          p.ray_u,
          p.ray_v,
          [&](const Eigen::Vector3f& d) {
            float t0 = -kInf, t1 = kInf;
            if (std::abs(d.z()) > 1e-12f) {
              float a = (-hl - o.z()) / d.z(), b = (hl - o.z()) / d.z();
              if (a > b) std::swap(a, b);
              t0 = a;
              t1 = b;
            } else if (std::abs(o.z()) > hl) {
              return kInf;
            }
            const float a = d.x() * d.x() + d.y() * d.y();
            if (a > 1e-12f) {
              const float b = o.x() * d.x() + o.y() * d.y();
              const float disc = b * b - a * c;
              if (disc < 0.0f) return kInf;
              const float sq = std::sqrt(disc);
              t0 = std::max(t0, (-b - sq) / a);
              t1 = std::min(t1, (-b + sq) / a);
            } else if (c > 0.0f) {
              return kInf;
            }
            return (t0 <= t1 && t0 >= near) ? t0 : kInf;
          },
          sink);
      break;
    }
    case SynthShape::kQuad:
      Raster(
          rect,
          p.ray0,
          p.ray_u,
          p.ray_v,
          [&](const Eigen::Vector3f& d) {
            if (std::abs(d.z()) < 1e-12f) return kInf;
            const float t = -o.z() / d.z();
            if (t < near) return kInf;
            if (std::abs(o.x() + t * d.x()) > e.x()) return kInf;
            if (std::abs(o.y() + t * d.y()) > e.y()) return kInf;
            return t;
          },
          sink);
      break;
  }
}

// Outward normal (not normalised) at the local surface point q.
Eigen::Vector3f LocalNormal(const Prepared& p, Eigen::Vector3f* q) {
  const Eigen::Vector3f& e = p.size;
  switch (p.shape) {
    case SynthShape::kEllipsoid:
      return {
          q->x() / (e.x() * e.x()), q->y() / (e.y() * e.y()), q->z() / (e.z() * e.z())};
    case SynthShape::kBox: {
      int axis = 0;
      float best = -1.0f;
      for (int i = 0; i < 3; ++i) {
        const float f = std::abs((*q)[i]) / e[i];
        if (f > best) {
          best = f;
          axis = i;
        }
      }
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = (*q)[axis] >= 0.0f ? 1.0f : -1.0f;
      return n;
    }
    case SynthShape::kCapsule: {
      const float z = std::clamp(q->z(), -e.z(), e.z());
      return {q->x(), q->y(), q->z() - z};
    }
    case SynthShape::kCylinder: {
      const float radial = std::sqrt(q->x() * q->x() + q->y() * q->y());
      if (e.z() - std::abs(q->z()) < e.x() - radial) {
        return {0.0f, 0.0f, q->z() >= 0.0f ? 1.0f : -1.0f};
      }
      return {q->x(), q->y(), 0.0f};
    }
    case SynthShape::kQuad:
      q->z() = 0.0f;  // exactly on the plane, for the textures
      return {0.0f, 0.0f, 1.0f};
  }
  return {0.0f, 0.0f, 1.0f};
}

// Linear [0, 1] to 8-bit with a display gamma of 2.2.
const std::array<uint8_t, 4096>& GammaTable() {
  static const std::array<uint8_t, 4096> table = [] {
    std::array<uint8_t, 4096> t{};
    for (int i = 0; i < 4096; ++i) {
      t[i] = static_cast<uint8_t>(std::lround(255.0 * std::pow(i / 4095.0, 1.0 / 2.2)));
    }
    return t;
  }();
  return table;
}

inline uint8_t Encode(const std::array<uint8_t, 4096>& gamma, float linear) {
  const float x = std::clamp(linear, 0.0f, 1.0f) * 4095.0f + 0.5f;
  return gamma[static_cast<int>(x)];
}

}  // namespace

uint64_t SynthHash(uint64_t seed, uint64_t a, uint64_t b) {
  uint64_t h = Mix64(seed);
  h = Mix64(h ^ (a * 0x632BE59BD9B4E019ull));
  h = Mix64(h ^ (b * 0x85157AF5A3E8B5D3ull + 0x2545F4914F6CDD1Dull));
  return h;
}

cv::Rect SynthScreenRect(const SynthPrimitive& primitive,
                         const Intrinsics& camera,
                         const Eigen::Isometry3d& camera_from_world,
                         double near_m) {
  CheckCamera(camera);
  return ScreenRect(primitive, camera_from_world * primitive.pose, camera, near_m);
}

SynthRendering RenderSynth(const std::vector<SynthPrimitive>& primitives,
                           const Intrinsics& camera,
                           const Eigen::Isometry3d& camera_from_world,
                           const SynthLighting& lighting,
                           const SynthRenderOptions& options) {
  SynthRendering out;
  RenderSynth(primitives, camera, camera_from_world, lighting, options, &out);
  return out;
}

void RenderSynth(const std::vector<SynthPrimitive>& primitives,
                 const Intrinsics& camera,
                 const Eigen::Isometry3d& camera_from_world,
                 const SynthLighting& lighting,
                 const SynthRenderOptions& options,
                 SynthRendering* out_ptr) {
  SynthRendering& out = *out_ptr;
  CheckCamera(camera);
  if (!options.Check() || !lighting.Check()) {
    throw std::invalid_argument("synthetic render: invalid options");
  }
  const int width = camera.width, height = camera.height;
  const cv::Rect full(0, 0, width, height);
  const cv::Rect region = options.region.empty() ? full : (options.region & full);
  const Eigen::Vector3d to_light = lighting.to_light.normalized();
  const float near = static_cast<float>(options.near_m);

  std::vector<Prepared> prepared;
  prepared.reserve(primitives.size());
  for (const SynthPrimitive& prim : primitives) {
    prepared.push_back(
        Prepare(prim, camera, camera_from_world, to_light, options.near_m));
  }

  // The z-buffer is the output depth image itself (infinity = nothing
  // yet); `index` holds the nearest primitive + 1 (0 = none), over the
  // region only.
  out.depth.create(height, width, CV_32FC1);
  out.depth.setTo(cv::Scalar(0.0f));
  out.depth(region).setTo(cv::Scalar(kInf));
  const int rw = region.width;
  // Per-thread scratch: fresh multi-megabyte buffers every frame cost
  // more in page faults than the rendering itself.
  thread_local std::vector<uint16_t> index;
  index.assign(static_cast<size_t>(region.area()), 0);
  if (prepared.size() >= 65535)
    throw std::invalid_argument("synthetic render: too many primitives");
  for (size_t i = 0; i < prepared.size(); ++i) {
    const uint16_t tag = static_cast<uint16_t>(i + 1);
    RasterPrimitive(
        prepared[i], prepared[i].rect & region, near, [&](int u, int v, float t) {
          float& z = out.depth.ptr<float>(v)[u];
          if (t < z) {
            z = t;
            index[static_cast<size_t>(v - region.y) * rw + (u - region.x)] = tag;
          }
        });
  }

  out.ids.create(height, width, CV_16UC1);
  out.ids.setTo(cv::Scalar(0));
  if (options.shade) {
    out.color.create(height, width, CV_8UC3);
    out.color.setTo(cv::Scalar::all(0));
    out.incidence.create(height, width, CV_32FC1);
    out.incidence.setTo(cv::Scalar(0.0f));
  } else {
    out.color.release();
    out.incidence.release();
  }
  const float* noise = NoiseTable();
  const auto& gamma = GammaTable();
  const float ambient = lighting.ambient * lighting.gain;
  const float diffuse = lighting.diffuse * lighting.gain;
  for (int v = region.y; v < region.y + region.height; ++v) {
    float* depth_row = out.depth.ptr<float>(v);
    uint16_t* id_row = out.ids.ptr<uint16_t>(v);
    uint8_t* color_row = options.shade ? out.color.ptr<uint8_t>(v) : nullptr;
    float* inc_row = options.shade ? out.incidence.ptr<float>(v) : nullptr;
    const uint16_t* index_row = index.data() + static_cast<size_t>(v - region.y) * rw;
    for (int u = region.x; u < region.x + region.width; ++u) {
      const uint16_t tag = index_row[u - region.x];
      if (tag == 0) {
        depth_row[u] = 0.0f;
        continue;
      }
      const Prepared& p = prepared[tag - 1];
      id_row[u] = p.id;
      if (!options.shade) continue;
      const float t = depth_row[u];
      const Eigen::Vector3f d =
          p.ray0 + static_cast<float>(u) * p.ray_u + static_cast<float>(v) * p.ray_v;
      Eigen::Vector3f q = p.origin + t * d;
      Eigen::Vector3f n = LocalNormal(p, &q);
      n *= 1.0f / std::sqrt(n.squaredNorm());
      float cos_view = n.dot(d);
      if (cos_view > 0.0f) {  // both sides of surfaces are lit alike
        n = -n;
        cos_view = -cos_view;
      }
      inc_row[u] = -cos_view / std::sqrt(d.squaredNorm());
      const Eigen::Vector3f albedo = Albedo(*p.material, q, noise);
      const float lambert = std::max(0.0f, n.dot(p.light));
      const float shade = ambient * (0.8f + 0.2f * n.dot(p.up)) + diffuse * lambert +
                          p.material->emission;
      color_row[3 * u + 0] = Encode(gamma, albedo.z() * shade);
      color_row[3 * u + 1] = Encode(gamma, albedo.y() * shade);
      color_row[3 * u + 2] = Encode(gamma, albedo.x() * shade);
    }
  }
}

int CountSynthCoverage(const std::vector<SynthPrimitive>& primitives,
                       const Intrinsics& camera,
                       const Eigen::Isometry3d& camera_from_world,
                       double near_m) {
  CheckCamera(camera);
  std::vector<Prepared> prepared;
  cv::Rect bounds;
  for (const SynthPrimitive& prim : primitives) {
    prepared.push_back(
        Prepare(prim, camera, camera_from_world, Eigen::Vector3d::UnitZ(), near_m));
    bounds |= prepared.back().rect;
  }
  if (bounds.empty()) return 0;
  std::vector<uint8_t> mask(static_cast<size_t>(bounds.area()), 0);
  const float near = static_cast<float>(near_m);
  for (const Prepared& p : prepared) {
    RasterPrimitive(p, p.rect, near, [&](int u, int v, float) {
      mask[static_cast<size_t>(v - bounds.y) * bounds.width + (u - bounds.x)] = 1;
    });
  }
  return static_cast<int>(std::count(mask.begin(), mask.end(), uint8_t{1}));
}

}  // namespace rgbd::tracking
