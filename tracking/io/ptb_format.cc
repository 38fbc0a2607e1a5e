#include "tracking/io/ptb_format.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"
#include "tracking/core/text_io.h"
#include "tracking/io/depth_codec.h"
#include "tracking/io/json_file.h"

namespace rgbd::tracking {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

const std::vector<std::string> kXywhk = {"x", "y", "w", "h", "k"};
const std::vector<std::string> kResultFields = {
    "x1", "y1", "x2", "y2", "flag", "confidence"};

// ---- JSON ------------------------------------------------------------------

const ordered_json& RequireKey(const ordered_json& doc,
                       const char* key,
                       const std::filesystem::path& file) {
  const auto it = doc.find(key);
  if (it == doc.end()) {
    throw DataError(file.string(), std::string("missing key \"") + key + "\"");
  }
  return *it;
}

int64_t RequireInteger(const ordered_json& value,
                       const std::string& what,
                       const std::filesystem::path& file) {
  if (!value.is_number_integer()) {
    throw DataError(file.string(), what + " must be an integer, not " + DescribeJson(value));
  }
  return value.get<int64_t>();
}

double RequireNumber(const ordered_json& value,
                     const std::string& what,
                     const std::filesystem::path& file) {
  if (!value.is_number()) {
    throw DataError(file.string(), what + " must be a number, not " + DescribeJson(value));
  }
  return value.get<double>();
}

std::vector<int64_t> RequireIntegerArray(const ordered_json& doc,
                                         const char* key,
                                         int64_t length,
                                         const std::filesystem::path& file) {
  const ordered_json& array = RequireKey(doc, key, file);
  if (!array.is_array())
    throw DataError(file.string(), std::string(key) + " must be an array");
  if (static_cast<int64_t>(array.size()) != length) {
    throw DataError(file.string(),
                    std::string(key) + " has " + std::to_string(array.size()) +
                        " entries but length is " + std::to_string(length));
  }
  std::vector<int64_t> values;
  values.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    values.push_back(
        RequireInteger(array[i], std::string(key) + "[" + std::to_string(i) + "]", file));
  }
  return values;
}

// K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]].
void ReadK(const ordered_json& doc, const std::filesystem::path& file, Intrinsics* camera) {
  const ordered_json& k = RequireKey(doc, "K", file);
  const auto is_row = [](const ordered_json& row) { return row.is_array() && row.size() == 3; };
  if (!k.is_array() || k.size() != 3 || !std::all_of(k.begin(), k.end(), is_row)) {
    throw DataError(file.string(), "K must be a 3x3 array of numbers");
  }
  camera->fx = RequireNumber(k[0][0], "K[0][0]", file);
  camera->cx = RequireNumber(k[0][2], "K[0][2]", file);
  camera->fy = RequireNumber(k[1][1], "K[1][1]", file);
  camera->cy = RequireNumber(k[1][2], "K[1][2]", file);
  if (!(camera->fx > 0.0 && camera->fy > 0.0)) {
    throw DataError(file.string(), "K must have positive focal lengths");
  }
  // A focal length of 1e5 pixels sees 0.4 degrees across 640 pixels; beyond
  // it (1e300) the point cloud and every depth in millimetres overflow.
  if (!(std::abs(camera->fx) <= kMaxBoxCoordinate && std::abs(camera->fy) <= kMaxBoxCoordinate &&
        std::abs(camera->cx) <= kMaxBoxCoordinate && std::abs(camera->cy) <= kMaxBoxCoordinate)) {
    throw DataError(file.string(), "K's focal lengths and centre must be at most " +
                                       FormatNumber(kMaxBoxCoordinate) + " pixels");
  }
}

// "width" and "height" are this tool's additions; PTB's own files have
// neither and are all 640x480, the default.
void ReadImageSize(const ordered_json& doc,
                   const std::filesystem::path& file,
                   Intrinsics* camera) {
  for (const auto& [key, field] :
       {std::pair{"width", &camera->width}, std::pair{"height", &camera->height}}) {
    if (!doc.contains(key)) continue;
    const int64_t value = RequireInteger(doc[key], key, file);
    if (value <= 0 || value > 1 << 16) {
      throw DataError(file.string(), std::string(key) + " must be a positive size");
    }
    *field = static_cast<int>(value);
  }
}

