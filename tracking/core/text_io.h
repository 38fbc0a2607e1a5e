#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "tracking/core/box.h"

namespace rgbd::tracking {

// Small helpers shared by the text-format readers and writers. Numbers are
// parsed and printed independently of the C locale (the GUI sets it from the
// environment, and "1,5" must never be read for 1.5).

// The limits of every text file a sequence, dataset or results folder names
// (lists, ground truth, JSON, annotations, journals): a text file is refused
// when larger than kMaxTextFileBytes or, read as lines, when it has more than
// kMaxTextLines; a bigger one is not data of this tool but a file meant to
// exhaust memory. What a reader keeps of a file is a few times its size (the
// text, its lines, ~32 bytes of bookkeeping a line however short, the parsed
// rows): 64 MB and a million lines keep every command under ~0.5 GB, where
// a 200 MB manifest took 2.3 GB. A million lines are 9 hours of 30 Hz
// frames; the biggest file this tool writes for 100 sequences is 0.4 MB.
inline constexpr std::uintmax_t kMaxTextFileBytes = 64u << 20;
inline constexpr std::size_t kMaxTextLines = 1'000'000;

// The bytes of a text file as they are. Throws DataError naming the file when
// it is missing, a folder, not a regular file (a FIFO would block, a device
// like /dev/zero never end), larger than kMaxTextFileBytes or unreadable.
std::string ReadTextFile(const std::filesystem::path& file);

// Removes a UTF-8 byte order mark from the start of `text`, if there is one
// (Windows editors write it; no reader of this tool wants it).
void StripByteOrderMark(std::string& text);

// The lines of a text file, without line terminators ("\r\n" too) and without
// a UTF-8 byte order mark. Throws DataError as ReadTextFile does, and when
// there are more than kMaxTextLines.
std::vector<std::string> ReadLines(const std::filesystem::path& file);

// The lines of a per-frame file (ground truth, results, tags), where line i is
// frame i: blank lines at the end are dropped; a blank line before the last
// data line throws DataError(file, line), because it would shift every frame
// after it.
std::vector<std::string> ReadFrameLines(const std::filesystem::path& file);

// A line of a list or settings file with its 1-based number.
struct NumberedLine {
  int number = 0;
  std::string text;  // trimmed
};

// The lines of a list or key=value file (TUM lists, VOT `sequence`, camera
// files), trimmed, with blank lines and '#' comments left out.
std::vector<NumberedLine> ReadDataLines(const std::filesystem::path& file);
// The same for lines already read (ReadLines' result, consumed).
std::vector<NumberedLine> DataLines(std::vector<std::string> lines);

// Splits `line` at `separator` (or at runs of whitespace when separator is
// ' '), trimming spaces around each field. A blank line has no fields.
std::vector<std::string> SplitFields(const std::string& line, char separator);

// Parses a number, accepting "NaN"/"nan"; throws DataError(file, line) with
// a message naming the field when `text` is not a finite number or NaN.
double ParseNumber(const std::string& text,
                   const std::filesystem::path& file,
                   int line,
                   const char* field_name);

// Parses one line of numbers separated by commas, or by whitespace when the
// line has no comma. `names` names the fields in messages ("x", "y", ...);
// fields beyond it are called "field N". Throws DataError(file, line) when the
// count is outside [min_fields, max_fields] or a field is not a number.
std::vector<double> ParseNumberRow(const std::string& line,
                                   const std::filesystem::path& file,
                                   int line_number,
                                   std::size_t min_fields,
                                   std::size_t max_fields,
                                   const std::vector<std::string>& names = {});

// No image is this many pixels across: a box coordinate beyond it is
// garbage (and its area would overflow what the metrics compute).
inline constexpr double kMaxBoxCoordinate = 1e5;

// x, y, w, h as read from a box line: none when all four are NaN. Throws
// DataError(file, line) when only some are NaN, when the width or height is
// not positive, or when a coordinate's magnitude exceeds kMaxBoxCoordinate.
MaybeBox BoxFromXywh(const double* xywh, const std::filesystem::path& file, int line);

// Whether a box row's four numbers are all zero, which some trackers and
// some VOT long-term sets write for "no box"; the first such row of a file
// (counted in *zero_rows, 0 at the file's start) logs a warning naming the
// file and line.
bool IsZeroBoxRow(const double* four, const std::filesystem::path& file, int line,
                  int* zero_rows);

// A number for a text file: integers without a decimal point, "NaN" for NaN,
// otherwise the shortest text that reads back as the same double.
std::string FormatNumber(double value);

// `format` (printf's, with up to three double conversions) applied to a,
// b, c, for messages and reports: FormatDoubles("%.1f of %.0f", 2.5, 7).
// The text stops at 255 characters.
std::string FormatDoubles(const char* format, double a, double b = 0.0, double c = 0.0);

// FormatNumber of each value, separated by commas: "12,7.5,NaN".
std::string JoinNumbers(std::initializer_list<double> values);

// Writers refuse boxes with an infinite or NaN coordinate: that is a bug in
// the caller (a missing box is std::nullopt), not bad input. Throws
// std::invalid_argument naming `writer`.
void RequireFiniteBox(const Box& box, const char* writer);

std::string Trim(const std::string& text);

// `text` for a message: whole when at most `max_chars` long, otherwise its
// first `max_chars` bytes (not cutting a UTF-8 character) and "...", so that
// a 20 MB line from a hostile file is not echoed whole.
std::string Excerpt(const std::string& text, std::size_t max_chars = 80);
// ASCII lower case (names, extensions, keys).
std::string ToLower(std::string text);

// Whether `path` is a regular file / a folder; false on any error, since the
// readers only use these to choose what to read.
bool IsFile(const std::filesystem::path& path);
bool IsFolder(const std::filesystem::path& path);

// What keeps `path` from being read as a file, for a message ("is a FIFO,
// not a regular file"): a folder, FIFO, device or socket, a symlink loop or
// a dangling symlink. Empty when it is a regular file or nothing is there.
std::string NotAFileProblem(const std::filesystem::path& path);

// Throws DataError(path, NotAFileProblem + "; refused") when something is at
// `path` but cannot be read as a file: a file a format looks for (frames.json,
// a manifest) must not be passed over as if it were missing.
void RequireFileIfPresent(const std::filesystem::path& path);

// Whether `path`, with every symlink resolved, lies inside `folder` (also
// resolved); a path that does not exist yet is resolved as far as it exists.
// False on any error.
bool IsInsideFolder(const std::filesystem::path& path,
                    const std::filesystem::path& folder);

// dir / name for a file name read from a sequence's own files (a TUM list, a
// VOT channel pattern). Sequences come from the internet, so a name must not
// make a reader open anything outside the sequence: throws DataError(list,
// line) when `name` is absolute or lands outside `dir` once ".." and symlinks
// are resolved.
std::filesystem::path ResolveInFolder(const std::filesystem::path& dir,
                                      const std::string& name,
                                      const std::filesystem::path& list,
                                      int line);

// ResolveInFolder for the many names of one list (a TUM list of thousands of
// frames), at a fraction of its cost: the folder and each subfolder named
// are resolved once, and a name then costs one lstat unless it holds ".." or
// is a symlink, which are resolved in full. Same results and errors.
class FolderResolver {
 public:
  explicit FolderResolver(std::filesystem::path dir);
  std::filesystem::path Resolve(const std::string& name,
                                const std::filesystem::path& list,
                                int line);

 private:
  std::filesystem::path dir_;
  std::map<std::string, bool> parent_inside_;  // subfolder (as named) -> inside dir_
};

// Whether `name` can be used as one component of a path that is written or
// read (a sequence name from a manifest): not empty, not "." or "..", no '/',
// '\\' or NUL.
bool IsPlainName(const std::string& name);

// Writes `contents` to `file` atomically: a temporary file in the same
// folder, flushed to disk, then a rename, so that a crash never leaves a
// half-written file. Throws DataError when it cannot write.
void WriteFileAtomically(const std::filesystem::path& file, const std::string& contents);

}  // namespace rgbd::tracking
