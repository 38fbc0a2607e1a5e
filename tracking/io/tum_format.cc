#include "tracking/io/tum_format.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include <opencv2/imgcodecs.hpp>

#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/text_io.h"
#include "tracking/io/frame_loader.h"

namespace rgbd::tracking {
namespace {

constexpr double kMaxTimestampSeconds = 1e11;

bool AllDigits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) {
    return std::isdigit(c) != 0;
  });
}

bool NamesDepth(const std::string& file) {
  return ToLower(file).find("depth") != std::string::npos;
}

bool IsSixteenBit(const std::filesystem::path& file) {
  return ReadImageFile(file, cv::IMREAD_UNCHANGED).depth() == CV_16U;
}

// Whether the first pair of columns of associations.txt is the depth one,
// told by the file names and, when they do not say, by the images.
bool DepthComesFirst(const std::string& first,
                     const std::string& second,
                     const std::filesystem::path& file,
                     int line) {
  if (NamesDepth(first) != NamesDepth(second)) return NamesDepth(first);
  const std::filesystem::path dir = file.parent_path();
  const bool first_deep = IsSixteenBit(dir / first);
  if (first_deep != IsSixteenBit(dir / second)) return first_deep;
  throw DataError(file.string(),
                  line,
                  "cannot tell the depth column from the colour one: neither file "
                  "name says \"depth\" and both images have the same bit depth");
}

Intrinsics ReadTumCamera(const std::filesystem::path& file) {
  Intrinsics camera = TumFreiburg1Intrinsics();
  const std::vector<NumberedLine> lines = ReadDataLines(file);
  if (lines.empty()) throw DataError(file.string(), "no \"fx fy cx cy\" line");
  const int line = lines.front().number;
  const std::vector<double> v = ParseNumberRow(
      lines.front().text, file, line, 4, 6, {"fx", "fy", "cx", "cy", "width", "height"});
  if (!(v[0] > 0.0 && v[1] > 0.0) || std::isnan(v[2]) || std::isnan(v[3])) {
    throw DataError(file.string(), line, "fx and fy must be positive, cx and cy numbers");
  }
  for (int i = 0; i < 4; ++i) {
    if (std::abs(v[i]) > kMaxBoxCoordinate) {
      throw DataError(file.string(), line, "fx, fy, cx and cy must be at most " +
                                               FormatNumber(kMaxBoxCoordinate) + " pixels");
    }
  }
  camera.fx = v[0];
  camera.fy = v[1];
  camera.cx = v[2];
  camera.cy = v[3];
  if (v.size() == 5) {
    throw DataError(file.string(), line, "give both width and height, or neither");
  }
  if (v.size() == 6) {
    if (!(v[4] >= 1.0 && v[5] >= 1.0) || v[4] != std::floor(v[4]) ||
        v[5] != std::floor(v[5])) {
      throw DataError(file.string(), line, "width and height must be positive integers");
    }
    camera.width = static_cast<int>(v[4]);
    camera.height = static_cast<int>(v[5]);
  }
  return camera;
}

// Drops the pairs whose images are not on disk: published samples and
// partial downloads list more frames than they hold.
std::vector<TumPair> KeepPresent(const std::filesystem::path& dir,
                                 std::vector<TumPair> pairs,
                                 const std::filesystem::path& list) {
  const std::size_t listed = pairs.size();
  std::string first_missing;
  const auto missing = [&](const TumPair& pair) {
    for (const std::string* f : {&pair.color.file, &pair.depth.file}) {
      if (IsFile(dir / *f)) continue;
      if (first_missing.empty()) first_missing = (dir / *f).string();
      return true;
    }
    return false;
  };
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(), missing), pairs.end());
  if (pairs.empty()) {
    throw DataError(list.string(),
                    "none of the " + std::to_string(listed) +
                        " listed frames has both image files on disk" +
                        (first_missing.empty() ? "" : " (e.g. " + first_missing + ")"));
  }
  if (pairs.size() < listed) {
    LogWarning(dir.string() + ": " + std::to_string(listed - pairs.size()) + " of " +
               std::to_string(listed) + " listed frames have no image file (first: " +
               first_missing + "); they are left out");
  }
  return pairs;
}

}  // namespace

int64_t ParseTumTimestampUs(const std::string& text,
                         const std::filesystem::path& file,
                         int line) {
  const std::size_t dot = text.find('.');
  const std::string whole = text.substr(0, dot);
  const std::string fraction = dot == std::string::npos ? "" : text.substr(dot + 1);
  if (AllDigits(whole) && whole.size() < 12 &&
      (fraction.empty() || AllDigits(fraction))) {
    int64_t us = std::stoll(whole) * 1000000;
    std::string digits = fraction.substr(0, 7);
    digits.resize(7, '0');
    us += std::stoll(digits.substr(0, 6)) + (digits[6] >= '5' ? 1 : 0);
    return us;
  }
  const double seconds = ParseNumber(text, file, line, "timestamp");
  // 1e11 s is the year 5138; beyond it microseconds would overflow (a
  // timestamp without its dot, "1305031102175304", reads as 4e7 years).
  if (!(std::fabs(seconds) < kMaxTimestampSeconds)) {
    throw DataError(file.string(), line,
                    "timestamp \"" + Excerpt(text, 40) + "\" is not a time in seconds");
  }
  return std::llround(seconds * 1e6);
}

Intrinsics TumFreiburg1Intrinsics() {
  Intrinsics camera;
  camera.fx = 517.3;
  camera.fy = 516.5;
  camera.cx = 318.6;
  camera.cy = 255.3;
  camera.width = 640;
  camera.height = 480;
  return camera;
}

