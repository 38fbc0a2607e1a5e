#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace rgbd::tracking {

// The deepest nesting of arrays and objects accepted in a user's JSON file.
// The project's own files nest 4 deep at most; a hostile one nested 100,000
// deep would overflow the stack of whatever walks it recursively.
constexpr int kMaxJsonDepth = 64;
// A parsed value takes 16 to ~60 bytes, whatever its text's length ("0,"):
// 8 million values stay under ~0.5 GB; frames.json of a million frames has 4
// million, the eval report of 1,000 sequences and 10 trackers with frames 4.5.
constexpr std::size_t kMaxJsonValues = 8'000'000;

// Parses the JSON `text` of `file` (frames.json, manifest.json, eval reports,
// params.json, ...). Throws DataError(file, line) when it is not valid JSON or
// nests deeper than kMaxJsonDepth or holds more than kMaxJsonValues values;
// the message quotes at most a short excerpt.
nlohmann::ordered_json ParseJsonText(const std::string& text,
                                     const std::filesystem::path& file);

// ReadTextFile(file) (its limits, without a byte order mark) parsed with
// ParseJsonText.
nlohmann::ordered_json ReadJsonFile(const std::filesystem::path& file);

// The value for an error message, bounded and without recursion: a scalar as
// JSON text cut to a short excerpt, an array or object by its type and size
// ("an array of 3 entries"). Never value.dump() of a user's value.
std::string DescribeJson(const nlohmann::ordered_json& value);

}  // namespace rgbd::tracking
