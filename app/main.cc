// rgbdtrack: one binary, git-style subcommands (DESIGN.md section 8).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <opencv2/core.hpp>

#include "app/command.h"
#include "tracking/core/data_error.h"

int main(int argc, char** argv) {
  // OpenCV's own loops run on one thread: DIS optical flow splits its patch
  // search into one stripe per thread and its flow depends on the split, so
  // a tracker's boxes would differ between machines. Work is parallel
  // across sequences instead (--threads).
  cv::setNumThreads(1);
  CLI::App app{"rgbdtrack: annotate, track and benchmark RGBD (colour + depth) video"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", "rgbdtrack 0.1.0");

  rgbd::app::Action action;
  rgbd::app::RegisterAnnotateCommand(app, action, argc, argv);
  rgbd::app::RegisterSynthCommand(app, action);
  rgbd::app::RegisterInfoCommand(app, action);
  rgbd::app::RegisterEvalCommand(app, action);
  rgbd::app::RegisterTrackCommand(app, action);
  rgbd::app::RegisterTuneCommand(app, action);
  rgbd::app::RegisterEffortCommand(app, action);
  rgbd::app::RegisterKeysCommand(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!action) {  // no subcommand: say what there is
    std::cerr << app.help();
    return 2;
  }
  try {
    return action();
  } catch (const rgbd::tracking::DataError& e) {
    std::cerr << "rgbdtrack: error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "rgbdtrack: error: " << e.what() << "\n";
  }
  return 1;
}
