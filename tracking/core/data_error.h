#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace rgbd::tracking {

// `text` as it can be shown on a terminal, in a dialog or a log: control
// bytes but newlines, NUL and bytes that are not UTF-8 as \xNN (\r and \t by
// name), at most `limit` bytes with the rest counted. DataError's messages
// and the log's lines go through it.
std::string Printable(const std::string& text, std::size_t limit);

// Bad input data: a file that is missing, truncated or malformed. The message
// always names the file, and the 1-based line for text files, so that a user
// can find and fix the problem. Readers throw it; commands and the GUI catch it
// and show what() to the user. What a message quotes from a file is shown
// printable: control bytes but newlines, NUL and bytes that are not UTF-8 as
// \xNN (\r, \t by name), the message cut at 1,200 bytes and the file's name
// at 400.
class DataError : public std::runtime_error {
 public:
  // `line` is 0 when the problem is not tied to one line of a text file.
  DataError(std::string file, int line, const std::string& message);
  DataError(std::string file, const std::string& message)
      : DataError(std::move(file), 0, message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  // The message without the "file:line: " prefix.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace rgbd::tracking
