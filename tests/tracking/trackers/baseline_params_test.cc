// The baseline's parameter registry: names, ranges, get/set, the parameter
// file, and the tuned tracker factory.
#include "tracking/trackers/baseline_params.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tracking/core/data_error.h"

namespace rgbd::tracking {
namespace {

// A value of the parameter's range other than `current` (the other end
// for a switch).
double OtherValue(const BaselineParameter& p, double current) {
  if (p.kind == ParameterKind::kBool) return current != 0.0 ? 0.0 : 1.0;
  double v = current + 0.37 * (p.hi - p.lo);
  if (v > p.hi) v = current - 0.37 * (p.hi - p.lo);
  return p.IsInteger() ? std::round(v) : v;
}

TEST(BaselineParamsTest, NamesAreUniqueAndDefaultsLieInRange) {
  const std::vector<std::string> names = BaselineParameterNames();
  EXPECT_GE(names.size(), 40u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const char* expected : {"alpha",
                               "search_factor",
                               "occlusion_enter",
                               "lost_confidence",
                               "detector.svm_c",
                               "detector.confidence_slope",
                               "depth.agree_sigmas",
                               "depth.min_agreement",
                               "depth.learning_rate",
                               "flow.max_fb_error",
                               "detector.hog.cell_size"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  for (const char* variant : {"rgb", "rgbd", "rgbocc", "rgbdocc"}) {
    const BaselineOptions options = BaselineVariant(variant);
    for (const BaselineParameter& p : BaselineParameters()) {
      const double v = p.get(options);
      EXPECT_GE(v, p.lo) << p.name;
      EXPECT_LE(v, p.hi) << p.name;
      EXPECT_LT(p.lo, p.hi) << p.name;
      EXPECT_FALSE(p.description.empty()) << p.name;
    }
  }
}

TEST(BaselineParamsTest, EveryNameRoundTripsAndTouchesOnlyItsField) {
  const BaselineOptions defaults;
  for (const BaselineParameter& p : BaselineParameters()) {
    BaselineOptions options;
    const double value = OtherValue(p, GetBaselineParameter(options, p.name));
    SetBaselineParameter(options, p.name, value);
    EXPECT_EQ(GetBaselineParameter(options, p.name), value) << p.name;
    // Every other parameter kept its default: no two entries share a field.
    for (const BaselineParameter& q : BaselineParameters()) {
      if (q.name == p.name) continue;
      EXPECT_EQ(q.get(options), q.get(defaults))
          << "setting " << p.name << " moved " << q.name;
    }
  }
  // The kinds follow the fields' types.
  EXPECT_EQ(FindBaselineParameter("update_interval").kind, ParameterKind::kInteger);
  EXPECT_EQ(FindBaselineParameter("tighten_output").kind, ParameterKind::kBool);
  EXPECT_EQ(FindBaselineParameter("alpha").kind, ParameterKind::kReal);
  BaselineOptions options;
  SetBaselineParameter(options, "detector.svm_c", 0.25);
  EXPECT_EQ(options.detector.svm_c, 0.25);
  SetBaselineParameter(options, "tighten_output", 0);
  EXPECT_FALSE(options.tighten_output);
}

TEST(BaselineParamsTest, UnknownNameAndBadValuesThrowClearly) {
  BaselineOptions options;
  try {
    SetBaselineParameter(options, "alpah", 0.5);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("\"alpah\""), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean: alpha"), std::string::npos) << message;
  }
  try {
    GetBaselineParameter(options, "depth.agree_sigma");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("depth.agree_sigmas"), std::string::npos)
        << e.what();
  }
  try {
    SetBaselineParameter(options, "lost_confidence", 1.5);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("lost_confidence = 1.5"), std::string::npos) << message;
    EXPECT_NE(message.find("[0, 1]"), std::string::npos) << message;
  }
  EXPECT_THROW(SetBaselineParameter(options, "update_interval", 2.5),
               std::invalid_argument);
  EXPECT_THROW(SetBaselineParameter(options, "adapt_box", 0.5), std::invalid_argument);
  EXPECT_THROW(SetBaselineParameter(options, "alpha", std::nan("")),
               std::invalid_argument);
  // Nothing was changed by the refused calls.
  EXPECT_EQ(options.lost_confidence, BaselineOptions().lost_confidence);
  EXPECT_EQ(options.update_interval, BaselineOptions().update_interval);

  // Each value in range, together against Check().
  EXPECT_THROW(ApplyBaselineParameters(BaselineOptions(),
                                       {{"detector.min_template_cells", 16},
                                        {"detector.max_template_cells", 8}}),
               std::invalid_argument);
  const BaselineOptions applied = ApplyBaselineParameters(
      BaselineOptions(), {{"alpha", 0.7}, {"flow.grid_points", 12}});
  EXPECT_EQ(applied.alpha, 0.7);
  EXPECT_EQ(applied.flow.grid_points, 12);
}

TEST(BaselineParamsTest, FileRoundTrip) {
  test::TempDir dir;
  BaselineOptions options = BaselineVariant("rgbd");
  options.alpha = 0.35;
  options.detector.svm_c = 0.123456789012345;
  options.update_interval = 5;
  options.adapt_box = true;
  BaselineParameterFile written{"rgbd", AllBaselineParameters(options)};
  WriteBaselineParameterFile(dir / "params.json", written);
  const std::string text = test::ReadFile(dir / "params.json");
  EXPECT_NE(text.find("\"update_interval\": 5,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"adapt_box\": true"), std::string::npos) << text;

  const BaselineParameterFile read = ReadBaselineParameterFile(dir / "params.json");
  EXPECT_EQ(read.tracker, "rgbd");
  EXPECT_EQ(read.parameters, written.parameters);
  const BaselineOptions back =
      ApplyBaselineParameters(BaselineVariant("rgbd"), read.parameters);
  for (const BaselineParameter& p : BaselineParameters()) {
    EXPECT_EQ(p.get(back), p.get(options)) << p.name;
  }
}

TEST(BaselineParamsTest, MalformedFilesAreDataErrorsNamingTheFile) {
  test::TempDir dir;
  const auto expect_error = [&](const std::string& contents,
                                const std::string& needle,
                                int line = -1) {
    const auto file = dir / "bad.json";
    test::WriteFile(file, contents);
    try {
      ReadBaselineParameterFile(file);
      ADD_FAILURE() << "no error for: " << contents;
    } catch (const DataError& e) {
      EXPECT_EQ(e.file(), file.string());
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(e.message().find(needle), std::string::npos) << e.what();
      if (line >= 0) {
        EXPECT_EQ(e.line(), line) << e.what();
      }
    }
  };
  expect_error(
      "{\n  \"parameters\": {\n    \"alpha\": 0.5,,\n  }\n}\n", "invalid JSON", 3);
  expect_error("", "invalid JSON");
  expect_error("[1, 2]", "expected {\"tracker\"");
  expect_error("{\"tracker\": \"rgbdocc\"}", "expected {\"tracker\"");
  expect_error("{\"tracker\": \"kcf\", \"parameters\": {}}", "not a baseline variant");
  expect_error("{\"parameters\": {\"alpah\": 0.5}}", "did you mean: alpha");
  expect_error("{\"parameters\": {\"alpha\": \"high\"}}", "must be a number");
  expect_error("{\"parameters\": {\"alpha\": 99}}", "outside its range");
  EXPECT_THROW(ReadBaselineParameterFile(dir / "missing.json"), DataError);
}

TEST(BaselineParamsTest, TunedTrackerFactory) {
  BaselineOptions options = BaselineVariant("rgbocc");
  options.alpha = 0.9;
  const auto tracker = CreateTunedBaselineTracker("RGBOcc", options);
  EXPECT_EQ(tracker->Name(), "rgbocc");
  const auto* baseline = dynamic_cast<const BaselineTracker*>(tracker.get());
  ASSERT_NE(baseline, nullptr);
  EXPECT_EQ(baseline->Options().alpha, 0.9);
  // The options of another variant would mislabel the results.
  EXPECT_THROW(CreateTunedBaselineTracker("rgbd", options), std::invalid_argument);
  EXPECT_THROW(CreateTunedBaselineTracker("kcf", options), std::invalid_argument);
  EXPECT_TRUE(IsBaselineVariant("RGBDOCC"));
  EXPECT_FALSE(IsBaselineVariant("kcf"));
}

}  // namespace
}  // namespace rgbd::tracking