std::string ColorName(int64_t timestamp, int64_t id) {
  return "r-" + std::to_string(timestamp) + "-" + std::to_string(id) + ".png";
}

std::string DepthName(int64_t timestamp, int64_t id) {
  return "d-" + std::to_string(timestamp) + "-" + std::to_string(id) + ".png";
}

// Frame i is named from the four arrays, never from a listing: depth IDs
// repeat, and folders hold stray extra frames.
void ReadFramesJson(const std::filesystem::path& dir, SequenceInfo* info) {
  const std::filesystem::path file = dir / "frames.json";
  const ordered_json doc = ReadJsonFile(file);
  if (!doc.is_object()) throw DataError(file.string(), "expected a JSON object");
  const int64_t length = RequireInteger(RequireKey(doc, "length", file), "length", file);
  if (length < 0) throw DataError(file.string(), "length must not be negative");
  if (length > kMaxSequenceFrames) {
    throw DataError(file.string(), "length " + std::to_string(length) + " is more than the " +
                                       std::to_string(kMaxSequenceFrames) +
                                       " frames a sequence may have; refused");
  }
  ReadK(doc, file, &info->camera);
  ReadImageSize(doc, file, &info->camera);
  const auto image_ts = RequireIntegerArray(doc, "imageTimestamp", length, file);
  const auto image_id = RequireIntegerArray(doc, "imageFrameID", length, file);
  const auto depth_ts = RequireIntegerArray(doc, "depthTimestamp", length, file);
  const auto depth_id = RequireIntegerArray(doc, "depthFrameID", length, file);
  info->frames.resize(static_cast<std::size_t>(length));
  for (std::size_t i = 0; i < info->frames.size(); ++i) {
    FrameFiles& frame = info->frames[i];
    frame.color = dir / "rgb" / ColorName(image_ts[i], image_id[i]);
    frame.depth = dir / "depth" / DepthName(depth_ts[i], depth_id[i]);
    frame.color_timestamp_us = image_ts[i];
    frame.depth_timestamp_us = depth_ts[i];
  }
}

std::vector<std::string> ReadCategories(const std::filesystem::path& file) {
  const ordered_json doc = ReadJsonFile(file);
  if (!doc.is_object()) throw DataError(file.string(), "expected a JSON object");
  std::vector<std::string> categories;
  if (!doc.contains("categories")) return categories;
  const ordered_json& array = doc["categories"];
  const auto is_string = [](const ordered_json& v) { return v.is_string(); };
  if (!array.is_array() || !std::all_of(array.begin(), array.end(), is_string)) {
    throw DataError(file.string(), "categories must be an array of strings");
  }
  for (const ordered_json& word : array) categories.push_back(word.get<std::string>());
  return categories;
}

// ---- images ----------------------------------------------------------------

// Frames are bulk data and not renamed into place: frames.json is written
// last, so an interrupted writer leaves a folder that is not a sequence.
void WritePng(const std::filesystem::path& file, const cv::Mat& image, int compression) {
  std::vector<uchar> bytes;
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, compression};
  if (!cv::imencode(".png", image, bytes, params)) {
    throw DataError(file.string(), "cannot encode PNG");
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw DataError(file.string(), "cannot write image");
}

void CheckImage(const cv::Mat& image,
                int type,
                const Intrinsics& camera,
                const char* what) {
  if (image.type() != type || image.cols != camera.width || image.rows != camera.height) {
    throw std::invalid_argument(std::string("PtbSequenceWriter: the ") + what +
                                " image must be " + std::to_string(camera.width) + "x" +
                                std::to_string(camera.height) + " of type " +
                                (type == CV_8UC3 ? "CV_8UC3" : "CV_16UC1"));
  }
}

}  // namespace

