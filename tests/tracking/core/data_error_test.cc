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
