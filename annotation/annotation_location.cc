#include "annotation/annotation_location.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <system_error>

#include <unistd.h>

#include "annotation/annotation_io.h"

namespace rgbd::annotation {
namespace {

// FNV-1a: the same folder gives the same name on every run and build.
std::uint64_t Fnv1a(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace

std::filesystem::path AnnotationFileFor(const std::filesystem::path& dir,
                                        const std::string& name,
                                        bool dir_writable,
                                        const std::filesystem::path& data_home) {
  const std::string file = name + kAnnotationFileExtension;
  if (dir_writable) return dir / file;
  std::error_code ec;
  std::filesystem::path absolute = std::filesystem::weakly_canonical(dir, ec);
  if (ec) absolute = std::filesystem::absolute(dir, ec).lexically_normal();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(Fnv1a(absolute.string())));
  return data_home / "rgbdtrack" / "annotations" / (name + "-" + hex) / file;
}

std::filesystem::path UserDataHome() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg != nullptr && xdg[0] == '/') return xdg;
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] == '/') return std::filesystem::path(home) / ".local" / "share";
  std::error_code ec;
  return std::filesystem::temp_directory_path(ec);
}

bool IsWritableFolder(const std::filesystem::path& dir) {
  return ::access(dir.c_str(), W_OK | X_OK) == 0;
}

}  // namespace rgbd::annotation
