#pragma once

// Internal to tracking/synth, not part of the API (include
// tracking/synth/synth_render.h): what the ray caster (synth_render.cc) and
// the sensor model (synth_sensor.cc) share.

#include <cstdint>
#include <limits>

#include "tracking/core/camera.h"

namespace rgbd::tracking::synth_internal {

constexpr float kInf = std::numeric_limits<float>::infinity();

// SplitMix64's finaliser: a fast, well-mixed bijection of 64-bit words.
// Per-pixel randomness is a hash of (frame seed, pixel index) rather than a
// sequential generator, so that it is cheap, needs no state and does not
// depend on the order in which pixels are visited.
inline uint64_t Mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Throws std::invalid_argument for invalid intrinsics (synth_render.cc).
void CheckCamera(const Intrinsics& camera);

}  // namespace rgbd::tracking::synth_internal
