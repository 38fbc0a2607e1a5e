#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace rgbd::test {

// ../shared/data beside the source tree (or $RGBD_SHARED_DIR/data), when it
// exists; tests that need it GTEST_SKIP() otherwise.
std::optional<std::filesystem::path> SharedDataDir();

// A fresh empty folder under the system temp dir, removed when the object
// dies.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "rgbdtrack_test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// Fixes OpenCV's and the C library's random seeds (done by the test mains).
void FixSeeds();

// The whole contents of a file, or "" when it cannot be read.
std::string ReadFile(const std::filesystem::path& file);
void WriteFile(const std::filesystem::path& file, const std::string& contents);

}  // namespace rgbd::test

// Skips the current test when the shared fixtures are absent.
#define RGBD_REQUIRE_SHARED_DATA(var)                                 \
  const auto var##_opt = ::rgbd::test::SharedDataDir();               \
  if (!var##_opt) GTEST_SKIP() << "../shared/data is not present";    \
  const std::filesystem::path var = *var##_opt
