#include "tracking/core/data_error.h"

#include <utility>

namespace rgbd::tracking {
namespace {

std::string Format(const std::string& file, int line, const std::string& message) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": " + message;
  return out;
}

}  // namespace

DataError::DataError(std::string file, int line, const std::string& message)
    : std::runtime_error(Format(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(message) {}

}  // namespace rgbd::tracking
