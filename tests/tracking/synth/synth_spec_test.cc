#include "tracking/synth/synth_scene.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace rgbd::tracking {
namespace {

using Eigen::Vector3d;

TEST(SynthSpecTest, SpecChecksAndDeclaredCategories) {
  SynthSpec spec;
  EXPECT_TRUE(spec.Check());
  EXPECT_EQ(spec.Categories(),
            (std::vector<std::string>{"human", "no_occlusion", "passive"}));
  spec.expected_size = SynthSizeClass::kSmall;
  spec.expected_speed = SynthSpeedClass::kFast;
  spec.occlusion = SynthOcclusion::kGradual;
  spec.camera_motion.follow = 0.1;
  spec.target = SynthTargetKind::kRigid;
  EXPECT_EQ(spec.Categories(),
            (std::vector<std::string>{"rigid", "small", "fast", "occlusion", "active"}));
  auto bad = [](auto change) {
    SynthSpec s;
    change(s);
    return !s.Check();
  };
  EXPECT_TRUE(bad([](SynthSpec& s) { s.num_frames = 0; }));
  EXPECT_TRUE(bad([](SynthSpec& s) { s.name.clear(); }));
  EXPECT_TRUE(
      bad([](SynthSpec& s) { s.path = {Vector3d(5.0, 2.0, 0.0)}; }));  // outside the room
  EXPECT_TRUE(bad([](SynthSpec& s) { s.target_speed = -1.0; }));
  EXPECT_TRUE(bad([](SynthSpec& s) { s.occlusion_time_s = -1.0; }));
  EXPECT_TRUE(bad([](SynthSpec& s) { s.camera_motion.follow = 2.0; }));
  EXPECT_TRUE(bad([](SynthSpec& s) { s.depth_noise.dropout_probability = 2.0; }));
  EXPECT_TRUE(bad([](SynthSpec& s) { s.camera.fx = 0.0; }));
  SynthSpec invalid;
  invalid.num_frames = -3;
  EXPECT_THROW(SynthScene{invalid}, std::invalid_argument);
}

}  // namespace
}  // namespace rgbd::tracking
