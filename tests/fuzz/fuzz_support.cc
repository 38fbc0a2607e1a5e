#include "tests/fuzz/fuzz_support.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tracking/core/logging.h"

namespace rgbd::fuzz {
namespace {

// Removes the process's temporary folder at exit.
struct TempRoot {
  std::filesystem::path path;
  TempRoot() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "rgbdtrack-fuzz-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    path = pattern;
    // The readers' warnings (cut ground truth, skipped rows) would flood the
    // fuzzer's output; errors still show.
    tracking::SetLogLevel(tracking::LogLevel::kError);
  }
  ~TempRoot() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

TempRoot& Root() {
  static TempRoot root;
  return root;
}

}  // namespace

std::vector<std::string> SplitParts(const uint8_t* data, std::size_t size, std::size_t count) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (parts.size() < count && start <= text.size()) {
    std::size_t end = text.find(kPartSeparator, start);
    if (end == std::string_view::npos || parts.size() + 1 == count) {
      end = text.size();
    }
    parts.emplace_back(text.substr(start, end - start));
    start = end + kPartSeparator.size();
  }
  return parts;
}

std::filesystem::path FreshFolder(const std::string& name) {
  const std::filesystem::path dir = Root().path / name;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir);
  return dir;
}

void WriteTinyImages(const std::filesystem::path& color, const std::filesystem::path& depth) {
  static const cv::Mat bgr(24, 32, CV_8UC3, cv::Scalar(40, 120, 200));
  static const cv::Mat millimetres(24, 32, CV_16UC1, cv::Scalar(1500));
  std::filesystem::create_directories(color.parent_path());
  std::filesystem::create_directories(depth.parent_path());
  if (!cv::imwrite(color.string(), bgr) || !cv::imwrite(depth.string(), millimetres)) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", color.c_str());
    std::abort();
  }
}

void WriteFile(const std::filesystem::path& file, const std::string& contents) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
}

bool Verbose() {
  static const bool verbose = std::getenv("RGBD_FUZZ_VERBOSE") != nullptr;
  return verbose;
}

void CheckMessage(const tracking::DataError& error) {
  const std::string what = error.what();
  if (error.file().empty() || error.message().empty() || what.size() > 2000) {
    std::fprintf(stderr, "fuzz: bad DataError message (%zu chars): %.300s\n", what.size(),
                 what.c_str());
    std::abort();
  }
}

}  // namespace rgbd::fuzz
