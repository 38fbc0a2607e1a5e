// rgbdtrack info SEQ [--check]: what a sequence folder holds, and whether
// every frame of it reads.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.h"
#include "app/progress_bar.h"
#include "tracking/io/frame_loader.h"
#include "tracking/io/sequence_info.h"

namespace rgbd::app {
namespace {

struct InfoOptions {
  std::string sequence;
  bool check = false;
};

int RunInfo(const InfoOptions& options) {
  const tracking::SequenceInfo info = tracking::ReadSequenceInfo(options.sequence);
  const auto visible = std::count_if(info.ground_truth.begin(), info.ground_truth.end(),
                                     [](const tracking::MaybeBox& b) { return b.has_value(); });
  std::cout << "name:         " << info.name << "\n"
            << "format:       " << tracking::ToString(info.format) << "\n"
            << "frames:       " << info.Length() << "\n"
            << "camera:       " << info.camera.width << "x" << info.camera.height
            << " fx=" << info.camera.fx << " fy=" << info.camera.fy << " cx=" << info.camera.cx
            << " cy=" << info.camera.cy << "\n"
            << "init box:     " << tracking::ToString(info.init_box) << "\n"
            << "ground truth: " << info.ground_truth.size() << " frames, " << visible
            << " with a box\n";
  std::cout << "categories:  ";
  for (const auto& c : info.categories) std::cout << " " << c;
  std::cout << "\n";
  for (const auto& [tag, values] : info.tags) {
    std::cout << "tag " << tag << ": "
              << std::count(values.begin(), values.end(), true) << " frames\n";
  }
  if (!options.check) return 0;

  // Read every frame; report each bad one (naming its file) and go on.
  ProgressBar bar("check");
  int bad = 0;
  for (int i = 0; i < info.Length(); ++i) {
    try {
      tracking::LoadFrame(info, i);
    } catch (const std::exception& e) {
      ++bad;
      std::cerr << "\nframe " << i + 1 << ": " << e.what() << "\n";
    }
    bar.Update((i + 1.0) / info.Length());
  }
  bar.Finish();
  std::cout << "checked " << info.Length() << " frames: " << bad << " unreadable\n";
  return bad == 0 ? 0 : 1;
}

}  // namespace

void RegisterInfoCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand("info", "Describe a sequence folder (PTB, TUM, VOT-RGBD)");
  sub->add_option("sequence", options->sequence, "Sequence folder")->required();
  sub->add_flag("--check", options->check, "Read every frame and report the unreadable ones");
  sub->callback([&action, options] { action = [options] { return RunInfo(*options); }; });
}

}  // namespace rgbd::app
