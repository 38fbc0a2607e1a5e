#pragma once

#include <optional>
#include <string>

namespace rgbd::tracking {

// One of N parts of a dataset, for batch work split over processes or
// machines (`track --shard`, `eval --shard`): sequence i (0-based, in
// manifest order) belongs to shard i % count, so that shards get similar
// work.
struct Shard {
  // 0-based here; 1-based in text ("2/4" is index 1).
  int index = 0;
  int count = 1;

  bool Contains(int sequence_index) const { return sequence_index % count == index; }
  // 0 <= index < count.
  bool Check() const;
};

// "i/N" with 1 <= i <= N, 1-based like Slurm array task ids and GNU
// parallel's {#}; none when malformed.
std::optional<Shard> ParseShard(const std::string& text);
std::string ToString(const Shard& shard);

}  // namespace rgbd::tracking
