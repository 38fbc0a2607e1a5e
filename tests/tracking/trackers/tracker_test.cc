// The tracker registry: names, creation by name, the error for a bad name.
#include "tracking/trackers/tracker.h"

#include <algorithm>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace rgbd::tracking {
namespace {

TEST(TrackerRegistryTest, EveryNameCreatesATrackerOfThatName) {
  const std::vector<std::string> names = TrackerNames();
  // The OpenCV peers of DESIGN.md section 8, at least.
  for (const char* name : {"kcf", "csrt", "mil", "tld", "boosting", "medianflow", "mosse"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size())
      << "a name is listed twice";
  for (const std::string& name : names) {
    const std::unique_ptr<Tracker> tracker = CreateTracker(name);
    ASSERT_NE(tracker, nullptr) << name;
    EXPECT_EQ(tracker->Name(), name);
  }
}

TEST(TrackerRegistryTest, NamesAreCaseInsensitive) {
  EXPECT_EQ(CreateTracker("KCF")->Name(), "kcf");
  EXPECT_EQ(CreateTracker("MedianFlow")->Name(), "medianflow");
  EXPECT_EQ(CreateTracker("mOsSe")->Name(), "mosse");
}

TEST(TrackerRegistryTest, UnknownNameListsTheKnownOnes) {
  try {
    CreateTracker("kfc");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("\"kfc\""), std::string::npos) << message;
    for (const std::string& name : TrackerNames()) {
      EXPECT_NE(message.find(name), std::string::npos) << message;
    }
  }
  EXPECT_THROW(CreateTracker(""), std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