std::vector<TumEntry> ReadTumList(const std::filesystem::path& file) {
  std::vector<TumEntry> entries;
  FolderResolver folder(file.parent_path());
  for (const NumberedLine& line : ReadDataLines(file)) {
    const std::vector<std::string> fields = SplitFields(line.text, ' ');
    if (fields.size() < 2) {
      throw DataError(file.string(), line.number, "expected \"timestamp filename\"");
    }
    CheckFrameCount(entries.size() + 1, file, line.number);
    folder.Resolve(fields[1], file, line.number);
    entries.push_back({ParseTumTimestampUs(fields[0], file, line.number), fields[1]});
  }
  return entries;
}

std::vector<TumPair> AssociateTum(std::vector<TumEntry> color,
                                  std::vector<TumEntry> depth,
                                  double max_difference_s) {
  if (!(max_difference_s > 0.0)) {
    throw std::invalid_argument("AssociateTum: max_difference_s must be positive");
  }
  const int64_t max_us = std::llround(max_difference_s * 1e6);
  const auto by_time = [](const TumEntry& a, const TumEntry& b) {
    return a.timestamp_us < b.timestamp_us;
  };
  std::stable_sort(color.begin(), color.end(), by_time);
  std::stable_sort(depth.begin(), depth.end(), by_time);

  // (difference, colour index, depth index) for every pair closer than the
  // maximum; both lists are sorted, so each colour frame scans a window.
  std::vector<std::tuple<int64_t, std::size_t, std::size_t>> candidates;
  std::size_t first = 0;
  for (std::size_t c = 0; c < color.size(); ++c) {
    const int64_t t = color[c].timestamp_us;
    while (first < depth.size() && depth[first].timestamp_us <= t - max_us) ++first;
    for (std::size_t d = first; d < depth.size() && depth[d].timestamp_us < t + max_us;
         ++d) {
      candidates.emplace_back(std::llabs(depth[d].timestamp_us - t), c, d);
    }
  }
  std::sort(candidates.begin(), candidates.end());

  std::vector<bool> color_used(color.size(), false);
  std::vector<bool> depth_used(depth.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> matches;
  for (const auto& [difference, c, d] : candidates) {
    if (color_used[c] || depth_used[d]) continue;
    color_used[c] = true;
    depth_used[d] = true;
    matches.emplace_back(c, d);
  }
  std::sort(matches.begin(), matches.end());
  std::vector<TumPair> pairs;
  pairs.reserve(matches.size());
  for (const auto& [c, d] : matches) pairs.push_back({color[c], depth[d]});
  return pairs;
}

std::vector<TumPair> ReadTumAssociations(const std::filesystem::path& file) {
  std::vector<TumPair> pairs;
  bool decided = false;
  bool depth_first = false;
  FolderResolver folder(file.parent_path());
  for (const NumberedLine& line : ReadDataLines(file)) {
    const std::vector<std::string> fields = SplitFields(line.text, ' ');
    if (fields.size() < 4) {
      throw DataError(
          file.string(), line.number, "expected \"timestamp file timestamp file\"");
    }
    CheckFrameCount(pairs.size() + 1, file, line.number);
    // Before DepthComesFirst opens them.
    for (const std::string* name : {&fields[1], &fields[3]}) {
      folder.Resolve(*name, file, line.number);
    }
    if (!decided) {
      depth_first = DepthComesFirst(fields[1], fields[3], file, line.number);
      decided = true;
    }
    const TumEntry a{ParseTumTimestampUs(fields[0], file, line.number), fields[1]};
    const TumEntry b{ParseTumTimestampUs(fields[2], file, line.number), fields[3]};
    pairs.push_back(depth_first ? TumPair{b, a} : TumPair{a, b});
  }
  return pairs;
}

SequenceInfo ReadTumSequence(const std::filesystem::path& dir, double max_difference_s) {
  SequenceInfo info;
  info.name = SequenceNameOf(dir);
  info.dir = dir;
  info.format = SequenceFormat::kTum;
  info.depth_encoding = DepthEncoding::kTum;
  info.camera = TumFreiburg1Intrinsics();
  for (const char* name : {"camera.txt", "calibration.txt"}) {
    if (IsFile(dir / name)) {
      info.camera = ReadTumCamera(dir / name);
      break;
    }
  }

  std::vector<TumPair> pairs;
  std::filesystem::path list = dir / "associations.txt";
  if (IsFile(list)) {
    pairs = ReadTumAssociations(list);
  } else {
    list = dir / "rgb.txt";
    const std::vector<TumEntry> color = ReadTumList(list);
    pairs = AssociateTum(color, ReadTumList(dir / "depth.txt"), max_difference_s);
    if (pairs.size() < color.size()) {
      LogWarning(list.string() + ": " + std::to_string(color.size() - pairs.size()) +
                 " colour frames have no depth frame within " +
                 FormatNumber(max_difference_s) + " s; they are left out");
    }
  }
  pairs = KeepPresent(dir, std::move(pairs), list);

  const int64_t t0 = pairs.front().color.timestamp_us;
  info.clock_origin_us = t0;
  info.frames.reserve(pairs.size());
  for (const TumPair& pair : pairs) {
    FrameFiles frame;
    frame.color = dir / pair.color.file;
    frame.depth = dir / pair.depth.file;
    frame.color_timestamp_us = pair.color.timestamp_us - t0;
    frame.depth_timestamp_us = pair.depth.timestamp_us - t0;
    info.frames.push_back(std::move(frame));
  }
  return info;
}

}  // namespace rgbd::tracking
