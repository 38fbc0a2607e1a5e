#include "ui/html_report.h"

#include <QFile>
#include <QString>
#include <QtCharts/QChart>
#include <cctype>
#include <cmath>
#include <memory>
#include <sstream>

#include "tracking/core/data_error.h"
#include "tracking/core/text_io.h"
#include "ui/report_charts.h"

namespace rgbd::ui {
namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Percent(double value) {
  if (!std::isfinite(value)) return "–";
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(1);
  out << value * 100.0;
  return out.str();
}

std::string Fixed(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

}  // namespace

// Writes the chart as PNG and SVG under plots/ and returns the SVG, to be
// inlined in the page.
class PlotWriter {
 public:
  PlotWriter(std::filesystem::path dir, const HtmlReportOptions& options)
      : dir_(std::move(dir)), size_(options.plot_width, options.plot_height) {
    std::filesystem::create_directories(dir_);
  }

  std::string Write(QtCharts::QChart& chart, const std::string& name) {
    const auto png = dir_ / (name + ".png");
    if (!SaveChartPng(chart, QString::fromStdString(png.string()), size_)) {
      throw tracking::DataError(png.string(), "cannot write the plot");
    }
    const QByteArray svg = ChartToSvg(chart, size_, QString::fromStdString(name));
    const auto svg_file = dir_ / (name + ".svg");
    tracking::WriteFileAtomically(svg_file, svg.toStdString());
    // Inline without the XML prolog, which is invalid inside HTML.
    std::string inline_svg = svg.toStdString();
    const auto start = inline_svg.find("<svg");
    return start == std::string::npos ? inline_svg : inline_svg.substr(start);
  }

