#include "tracking/core/text_io.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "tracking/core/data_error.h"
#include "tracking/core/logging.h"

namespace rgbd::tracking {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

bool IsBlank(const std::string& line) {
  for (char c : line) {
    if (!IsSpace(c)) return false;
  }
  return true;
}

// strerror is not thread-safe; the category's message is.
std::string ErrnoText() { return std::generic_category().message(errno); }

std::string FieldName(const std::vector<std::string>& names, std::size_t i) {
  if (i < names.size()) return names[i];
  return "field " + std::to_string(i + 1);
}

// Writes all of `contents` to the open descriptor and flushes it to disk.
bool WriteAllAndSync(int fd, const std::string& contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return ::fsync(fd) == 0;
}

}  // namespace

bool IsFile(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

bool IsFolder(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec);
}

std::string NotAFileProblem(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status link = std::filesystem::symlink_status(path, ec);
  if (ec || link.type() == std::filesystem::file_type::not_found) return "";
  const std::filesystem::file_status target = std::filesystem::status(path, ec);
  if (ec) {
    if (ec == std::errc::too_many_symbolic_link_levels) {
      return "is a symlink loop (or a chain of symlinks too long to follow)";
    }
    if (link.type() == std::filesystem::file_type::symlink &&
        ec == std::errc::no_such_file_or_directory) {
      return "is a symlink to nothing (dangling)";
    }
    return "cannot be examined: " + ec.message();
  }
  switch (target.type()) {
    case std::filesystem::file_type::regular: return "";
    case std::filesystem::file_type::directory: return "is a folder, not a file";
    case std::filesystem::file_type::fifo: return "is a FIFO (named pipe), not a regular file";
    case std::filesystem::file_type::socket: return "is a socket, not a regular file";
    case std::filesystem::file_type::block:
    case std::filesystem::file_type::character: return "is a device, not a regular file";
    default: return "is not a regular file";
  }
}

void RequireFileIfPresent(const std::filesystem::path& path) {
  if (const std::string problem = NotAFileProblem(path); !problem.empty()) {
    throw DataError(path.string(), problem + "; refused");
  }
}

namespace {

// The path's components without the empty one a trailing '/' gives.
std::vector<std::filesystem::path> Components(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> parts;
  for (const std::filesystem::path& part : path) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

}  // namespace

bool IsInsideFolder(const std::filesystem::path& path,
                    const std::filesystem::path& folder) {
  std::error_code ec;
  const std::filesystem::path real_path = std::filesystem::weakly_canonical(path, ec);
  if (ec) return false;
  // The folder of a list file given as "rgb.txt" is "".
  const std::filesystem::path real_folder =
      std::filesystem::weakly_canonical(folder.empty() ? "." : folder, ec);
  if (ec) return false;
  const auto inner = Components(real_path);
  const auto outer = Components(real_folder);
  return inner.size() >= outer.size() &&
         std::equal(outer.begin(), outer.end(), inner.begin());
}

std::filesystem::path ResolveInFolder(const std::filesystem::path& dir,
                                      const std::string& name,
                                      const std::filesystem::path& list,
                                      int line) {
  const std::filesystem::path relative(name);
  if (relative.is_absolute() || relative.has_root_name() ||
      name.find('\0') != std::string::npos) {
    throw DataError(list.string(),
                    line,
                    "\"" + Excerpt(name) +
                        "\" is not a path inside the sequence folder (absolute paths "
                        "are refused)");
  }
  const std::filesystem::path file = dir / relative;
  if (!IsInsideFolder(file, dir)) {
    throw DataError(list.string(),
                    line,
                    "\"" + Excerpt(name) + "\" lands outside the sequence folder " +
                        dir.string() + " (through \"..\" or a symlink); refused");
  }
  return file;
}

FolderResolver::FolderResolver(std::filesystem::path dir) : dir_(std::move(dir)) {}

std::filesystem::path FolderResolver::Resolve(const std::string& name,
                                              const std::filesystem::path& list,
                                              int line) {
  const std::filesystem::path relative(name);
  bool simple = !relative.is_absolute() && !relative.has_root_name() &&
                name.find('\0') == std::string::npos;
  for (const auto& part : relative) simple = simple && part != "..";
  if (!simple) return ResolveInFolder(dir_, name, list, line);
  const std::filesystem::path file = dir_ / relative;
  const std::string parent = relative.parent_path().string();
  auto known = parent_inside_.find(parent);
  if (known == parent_inside_.end()) {
    known = parent_inside_.emplace(parent, IsInsideFolder(dir_ / parent, dir_)).first;
  }
  std::error_code ec;
  // Inside a folder that resolves inside dir_, only the name itself can
  // lead out, as a symlink.
  if (!known->second || std::filesystem::is_symlink(file, ec)) {
    return ResolveInFolder(dir_, name, list, line);
  }
  return file;
}

bool IsPlainName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of(std::string("/\\\0", 3)) == std::string::npos;
}

