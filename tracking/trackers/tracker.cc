#include "tracking/trackers/tracker.h"

#include <algorithm>
#include <stdexcept>

#include "tracking/core/text_io.h"
#include "tracking/trackers/baseline_tracker.h"
#include "tracking/trackers/ct_tracker.h"
#include "tracking/trackers/opencv_trackers.h"

namespace rgbd::tracking {
namespace {

using Factory = std::unique_ptr<Tracker> (*)(const std::string& name);

struct RegistryEntry {
  const char* name;  // lower case
  Factory create;
};

// Every tracker, in the order of DESIGN.md section 8. Adding one is one line
// here: {"name", [](const std::string& n) { return CreateX({}, n); }}.
// The paper's baseline variants (rgb, rgbd, rgbocc, rgbdocc) go first.
// An immutable table, not state: it is built once and only read.
const std::vector<RegistryEntry>& Registry() {
  static const std::vector<RegistryEntry> kRegistry = {
      {"rgb", [](const std::string& n) { return CreateBaselineTracker(n); }},
      {"rgbd", [](const std::string& n) { return CreateBaselineTracker(n); }},
      {"rgbocc", [](const std::string& n) { return CreateBaselineTracker(n); }},
      {"rgbdocc", [](const std::string& n) { return CreateBaselineTracker(n); }},
      {"kcf", [](const std::string& n) { return CreateKcfTracker({}, n); }},
      {"csrt", [](const std::string& n) { return CreateCsrtTracker({}, n); }},
      {"mil", [](const std::string& n) { return CreateMilTracker({}, n); }},
      {"tld", [](const std::string& n) { return CreateTldTracker({}, n); }},
      {"boosting", [](const std::string& n) { return CreateBoostingTracker({}, n); }},
      {"medianflow", [](const std::string& n) { return CreateMedianFlowTracker({}, n); }},
      {"mosse", [](const std::string& n) { return CreateMosseTracker({}, n); }},
      {"ct", [](const std::string& n) { return CreateCtTracker({}, n); }},
  };
  return kRegistry;
}

}  // namespace

bool Tracker::Correct(const RgbdFrame& frame, const MaybeBox& box) {
  if (!box) return false;
  Init(frame, *box);
  return true;
}

std::vector<std::string> TrackerNames() {
  std::vector<std::string> names;
  for (const RegistryEntry& entry : Registry()) names.emplace_back(entry.name);
  return names;
}

std::unique_ptr<Tracker> CreateTracker(const std::string& name) {
  const std::string key = ToLower(name);
  for (const RegistryEntry& entry : Registry()) {
    if (key == entry.name) return entry.create(entry.name);
  }
  std::string known;
  for (const RegistryEntry& entry : Registry()) {
    known += known.empty() ? "" : ", ";
    known += entry.name;
  }
  throw std::invalid_argument("unknown tracker \"" + name + "\" (known: " + known + ")");
}

}  // namespace rgbd::tracking
