#include "tracking/core/data_error.h"

#include <string>

#include <gtest/gtest.h>

namespace rgbd::tracking {
namespace {

TEST(DataErrorTest, MessageNamesFileAndLine) {
  const DataError error("/data/seq/seq.txt", 12, "expected 4 fields");
  EXPECT_STREQ(error.what(), "/data/seq/seq.txt:12: expected 4 fields");
  EXPECT_EQ(error.file(), "/data/seq/seq.txt");
  EXPECT_EQ(error.line(), 12);
  EXPECT_EQ(error.message(), "expected 4 fields");
}

// A hostile file's bytes quoted in a message: a NUL must not cut it, binary
// (an escape sequence) not reach the terminal, a 1 MB field not fill it;
// UTF-8 stays as it is.
TEST(DataErrorTest, QuotedBytesArePrintableAndBounded) {
  const DataError nul("a.txt", 2, std::string("\"rgb/\0x\" is not a file", 22));
  EXPECT_STREQ(nul.what(), "a.txt:2: \"rgb/\\x00x\" is not a file");
  // Newlines stay: messages list files on lines of their own.
  const DataError lines("r", "2 results files not found:\n  r/a.txt\n  r/b.txt\r");
  EXPECT_EQ(lines.message(), "2 results files not found:\n  r/a.txt\n  r/b.txt\\r");
  const DataError binary("b.csv", 1, "\"\x1B[2J\xFF\xFE\" is not a name");
  EXPECT_STREQ(binary.what(), "b.csv:1: \"\\x1B[2J\\xFF\\xFE\" is not a name");
  const DataError utf8("é.txt", 1, "\"Zürich 東京\" is not a number");
  EXPECT_STREQ(utf8.what(), "é.txt:1: \"Zürich 東京\" is not a number");
  const DataError huge("q.csv", 3, "\"" + std::string(1 << 20, 'a') + "\" is not a name");
  EXPECT_LT(std::string(huge.what()).size(), 1300u);
  EXPECT_NE(std::string(huge.what()).find("... (1047392 more bytes)"), std::string::npos)
      << std::string(huge.what()).substr(1190);
  const DataError long_file(std::string(10000, 'd') + "/x.txt", "bad");
  EXPECT_LT(std::string(long_file.what()).size(), 500u);
  EXPECT_EQ(long_file.file().size(), 10006u);  // the name itself is kept
}

TEST(DataErrorTest, WithoutLineThereIsNoLineNumber) {
  const DataError error("/data/seq/frames.json", "missing key \"K\"");
  EXPECT_STREQ(error.what(), "/data/seq/frames.json: missing key \"K\"");
  EXPECT_EQ(error.line(), 0);
}

TEST(DataErrorTest, IsARuntimeError) {
  try {
    throw DataError("a.png", "truncated");
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "a.png: truncated");
    return;
  }
  ADD_FAILURE() << "not caught as std::runtime_error";
}

}  // namespace
}  // namespace rgbd::tracking
