#include "tracking/synth/synth_render.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "tracking/synth/synth_render_internal.h"

// The Kinect-like sensor model: depth noise, projector shadows, holes at
// depth edges and dropouts; colour blur and noise.

namespace rgbd::tracking {

using synth_internal::CheckCamera;
using synth_internal::kInf;
using synth_internal::Mix64;

namespace {

inline uint64_t PixelHash(uint64_t seed, uint64_t index) {
  return Mix64(seed ^ (index * 0xD6E8FEB86659FD93ull));
}

// Unit-variance, approximately Gaussian number from 48 random bits: the
// sum of three 16-bit uniforms (Irwin-Hall) with exact variance and tails
// to 3 sigma.
inline float Gauss3FromBits(uint64_t h) {
  constexpr float kScale = 2.0f / 65536.0f;  // sqrt(12 / 3) / 2^16
  const float sum =
      static_cast<float>((h & 0xFFFF) + ((h >> 16) & 0xFFFF) + ((h >> 32) & 0xFFFF));
  return sum * kScale - 3.0f;
}

}  // namespace

bool SynthDepthNoise::Check() const {
  return min_range_m >= 0.0 && max_range_m > min_range_m && max_range_m < 65.0 &&
         noise_coefficient >= 0.0 && projector_baseline_m >= 0.0 && edge_jump_m > 0.0 &&
         edge_jump_relative >= 0.0 && edge_hole_radius >= 0 &&
         edge_hole_probability >= 0.0 && edge_hole_probability <= 1.0 &&
         dropout_probability >= 0.0 && dropout_probability <= 1.0 && grazing_cos >= 0.0 &&
         grazing_cos < 1.0;
}

cv::Mat SimulateSynthDepth(const SynthRendering& rendering,
                           const Intrinsics& camera,
                           const SynthDepthNoise& noise,
                           uint64_t seed) {
  CheckCamera(camera);
  if (!noise.Check())
    throw std::invalid_argument("synthetic depth: invalid noise options");
  const cv::Mat& z = rendering.depth;
  if (z.type() != CV_32FC1 || z.cols != camera.width || z.rows != camera.height) {
    throw std::invalid_argument(
        "synthetic depth: depth must be CV_32FC1 of the camera size");
  }
  const int width = z.cols, height = z.rows;
  const int min_mm = static_cast<int>(std::ceil(noise.min_range_m * 1000.0));
  const int max_mm = static_cast<int>(std::floor(noise.max_range_m * 1000.0));
  cv::Mat out = cv::Mat::zeros(height, width, CV_16UC1);

  thread_local cv::Mat lost, edge;  // scratch: projector shadow, discontinuities
  lost.create(height, width, CV_8UC1);
  lost.setTo(cv::Scalar(0));
  edge.create(height, width, CV_8UC1);
  edge.setTo(cv::Scalar(0));
  if (noise.enabled) {
    // Projector shadow: a point at column u and depth Z is lit only if no
    // surface to its right is nearer than the ray to the projector, i.e.
    // if g(u) = f b / Z - u exceeds g of every pixel to its right.
    if (noise.projector_baseline_m > 0.0) {
      const float fb = static_cast<float>(camera.fx * noise.projector_baseline_m);
      for (int v = 0; v < height; ++v) {
        const float* zr = z.ptr<float>(v);
        uint8_t* lr = lost.ptr<uint8_t>(v);
        float running = -kInf;
        for (int u = width - 1; u >= 0; --u) {
          if (zr[u] <= 0.0f) continue;
          const float g = fb / zr[u] - static_cast<float>(u);
          if (running > g + 0.35f) lr[u] = 1;
          running = std::max(running, g);
        }
      }
    }
    // Depth discontinuities between 4-neighbours mark both sides.
    const float jump_abs = static_cast<float>(noise.edge_jump_m);
    const float jump_rel = static_cast<float>(noise.edge_jump_relative);
    auto is_jump = [&](float a, float b) {
      if ((a > 0.0f) != (b > 0.0f)) return true;
      if (a <= 0.0f) return false;
      return std::abs(a - b) > std::max(jump_abs, jump_rel * std::min(a, b));
    };
    if (noise.edge_hole_radius > 0) {
      for (int v = 0; v < height; ++v) {
        const float* zr = z.ptr<float>(v);
        const float* zn = v + 1 < height ? z.ptr<float>(v + 1) : nullptr;
        uint8_t* er = edge.ptr<uint8_t>(v);
        uint8_t* en = v + 1 < height ? edge.ptr<uint8_t>(v + 1) : nullptr;
        for (int u = 0; u < width; ++u) {
          if (u + 1 < width && is_jump(zr[u], zr[u + 1])) er[u] = er[u + 1] = 1;
          if (zn && is_jump(zr[u], zn[u])) er[u] = en[u] = 1;
        }
      }
      if (noise.edge_hole_radius > 1) {
        const int k = 2 * (noise.edge_hole_radius - 1) + 1;
        cv::dilate(edge, edge, cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
      }
    }
  }

  const uint64_t pixel_seed = SynthHash(seed, 1);
  const float coefficient = static_cast<float>(noise.noise_coefficient);
  // One 64-bit hash per pixel: 48 bits for the noise, 16 for the dropout
  // decisions (edge holes and random dropouts share them; only their union
  // matters).
  const uint32_t edge_threshold =
      static_cast<uint32_t>(std::lround(noise.edge_hole_probability * 65536.0));
  const uint32_t drop_threshold =
      static_cast<uint32_t>(std::lround(noise.dropout_probability * 65536.0));
  const float grazing = static_cast<float>(noise.grazing_cos);
  const bool has_incidence = !rendering.incidence.empty();
  for (int v = 0; v < height; ++v) {
    const float* zr = z.ptr<float>(v);
    const uint8_t* lr = lost.ptr<uint8_t>(v);
    const uint8_t* er = edge.ptr<uint8_t>(v);
    const float* ir = has_incidence ? rendering.incidence.ptr<float>(v) : nullptr;
    uint16_t* out_row = out.ptr<uint16_t>(v);
    for (int u = 0; u < width; ++u) {
      const float depth = zr[u];
      if (depth <= 0.0f) continue;
      float measured = depth;
      if (noise.enabled) {
        if (lr[u]) continue;
        const uint64_t h = PixelHash(pixel_seed, static_cast<uint64_t>(v) * width + u);
        const uint32_t decide = static_cast<uint32_t>(h >> 48);
        if (er[u] && decide < edge_threshold) continue;
        if (decide < drop_threshold) continue;
        if (ir && ir[u] < grazing) continue;
        measured += coefficient * depth * depth * Gauss3FromBits(h);
      }
      const int mm = cvRound(measured * 1000.0f);
      if (mm < min_mm || mm > max_mm) continue;
      out_row[u] = static_cast<uint16_t>(mm);
    }
  }
  return out;
}

cv::Mat SimulateSynthColor(const cv::Mat& bgr,
                           const SynthColorNoise& noise,
                           uint64_t seed) {
  if (!noise.Check())
    throw std::invalid_argument("synthetic colour: invalid noise options");
  if (bgr.type() != CV_8UC3)
    throw std::invalid_argument("synthetic colour: need CV_8UC3");
  cv::Mat out;
  if (noise.blur_sigma > 0.0) {
    cv::GaussianBlur(bgr, out, cv::Size(0, 0), noise.blur_sigma);
  } else {
    out = bgr.clone();
  }
  if (noise.sigma <= 0.0) return out;
  // Triangular noise (sum of two uniforms) scaled to unit variance: cheap,
  // and its shape is invisible at this amplitude.
  const int scale =
      static_cast<int>(std::lround(noise.sigma * 2.4494897 / 1024.0 * 65536.0));
  const uint64_t colour_seed = SynthHash(seed, 3);
  for (int v = 0; v < out.rows; ++v) {
    uint8_t* row = out.ptr<uint8_t>(v);
    for (int u = 0; u < out.cols; ++u) {
      uint64_t h = PixelHash(colour_seed, static_cast<uint64_t>(v) * out.cols + u);
      for (int c = 0; c < 3; ++c) {
        const int a = static_cast<int>(h & 0x3FF),
                  b = static_cast<int>((h >> 10) & 0x3FF);
        h >>= 20;
        // Rounded fixed-point product, kept non-negative before the shift.
        const int n = (((a + b - 1023) * scale + (1 << 30) + 32768) >> 16) - (1 << 14);
        const int value = row[3 * u + c] + n;
        row[3 * u + c] = static_cast<uint8_t>(std::clamp(value, 0, 255));
      }
    }
  }
  return out;
}

}  // namespace rgbd::tracking
