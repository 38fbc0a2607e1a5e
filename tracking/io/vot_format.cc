#include "tracking/io/vot_format.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <system_error>

#include <opencv2/imgcodecs.hpp>

#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/text_io.h"
#include "tracking/io/frame_loader.h"

namespace rgbd::tracking {
namespace {

// A file name pattern with one printf-style frame number, "color/%08d.jpg".
// Parsed here rather than passed to snprintf: the pattern comes from a file.
struct FramePattern {
  std::string prefix;
  std::string suffix;
  int width = 0;  // digits, zero-padded
  std::string text;

  std::string Format(int frame) const {
    std::string number = std::to_string(frame);
    if (static_cast<int>(number.size()) < width) {
      number.insert(0, static_cast<std::size_t>(width) - number.size(), '0');
    }
    return prefix + number + suffix;
  }
};

std::string Unescape(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '%' && i + 1 < text.size() && text[i + 1] == '%') ++i;
  }
  return out;
}

FramePattern ParsePattern(const std::string& text,
                          const std::filesystem::path& file,
                          int line) {
  const auto fail = [&]() -> FramePattern {
    throw DataError(
        file.string(), line, "\"" + Excerpt(text) + "\" must hold one frame number such as %08d");
  };
  std::size_t percent = std::string::npos;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') continue;
    if (i + 1 < text.size() && text[i + 1] == '%') {
      ++i;
      continue;
    }
    if (percent != std::string::npos) return fail();
    percent = i;
  }
  if (percent == std::string::npos) return fail();
  std::size_t i = percent + 1;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) != 0) ++i;
  if (i >= text.size() || text[i] != 'd' || i - percent > 4) return fail();
  FramePattern pattern;
  pattern.prefix = Unescape(text.substr(0, percent));
  pattern.suffix = Unescape(text.substr(i + 1));
  pattern.width =
      i > percent + 1 ? std::stoi(text.substr(percent + 1, i - percent - 1)) : 0;
  pattern.text = text;
  return pattern;
}

struct Channels {
  FramePattern color;
  FramePattern depth;
};

// The frames of a pattern stay in the sequence folder: the pattern comes
// from the internet with the rest of the sequence. The frame number is
// digits only, so frame 1 stands for all of them; a frame that is a symlink
// out of the folder is refused by LoadFrame.
FramePattern ParseChannel(const std::string& text,
                          const std::filesystem::path& dir,
                          const std::filesystem::path& file,
                          int line) {
  FramePattern pattern = ParsePattern(text, file, line);
  ResolveInFolder(dir, pattern.Format(1), file, line);
  return pattern;
}

Channels ReadChannels(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "sequence";
  Channels channels;
  channels.color = ParsePattern("color/%08d.jpg", file, 0);
  channels.depth = ParsePattern("depth/%08d.png", file, 0);
  if (!IsFile(file)) return channels;
  for (const NumberedLine& line : ReadDataLines(file)) {
    const std::size_t equals = line.text.find('=');
    if (equals == std::string::npos) {
      throw DataError(
          file.string(), line.number, "expected key=value: \"" + Excerpt(line.text) + "\"");
    }
    const std::string key = Trim(line.text.substr(0, equals));
    const std::string value = Trim(line.text.substr(equals + 1));
    if (key == "channels.color") {
      channels.color = ParseChannel(value, dir, file, line.number);
    }
    if (key == "channels.depth") {
      channels.depth = ParseChannel(value, dir, file, line.number);
    }
  }
  return channels;
}

// Frames 1, 2, ... while both images exist; `missing` gets the first file
// that does not.
std::vector<FrameFiles> ListFrames(const std::filesystem::path& dir,
                                   const Channels& channels,
                                   std::filesystem::path* missing) {
  std::vector<FrameFiles> frames;
  for (int n = 1; n < std::numeric_limits<int>::max(); ++n) {
    FrameFiles frame;
    frame.color = dir / channels.color.Format(n);
    frame.depth = dir / channels.depth.Format(n);
    // A FIFO or folder at a frame's name is refused, not taken for the end.
    RequireFileIfPresent(frame.color);
    RequireFileIfPresent(frame.depth);
    if (!IsFile(frame.color) || !IsFile(frame.depth)) {
      *missing = IsFile(frame.color) ? frame.depth : frame.color;
      break;
    }
    CheckFrameCount(static_cast<std::size_t>(n), dir);
    frames.push_back(std::move(frame));
  }
  return frames;
}

template <typename T>
void CutToLength(std::vector<T>* values,
                 std::size_t length,
                 const std::filesystem::path& file,
                 const std::filesystem::path& missing) {
  if (values->size() <= length) return;
  LogWarning(file.string() + ": " + std::to_string(values->size()) + " lines but only " +
             std::to_string(length) + " frames (" + missing.string() +
             " is missing); the sequence is cut to " + std::to_string(length) +
             " frames");
  values->resize(length);
}

