#include "tracking/io/json_file.h"

#include <string>

#include <gtest/gtest.h>

#include "tests/test_support.h"
#include "tests/tracking/io/io_fixtures.h"

namespace rgbd::tracking {
namespace {

using nlohmann::ordered_json;
using ::rgbd::test::TempDir;
using ::rgbd::test::WriteFile;
using testing::DataErrorOf;

std::string Nested(int depth, const std::string& inner = "1") {
  return std::string(static_cast<std::size_t>(depth), '[') + inner +
         std::string(static_cast<std::size_t>(depth), ']');
}

TEST(JsonFileTest, ParsesNestingUpToTheLimit) {
  TempDir dir;
  const ordered_json doc = ParseJsonText(Nested(kMaxJsonDepth), dir / "a.json");
  EXPECT_TRUE(doc.is_array());
}

TEST(JsonFileTest, RefusesDeepNestingNamingFileAndLine) {
  TempDir dir;
  WriteFile(dir / "deep.json", "{\n\"length\": " + Nested(100000) + "}\n");
  const std::string message = DataErrorOf([&] { ReadJsonFile(dir / "deep.json"); });
  EXPECT_NE(message.find("deep.json:2: invalid JSON: arrays and objects nested deeper"),
            std::string::npos)
      << message.substr(0, 300);
}

// "0," is two bytes of text but 16 bytes parsed, "{}," 3 bytes and ~60: a
// count of values bounds the parser's memory whatever the text's size.
TEST(JsonFileTest, RefusesMoreValuesThanTheLimit) {
  TempDir dir;
  std::string at_limit = "[0";
  for (std::size_t i = 1; i < kMaxJsonValues - 1; ++i) at_limit += ",0";
  EXPECT_EQ(ParseJsonText(at_limit + "]", dir / "a.json").size(), kMaxJsonValues - 1);
  WriteFile(dir / "many.json", "{\n\"a\": " + at_limit + ",0,0]}\n");
  const std::string message = DataErrorOf([&] { ReadJsonFile(dir / "many.json"); });
  EXPECT_NE(message.find("many.json:2: more than 8000000 JSON values"), std::string::npos)
      << message.substr(0, 300);
  // Commas inside strings are text, not values.
  EXPECT_TRUE(ParseJsonText("[\"" + std::string(kMaxJsonValues + 1, ',') + "\"]",
                            dir / "b.json").is_array());
}

TEST(JsonFileTest, BracketsInsideStringsDoNotCount) {
  TempDir dir;
  const std::string text =
      "{\"a\": \"" + std::string(1000, '[') + "\\\"" + std::string(1000, '{') + "\"}";
  EXPECT_TRUE(ParseJsonText(text, dir / "a.json").is_object());
}

TEST(JsonFileTest, SyntaxErrorsGiveTheLineAndAShortMessage) {
  TempDir dir;
  // An unterminated 1 MB string: nlohmann's message would quote all of it.
  const std::string text = "{\n\"a\": 1,\n\"b\": \"" + std::string(1 << 20, 'x');
  const std::string message = DataErrorOf([&] { ParseJsonText(text, dir / "b.json"); });
  EXPECT_NE(message.find("b.json:3: invalid JSON"), std::string::npos) << message;
  EXPECT_LT(message.size(), 400u);
}

TEST(JsonFileTest, DescribeIsBoundedAndNotRecursive) {
  // Built in code, past the parser's limit: a value from elsewhere may be deep.
  ordered_json deep = 1;
  for (int i = 0; i < 100000; ++i) deep = ordered_json::array({std::move(deep)});
  EXPECT_EQ(DescribeJson(deep), "an array of 1 entry");
  EXPECT_EQ(DescribeJson(ordered_json::object({{"a", 1}, {"b", 2}})),
            "an object of 2 keys");
  EXPECT_EQ(DescribeJson("33338"), "\"33338\"");
  EXPECT_EQ(DescribeJson(1.5), "1.5");
  EXPECT_EQ(DescribeJson(nullptr), "null");
  EXPECT_LT(DescribeJson(std::string(1 << 20, 'x')).size(), 100u);
}

}  // namespace
}  // namespace rgbd::tracking
