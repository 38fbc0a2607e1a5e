#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/core/camera.h"
#include "tracking/core/rgbd_frame.h"
#include "tracking/io/sequence_info.h"

namespace rgbd::tracking {

// The Princeton Tracking Benchmark formats (DESIGN.md section 3).
//
// Sequence folder <seq>/: rgb/r-<imageTimestamp>-<imageFrameID>.png,
// depth/d-<depthTimestamp>-<depthFrameID>.png, frames.json, init.txt and,
// for the validation set, the ground truth <seq>.txt. Frame i is named from
// the frames.json arrays, never from a directory listing.

// Reads a PTB sequence folder (frames.json is required; init.txt, <seq>.txt
// and attributes.json {"categories": [...]} are read when present). The
// image size is frames.json's "width"/"height" when present (this tool's
// writer adds them), else PTB's 640x480. Without init.txt the init box is the
// first ground-truth row; ground truth longer than `length` is cut with a
// warning. Throws DataError naming the file (and line).
SequenceInfo ReadPtbSequence(const std::filesystem::path& dir);

// Ground truth: one line per frame "x,y,w,h,k" (or "x,y,w,h");
// "NaN,NaN,NaN,NaN,k" when the target is fully occluded. The k column is
// checked to be a number but not used. Throws DataError naming the file and
// line.
std::vector<MaybeBox> ReadPtbGroundTruth(const std::filesystem::path& file);
// Writes the lines with k = the 1-based index of the frame on visible
// frames, and of the last visible frame on NaN rows (0 before any).
void WritePtbGroundTruth(const std::filesystem::path& file,
                         const std::vector<MaybeBox>& boxes);

// init.txt: one line "x,y,w,h", possibly without a newline.
Box ReadPtbInit(const std::filesystem::path& file);
void WritePtbInit(const std::filesystem::path& file, const Box& box);

// A tracker's output for one frame.
struct TrackResult {
  MaybeBox box;             // none = "no target"
  double confidence = 1.0;  // in [0, 1] when the tracker reports one
};

// Results: one line per frame "x1,y1,x2,y2[,flag[,confidence]]" with
// x2 = x + w; a NaN row or flag 1 means "no target". The writer always
// writes the flag, and the confidence as a 6th column when
// `write_confidence` is set; the reader takes 4 to 6 columns.
std::vector<TrackResult> ReadPtbResults(const std::filesystem::path& file);
void WritePtbResults(const std::filesystem::path& file,
                     const std::vector<TrackResult>& results,
                     bool write_confidence = true);

// Writes a PTB sequence frame by frame. Depth is given in millimetres and
// stored rotated left by 3 bits; frame IDs count from 1. Finish() writes the
// ground truth <seq>.txt (when set), init.txt (the init box, else the first
// ground-truth box), attributes.json (when there are categories) and, last,
// frames.json (K, length, format "OpenNI", path, fov, the four arrays, and
// width/height), so that an interrupted writer leaves no readable sequence.
// Re-reading the folder gives identical colour and depth. Images of the
// wrong type or size are std::invalid_argument.
class PtbSequenceWriter {
 public:
  PtbSequenceWriter(const std::filesystem::path& dir, const Intrinsics& camera);

  // Appends frame Length(); its timestamps are taken from `frame`. Throws
  // DataError when a file cannot be written.
  void Append(const RgbdFrame& frame);
  // Makes the next frame reuse the previous depth image (PTB pairs one depth
  // image with two colour frames at times).
  void AppendReusingDepth(const cv::Mat& color, int64_t color_timestamp_us);

  void SetGroundTruth(std::vector<MaybeBox> boxes) { ground_truth_ = std::move(boxes); }
  void SetInitBox(const Box& box) { init_box_ = box; }
  void SetCategories(std::vector<std::string> categories) {
    categories_ = std::move(categories);
  }
  int Length() const { return static_cast<int>(image_timestamps_.size()); }
  void Finish();

  // PNG compression level 0-9 (PNG is lossless at every level; lower is faster).
  void SetPngCompression(int level) { png_compression_ = level; }

 private:
  std::filesystem::path dir_;
  std::string name_;
  Intrinsics camera_;
  std::vector<int64_t> image_timestamps_, depth_timestamps_;
  std::vector<int> image_ids_, depth_ids_;
  std::vector<MaybeBox> ground_truth_;
  MaybeBox init_box_;
  std::vector<std::string> categories_;
  int png_compression_ = 1;
};

}  // namespace rgbd::tracking
