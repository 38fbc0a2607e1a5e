#include "tracking/core/shard.h"

#include <algorithm>

#include "tracking/core/text_io.h"

namespace rgbd::tracking {

bool Shard::Check() const { return count >= 1 && index >= 0 && index < count; }

std::optional<Shard> ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const std::string i_text = Trim(text.substr(0, slash));
  const std::string n_text = Trim(text.substr(slash + 1));
  const auto all_digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 9 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (!all_digits(i_text) || !all_digits(n_text)) return std::nullopt;
  const int i = std::stoi(i_text);
  const int n = std::stoi(n_text);
  if (n < 1 || i < 1 || i > n) return std::nullopt;
  return Shard{i - 1, n};
}

std::string ToString(const Shard& shard) {
  return std::to_string(shard.index + 1) + "/" + std::to_string(shard.count);
}

}  // namespace rgbd::tracking
