#include "tracking/core/data_error.h"

#include <cstddef>
#include <utility>

namespace rgbd::tracking {
namespace {

// The length of the valid UTF-8 sequence at text[i], 0 when there is none.
std::size_t Utf8Length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  const std::size_t n = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
  if (n == 0 || c >= 0xF5 || i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  return n;
}


constexpr std::size_t kMaxShownFile = 400;
constexpr std::size_t kMaxShownMessage = 1200;

std::string Format(const std::string& file, int line, const std::string& message) {
  std::string out = Printable(file, kMaxShownFile);
  if (line > 0) out += ":" + std::to_string(line);
  out += ": " + message;
  return out;
}

}  // namespace

// (data_error.h) `text` as it can be shown on a terminal or in a dialog: control bytes, NUL
// and bytes that are not UTF-8 as \xNN (\r and \t by name; newlines are
// kept, as messages list files on lines of their own), at most `limit` bytes
// with the rest counted. Messages quote what a file holds, and a hostile file
// may hold anything: a NUL would cut the message short, an escape sequence
// drive the terminal, a 1 MB field fill the screen.
std::string Printable(const std::string& text, std::size_t limit) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && out.size() < limit; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += '\n';  // messages list files on lines of their own
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (const std::size_t n = c >= 0x80 ? Utf8Length(text, i) : 0; n > 0) {
      out.append(text, i, n);
      i += n - 1;
    } else {
      static const char kHex[] = "0123456789ABCDEF";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size() - i) + " more bytes)";
  return out;
}

DataError::DataError(std::string file, int line, const std::string& message)
    : std::runtime_error(Format(file, line, Printable(message, kMaxShownMessage))),
      file_(std::move(file)),
      line_(line),
      message_(Printable(message, kMaxShownMessage)) {}

}  // namespace rgbd::tracking
