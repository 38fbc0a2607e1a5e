#pragma once

#include <QSize>
#include <QString>
#include <memory>

#include "tracking/eval/eval_job.h"

namespace QtCharts {
class QChart;
}

namespace rgbd::ui {

// The subsets of the paper's success plots and error bars (its figures 6 and 7).
enum class ReportSubset { kNoOcclusion, kOcclusion, kAll };
const char* ToString(ReportSubset subset);  // "no occlusion", "occlusion", "all"

// The pooled counts of `tracker` in `subset`.
const tracking::SuccessCounts& SubsetCounts(const tracking::TrackerEvaluation& tracker,
                                            ReportSubset subset);

// Success rate against the overlap threshold r_t, a line per tracker with its
// AUC in the legend.
std::unique_ptr<QtCharts::QChart> MakeSuccessPlot(const tracking::EvalReport& report,
                                                  ReportSubset subset);

// Type I / II / III error at the report's threshold, stacked per tracker,
// over the sequences of `subset` (the paper's figure 6 has one per subset).
std::unique_ptr<QtCharts::QChart> MakeTypeErrorChart(const tracking::EvalReport& report,
                                                     ReportSubset subset);

// Centre position error over the frames of one sequence, a line per tracker;
// gaps where it is undefined (a box missing on either side).
std::unique_ptr<QtCharts::QChart> MakeCenterErrorChart(const tracking::EvalReport& report,
                                                       int sequence_index);

// Renders a chart offscreen (a QApplication must exist). PNG at `size`
// pixels; SVG as text.
bool SaveChartPng(QtCharts::QChart& chart, const QString& file, const QSize& size);
QByteArray ChartToSvg(QtCharts::QChart& chart, const QSize& size, const QString& title);

}  // namespace rgbd::ui
