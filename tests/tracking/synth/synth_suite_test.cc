#include "tracking/synth/synth_suite.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tracking/io/dataset.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::tracking {
namespace {

// The paper's Table 1 columns.
const std::vector<std::string>& kCategoryWords = TableCategories();

bool Has(const std::vector<std::string>& v, const std::string& word) {
  return std::find(v.begin(), v.end(), word) != v.end();
}

TEST(SynthSuiteTest, CoversEveryCategoryWithWellFormedSpecs) {
  const std::vector<SynthSpec> suite = BuiltInSuite();
  EXPECT_GE(suite.size(), 16u);
  EXPECT_LE(suite.size(), 22u);
  std::set<std::string> names;
  std::map<std::string, int> count;
  for (const SynthSpec& s : suite) {
    EXPECT_TRUE(s.Check()) << s.name;
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    EXPECT_EQ(s.name.rfind("synth_", 0), 0u) << s.name;
    EXPECT_GE(s.num_frames, 100) << s.name;
    EXPECT_LE(s.num_frames, 300) << s.name;
    EXPECT_EQ(s.camera, Intrinsics{}) << s.name;  // Kinect geometry
    const std::vector<std::string> c = s.Categories();
    ASSERT_EQ(c.size(), 5u) << s.name;  // type, size, speed, occlusion, camera
    for (const std::string& word : c) {
      EXPECT_TRUE(Has(kCategoryWords, word)) << s.name << ": " << word;
      ++count[word];
    }
  }
  for (const std::string& word : kCategoryWords) EXPECT_GE(count[word], 2) << word;
  // The extra properties of the issue are there too.
  auto any = [&](auto pred) { return std::any_of(suite.begin(), suite.end(), pred); };
  EXPECT_TRUE(any([](const SynthSpec& s) { return s.textured_target; }));
  EXPECT_TRUE(any([](const SynthSpec& s) { return s.distractor; }));
  EXPECT_TRUE(any([](const SynthSpec& s) { return s.occluder_like_target; }));
  EXPECT_TRUE(any([](const SynthSpec& s) { return s.illumination_change > 0.0; }));
  EXPECT_TRUE(any([](const SynthSpec& s) { return s.clutter >= 15; }));
  for (const SynthOcclusion o :
       {SynthOcclusion::kPartial, SynthOcclusion::kFull, SynthOcclusion::kGradual}) {
    EXPECT_TRUE(any([o](const SynthSpec& s) { return s.occlusion == o; }));
  }
  EXPECT_EQ(kSynthFastSpeed, DatasetOptions{}.fast_speed);
}

// The labels of every built-in sequence agree with its generated ground
// truth (full resolution, every frame).
TEST(SynthSuiteTest, DeclaredCategoriesMatchTheGeneratedGroundTruth) {
  for (const SynthSpec& spec : BuiltInSuite()) {
    SCOPED_TRACE(spec.name);
    const SynthScene scene(spec);
    std::vector<SynthTruth> truth;
    for (int i = 0; i < scene.NumFrames(); ++i) truth.push_back(scene.RenderTruth(i));
    const SynthSequenceStats s = ComputeSynthStats(truth, spec.camera);
    EXPECT_EQ(SynthCategories(spec, s), spec.Categories())
        << "speed " << s.speed << " area " << s.median_area_fraction << " occluded "
        << s.occluded_frames;
    ASSERT_TRUE(truth[0].box.has_value());
    EXPECT_EQ(truth[0].visible_fraction, 1.0);
    // Margins, so that the labels do not hinge on a pixel.
    EXPECT_GT(std::abs(s.speed - kSynthFastSpeed), 0.04) << s.speed;
    EXPECT_GT(std::abs(s.median_area_fraction / kSynthLargeAreaFraction - 1.0), 0.25)
        << s.median_area_fraction;
    if (spec.occlusion == SynthOcclusion::kNone) {
      // Nothing ever hides any pixel of the target, and it stays in view.
      EXPECT_EQ(s.min_visible_fraction, 1.0);
      EXPECT_EQ(s.no_box_frames, 0);
      EXPECT_EQ(s.speed, s.speed_all_boxes);  // as the evaluator would measure
    } else {
      EXPECT_GE(s.occluded_frames, 10);
      EXPECT_LT(s.occluded_frames, spec.num_frames * 3 / 4);
      EXPECT_LT(s.min_visible_fraction, 0.6);
      if (spec.occlusion == SynthOcclusion::kFull) {
        EXPECT_GE(s.no_box_frames, spec.occlusion_frames);
      }
      if (spec.occlusion == SynthOcclusion::kPartial) {
        EXPECT_EQ(s.no_box_frames, 0);
      }
    }
    if (spec.target != SynthTargetKind::kRigid) {
      EXPECT_GT(s.max_aspect / s.min_aspect, 1.3);  // limbs swing, bodies turn
    }
  }
}

TEST(SynthSuiteTest, DemoSpecIsAPersonWhoDisappearsBehindSomething) {
  const SynthSpec demo = DemoSpec();
  EXPECT_TRUE(demo.Check());
  EXPECT_EQ(demo.num_frames, 150);
  EXPECT_EQ(demo.target, SynthTargetKind::kHuman);
  const auto summary = MeasureSynthScene(SynthScene(demo.WithImageSize(320, 240)));
  ASSERT_TRUE(summary.has_value());
  EXPECT_EQ(summary->categories, demo.Categories());
  EXPECT_GE(summary->stats.no_box_frames, 10);
  EXPECT_LE(summary->stats.no_box_frames, 60);
}

// Short sequences so that the test stays fast; the same code writes the
// whole suite.
std::vector<SynthSpec> SmallSpecs() {
  std::vector<SynthSpec> specs;
  for (const SynthSpec& s : BuiltInSuite()) {
    if (specs.size() == 3) break;
    if (s.occlusion != SynthOcclusion::kNone) continue;  // it would come after frame 12
    SynthSpec small = s.WithImageSize(160, 120);
    small.num_frames = 12;
    small.expected_size = SynthSizeClass::kAuto;  // 12 frames are not the sequence
    small.expected_speed = SynthSpeedClass::kAuto;
    specs.push_back(small);
  }
  return specs;
}

TEST(SynthSuiteTest, WritesADatasetWithAManifestInParallel) {
  const test::TempDir tmp("synth_suite_test");
  const std::vector<SynthSpec> specs = SmallSpecs();
  std::mutex mutex;
  std::vector<double> reported;
  const auto result = WriteSynthDataset(specs, tmp.path(), 2, [&](double f) {
    std::lock_guard<std::mutex> lock(mutex);
    reported.push_back(f);
    return true;
  });
  ASSERT_TRUE(result.has_value());
  ASSERT_EQ(result->size(), specs.size());
  EXPECT_EQ(reported.size(), 36u);  // one per frame
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);

