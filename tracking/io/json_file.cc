#include "tracking/io/json_file.h"

#include <algorithm>

#include "tracking/core/data_error.h"
#include "tracking/core/text_io.h"

namespace rgbd::tracking {
namespace {

using nlohmann::ordered_json;

int LineAt(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(
                 text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
}

// A scan of brackets outside strings, before the parser sees the text: cheap,
// and it names the line where the nesting goes too deep or the values become
// too many.
void CheckShape(const std::string& text, const std::filesystem::path& file) {
  int depth = 0;
  std::size_t values = 1;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == ',' || c == '[' || c == '{') {
      if (++values > kMaxJsonValues) {
        throw DataError(file.string(),
                        LineAt(text, i),
                        "more than " + std::to_string(kMaxJsonValues) +
                            " JSON values; refused");
      }
      if (c != ',' && ++depth > kMaxJsonDepth) {
        throw DataError(file.string(),
                        LineAt(text, i),
                        "invalid JSON: arrays and objects nested deeper than " +
                            std::to_string(kMaxJsonDepth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

ordered_json ParseJsonText(const std::string& text, const std::filesystem::path& file) {
  CheckShape(text, file);
  try {
    return ordered_json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message ends with the token last read, which can be a whole
    // multi-megabyte string.
    throw DataError(
        file.string(), LineAt(text, e.byte), "invalid JSON: " + Excerpt(e.what(), 200));
  } catch (const nlohmann::json::exception& e) {
    throw DataError(file.string(), "invalid JSON: " + Excerpt(e.what(), 200));
  }
}

ordered_json ReadJsonFile(const std::filesystem::path& file) {
  std::string text = ReadTextFile(file);
  StripByteOrderMark(text);
  return ParseJsonText(text, file);
}

std::string DescribeJson(const ordered_json& value) {
  const auto count = [&](const char* one, const char* many) {
    return std::to_string(value.size()) + " " + (value.size() == 1 ? one : many);
  };
  if (value.is_array()) return "an array of " + count("entry", "entries");
  if (value.is_object()) return "an object of " + count("key", "keys");
  if (value.is_string()) {
    // Cut before dumping, so that a huge string is not copied whole.
    return ordered_json(Excerpt(value.get_ref<const std::string&>())).dump(
        -1, ' ', false, ordered_json::error_handler_t::replace);
  }
  if (value.is_binary()) return "binary data";
  return value.dump();
}

}  // namespace rgbd::tracking