Intrinsics NominalCamera(const std::filesystem::path& dir,
                         const std::filesystem::path& first_color) {
  RequireInSequence(first_color, dir);
  const cv::Mat image = ReadImageFile(first_color, cv::IMREAD_COLOR);
  Intrinsics camera;
  camera.width = image.cols;
  camera.height = image.rows;
  camera.fx = camera.fy = Intrinsics().fx * image.cols / 640.0;
  camera.cx = image.cols / 2.0;
  camera.cy = image.rows / 2.0;
  return camera;
}

MaybeBox PolygonBounds(const std::vector<double>& v,
                       const std::filesystem::path& file,
                       int line) {
  const bool all_nan =
      std::all_of(v.begin(), v.end(), [](double x) { return std::isnan(x); });
  if (all_nan) return std::nullopt;
  if (std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); })) {
    throw DataError(file.string(), line, "a polygon is either all NaN or all numbers");
  }
  double x0 = v[0], x1 = v[0], y0 = v[1], y1 = v[1];
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) {
    x0 = std::min(x0, v[i]);
    x1 = std::max(x1, v[i]);
    y0 = std::min(y0, v[i + 1]);
    y1 = std::max(y1, v[i + 1]);
  }
  const double xywh[4] = {x0, y0, x1 - x0, y1 - y0};
  return BoxFromXywh(xywh, file, line);  // a degenerate or far-off polygon is refused
}

}  // namespace

SequenceInfo ReadVotSequence(const std::filesystem::path& dir) {
  SequenceInfo info;
  info.name = SequenceNameOf(dir);
  info.dir = dir;
  info.format = SequenceFormat::kVot;
  info.depth_encoding = DepthEncoding::kMillimetres;

  const Channels channels = ReadChannels(dir);
  std::filesystem::path missing;
  info.frames = ListFrames(dir, channels, &missing);
  if (info.frames.empty()) {
    throw DataError(missing.string(),
                    "image file not found: the sequence has no frame 1");
  }
  info.camera = NominalCamera(dir, info.frames.front().color);

  if (const auto gt = dir / "groundtruth.txt"; IsFile(gt)) {
    info.ground_truth = ReadVotGroundTruth(gt);
    CutToLength(&info.ground_truth, info.frames.size(), gt, missing);
    if (!info.ground_truth.empty()) info.init_box = info.ground_truth.front();
  }
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::filesystem::path& file = entry.path();
    if (file.extension() != ".tag" || !IsFile(file)) continue;
    std::vector<bool> tag = ReadVotTag(file);
    CutToLength(&tag, info.frames.size(), file, missing);
    info.tags[file.stem().string()] = std::move(tag);
  }
  return info;
}

std::vector<MaybeBox> ReadVotGroundTruth(const std::filesystem::path& file) {
  const std::vector<std::string> lines = ReadFrameLines(file);
  std::vector<MaybeBox> boxes;
  boxes.reserve(lines.size());
  int zero_rows = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = static_cast<int>(i + 1);
    if (Trim(lines[i]).rfind('m', 0) == 0) {
      throw DataError(file.string(),
                      line,
                      "segmentation masks (VOT 2020 and later) are not supported; "
                      "boxes or polygons are");
    }
    const std::vector<double> v = ParseNumberRow(lines[i],
                                                 file,
                                                 line,
                                                 4,
                                                 std::numeric_limits<std::size_t>::max(),
                                                 {"x", "y", "w", "h"});
    if (v.size() == 4 && IsZeroBoxRow(v.data(), file, line, &zero_rows)) {
      boxes.push_back(std::nullopt);  // the long-term sets' "target absent"
    } else if (v.size() == 4) {
      boxes.push_back(BoxFromXywh(v.data(), file, line));
    } else if (v.size() >= 6 && v.size() % 2 == 0) {
      boxes.push_back(PolygonBounds(v, file, line));
    } else {
      throw DataError(file.string(),
                      line,
                      "expected x,y,w,h or a polygon of x,y pairs, found " +
                          std::to_string(v.size()) + " numbers");
    }
  }
  return boxes;
}

void WriteVotGroundTruth(const std::filesystem::path& file,
                         const std::vector<MaybeBox>& boxes) {
  std::string text;
  for (const MaybeBox& box : boxes) {
    if (box) {
      RequireFiniteBox(*box, "WriteVotGroundTruth");
      text += JoinNumbers({box->x, box->y, box->w, box->h});
    } else {
      text += "nan,nan,nan,nan";
    }
    text += '\n';
  }
  WriteFileAtomically(file, text);
}

std::vector<bool> ReadVotTag(const std::filesystem::path& file) {
  const std::vector<std::string> lines = ReadFrameLines(file);
  std::vector<bool> tag;
  tag.reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = static_cast<int>(i + 1);
    const double value = ParseNumberRow(lines[i], file, line, 1, 1, {"tag"})[0];
    if (value != 0.0 && value != 1.0) {
      throw DataError(file.string(), line, "a tag is 0 or 1, not " + Trim(lines[i]));
    }
    tag.push_back(value == 1.0);
  }
  return tag;
}

}  // namespace rgbd::tracking
