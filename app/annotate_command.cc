// rgbdtrack annotate [SEQ]: the annotator window, on SEQ or the demo sequence.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"

#ifdef RGBD_WITH_GUI
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QTimer>

#include "ui/failure_inspector.h"
#include "ui/frame_view.h"
#include "ui/main_window.h"
#include "ui/point_cloud_view.h"
#include "ui/resources.h"
#include "ui/review_panel.h"
#include "ui/sequence_controller.h"
#endif

namespace rgbd::app {
namespace {

struct AnnotateOptions {
  std::string sequence;  // empty: the demo sequence
  std::string demo_dir;  // where the demo is generated on first run
  int quit_after_ms = 0;  // for scripted runs and screenshots
  std::string screenshot;  // save the window here once the sequence shows, then quit
  int frame = 1;            // 1-based frame to show first
  std::string view = "color";
  std::vector<std::string> results;  // PTB results files to inspect over the sequence
  bool compare = false;              // two trackers side by side
  bool show_3d = false;     // open the 3D dock
  std::vector<double> orbit_3d;  // then orbit its camera: azimuth, elevation (degrees)
  bool review = false;               // run the ground-truth checks once it opens
};

std::filesystem::path DefaultDemoDir() {
  std::filesystem::path cache;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    cache = xdg;
  } else if (const char* home = std::getenv("HOME"); home && *home) {
    cache = std::filesystem::path(home) / ".cache";
  } else {
    cache = std::filesystem::temp_directory_path();
  }
  return cache / "rgbdtrack" / "demo";
}

#ifdef RGBD_WITH_GUI
bool HaveDisplay() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) {
    const char* value = std::getenv(name);
    if (value && *value) return true;
  }
  return false;
}
#endif

int RunAnnotate(const AnnotateOptions& options, int& argc, char** argv) {
#ifdef RGBD_WITH_GUI
  if (!HaveDisplay()) {
    std::cerr << "rgbdtrack annotate: no display (DISPLAY is not set), so the annotator "
                 "window cannot open.\n"
                 "  Run it on a desktop, or under a virtual display:  xvfb-run -a "
                 "rgbdtrack annotate\n"
                 "  The headless subcommands work without one, e.g.:  rgbdtrack synth --out "
                 "DIR   (see rgbdtrack --help)\n";
    return 2;
  }
  ui::SetDefaultSurfaceFormatFor3d();  // before the QApplication, as VTK requires
  QApplication application(argc, argv);
  QApplication::setOrganizationName("rgbdtrack");
  QApplication::setApplicationName("rgbdtrack");
  ui::InitResources();
  ui::MainWindow window;
  window.show();
  bool open_failed = false;
  if (options.sequence.empty()) {
    window.OpenDemo(QString::fromStdString(options.demo_dir));
  } else {
    // The reader's message is logged (on stderr too) and shown in the window.
    open_failed = !window.OpenSequence(QString::fromStdString(options.sequence));
  }
  const auto show_first = [&window, &options] {
    window.controller()->SetIndex(options.frame - 1);
    const std::map<std::string, ui::FrameView::Mode> modes = {
        {"color", ui::FrameView::Mode::kColor},
        {"depth", ui::FrameView::Mode::kDepth},
        {"blend", ui::FrameView::Mode::kBlend},
        {"side", ui::FrameView::Mode::kSideBySide}};
    window.frameView()->SetMode(modes.at(options.view));
    if (!options.results.empty()) {
      QStringList files;
      for (const std::string& file : options.results) files << QString::fromStdString(file);
      window.inspector()->LoadFiles(files);
    }
    if (options.compare) window.inspector()->SetCompare(true);
    if (options.review) window.review()->RunChecks();
    // Loading the results may have moved the frame; show the one asked for.
    window.controller()->SetIndex(options.frame - 1);
    if (options.show_3d) {
      auto* dock = window.findChild<QDockWidget*>("pointCloudDock");
      if (dock && !dock->isVisible()) dock->toggleViewAction()->trigger();
      if (options.orbit_3d.size() == 2) {
        window.pointCloudView()->Orbit(options.orbit_3d[0], options.orbit_3d[1]);
      }
    }
  };
  if (window.controller()->IsOpen()) {
    show_first();
  } else {
    QObject::connect(window.controller(), &ui::SequenceController::opened, &window, show_first);
  }
  if (!options.screenshot.empty()) {
    const QString file = QString::fromStdString(options.screenshot);
    const auto grab = [&window, file] {
      QTimer::singleShot(800, &window, [&window, file] {
        if (!window.grab().save(file)) std::cerr << "could not write " << file.toStdString() << "\n";
        window.close();
      });
    };
    if (window.controller()->IsOpen() || open_failed) {
      grab();  // a failed open is shown too: the window with its message
    } else {
      QObject::connect(window.controller(), &ui::SequenceController::opened, &window, grab);
    }
  }
  if (options.quit_after_ms > 0) {
    QTimer::singleShot(options.quit_after_ms, &window, &QWidget::close);
  }
  const int code = application.exec();
  // A scripted run (a screenshot, a timed close) that could not open its
  // sequence failed, though the window closed normally.
  const bool scripted = !options.screenshot.empty() || options.quit_after_ms > 0;
  return code == 0 && open_failed && scripted ? 1 : code;
#else
  (void)options;
  (void)argc;
  (void)argv;
  std::cerr << "rgbdtrack annotate: this build has no GUI (built with RGBD_BUILD_GUI=OFF)\n";
  return 2;
#endif
}

}  // namespace

void RegisterAnnotateCommand(CLI::App& app, Action& action, int& argc, char** argv) {
  auto options = std::make_shared<AnnotateOptions>();
  options->demo_dir = DefaultDemoDir().string();
  CLI::App* sub = app.add_subcommand(
      "annotate", "Open the annotator window on SEQ (PTB, TUM or VOT-RGBD folder), or on "
                  "the built-in demo sequence");
  sub->add_option("sequence", options->sequence, "Sequence folder")->check(CLI::ExistingDirectory);
  sub->add_option("--demo-dir", options->demo_dir,
                  "Where the demo sequence is generated on first run")
      ->capture_default_str();
  sub->add_option("--quit-after-ms", options->quit_after_ms,
                  "Close the window after this many milliseconds (scripted runs)");
  sub->add_option("--frame", options->frame, "Frame to show first (1-based)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--view", options->view, "View: color, depth, blend or side (by side)")
      ->check(CLI::IsMember({"color", "depth", "blend", "side"}))
      ->capture_default_str();
  sub->add_option("--results", options->results,
                  "PTB results files to inspect over the sequence (tracker name from "
                  "<tracker>_<seq>.txt or <tracker>/<seq>.txt)")
      ->check(CLI::ExistingFile);
  sub->add_flag("--compare", options->compare,
                "Show the first two loaded trackers side by side");
  sub->add_flag("--show-3d", options->show_3d, "Open the 3D view (also View > 3D View)");
  sub->add_option("--orbit-3d", options->orbit_3d,
                  "With --show-3d: orbit the 3D camera by AZIMUTH ELEVATION degrees "
                  "(scripted screenshots)")
      ->expected(2);
  sub->add_flag("--review", options->review,
                "Run the ground-truth checks (Annotate > Review Ground Truth) once it opens");
  sub->add_option("--screenshot", options->screenshot,
                  "Save a PNG of the window once the sequence shows, then quit");
  sub->callback([&action, options, &argc, argv] {
    action = [options, &argc, argv] { return RunAnnotate(*options, argc, argv); };
  });
}

}  // namespace rgbd::app
