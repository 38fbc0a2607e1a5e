#include "tracking/io/sequence.h"

#include <stdexcept>
#include <utility>

#include "tracking/io/frame_loader.h"

namespace rgbd::tracking {

std::unique_ptr<Sequence> Sequence::Open(const std::filesystem::path& dir,
                                         const FrameCacheOptions& cache) {
  return std::make_unique<Sequence>(ReadSequenceInfo(dir), cache);
}

// info_ is declared before cache_, so it exists when the cache's loader runs;
// Sequence can be neither copied nor moved, so `this` stays valid.
Sequence::Sequence(SequenceInfo info, const FrameCacheOptions& cache)
    : info_(std::move(info)),
      cache_(
          info_.Length(), [this](int index) { return LoadFrame(info_, index); }, cache) {}

}  // namespace rgbd::tracking
