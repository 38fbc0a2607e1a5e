// The shared main of every test binary: fixes the random seeds so that runs
// are repeatable.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <opencv2/core.hpp>
#include <random>
#include <sstream>

#include "tests/test_support.h"

namespace rgbd::test {

std::optional<std::filesystem::path> SharedDataDir() {
  std::filesystem::path shared;
  if (const char* env = std::getenv("RGBD_SHARED_DIR"); env && *env) {
    shared = env;
  } else {
    shared = std::filesystem::path(RGBD_SOURCE_DIR) / ".." / "shared";
  }
  const auto data = shared / "data";
  std::error_code ec;
  if (!std::filesystem::is_directory(data, ec)) return std::nullopt;
  return std::filesystem::canonical(data, ec);
}

TempDir::TempDir(const std::string& prefix) {
  static std::mt19937_64 rng(std::random_device{}());
  for (;;) {
    path_ = std::filesystem::temp_directory_path() /
            (prefix + "_" + std::to_string(rng() % 100000000));
    if (std::filesystem::create_directories(path_)) break;
  }
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void FixSeeds() {
  cv::theRNG().state = 12345;
  // As rgbdtrack does: OpenCV's own loops on one thread (DIS splits its
  // patch search into one stripe per thread and its flow depends on the
  // split), so that a tracker gives the same boxes on every machine.
  cv::setNumThreads(1);
  std::srand(12345);
}

std::string ReadFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void WriteFile(const std::filesystem::path& file, const std::string& contents) {
  std::ofstream out(file, std::ios::binary);
  out << contents;
}

}  // namespace rgbd::test

#ifndef RGBD_TEST_MAIN_EXTERNAL
int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  rgbd::test::FixSeeds();
  return RUN_ALL_TESTS();
}
#endif
