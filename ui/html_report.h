#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tracking/eval/eval_job.h"

namespace rgbd::ui {

struct HtmlReportOptions {
  // Pixel size of the PNG and SVG plots.
  int plot_width = 640;
  int plot_height = 420;
  // Centre-error plots are drawn for at most this many sequences (all of
  // them are in the tables).
  int max_sequence_plots = 100;

  bool Check() const { return plot_width > 0 && plot_height > 0 && max_sequence_plots >= 0; }
};

// The id of `tracker`'s section in index.html ("tracker-" and the name, each
// character other than a letter, digit, '-' or '.' as "_" and two hex
// digits): stable, unique per name, and safe in a URL fragment, so that
// index.html#<anchor> opens that tracker's section.
std::string TrackerAnchor(const std::string& tracker);

// Writes DIR/index.html, one self-contained page (the plots are inline SVG)
// with the category table, the success plots for all / occlusion /
// no-occlusion sequences, the Type I/II/III charts, the long-term scores and
// per-sequence tables with centre-error plots, and a section per tracker
// (id TrackerAnchor(name)) with its scores on every sequence; and every plot again as
// DIR/plots/<name>.png and .svg. Needs a QApplication (offscreen is enough).
// Throws tracking::DataError naming a file that cannot be written.
void WriteHtmlReport(const tracking::EvalReport& report,
                     const std::filesystem::path& dir,
                     const HtmlReportOptions& options = {});

class PlotWriter;

// WriteHtmlReport in steps of one plot each (the page is written by the
// last), for a GUI that draws the plots on its own thread between events.
// Keeps a reference to `report`, which must outlive it. Step() and the
// constructor throw as WriteHtmlReport does.
class HtmlReportWriter {
 public:
  HtmlReportWriter(const tracking::EvalReport& report, std::filesystem::path dir,
                   const HtmlReportOptions& options = {});
  ~HtmlReportWriter();
  HtmlReportWriter(const HtmlReportWriter&) = delete;
  HtmlReportWriter& operator=(const HtmlReportWriter&) = delete;

  // Does the next step; false once index.html is written.
  bool Step();
  int steps() const { return static_cast<int>(steps_.size()); }
  int done() const { return done_; }

 private:
  const tracking::EvalReport& report_;
  std::filesystem::path dir_;
  std::unique_ptr<PlotWriter> plots_;
  std::unique_ptr<std::ostringstream> html_ = std::make_unique<std::ostringstream>();
  std::vector<std::function<void()>> steps_;
  int done_ = 0;
};

}  // namespace rgbd::ui