std::string ReadTextFile(const std::filesystem::path& file) {
  // An ifstream opens a folder and reads it as empty.
  // A FIFO would block the open, a device (/dev/zero) be read forever.
  if (const std::string problem = NotAFileProblem(file); !problem.empty()) {
    throw DataError(file.string(), problem);
  }
  std::error_code ec;
  if (!IsFile(file)) throw DataError(file.string(), "file not found");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw DataError(file.string(), "cannot read file: " + ec.message());
  if (size > kMaxTextFileBytes) {
    throw DataError(file.string(),
                    std::to_string(size >> 20) + " MB, more than the " +
                        std::to_string(kMaxTextFileBytes >> 20) +
                        " MB a text file of a sequence may have; refused");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DataError(file.string(), "cannot open file: " + ErrnoText());
  // Stop once past the limit, in case the file grew since its size was read.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof(chunk)), in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxTextFileBytes) {
      throw DataError(file.string(), "grew past " + std::to_string(kMaxTextFileBytes >> 20) +
                                         " MB while being read; refused");
    }
  }
  if (in.bad()) throw DataError(file.string(), "cannot read file: " + ErrnoText());
  return text;
}

void StripByteOrderMark(std::string& text) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
}

std::vector<std::string> ReadLines(const std::filesystem::path& file) {
  std::string text = ReadTextFile(file);
  StripByteOrderMark(text);
  const std::size_t count =
      static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) +
      (!text.empty() && text.back() != '\n' ? 1 : 0);
  if (count > kMaxTextLines) {
    throw DataError(file.string(), "more than " + std::to_string(kMaxTextLines) +
                                       " lines; refused");
  }

  std::vector<std::string> lines;
  lines.reserve(count);
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

std::vector<std::string> ReadFrameLines(const std::filesystem::path& file) {
  std::vector<std::string> lines = ReadLines(file);
  while (!lines.empty() && IsBlank(lines.back())) lines.pop_back();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (IsBlank(lines[i])) {
      throw DataError(file.string(),
                      static_cast<int>(i + 1),
                      "empty line (each line is one frame; use NaN for a frame "
                      "without a box)");
    }
  }
  return lines;
}

std::vector<NumberedLine> DataLines(std::vector<std::string> lines) {
  std::vector<NumberedLine> data;
  data.reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string text = Trim(lines[i]);
    std::string().swap(lines[i]);  // one copy of the file's lines at a time
    if (text.empty() || text[0] == '#') continue;
    data.push_back({static_cast<int>(i + 1), std::move(text)});
  }
  return data;
}

std::vector<NumberedLine> ReadDataLines(const std::filesystem::path& file) {
  return DataLines(ReadLines(file));
}

std::string ToLower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string Excerpt(const std::string& text, std::size_t max_chars) {
  if (text.size() <= max_chars) return text;
  std::size_t end = max_chars;
  // Back up to the first byte of a UTF-8 character (continuations are 10xxxxxx).
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end) + "...";
}

std::string Trim(const std::string& text) {
  std::size_t begin = 0;
  std::size_t end = text.size();
  while (begin < end && IsSpace(text[begin])) ++begin;
  while (end > begin && IsSpace(text[end - 1])) --end;
  return text.substr(begin, end - begin);
}

std::vector<std::string> SplitFields(const std::string& line, char separator) {
  std::vector<std::string> fields;
  if (IsBlank(line)) return fields;
  if (separator == ' ') {
    std::istringstream in(line);
    std::string field;
    while (in >> field) fields.push_back(field);
    return fields;
  }
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(separator, start);
    fields.push_back(Trim(line.substr(start, end - start)));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return fields;
}

double ParseNumber(const std::string& text,
                   const std::filesystem::path& file,
                   int line,
                   const char* field_name) {
  // from_chars is locale-independent; it rejects a leading '+', which
  // hand-edited files do contain.
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value);
  const bool parsed = result.ec == std::errc() && result.ptr == end && begin != end;
  if (!parsed || std::isinf(value)) {
    throw DataError(file.string(),
                    line,
                    std::string(field_name) + " is not a number: \"" + Excerpt(text) + "\"");
  }
  return value;
}

