#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tracking/trackers/baseline_tracker.h"
#include "tracking/trackers/tracker.h"

namespace rgbd::tracking {

// The tunable values of BaselineOptions by dotted name, the member path
// ("alpha", "detector.svm_c", "detector.hog.cell_size", "flow.context",
// "depth.agree_sigmas"), so that a tuning program, a parameter file and the
// command line name them one way. Left out: the variant's switches
// (use_depth_features, handle_occlusion, and use_depth_model, which all four
// of the paper's variants use), vectors (scales, jitter_scales), seeds, and
// values that only make a computation exact or bounded (hog.padding_cells).

enum class ParameterKind {
  kReal,
  kInteger,
  kBool,  // 0 or 1
};

struct BaselineParameter {
  std::string name;
  std::string description;
  ParameterKind kind = ParameterKind::kReal;
  // The values a tuner may try, inclusive. Wider than the values that make
  // sense, narrower than what Check() accepts: they keep a search from
  // wandering to absurd settings (an SVM C of 1e9). Cross-field constraints
  // (min_template_cells <= max_template_cells, ...) are BaselineOptions::
  // Check()'s.
  double lo = 0.0;
  double hi = 1.0;
  std::function<double(const BaselineOptions&)> get;
  std::function<void(BaselineOptions&, double)> set;

  bool IsInteger() const { return kind != ParameterKind::kReal; }
};

// Every tunable parameter, in the order of the structs' fields (the top
// level first, then detector, flow, depth).
const std::vector<BaselineParameter>& BaselineParameters();
std::vector<std::string> BaselineParameterNames();

// The entry of `name`; throws std::invalid_argument naming it and listing
// the closest known names.
const BaselineParameter& FindBaselineParameter(const std::string& name);

double GetBaselineParameter(const BaselineOptions& options, const std::string& name);
// Throws std::invalid_argument for an unknown name, a value outside the
// parameter's range, not finite, or not whole for an integer (0/1 for a
// bool). Does not call Check(): a cross-field constraint may need two sets.
void SetBaselineParameter(BaselineOptions& options,
                          const std::string& name,
                          double value);

// Overrides by name, in the order given (a parameter file's order).
using ParameterValues = std::vector<std::pair<std::string, double>>;

// `base` with `values` set; throws std::invalid_argument as
// SetBaselineParameter does, or when the result fails Check().
BaselineOptions ApplyBaselineParameters(const BaselineOptions& base,
                                        const ParameterValues& values);

// Every registered parameter of `options`, in registry order.
ParameterValues AllBaselineParameters(const BaselineOptions& options);

// A parameter file:
//   {"tracker": "rgbdocc", "parameters": {"alpha": 0.5, "tighten_output": true, ...}}
// `tracker` names the baseline variant the values were chosen for.
struct BaselineParameterFile {
  std::string tracker = "rgbdocc";
  ParameterValues parameters;
};

// Throws DataError naming the file (and the line of a JSON syntax error)
// when it cannot be read, is not such an object, names an unknown variant or
// parameter, or gives a value out of range. Cross-field constraints are
// checked when the values are applied.
BaselineParameterFile ReadBaselineParameterFile(const std::filesystem::path& file);
std::string BaselineParameterFileToJson(const BaselineParameterFile& params);
// Atomically; integers and bools are written as such.
void WriteBaselineParameterFile(const std::filesystem::path& file,
                                const BaselineParameterFile& params);

// Whether `name` is one of the baseline's variants (any case).
bool IsBaselineVariant(const std::string& name);

// A baseline tracker named `variant` (lower case) with `options`. Throws
// std::invalid_argument for an unknown variant, options failing Check(), or
// options whose variant switches (use_depth_features, handle_occlusion)
// differ from the variant's: results under "rgbd" must be an RGBD tracker's.
std::unique_ptr<Tracker> CreateTunedBaselineTracker(const std::string& variant,
                                                    const BaselineOptions& options);

}  // namespace rgbd::tracking