 private:
  std::filesystem::path dir_;
  QSize size_;
};

namespace {

void CategoryTableHtml(const tracking::EvalReport& report, std::ostringstream& html) {
  const tracking::CategoryTable& table = report.table;
  html << "<h2>Success rate by category (r<sub>t</sub> = " << report.options.threshold
       << ")</h2>\n<p>As the paper's Table 1: success in % pooled over the frames of the "
          "sequences in each category, the rank in brackets (ties share the best rank), "
          "and the average rank over the columns that have sequences.</p>\n"
       << "<table><tr><th>tracker</th><th>avg. rank</th><th>all</th><th>AUC</th>";
  for (size_t c = 0; c < table.categories.size(); ++c) {
    html << "<th>" << Escape(table.categories[c]) << "<br><small>" << table.sequences[c]
         << " seq.</small></th>";
  }
  html << "</tr>\n";
  for (size_t t = 0; t < report.trackers.size(); ++t) {
    const tracking::TrackerEvaluation& tracker = report.trackers[t];
    html << "<tr><td>" << Escape(tracker.name) << "</td><td>" << Fixed(table.avg_ranks[t], 2)
         << "</td><td>" << Percent(tracker.all.Success()) << "</td><td>"
         << Fixed(tracker.all.Auc(), 3) << "</td>";
    for (size_t c = 0; c < table.categories.size(); ++c) {
      const int rank = table.ranks[t][c];
      html << "<td" << (rank == 1 ? " class=best" : "") << ">" << Percent(table.success[t][c]);
      if (rank > 0) html << " (" << rank << ")";
      html << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</table>\n";
}

void ErrorTableHtml(const tracking::EvalReport& report, std::ostringstream& html) {
  html << "<h2>Failures and centre error</h2>\n<table><tr><th>tracker</th>"
          "<th>Type I</th><th>Type II</th><th>Type III</th><th>mean centre error (px)</th>"
          "<th>long-term P / R / F</th></tr>\n";
  for (const tracking::TrackerEvaluation& tracker : report.trackers) {
    const tracking::TypeErrors e = tracker.all.Errors();
    html << "<tr><td>" << Escape(tracker.name) << "</td><td>" << Percent(e.type1) << "</td><td>"
         << Percent(e.type2) << "</td><td>" << Percent(e.type3) << "</td><td>"
         << Fixed(tracker.mean_center_error, 1) << "</td><td>"
         << Fixed(tracker.long_term.precision, 3) << " / " << Fixed(tracker.long_term.recall, 3)
         << " / " << Fixed(tracker.long_term.f_score, 3) << "</td></tr>\n";
  }
  html << "</table>\n";
}

// A section a tracker: its pooled scores and its success on every sequence.
void TrackerSectionsHtml(const tracking::EvalReport& report, std::ostringstream& html) {
  html << "<h2>Trackers</h2>\n";
  for (const tracking::TrackerEvaluation& tracker : report.trackers) {
    const tracking::TypeErrors e = tracker.all.Errors();
    html << "<section id=\"" << TrackerAnchor(tracker.name) << "\">\n<h3>" << Escape(tracker.name)
         << "</h3>\n<p>Success " << Percent(tracker.all.Success()) << " %, AUC "
         << Fixed(tracker.all.Auc(), 3) << "; Type I " << Percent(e.type1) << " %, Type II "
         << Percent(e.type2) << " %, Type III " << Percent(e.type3)
         << " %; mean centre error " << Fixed(tracker.mean_center_error, 1)
         << " px.</p>\n<table><tr><th>sequence</th><th>frames</th><th>success</th>"
            "<th>Type I</th><th>Type II</th><th>Type III</th></tr>\n";
    for (size_t s = 0; s < report.sequences.size() && s < tracker.sequences.size(); ++s) {
      const tracking::SequenceEvaluation& sequence = tracker.sequences[s];
      const tracking::TypeErrors se = sequence.counts.Errors();
      html << "<tr><td><a href=\"#seq-" << s << "\">" << Escape(report.sequences[s].name)
           << "</a>" << (sequence.missing_results ? " <small>(no results file)</small>" : "")
           << "</td><td>" << sequence.frames.Size() << "</td><td>"
           << Percent(sequence.counts.Success()) << "</td><td>" << Percent(se.type1)
           << "</td><td>" << Percent(se.type2) << "</td><td>" << Percent(se.type3)
           << "</td></tr>\n";
    }
    html << "</table>\n</section>\n";
  }
}

}  // namespace

std::string TrackerAnchor(const std::string& tracker) {
  static const char kHex[] = "0123456789abcdef";
  std::string anchor = "tracker-";
  for (const char c : tracker) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '.') {
      anchor += c;
    } else {
      anchor += '_';
      anchor += kHex[u >> 4];
      anchor += kHex[u & 15];
    }
  }
  return anchor;
}

HtmlReportWriter::HtmlReportWriter(const tracking::EvalReport& report,
                                   std::filesystem::path dir, const HtmlReportOptions& options)
    : report_(report), dir_(std::move(dir)) {
  if (!options.Check()) throw std::invalid_argument("HtmlReportOptions: bad plot size");
  plots_ = std::make_unique<PlotWriter>(dir_ / "plots", options);
  std::ostringstream& html = *html_;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>rgbdtrack "
          "evaluation</title>\n<style>body{font-family:sans-serif;margin:24px;max-width:1400px}"
          "table{border-collapse:collapse;margin:8px 0 24px}td,th{border:1px solid #ccc;"
          "padding:3px 8px;text-align:right;white-space:nowrap}td:first-child,th:first-child{text-align:left}"
          "td.best{font-weight:bold;background:#e8f4ea}.plots{display:flex;flex-wrap:wrap;"
          "gap:12px}.plots svg{border:1px solid #ddd;width:32%;min-width:420px;height:auto}"
          "</style></head><body>\n"
       << "<h1>rgbdtrack evaluation</h1>\n<p>" << report.trackers.size() << " trackers, "
       << report.sequences.size() << " sequences; success counts u<sub>i</sub> = (r<sub>i</sub> "
       << (report.options.comparison == tracking::SuccessComparison::kAtLeast ? "&ge;" : "&gt;")
       << " r<sub>t</sub>) as "
       << (report.options.comparison == tracking::SuccessComparison::kAtLeast
               ? "the official PTB evaluator does"
               : "the paper's equation writes it")
       << "; r<sub>i</sub> = 1 where neither box exists and &minus;1 where only one does.</p>\n";
  CategoryTableHtml(report, html);

  // One plot a step, in the page's order; the text between them goes with
  // the plot after it (or the last step).
  html << "<h2>Success plots</h2>\n<div class=plots>\n";
  const ReportSubset kSubsets[] = {ReportSubset::kNoOcclusion, ReportSubset::kOcclusion,
                                   ReportSubset::kAll};
  for (ReportSubset subset : kSubsets) {
    steps_.push_back([this, subset] {
      auto chart = MakeSuccessPlot(report_, subset);
      std::string name = std::string("success_") + ToString(subset);
      for (char& c : name) c = c == ' ' ? '_' : c;
      *html_ << plots_->Write(*chart, name) << "\n";
    });
  }
  for (ReportSubset subset : kSubsets) {
    steps_.push_back([this, subset] {
      if (subset == ReportSubset::kNoOcclusion) {
        *html_ << "</div>\n<h2>Error types</h2>\n<p>Type I: the tracker's box is far from the "
                  "visible target (r<sub>i</sub> below the threshold); Type II: a box while the "
                  "target is invisible; Type III: no box while the target is visible.</p>\n"
                  "<div class=plots>\n";
      }
      auto chart = MakeTypeErrorChart(report_, subset);
      std::string name = std::string("type_errors_") + ToString(subset);
      for (char& c : name) c = c == ' ' ? '_' : c;
      *html_ << plots_->Write(*chart, name) << "\n";
    });
  }
  steps_.push_back([this] {
    const tracking::EvalReport& r = report_;
    std::ostringstream& out = *html_;
    out << "</div>\n";
    ErrorTableHtml(r, out);
    TrackerSectionsHtml(r, out);
    out << "<h2>Sequences</h2>\n<table><tr><th>sequence</th><th>frames</th><th>categories</th>";
    for (const auto& tracker : r.trackers) out << "<th>" << Escape(tracker.name) << "</th>";
    out << "</tr>\n";
    for (size_t s = 0; s < r.sequences.size(); ++s) {
      const tracking::EvalSequence& sequence = r.sequences[s];
      const int frames =
          r.trackers.empty() ? 0 : r.trackers.front().sequences[s].frames.Size();
      out << "<tr><td><a href=\"#seq-" << s << "\">" << Escape(sequence.name) << "</a></td><td>"
           << frames << "</td><td>";
      for (const auto& c : sequence.categories) out << Escape(c) << " ";
      out << "</td>";
      for (const auto& tracker : r.trackers) {
        out << "<td>" << Percent(tracker.sequences[s].counts.Success()) << "</td>";
      }
      out << "</tr>\n";
    }
    out << "</table>\n<div class=plots>\n";
  });
  const int plotted =
      std::min(static_cast<int>(report.sequences.size()), options.max_sequence_plots);
  for (int s = 0; s < plotted; ++s) {
    steps_.push_back([this, s] {
      auto chart = MakeCenterErrorChart(report_, s);
      *html_ << "<div id=\"seq-" << s << "\">"
             << plots_->Write(*chart, "center_error_" + report_.sequences[s].name) << "</div>\n";
    });
  }
  steps_.push_back([this] {
    *html_ << "</div>\n</body></html>\n";
    tracking::WriteFileAtomically(dir_ / "index.html", html_->str());
  });
}

HtmlReportWriter::~HtmlReportWriter() = default;

bool HtmlReportWriter::Step() {
  if (done_ < steps()) steps_[done_++]();
  return done_ < steps();
}

void WriteHtmlReport(const tracking::EvalReport& report,
                     const std::filesystem::path& dir,
                     const HtmlReportOptions& options) {
  HtmlReportWriter writer(report, dir, options);
  while (writer.Step()) {
  }
}

}  // namespace rgbd::ui
