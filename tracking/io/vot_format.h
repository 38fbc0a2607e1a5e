#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tracking/core/box.h"
#include "tracking/io/sequence_info.h"

namespace rgbd::tracking {

// VOT-RGBD / CDTB / DepthTrack: a `sequence` file (key=value lines, e.g.
// channels.color=color/%08d.jpg, channels.depth=depth/%08d.png; these two
// are the defaults when the file or a key is missing), groundtruth.txt
// ("x,y,w,h" lines, NaN rows when the target is absent, polygons reduced to
// their bounding box) and per-frame tag files <tag>.tag (one 0/1 a line).
// Frames are numbered from 1 in file names. Depth PNGs are in millimetres.
//
// The length is the number of frames whose colour and depth files are both
// present, counting from 1 up to the first gap; ground truth and tags longer
// than that are cut to it with a warning (naming the first missing file), so
// that a partial download opens and says what is missing. The image size is
// that of the first colour image; VOT sequences carry no calibration, so
// fx = fy are the Kinect's 575.8 px scaled to the image width and (cx, cy) is
// the image centre.
SequenceInfo ReadVotSequence(const std::filesystem::path& dir);

// Throws DataError(file, line) for a malformed line; VOT 2020 mask lines
// ("m...") are refused with a message saying so.
std::vector<MaybeBox> ReadVotGroundTruth(const std::filesystem::path& file);
void WriteVotGroundTruth(const std::filesystem::path& file,
                         const std::vector<MaybeBox>& boxes);

std::vector<bool> ReadVotTag(const std::filesystem::path& file);

}  // namespace rgbd::tracking
