#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "tracking/core/rgbd_frame.h"
#include "tracking/io/frame_cache.h"
#include "tracking/io/sequence_info.h"

namespace rgbd::tracking {

// An opened RGBD sequence: its metadata plus lazy, cached frame access.
class Sequence {
 public:
  // Reads the metadata (see ReadSequenceInfo); frames are read on demand.
  // Throws DataError for a folder that is not a readable sequence.
  static std::unique_ptr<Sequence> Open(const std::filesystem::path& dir,
                                        const FrameCacheOptions& cache = {});
  explicit Sequence(SequenceInfo info, const FrameCacheOptions& cache = {});
  // The cache's loader refers to this object.
  Sequence(const Sequence&) = delete;
  Sequence& operator=(const Sequence&) = delete;

  int Length() const { return info_.Length(); }
  const std::string& Name() const { return info_.name; }
  const Intrinsics& Camera() const { return info_.camera; }
  const SequenceInfo& Info() const { return info_; }

  // Frame `index` (0-based). Throws DataError for a bad file and
  // std::out_of_range for a bad index.
  std::shared_ptr<const RgbdFrame> Frame(int index) { return cache_.Get(index); }

  FrameCache& Cache() { return cache_; }

 private:
  SequenceInfo info_;
  FrameCache cache_;
};

}  // namespace rgbd::tracking
