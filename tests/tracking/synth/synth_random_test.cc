#include "tracking/synth/synth_random.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_support.h"
#include "tracking/io/dataset.h"

namespace rgbd::tracking {
namespace {

TEST(SynthRandomTest, SplitsAreFixedDisjointAndLargeEnough) {
  EXPECT_GE(kTuneSplit.count, 60);
  EXPECT_GE(kTestSplit.count, 60);
  EXPECT_TRUE(kTuneSplit.first_seed + kTuneSplit.count <= kTestSplit.first_seed ||
              kTestSplit.first_seed + kTestSplit.count <= kTuneSplit.first_seed);
  ASSERT_TRUE(FindSynthSplit("Tune").has_value());
  EXPECT_EQ(FindSynthSplit("tune")->first_seed, kTuneSplit.first_seed);
  EXPECT_EQ(FindSynthSplit("test")->first_seed, kTestSplit.first_seed);
  EXPECT_FALSE(FindSynthSplit("suite").has_value());
}

TEST(SynthRandomTest, AMemberIsAPureFunctionOfItsSeed) {
  SynthFactors a, b, c;
  const SynthSpec first = FamilySpec(17, &a);
  const SynthSpec again = FamilySpec(17, &b);
  const SynthSpec other = FamilySpec(18, &c);
  EXPECT_EQ(first.name, "rand_0017");
  EXPECT_EQ(other.name, "rand_0018");
  EXPECT_EQ(first.path, again.path);
  EXPECT_EQ(first.target_speed, again.target_speed);
  EXPECT_EQ(first.target_scale, again.target_scale);
  EXPECT_EQ(first.clutter, again.clutter);
  EXPECT_EQ(a.camera, b.camera);
  EXPECT_EQ(a.height_px, b.height_px);
  EXPECT_TRUE(first.path != other.path || first.target_scale != other.target_scale);
}

// Every factor takes values across its whole range over a few dozen seeds,
// and every member is well posed: target inside frame 0.
TEST(SynthRandomTest, FactorsSpanTheirRangesAndEveryMemberIsWellPosed) {
  std::vector<SynthFactors> factors;
  const std::vector<SynthSpec> specs = FamilySpecs(1, 60, &factors);
  ASSERT_EQ(specs.size(), 60u);
  ASSERT_EQ(factors.size(), 60u);
  std::map<std::string, int> kinds, occlusions, paths;
  int still_camera = 0, small = 0, large = 0, slow = 0, fast = 0, distractors = 0, dark_light = 0;
  std::set<std::string> names;
  for (size_t i = 0; i < specs.size(); ++i) {
    const SynthSpec& s = specs[i];
    const SynthFactors& f = factors[i];
    ASSERT_TRUE(s.Check()) << s.name;
    EXPECT_TRUE(names.insert(s.name).second);
    EXPECT_EQ(f.name, s.name);
    const SynthTruth first = SynthScene(s.WithImageSize(160, 120)).RenderTruth(0);
    ASSERT_TRUE(first.box.has_value()) << s.name;
    EXPECT_GE(first.visible_fraction, 0.95) << s.name;
    ++kinds[s.target == SynthTargetKind::kHuman    ? "human"
            : s.target == SynthTargetKind::kAnimal ? "animal"
                                                   : "rigid"];
    ++occlusions[f.occlusion];
    ++paths[f.path];
    still_camera += f.camera == "still";
    small += f.height_px < 40.0;
    large += f.height_px > 150.0;
    slow += f.speed_px < 2.0;
    fast += f.speed_px > 15.0;
    distractors += f.distractor;
    dark_light += s.illumination_change > 0.0;
  }
  EXPECT_GE(kinds["human"], 10);
  EXPECT_GE(kinds["animal"], 8);
  EXPECT_GE(kinds["rigid"], 8);
  for (const char* o : {"none", "partial", "full", "gradual"}) EXPECT_GE(occlusions[o], 3) << o;
  for (const char* p : {"across", "depth", "wander"}) EXPECT_GE(paths[p], 3) << p;
  EXPECT_GE(still_camera, 15);
  EXPECT_LE(still_camera, 45);
  EXPECT_GE(small, 4);
  EXPECT_GE(large, 10);
  EXPECT_GE(slow, 8);
  EXPECT_GE(fast, 8);
  EXPECT_GE(distractors, 10);
  EXPECT_GE(dark_light, 8);
}

TEST(SynthRandomTest, WritesSequencesManifestAndFactors) {
  const test::TempDir dir("synth_random");
  const auto written = WriteSynthFamily(5, 2, dir.path(), 2, {}, 6);
  ASSERT_TRUE(written.has_value());
  ASSERT_EQ(written->size(), 2u);
  const std::vector<ManifestEntry> manifest = ReadManifest(dir.path() / "manifest.json");
  ASSERT_EQ(manifest.size(), 2u);
  EXPECT_EQ(manifest[0].name, "rand_0005");
  EXPECT_EQ(manifest[1].name, "rand_0006");
  for (const ManifestEntry& e : manifest) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / e.name / "frames.json")) << e.name;
    // Measured: a type, a size, a speed, occlusion or not, the camera.
    EXPECT_EQ(e.categories.size(), 5u) << e.name;
  }
  std::ifstream in(dir.path() / "factors.json");
  const nlohmann::json factors = nlohmann::json::parse(in);
  ASSERT_EQ(factors.size(), 2u);
  EXPECT_EQ(factors[0]["name"], "rand_0005");
  EXPECT_EQ(factors[1]["seed"], 6);
  EXPECT_TRUE(factors[0].contains("speed_px"));
  EXPECT_TRUE(factors[0].contains("occlusion"));
}

}  // namespace
}  // namespace rgbd::tracking