SequenceInfo ReadPtbSequence(const std::filesystem::path& dir) {
  SequenceInfo info;
  info.name = SequenceNameOf(dir);
  info.dir = dir;
  info.format = SequenceFormat::kPtb;
  info.depth_encoding = DepthEncoding::kPtbRotated;
  ReadFramesJson(dir, &info);

  if (const auto gt = dir / (info.name + ".txt"); IsFile(gt)) {
    info.ground_truth = ReadPtbGroundTruth(gt);
    if (info.ground_truth.size() > info.frames.size()) {
      LogWarning(gt.string() + ": " + std::to_string(info.ground_truth.size()) +
                 " boxes for " + std::to_string(info.frames.size()) +
                 " frames; the extra boxes are ignored");
      info.ground_truth.resize(info.frames.size());
    }
  }
  if (const auto init = dir / "init.txt"; IsFile(init)) {
    info.init_box = ReadPtbInit(init);
  } else if (!info.ground_truth.empty()) {
    info.init_box = info.ground_truth.front();
  }
  if (const auto attributes = dir / "attributes.json"; IsFile(attributes)) {
    info.categories = ReadCategories(attributes);
  }
  return info;
}

std::vector<MaybeBox> ReadPtbGroundTruth(const std::filesystem::path& file) {
  const std::vector<std::string> lines = ReadFrameLines(file);
  std::vector<MaybeBox> boxes;
  boxes.reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = static_cast<int>(i + 1);
    // The k column (last visible frame) is redundant with the rows; it is
    // checked to be a number but not trusted.
    const std::vector<double> v = ParseNumberRow(lines[i], file, line, 4, 5, kXywhk);
    boxes.push_back(BoxFromXywh(v.data(), file, line));
  }
  return boxes;
}

void WritePtbGroundTruth(const std::filesystem::path& file,
                         const std::vector<MaybeBox>& boxes) {
  std::string text;
  int last_visible = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const MaybeBox& box = boxes[i];
    if (box) {
      RequireFiniteBox(*box, "WritePtbGroundTruth");
      last_visible = static_cast<int>(i + 1);
      text += JoinNumbers(
          {box->x, box->y, box->w, box->h, static_cast<double>(last_visible)});
    } else {
      text += "NaN,NaN,NaN,NaN," + std::to_string(last_visible);
    }
    text += '\n';
  }
  WriteFileAtomically(file, text);
}

Box ReadPtbInit(const std::filesystem::path& file) {
  const std::vector<std::string> lines = ReadFrameLines(file);
  if (lines.empty()) throw DataError(file.string(), "empty file; expected x,y,w,h");
  const std::vector<double> v = ParseNumberRow(lines[0], file, 1, 4, 4, kXywhk);
  const MaybeBox box = BoxFromXywh(v.data(), file, 1);
  if (!box || !box->IsValid()) {
    throw DataError(file.string(), 1, "the initial box must have a positive size");
  }
  return *box;
}

void WritePtbInit(const std::filesystem::path& file, const Box& box) {
  RequireFiniteBox(box, "WritePtbInit");
  WriteFileAtomically(file, JoinNumbers({box.x, box.y, box.w, box.h}) + "\n");
}

std::vector<TrackResult> ReadPtbResults(const std::filesystem::path& file) {
  const std::vector<std::string> lines = ReadFrameLines(file);
  std::vector<TrackResult> results;
  results.reserve(lines.size());
  int zero_rows = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line = static_cast<int>(i + 1);
    const std::vector<double> v =
        ParseNumberRow(lines[i], file, line, 4, 6, kResultFields);
    TrackResult result;
    if (v.size() == 6) result.confidence = v[5];
    if (v.size() >= 5) {
      if (v[4] != 0.0 && v[4] != 1.0) {
        throw DataError(
            file.string(), line, "flag must be 0 or 1, not " + FormatNumber(v[4]));
      }
      if (v[4] == 1.0) {  // no box: the coordinates are not read
        results.push_back(result);
        continue;
      }
    }
    if (IsZeroBoxRow(v.data(), file, line, &zero_rows)) {
      results.push_back(result);
      continue;
    }
    const double xywh[4] = {v[0], v[1], v[2] - v[0], v[3] - v[1]};
    result.box = BoxFromXywh(xywh, file, line);
    results.push_back(result);
  }
  return results;
}

void WritePtbResults(const std::filesystem::path& file,
                     const std::vector<TrackResult>& results,
                     bool write_confidence) {
  std::string text;
  for (const TrackResult& result : results) {
    if (result.box) {
      const Box& b = *result.box;
      RequireFiniteBox(b, "WritePtbResults");
      text += JoinNumbers({b.x, b.y, b.Right(), b.Bottom(), 0.0});
    } else {
      text += "NaN,NaN,NaN,NaN,1";
    }
    if (write_confidence) text += "," + FormatNumber(result.confidence);
    text += '\n';
  }
  WriteFileAtomically(file, text);
}

