#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tracking/eval/eval_job.h"
#include "tracking/io/dataset.h"
#include "tracking/io/ptb_format.h"

namespace rgbd::test {

// A two-sequence dataset ("occ" with an occlusion, "free" without) and the
// results of two trackers: "exact" reports the ground truth, "late" has no box
// on the first 3 frames of each sequence and reports the ground truth after.
// Returns the evaluated report.
inline tracking::EvalReport MakeSmallReport(const std::filesystem::path& root) {
  using tracking::Box;
  using tracking::MaybeBox;
  const std::vector<MaybeBox> occ = {Box{10, 10, 20, 20}, Box{12, 10, 20, 20}, std::nullopt,
                                     std::nullopt,        Box{16, 10, 20, 20}, Box{18, 10, 20, 20}};
  const std::vector<MaybeBox> free = {Box{5, 5, 10, 10}, Box{6, 5, 10, 10}, Box{7, 5, 10, 10},
                                      Box{8, 5, 10, 10}, Box{9, 5, 10, 10}};
  const auto dataset = root / "dataset";
  const auto results = root / "results";
  for (const auto& [name, truth] : {std::pair{"occ", occ}, std::pair{"free", free}}) {
    std::filesystem::create_directories(dataset / name);
    tracking::WritePtbGroundTruth(dataset / name / (std::string(name) + ".txt"), truth);
    std::vector<tracking::TrackResult> exact, late;
    for (size_t i = 0; i < truth.size(); ++i) {
      exact.push_back({truth[i], 0.9});
      late.push_back({i < 3 ? MaybeBox() : truth[i], 0.5});
    }
    std::filesystem::create_directories(results / "exact");
    std::filesystem::create_directories(results / "late");
    tracking::WritePtbResults(results / "exact" / (std::string(name) + ".txt"), exact);
    tracking::WritePtbResults(results / "late" / (std::string(name) + ".txt"), late);
  }
  tracking::WriteManifest(dataset / "manifest.json",
                          {{"occ", {"human", "small", "slow", "occlusion", "passive"}},
                           {"free", {"rigid", "small", "fast", "no_occlusion", "active"}}});
  tracking::EvalJobOptions options;
  options.dataset_dir = dataset;
  options.results_dir = results;
  options.num_threads = 1;
  return *tracking::EvalJob(options).Run();
}

}  // namespace rgbd::test
