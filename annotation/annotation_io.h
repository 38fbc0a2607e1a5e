#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "annotation/annotation_track.h"
#include "annotation/review.h"

namespace rgbd::annotation {

// The native annotation file, `<seq>.rgbdann`: a text file that keeps
// everything the annotator knows about every frame, so that saving and
// reopening loses nothing. The benchmark formats (export.h) keep less.
//
// clang-format off
//   rgbdann 2
//   length 3
//   0 visibility=visible provenance=manual keyframe=1 box=10,20,30,40 confidence=none
//   1 visibility=partly_occluded provenance=unreviewed keyframe=0 box=11,20,29,40 confidence=0.82
//   2 visibility=fully_occluded provenance=manual keyframe=0 box=none confidence=none
//   flag frame=1 kind=size_spike status=dismissed message=width 1.80x the neighbours' median
// clang-format on
//
// Line 1 names the format and its version, line 2 the number of frames; then
// one line per frame, in order, every frame listed (a short file is a
// truncated file, not a short sequence). Frame fields are key=value words in
// any order; blank lines and lines starting with '#' are ignored. Numbers
// are written so that they read back exactly. New data is added with a new
// version number (as new keys, or new lines as version 2's flags); a reader
// refuses versions newer than its own and keys it does not know, so that a
// save never drops data it did not understand.
//
// Version 2 adds the review flags (review.h): after the frames, one "flag"
// line each, in the file's order, with the keys frame, kind, status and
// message; message comes last and is the rest of the line (it has spaces).
// Version 1 files (no flags) are still read; every write is version 2.
inline constexpr int kAnnotationFormatVersion = 2;
inline constexpr const char* kAnnotationFileExtension = ".rgbdann";

// The words used in the files for the enum values: "visible",
// "partly_occluded", "fully_occluded", "out_of_view"; "none", "manual",
// "accepted", "unreviewed", "interpolated".
const char* ToToken(Visibility visibility);
const char* ToToken(Provenance provenance);
std::optional<Visibility> ParseVisibility(const std::string& token);
std::optional<Provenance> ParseProvenance(const std::string& token);

// The key=value words of one frame, as in the annotation file and the
// journal ("visibility=visible provenance=manual keyframe=0 box=... confidence=...").
std::string FormatFrameFields(const FrameAnnotation& frame);
// Parses the words written by FormatFrameFields (each word one key=value;
// all five keys required). Throws tracking::DataError(file, line) naming the
// bad key, and for an inconsistent frame (a box on an occluded frame, say).
FrameAnnotation ParseFrameFields(const std::vector<std::string>& words,
                                 const std::filesystem::path& file,
                                 int line);

// Everything an annotation file holds.
struct AnnotationFile {
  AnnotationTrack track{0};
  std::vector<ReviewFlag> flags;  // in the file's order
};

// The whole file as text, and back. `file` only names the source in errors.
// A flag line that is malformed, names a frame outside the track or a kind
// or status this build does not know, throws tracking::DataError(file, line).
std::string FormatAnnotation(const AnnotationTrack& track,
                             const std::vector<ReviewFlag>& flags = {});
AnnotationFile ParseAnnotationFile(const std::string& text,
                                   const std::filesystem::path& file);
// The track alone (the flags are still checked).
AnnotationTrack ParseAnnotation(const std::string& text,
                                const std::filesystem::path& file);

// Reads an annotation file; throws tracking::DataError naming the file and
// line when it is missing, truncated or malformed.
AnnotationFile ReadAnnotationFile(const std::filesystem::path& file);
AnnotationTrack ReadAnnotation(const std::filesystem::path& file);
// Writes atomically (temporary file in the same folder, flushed to disk,
// renamed over `file`, folder flushed), so that a crash leaves either the old
// or the new file, never a mix. Throws tracking::DataError when it cannot.
void WriteAnnotation(const std::filesystem::path& file,
                     const AnnotationTrack& track,
                     const std::vector<ReviewFlag>& flags = {});

// Flushes a folder's entries (a rename or a new file in it) to disk; a
// failure is only logged, since the data itself is already on disk.
void SyncFolder(const std::filesystem::path& folder);

}  // namespace rgbd::annotation