// ---- PtbSequenceWriter -------------------------------------------------------

PtbSequenceWriter::PtbSequenceWriter(const std::filesystem::path& dir,
                                     const Intrinsics& camera)
    : dir_(dir), camera_(camera) {
  if (!camera_.Check()) throw std::invalid_argument("PtbSequenceWriter: invalid camera");
  std::error_code ec;
  std::filesystem::create_directories(dir_ / "rgb", ec);
  if (!ec) std::filesystem::create_directories(dir_ / "depth", ec);
  if (ec) throw DataError(dir_.string(), "cannot create folder: " + ec.message());
  name_ = SequenceNameOf(dir_);
}

void PtbSequenceWriter::Append(const RgbdFrame& frame) {
  CheckImage(frame.color, CV_8UC3, camera_, "colour");
  CheckImage(frame.depth, CV_16UC1, camera_, "depth");
  const int image_id = Length() + 1;
  const int depth_id = depth_ids_.empty() ? 1 : depth_ids_.back() + 1;
  WritePng(dir_ / "rgb" / ColorName(frame.color_timestamp_us, image_id),
           frame.color,
           png_compression_);
  WritePng(dir_ / "depth" / DepthName(frame.depth_timestamp_us, depth_id),
           EncodeDepth(frame.depth, DepthEncoding::kPtbRotated),
           png_compression_);
  image_timestamps_.push_back(frame.color_timestamp_us);
  image_ids_.push_back(image_id);
  depth_timestamps_.push_back(frame.depth_timestamp_us);
  depth_ids_.push_back(depth_id);
}

void PtbSequenceWriter::AppendReusingDepth(const cv::Mat& color,
                                           int64_t color_timestamp_us) {
  if (Length() == 0) {
    throw std::logic_error("PtbSequenceWriter: the first frame needs its own depth");
  }
  CheckImage(color, CV_8UC3, camera_, "colour");
  const int image_id = Length() + 1;
  WritePng(
      dir_ / "rgb" / ColorName(color_timestamp_us, image_id), color, png_compression_);
  image_timestamps_.push_back(color_timestamp_us);
  image_ids_.push_back(image_id);
  depth_timestamps_.push_back(depth_timestamps_.back());
  depth_ids_.push_back(depth_ids_.back());
}

void PtbSequenceWriter::Finish() {
  if (ground_truth_.size() > image_ids_.size()) {
    throw std::logic_error("PtbSequenceWriter: " + std::to_string(ground_truth_.size()) +
                           " ground-truth boxes for " + std::to_string(Length()) +
                           " frames");
  }
  if (!ground_truth_.empty()) WritePtbGroundTruth(dir_ / (name_ + ".txt"), ground_truth_);
  const MaybeBox init = init_box_               ? init_box_
                        : ground_truth_.empty() ? std::nullopt
                                                : ground_truth_.front();
  if (init) WritePtbInit(dir_ / "init.txt", *init);
  if (!categories_.empty()) {
    WriteFileAtomically(dir_ / "attributes.json",
                        json{{"categories", categories_}}.dump(2) + "\n");
  }

  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(dir_, ec);
  json doc;
  doc["K"] = {{camera_.fx, 0, camera_.cx}, {0, camera_.fy, camera_.cy}, {0, 0, 1}};
  doc["format"] = "OpenNI";
  doc["path"] = (ec ? dir_ : absolute).string();
  doc["depthTimestamp"] = depth_timestamps_;
  doc["depthFrameID"] = depth_ids_;
  doc["imageTimestamp"] = image_timestamps_;
  doc["imageFrameID"] = image_ids_;
  doc["length"] = Length();
  // PTB's fov is the full horizontal and vertical field of view in radians.
  doc["fov"] = {2.0 * std::atan(camera_.width / (2.0 * camera_.fx)),
                2.0 * std::atan(camera_.height / (2.0 * camera_.fy))};
  doc["width"] = camera_.width;
  doc["height"] = camera_.height;
  // Written last: its presence says that every frame is on disk.
  WriteFileAtomically(dir_ / "frames.json", doc.dump(1, '\t') + "\n");
}

}  // namespace rgbd::tracking
