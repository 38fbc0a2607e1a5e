// rgbdtrack: one binary, git-style subcommands (DESIGN.md section 8).
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <opencv2/core.hpp>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "app/command.h"
#include "tracking/core/data_error.h"

namespace {

// Qt prints "QStandardPaths: XDG_RUNTIME_DIR not set" on stderr wherever the
// variable is unset (cron, containers, CI, su) and then makes a private
// folder in /tmp itself; the same folder, made here, keeps the noise out of
// every command's output. Left alone when the folder is not ours and private.
void EnsureRuntimeDir() {
  const char* set = std::getenv("XDG_RUNTIME_DIR");
  if (set && *set) return;
  const std::string dir = "/tmp/runtime-" + std::to_string(::getuid());
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) return;
  struct stat info {};
  if (::lstat(dir.c_str(), &info) != 0 || !S_ISDIR(info.st_mode) || info.st_uid != ::getuid() ||
      (info.st_mode & 0077) != 0) {
    return;
  }
  ::setenv("XDG_RUNTIME_DIR", dir.c_str(), 1);
}

}  // namespace

int main(int argc, char** argv) {
  EnsureRuntimeDir();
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
  rgbd::app::RegisterConvertCommand(app, action);
  rgbd::app::RegisterKeysCommand(app, action);
  rgbd::app::RegisterProjectCommand(app, action);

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
