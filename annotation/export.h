#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "annotation/annotation_track.h"

namespace rgbd::annotation {

// Ground-truth formats of the benchmarks (DESIGN.md section 3). Each is
// written into, and read from, one folder (the sequence's folder):
//
// kPtb    <name>.txt: "x,y,w,h,k", NaN rows when there is no box.
// kVot    groundtruth.txt ("x,y,w,h", NaN rows) and one 0/1 a line in
//         full-occlusion.tag, partial-occlusion.tag, out-of-frame.tag
//         (VOT-RGBD, CDTB, DepthTrack).
// kLasot  groundtruth.txt ("x,y,w,h", 0,0,0,0 when there is no box) and
//         full_occlusion.txt, out_of_view.txt: one comma-separated line of 0/1.
// kGot10k groundtruth.txt ("x,y,w,h", NaN rows), absence.label (1 when
//         there is no box) and cover.label (visible fraction in bins 0-8:
//         0 when there is no box, 8 visible, kGotPartlyOccludedCover for a
//         partly occluded frame).
// kMot    gt/gt.txt: "frame,id,x,y,w,h,conf,class,visibility" with 1-based
//         frames, only the frames with a box; visibility 1 for a visible
//         frame and kMotPartlyOccludedVisibility for a partly occluded one;
//         and seqinfo.ini's seqLength (the sequence's frames, so that absent
//         frames after the last box are kept; an existing seqinfo.ini keeps
//         its other keys). Import takes the length from there unless given.
// kCsv    <name>.csv with the header "frame,x,y,w,h,visibility,provenance,
//         keyframe,confidence": every frame (0-based), nothing lost; NaN for
//         no box and no confidence, the words of annotation_io.h for the
//         visibility and the provenance.
//
// <name> is the sequence's name (ExportOptions::sequence_name, by default
// the folder's name).
enum class GroundTruthFormat { kPtb, kVot, kLasot, kGot10k, kMot, kCsv };

inline constexpr int kGotPartlyOccludedCover = 4;
inline constexpr double kMotPartlyOccludedVisibility = 0.5;

// "ptb", "vot", "lasot", "got10k", "mot", "csv".
const char* ToString(GroundTruthFormat format);
// The inverse of ToString, ignoring case; none for an unknown name.
std::optional<GroundTruthFormat> ParseGroundTruthFormat(const std::string& name);
std::vector<GroundTruthFormat> AllGroundTruthFormats();

struct ExportOptions {
  // Export only the frames a person confirmed (manual, accepted proposals);
  // the others are written as frames without a box. By default every frame
  // with a box is exported, unreviewed proposals and interpolated frames too:
  // the export is what the screen shows.
  bool confirmed_only = false;
  // Names <name>.txt (PTB) and <name>.csv (CSV); empty: the folder's name.
  std::string sequence_name;
  // MOT's object id and class columns.
  int mot_id = 1;
  int mot_class = 1;

  bool Check() const { return mot_id >= 0 && mot_class >= 0; }
};

struct ImportOptions {
  // The sequence's length: shorter ground truth is padded with frames that
  // are not annotated, longer is cut with a warning. -1: the length of the
  // ground truth (for MOT, its last frame).
  int length = -1;
  // As in ExportOptions.
  std::string sequence_name;
  // MOT: the object to read; -1 reads the only object in the file (more than
  // one is a DataError).
  int mot_id = -1;

  bool Check() const { return length >= -1 && mot_id >= -1; }
};

// The files Export writes for `format` into `dir`.
std::vector<std::filesystem::path> GroundTruthFiles(
    GroundTruthFormat format,
    const std::filesystem::path& dir,
    const std::string& sequence_name = "");

// The format of the ground truth in `dir`, judged by the files there (the
// first that matches): <name>.txt is PTB (as the sequence readers choose);
// groundtruth.txt is GOT-10k beside absence.label or cover.label, LaSOT
// beside full_occlusion.txt or out_of_view.txt, otherwise VOT; then
// <name>.csv is CSV and gt/gt.txt MOT. None when there is no ground truth.
std::optional<GroundTruthFormat> DetectGroundTruthFormat(
    const std::filesystem::path& dir, const std::string& sequence_name = "");

// Writes the track's current state in `format` into `dir` (created when
// missing), each file atomically. A frame without a box is written as the
// format says "no target", and the visibility as far as the format can say
// it (PTB: not at all; LaSOT: not partly occluded; GOT-10k: fully occluded
// and out of view are both absent). Returns the files written. Throws
// tracking::DataError when a file cannot be written and
// std::invalid_argument for options that fail Check().
std::vector<std::filesystem::path> ExportGroundTruth(const AnnotationTrack& track,
                                                     GroundTruthFormat format,
                                                     const std::filesystem::path& dir,
                                                     const ExportOptions& options = {});

// Reads ground truth in `format` from `dir` (the files GroundTruthFiles
// names; tag and label files are optional). Frames with a box become
// visible, manual frames (partly occluded where the format says so), frames
// without one fully occluded (out of view where the format says so) manual
// frames; CSV keeps everything it stores. Throws tracking::DataError naming
// the file and line for missing or malformed files, and boxes without area.
AnnotationTrack ImportGroundTruth(GroundTruthFormat format,
                                  const std::filesystem::path& dir,
                                  const ImportOptions& options = {});

}  // namespace rgbd::annotation