  const std::vector<ManifestEntry> manifest = ReadManifest(tmp / "manifest.json");
  ASSERT_EQ(manifest.size(), specs.size());
  const Dataset dataset = ReadDataset(tmp.path());
  ASSERT_EQ(dataset.sequences.size(), specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(manifest[i].name, specs[i].name);  // the order of the specs
    EXPECT_EQ(manifest[i].categories, (*result)[i].categories);
    const SequenceInfo info = ReadPtbSequence(tmp / specs[i].name);
    EXPECT_EQ(info.Length(), 12);
    EXPECT_EQ(info.categories, manifest[i].categories);
    // Writing is deterministic: the same frames as a sequence written alone.
    const SynthFrame f = SynthScene(specs[i]).Render(5, false);
    EXPECT_EQ(info.ground_truth[5], f.truth.box);
  }
}

TEST(SynthSuiteTest, CancellingStopsAndWritesNoManifest) {
  const test::TempDir tmp("synth_suite_test");
  std::atomic<int> calls{0};
  const auto result =
      WriteSynthDataset(SmallSpecs(), tmp.path(), 2, [&](double) { return ++calls < 4; });
  EXPECT_FALSE(result.has_value());
  EXPECT_LT(calls.load(), 10);
  EXPECT_FALSE(std::filesystem::exists(tmp / "manifest.json"));
}

TEST(SynthSuiteTest, RejectsDuplicateNamesAndInvalidSpecs) {
  const test::TempDir tmp("synth_suite_test");
  std::vector<SynthSpec> specs = SmallSpecs();
  specs[1].name = specs[0].name;
  EXPECT_THROW(WriteSynthDataset(specs, tmp.path(), 1), std::invalid_argument);
  specs = SmallSpecs();
  specs[2].num_frames = 0;
  EXPECT_THROW(WriteSynthDataset(specs, tmp.path(), 1), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(tmp / specs[0].name));  // checked before writing
}

}  // namespace
}  // namespace rgbd::tracking
