#include "tracking/trackers/baseline_params.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>

#include "tracking/core/data_error.h"
#include "tracking/core/text_io.h"
#include "tracking/io/json_file.h"

namespace rgbd::tracking {
namespace {

using ordered_json = nlohmann::ordered_json;

constexpr const char* kVariants[] = {"rgb", "rgbd", "rgbocc", "rgbdocc"};

template <typename T>
constexpr ParameterKind KindOf() {
  if constexpr (std::is_same_v<T, bool>) {
    return ParameterKind::kBool;
  } else if constexpr (std::is_integral_v<T>) {
    return ParameterKind::kInteger;
  } else {
    static_assert(std::is_floating_point_v<T>);
    return ParameterKind::kReal;
  }
}

// `value` has been checked by SetBaselineParameter (whole for an int, 0 or
// 1 for a bool).
template <typename T>
void Assign(T& field, double value) {
  if constexpr (std::is_same_v<T, bool>) {
    field = value != 0.0;
  } else if constexpr (std::is_integral_v<T>) {
    field = static_cast<T>(std::llround(value));
  } else {
    field = value;
  }
}

// An entry whose name is the member path itself and whose kind is the
// member's type, so that the table cannot name a field other than the one
// it reads and writes, nor call an int real.
// clang-format off
#define RGBD_PARAM(path, lo, hi, description)                                       \
  BaselineParameter{                                                                \
      #path, description, KindOf<decltype(std::declval<BaselineOptions>().path)>(), \
      lo, hi,                                                                       \
      [](const BaselineOptions& o) { return static_cast<double>(o.path); },         \
      [](BaselineOptions& o, double v) { Assign(o.path, v); }}
// clang-format on

std::vector<BaselineParameter> MakeRegistry() {
  return {
      // Fusion, search and model updates.
      RGBD_PARAM(alpha, 0.0, 4.0, "fusion weight of the flow tracker's vote"),
      RGBD_PARAM(search_factor, 1.0, 6.0, "detection search region, in box sizes"),
      RGBD_PARAM(velocity_rate, 0.0, 1.0, "rate at which the measured speed follows the box"),
      RGBD_PARAM(speed_search_margin, 0.0, 6.0, "search margin, in frames of the target's speed"),
      RGBD_PARAM(min_valid_depth, 0.0, 1.0, "share of a box with depth for its depth to count"),
      RGBD_PARAM(
          min_flow_confidence, 0.0, 1.0, "c_t at which flow predicts the position"),
      RGBD_PARAM(update_min_confidence, 0.0, 1.0, "c_d at which the models are updated"),
      RGBD_PARAM(update_interval, 1, 20, "model updates between SVM updates"),
      RGBD_PARAM(update_anchor_min_confidence,
                 0.0,
                 1.0,
                 "c_d of the first model a box needs for an SVM update"),
      RGBD_PARAM(follow_depth_min_confidence,
                 0.0,
                 1.0,
                 "c_d at which the depth model follows the box"),
      RGBD_PARAM(depth_velocity_gain, 0.0, 1.0, "alpha-beta gain of the depth velocity"),
      RGBD_PARAM(depth_velocity_decay,
                 0.0,
                 1.0,
                 "per-frame decay of the depth velocity without a measurement"),
      // Occlusion and recovery.
      RGBD_PARAM(occlusion_enter, 0.0, 1.0, "O_i above which occlusion is entered"),
      RGBD_PARAM(occlusion_max_confidence,
                 0.0,
                 1.0,
                 "c_d below which a high O_i enters occlusion"),
      RGBD_PARAM(
          lost_confidence, 0.0, 1.0, "fused confidence below which no box is output"),
      RGBD_PARAM(recover_sure_confidence,
                 0.0,
                 1.0,
                 "c_d that recovers at the target's depth with little of it in view"),
      RGBD_PARAM(recover_min_area,
                 0.0,
                 1.5,
                 "recovery: candidate area over the target's before the occlusion"),
      RGBD_PARAM(recover_max_occluder_overlap,
                 0.0,
                 1.0,
                 "recovery: most of the candidate under the occluder"),
      RGBD_PARAM(recover_min_confidence, 0.0, 1.0, "recovery: least c_d of a candidate"),
      RGBD_PARAM(recover_depth_past_occluder,
                 0,
                 1,
                 "recovery: a candidate's own depth fitted past the occluder's pixels"),
      RGBD_PARAM(recover_overlap_waiver_depth_change,
                 0.0,
                 1.0,
                 "recovery: own depth change under which the occluder overlap is waived"),
      RGBD_PARAM(redetect_confidence,
                 0.0,
                 1.0,
                 "c_d below which the wider region is searched too"),
      RGBD_PARAM(recovery_search_factor,
                 1.0,
                 10.0,
                 "search region while occluded, in target sizes"),
      RGBD_PARAM(
          recovery_search_growth, 0.0, 1.0, "growth of that region per occluded frame"),
      RGBD_PARAM(max_recovery_search_factor, 1.0, 60.0, "largest region while occluded"),
      RGBD_PARAM(occluded_search_growth, 0.0, 2.0, "growth of the occluded search per frame"),
      RGBD_PARAM(max_occluded_search_factor, 1.0, 60.0, "largest occluded search region"),
      RGBD_PARAM(report_visible_part, 0, 1, "while occluded, report what is visible of the target"),
      RGBD_PARAM(visible_part_follows_candidates,
                 0,
                 1,
                 "while occluded, the visible part is sought around the best candidate at the "
                 "target's depth"),
      RGBD_PARAM(visible_part_candidate_confidence,
                 0.0,
                 1.0,
                 "least c_d of that candidate"),
      RGBD_PARAM(visible_part_min_agreement,
                 0.0,
                 1.0,
                 "share of the last box at the target's depth to report it"),
      // The reported box.
      RGBD_PARAM(tighten_output, 0, 1, "report the minimal box of agreeing depth"),
      RGBD_PARAM(adapt_box, 0, 1, "the models track the tightened box"),
      RGBD_PARAM(adapt_rate, 0.0, 1.0, "rate at which adapt_box moves the box"),
      RGBD_PARAM(calibrate_extent, 0, 1, "the reported box's depth spread measured on the start box"),
      RGBD_PARAM(learned_recovery, 0, 1, "recovery by the logistic model of the evidence"),
      RGBD_PARAM(recover_min_probability, 0.0, 1.0, "learned recovery: least probability"),
      RGBD_PARAM(recovery_model.bias, -50.0, 50.0, "learned recovery: bias"),
      RGBD_PARAM(recovery_model.detector, -50.0, 50.0, "learned recovery: weight of c_d"),
      RGBD_PARAM(recovery_model.depth_valid, -50.0, 50.0, "learned recovery: weight of a depth mode"),
      RGBD_PARAM(recovery_model.target_z, -50.0, 50.0, "learned recovery: weight of log(1 + z target)"),
      RGBD_PARAM(recovery_model.occluder_z, -50.0, 50.0, "learned recovery: weight of log(1 + z occluder)"),
      RGBD_PARAM(recovery_model.depth_change, -50.0, 50.0, "learned recovery: weight of the depth change"),
      RGBD_PARAM(recovery_model.visible_share, -50.0, 50.0, "learned recovery: weight of the visible share"),
      RGBD_PARAM(recovery_model.occluder_overlap, -50.0, 50.0, "learned recovery: weight of the occluder overlap"),
      RGBD_PARAM(recovery_model.distance, -50.0, 50.0, "learned recovery: weight of log(1 + distance)"),
      RGBD_PARAM(recovery_model.segmentation, -50.0, 50.0, "learned recovery: weight of a segmentation candidate"),
      RGBD_PARAM(tighten_context, 0.0, 1.0, "growth of the box searched by tightening"),
      RGBD_PARAM(tighten_min_fill,
                 0.0,
                 1.0,
                 "share of the fullest column (row) a tightened column needs"),
      RGBD_PARAM(min_agreement_share,
                 0.01,
                 1.0,
                 "share of the start box's depth agreement a candidate needs"),
      RGBD_PARAM(scale_from_depth, 0, 1, "rescale a rigid target's box by its depth"),
      RGBD_PARAM(depth_scale_rate, 0.0, 1.0, "rate of that rescaling per update"),
      RGBD_PARAM(max_correction_aspect_change,
                 1.0,
                 4.0,
                 "Correct(): aspect change that retrains the SVM"),
      // Detector.
      RGBD_PARAM(detector.hog.cell_size, 4, 16, "HOG cell size in pixels"),
      RGBD_PARAM(detector.hog.depth_scale_mm,
                 1000.0,
                 100000.0,
                 "depth (mm) mapped to grey 1 for the depth HOG"),
      RGBD_PARAM(detector.hog.depth_noise_sigmas,
                 0.0,
                 5.0,
                 "depth gradients under this many noise sigmas count as flat"),
      RGBD_PARAM(detector.hog.depth_median_size,
                 0,
                 5,
                 "median filter before the depth HOG (odd, 0 or 1 = none)"),
      RGBD_PARAM(
          detector.max_template_cells, 4, 32, "template cells, longest side, most"),
      RGBD_PARAM(
          detector.min_template_cells, 1, 16, "template cells, longest side, least"),
      RGBD_PARAM(detector.svm_c, 1e-4, 100.0, "liblinear's C"),
      RGBD_PARAM(detector.jitter_shift_cells, 0.0, 2.0, "positives' shift in cells"),
      RGBD_PARAM(detector.positive_min_iou, 0.3, 1.0, "least IoU of a jittered positive"),
      RGBD_PARAM(detector.negative_max_iou, 0.0, 0.9, "most IoU of a negative"),
      RGBD_PARAM(
          detector.negative_region_factor, 2.0, 10.0, "negatives' region, in box sizes"),
      RGBD_PARAM(detector.initial_negatives, 10, 2000, "negatives of the first training"),
      RGBD_PARAM(detector.max_positives, 1, 200, "later positives kept"),
      RGBD_PARAM(detector.max_negatives, 10, 4000, "negatives kept"),
      RGBD_PARAM(
          detector.hard_negatives_per_update, 0, 200, "hard negatives mined per update"),
      RGBD_PARAM(detector.hard_negative_min_score,
                 -5.0,
                 2.0,
                 "least SVM score of a hard negative"),
      RGBD_PARAM(detector.update_region_factor,
                 2.0,
                 8.0,
                 "hard negatives' region, in box sizes"),
      RGBD_PARAM(detector.nms_iou, 0.0, 1.0, "non-maximum suppression IoU"),
      RGBD_PARAM(detector.max_candidates, 1, 20, "detections kept per frame"),
      RGBD_PARAM(detector.confidence_slope, 0.1, 20.0, "slope of the score-to-c_d map"),
      RGBD_PARAM(detector.confidence_offset, -3.0, 3.0, "offset of the score-to-c_d map"),
      // Flow.
      RGBD_PARAM(flow.context, 0.1, 4.0, "flow crop around the box, in box sizes"),
      RGBD_PARAM(flow.max_crop_side, 32, 640, "longest side of the resized crop"),
      RGBD_PARAM(flow.grid_points, 3, 40, "grid points per side"),
      RGBD_PARAM(flow.max_fb_error,
                 0.005,
                 1.0,
                 "forward-backward error of a reliable point, of the box's side"),
      RGBD_PARAM(flow.max_grey_change, 1.0, 255.0, "grey change of a reliable point"),
      RGBD_PARAM(flow.max_scale_step, 1.0, 2.0, "largest scale change per frame"),
      RGBD_PARAM(flow.dis_preset, 0, 2, "DIS preset (0 ultrafast, 1 fast, 2 medium)"),
      // Depth model.
      RGBD_PARAM(depth.bin_mm, 5.0, 200.0, "histogram bin of the depth modes"),
      RGBD_PARAM(
          depth.mode_min_mass, 0.05, 1.0, "mass of the target's mode, of the biggest"),
      RGBD_PARAM(depth.fit_sigmas, 0.5, 6.0, "sigmas of the depths the fit keeps"),
      RGBD_PARAM(depth.min_sigma_mm, 0.0, 200.0, "floor of the target's sigma"),
      RGBD_PARAM(depth.learning_rate, 0.0, 1.0, "online rate of the depth model"),
      RGBD_PARAM(depth.search_sigmas, 0.5, 10.0, "sigmas searched for the next mode"),
      RGBD_PARAM(
          depth.max_jump_mm, 0.0, 2000.0, "least search distance for the next mode"),
      RGBD_PARAM(depth.agree_sigmas, 0.5, 6.0, "sigmas within which a pixel agrees"),
      RGBD_PARAM(depth.min_agreement, 0.0, 1.0, "agreeing share a candidate needs"),
      RGBD_PARAM(
          depth.recentre_context, 0.0, 1.0, "growth of the box re-centring looks at"),
      RGBD_PARAM(depth.recentre_rate, 0.0, 1.0, "rate of re-centring"),
      RGBD_PARAM(depth.max_recentre, 0.0, 1.0, "largest re-centring, of the box's size"),
      RGBD_PARAM(depth.max_samples, 500, 50000, "pixels read per box"),
  };
}

#undef RGBD_PARAM

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min(
          {row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Up to five known names a misspelling may have meant: those within a few
// edits (of the whole name or of its last part), or containing it.
std::string CloseNames(const std::string& name) {
  const std::string key = ToLower(name);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const BaselineParameter& p : BaselineParameters()) {
    const std::string leaf = p.name.substr(p.name.rfind('.') + 1);
    std::size_t d = std::min(EditDistance(key, p.name), EditDistance(key, leaf));
    if (key.size() >= 3 && p.name.find(key) != std::string::npos)
      d = std::min<std::size_t>(d, 1);
    if (d <= std::max<std::size_t>(2, key.size() / 4)) scored.emplace_back(d, p.name);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) {
    return a.first < b.first;
  });
  std::string out;
  for (std::size_t i = 0; i < scored.size() && i < 5; ++i) {
    out += (out.empty() ? "" : ", ") + scored[i].second;
  }
  return out;
}

std::string FormatValue(double value) { return FormatNumber(value); }

}  // namespace

const std::vector<BaselineParameter>& BaselineParameters() {
  // Built once and only read.
  static const std::vector<BaselineParameter> kRegistry = MakeRegistry();
  return kRegistry;
}

std::vector<std::string> BaselineParameterNames() {
  std::vector<std::string> names;
  for (const BaselineParameter& p : BaselineParameters()) names.push_back(p.name);
  return names;
}

const BaselineParameter& FindBaselineParameter(const std::string& name) {
  for (const BaselineParameter& p : BaselineParameters()) {
    if (p.name == name) return p;
  }
  const std::string close = CloseNames(name);
  throw std::invalid_argument(
      "unknown baseline parameter \"" + name + "\"" +
      (close.empty() ? std::string(" (`rgbdtrack tune --list-params` lists them)")
                     : " (did you mean: " + close + "?)"));
}

double GetBaselineParameter(const BaselineOptions& options, const std::string& name) {
  return FindBaselineParameter(name).get(options);
}

void SetBaselineParameter(BaselineOptions& options,
                          const std::string& name,
                          double value) {
  const BaselineParameter& p = FindBaselineParameter(name);
  const std::string range = "[" + FormatValue(p.lo) + ", " + FormatValue(p.hi) + "]";
  if (!std::isfinite(value) || value < p.lo || value > p.hi) {
    throw std::invalid_argument("baseline parameter " + name + " = " +
                                FormatValue(value) + " is outside its range " + range);
  }
  if (p.IsInteger() && value != std::round(value)) {
    throw std::invalid_argument(
        "baseline parameter " + name + " = " + FormatValue(value) +
        (p.kind == ParameterKind::kBool ? " is not 0 or 1 (a switch)"
                                        : " is not a whole number"));
  }
  p.set(options, value);
}

BaselineOptions ApplyBaselineParameters(const BaselineOptions& base,
                                        const ParameterValues& values) {
  BaselineOptions options = base;
  for (const auto& [name, value] : values) SetBaselineParameter(options, name, value);
  if (!options.Check()) {
    throw std::invalid_argument(
        "the baseline parameters break a constraint between fields "
        "(BaselineOptions::Check; "
        "e.g. detector.min_template_cells <= detector.max_template_cells, "
        "detector.negative_max_iou < detector.positive_min_iou, "
        "recovery_search_factor <= max_recovery_search_factor)");
  }
  return options;
}

ParameterValues AllBaselineParameters(const BaselineOptions& options) {
  ParameterValues values;
  for (const BaselineParameter& p : BaselineParameters())
    values.emplace_back(p.name, p.get(options));
  return values;
}

BaselineParameterFile ReadBaselineParameterFile(const std::filesystem::path& file) {
  const std::string where = file.string();
  const ordered_json doc = ReadJsonFile(file);
  const char* kShape =
      "expected {\"tracker\": \"rgbdocc\", \"parameters\": {\"alpha\": 0.5, ...}}";
  if (!doc.is_object() || !doc.contains("parameters") || !doc["parameters"].is_object()) {
    throw DataError(where, kShape);
  }
  BaselineParameterFile params;
  if (doc.contains("tracker")) {
    if (!doc["tracker"].is_string()) throw DataError(where, kShape);
    params.tracker = ToLower(doc["tracker"].get<std::string>());
    if (!IsBaselineVariant(params.tracker)) {
      throw DataError(where,
                      "\"tracker\": \"" + params.tracker +
                          "\" is not a baseline variant (rgb, rgbd, rgbocc, rgbdocc)");
    }
  }
  for (const auto& [name, value] : doc["parameters"].items()) {
    double number = 0.0;
    if (value.is_boolean()) {
      number = value.get<bool>() ? 1.0 : 0.0;
    } else if (value.is_number()) {
      number = value.get<double>();
    } else {
      throw DataError(where,
                      "parameter \"" + name + "\" must be a number (or true/false)");
    }
    try {
      BaselineOptions scratch;
      SetBaselineParameter(scratch, name, number);
    } catch (const std::invalid_argument& e) {
      throw DataError(where, e.what());
    }
    params.parameters.emplace_back(name, number);
  }
  return params;
}

std::string BaselineParameterFileToJson(const BaselineParameterFile& params) {
  ordered_json values = ordered_json::object();
  for (const auto& [name, value] : params.parameters) {
    const BaselineParameter& p = FindBaselineParameter(name);
    if (p.kind == ParameterKind::kBool) {
      values[name] = value != 0.0;
    } else if (p.kind == ParameterKind::kInteger) {
      values[name] = static_cast<int64_t>(std::llround(value));
    } else {
      values[name] = value;
    }
  }
  return ordered_json{{"tracker", params.tracker}, {"parameters", values}}.dump(2) + "\n";
}

void WriteBaselineParameterFile(const std::filesystem::path& file,
                                const BaselineParameterFile& params) {
  WriteFileAtomically(file, BaselineParameterFileToJson(params));
}

bool IsBaselineVariant(const std::string& name) {
  const std::string key = ToLower(name);
  return std::any_of(std::begin(kVariants), std::end(kVariants), [&](const char* v) {
    return key == v;
  });
}

std::unique_ptr<Tracker> CreateTunedBaselineTracker(const std::string& variant,
                                                    const BaselineOptions& options) {
  const BaselineOptions reference = BaselineVariant(variant);  // checks the name
  if (options.use_depth_features != reference.use_depth_features ||
      options.handle_occlusion != reference.handle_occlusion) {
    throw std::invalid_argument(
        "CreateTunedBaselineTracker: the options are not those of a " + ToLower(variant) +
        " tracker (use_depth_features, handle_occlusion differ)");
  }
  return std::make_unique<BaselineTracker>(options, ToLower(variant));
}

}  // namespace rgbd::tracking