std::vector<double> ParseNumberRow(const std::string& line,
                                   const std::filesystem::path& file,
                                   int line_number,
                                   std::size_t min_fields,
                                   std::size_t max_fields,
                                   const std::vector<std::string>& names) {
  const char separator = line.find(',') != std::string::npos ? ',' : ' ';
  const std::vector<std::string> fields = SplitFields(line, separator);
  if (fields.size() < min_fields || fields.size() > max_fields) {
    const std::string expected =
        min_fields == max_fields ? std::to_string(min_fields)
        // "no upper limit" (VOT polygons) is SIZE_MAX, not a count to print.
        : max_fields == std::numeric_limits<std::size_t>::max()
            ? "at least " + std::to_string(min_fields)
            : std::to_string(min_fields) + " to " + std::to_string(max_fields);
    throw DataError(file.string(),
                    line_number,
                    "expected " + expected + " fields, found " +
                        std::to_string(fields.size()) + ": \"" + Excerpt(line) + "\"");
  }
  std::vector<double> values;
  values.reserve(fields.size());
  for (std::size_t i = 0; i < fields.size(); ++i) {
    values.push_back(
        ParseNumber(fields[i], file, line_number, FieldName(names, i).c_str()));
  }
  return values;
}

MaybeBox BoxFromXywh(const double* xywh, const std::filesystem::path& file, int line) {
  int nans = 0;
  for (int i = 0; i < 4; ++i) nans += std::isnan(xywh[i]) ? 1 : 0;
  if (nans == 4) return std::nullopt;
  if (nans > 0) {
    throw DataError(
        file.string(), line, "a box is either all NaN (no target) or all numbers");
  }
  if (!(xywh[2] > 0.0 && xywh[3] > 0.0)) {
    throw DataError(file.string(), line,
                    "a box needs a positive width and height, not " + FormatNumber(xywh[2]) +
                        " x " + FormatNumber(xywh[3]));
  }
  for (int i = 0; i < 4; ++i) {
    if (std::fabs(xywh[i]) > kMaxBoxCoordinate) {
      throw DataError(file.string(), line,
                      "a box coordinate of " + FormatNumber(xywh[i]) +
                          " pixels is beyond any image (at most " +
                          FormatNumber(kMaxBoxCoordinate) + ")");
    }
  }
  return Box{xywh[0], xywh[1], xywh[2], xywh[3]};
}

bool IsZeroBoxRow(const double* four, const std::filesystem::path& file, int line,
                  int* zero_rows) {
  if (four[0] != 0.0 || four[1] != 0.0 || four[2] != 0.0 || four[3] != 0.0) return false;
  if ((*zero_rows)++ == 0) {
    LogWarning(file.string() + ":" + std::to_string(line) +
               ": an all-zero box is read as no box (and so on every such line)");
  }
  return true;
}

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "NaN";
  if (value == std::floor(value) && std::fabs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string FormatDoubles(const char* format, double a, double b, double c) {
  char text[256];
  std::snprintf(text, sizeof(text), format, a, b, c);
  return text;
}

std::string JoinNumbers(std::initializer_list<double> values) {
  std::string line;
  for (double v : values) {
    if (!line.empty()) line += ',';
    line += FormatNumber(v);
  }
  return line;
}

void RequireFiniteBox(const Box& box, const char* writer) {
  if (!(std::isfinite(box.x) && std::isfinite(box.y) && std::isfinite(box.w) &&
        std::isfinite(box.h))) {
    throw std::invalid_argument(std::string(writer) +
                                ": a box is not finite: " + ToString(MaybeBox(box)));
  }
}

void WriteFileAtomically(const std::filesystem::path& file, const std::string& contents) {
  // A unique temporary name beside the target, so that the rename stays on
  // one file system and concurrent writers never share a temporary file.
  static std::atomic<unsigned> counter{0};
  std::filesystem::path temp = file;
  temp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);

  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw DataError(file.string(), "cannot write file: " + ErrnoText());
  const bool written = WriteAllAndSync(fd, contents);
  const std::string write_error = written ? "" : ErrnoText();
  const bool closed = ::close(fd) == 0;
  std::error_code ec;
  if (!written || !closed) {
    std::filesystem::remove(temp, ec);
    throw DataError(file.string(),
                    "cannot write file: " + (written ? ErrnoText() : write_error));
  }
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    const std::string rename_error = ec.message();
    std::filesystem::remove(temp, ec);
    throw DataError(file.string(), "cannot replace file: " + rename_error);
  }
  // The rename is durable once the folder's entry is on disk. Best effort:
  // the new contents are already in place, and some file systems refuse to
  // sync a folder.
  std::filesystem::path folder = file.parent_path();
  if (folder.empty()) folder = ".";
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace rgbd::tracking
