#pragma once

#include <functional>

namespace rgbd::tracking {

// Reports the fraction done in [0, 1]; returns false to cancel the job.
using ProgressCallback = std::function<bool(double fraction)>;

}  // namespace rgbd::tracking
