#include "tracking/tune/coordinate_search.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "tracking/trackers/baseline_params.h"

namespace rgbd::tracking {

bool CoordinateSearchOptions::Check() const {
  if (rounds < 1 || !(min_gain >= 0.0) || !std::isfinite(min_gain)) return false;
  std::set<std::string> seen;
  for (const std::string& name : parameters) {
    try {
      FindBaselineParameter(name);
    } catch (const std::invalid_argument&) {
      return false;
    }
    if (!seen.insert(name).second) return false;
  }
  return true;
}

std::vector<std::string> DefaultTuneParameters() {
  return {"alpha",
          "search_factor",
          "update_min_confidence",
          "occlusion_enter",
          "lost_confidence",
          "recover_min_confidence",
          "detector.svm_c",
          "detector.confidence_slope",
          "depth.agree_sigmas",
          "depth.min_agreement",
          "depth.learning_rate",
          "flow.max_fb_error"};
}

std::vector<double> CandidateValues(const BaselineOptions& current,
                                    const std::string& parameter) {
  const BaselineParameter& p = FindBaselineParameter(parameter);
  const double v = p.get(current);
  std::vector<double> raw;
  if (p.kind == ParameterKind::kBool) {
    raw.push_back(v != 0.0 ? 0.0 : 1.0);
  } else {
    for (double factor : {0.5, 0.7, 1.4, 2.0}) raw.push_back(v * factor);
    // Multiples of zero are zero: a switched-off term (a margin of 0) is
    // tried at small shares of its range; and zero, the term switched off,
    // is tried for every value that may be it.
    if (v == 0.0 && p.lo == 0.0) {
      for (double share : {0.05, 0.1, 0.25}) raw.push_back(p.lo + share * (p.hi - p.lo));
    }
    if (p.lo == 0.0) raw.push_back(0.0);
    double step = 0.0;
    if (p.lo >= 0.0 && p.hi <= 1.0) {
      step = 0.1;
    } else if (p.lo < 0.0) {
      step = 0.1 * (p.hi - p.lo);
    }
    if (step > 0.0) {
      for (double k : {-2.0, -1.0, 1.0, 2.0}) raw.push_back(v + k * step);
    }
    if (p.kind == ParameterKind::kInteger && std::abs(v) < 10.0) {
      raw.push_back(v - 1.0);
      raw.push_back(v + 1.0);
    }
  }
  std::vector<double> values;
  for (double x : raw) {
    if (p.IsInteger()) x = std::round(x);
    // v + 0.1 - 0.1 style sums: keep the values a person would type.
    if (!p.IsInteger()) x = std::round(x * 1e9) / 1e9;
    x = std::clamp(x, p.lo, p.hi);
    if (x == v) continue;
    BaselineOptions candidate = current;
    p.set(candidate, x);
    if (!candidate.Check()) continue;
    values.push_back(x);
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::optional<CoordinateSearchResult> CoordinateSearch(
    const BaselineOptions& start,
    const CoordinateSearchOptions& options,
    const TuneObjective& objective,
    const TuneProgressCallback& progress,
    const TunePassCallback& after_pass) {
  if (!options.Check()) throw std::invalid_argument("CoordinateSearch: invalid options");
  if (!start.Check())
    throw std::invalid_argument("CoordinateSearch: the start fails Check()");
  if (!objective) throw std::invalid_argument("CoordinateSearch: no objective");
  const std::vector<std::string> parameters =
      options.parameters.empty() ? DefaultTuneParameters() : options.parameters;
  const int steps = static_cast<int>(parameters.size());
  const double total = static_cast<double>(options.rounds) * steps;

  CoordinateSearchResult result;
  result.start = start;
  result.best = start;
  bool have_start = false;
  for (int round = 1; round <= options.rounds; ++round) {
    bool changed = false;
    for (int step = 1; step <= steps; ++step) {
      const std::string& name = parameters[step - 1];
      const BaselineParameter& p = FindBaselineParameter(name);
      const double current = p.get(result.best);
      std::vector<double> values = CandidateValues(result.best, name);
      // Nothing to compare: skip, unless the start's score is still unknown.
      if (values.empty() && have_start) continue;
      values.push_back(current);
      std::sort(values.begin(), values.end());
      const int current_index = static_cast<int>(
          std::find(values.begin(), values.end(), current) - values.begin());
      std::vector<BaselineOptions> configs;
      for (double value : values) {
        BaselineOptions config = result.best;
        p.set(config, value);
        configs.push_back(config);
      }
      TuneProgress status{(((round - 1) * steps) + (step - 1)) / total,
                          round,
                          options.rounds,
                          step,
                          steps,
                          name};
      if (progress && !progress(status)) return std::nullopt;
      const std::optional<std::vector<ConfigScore>> scores =
          objective(configs, [&](double fraction) {
            status.fraction = (((round - 1) * steps) + (step - 1) + fraction) / total;
            return !progress || progress(status);
          });
      if (!scores) return std::nullopt;
      if (scores->size() != configs.size()) {
        throw std::logic_error("CoordinateSearch: the objective gave " +
                               std::to_string(scores->size()) + " scores for " +
                               std::to_string(configs.size()) + " configurations");
      }
      ++result.passes;
      // Compared within the pass: the current value is scored beside the
      // others, not taken from an earlier pass.
      const ConfigScore reference = (*scores)[current_index];
      if (!have_start) {
        result.start_score = reference;
        have_start = true;
      }
      result.best_score = reference;
      // The first best in ascending order of value, so ties go one way.
      int best_index = current_index;
      for (int i = 0; i < static_cast<int>(values.size()); ++i) {
        const double s = (*scores)[i].success;
        if (std::isfinite(s) && (!std::isfinite((*scores)[best_index].success) ||
                                 s > (*scores)[best_index].success)) {
          best_index = i;
        }
      }
      const double gain = 100.0 * ((*scores)[best_index].success - reference.success);
      const bool accept = best_index != current_index && std::isfinite(gain) &&
                          gain > 0.0 && gain >= options.min_gain;
      for (int i = 0; i < static_cast<int>(values.size()); ++i) {
        result.log.push_back({round,
                              name,
                              values[i],
                              (*scores)[i],
                              i == current_index,
                              accept && i == best_index});
      }
      if (accept) {
        result.changes.push_back({round,
                                  name,
                                  current,
                                  values[best_index],
                                  reference.success,
                                  (*scores)[best_index].success});
        result.best = configs[best_index];
        result.best_score = (*scores)[best_index];
        changed = true;
      }
      if (after_pass) {
        result.rounds_run = round;
        after_pass(result);
      }
    }
    result.rounds_run = round;
    if (!changed) break;
  }
  if (progress) {
    TuneProgress done{1.0, result.rounds_run, options.rounds, steps, steps, ""};
    if (!progress(done)) return std::nullopt;
  }
  return result;
}

}  // namespace rgbd::tracking
