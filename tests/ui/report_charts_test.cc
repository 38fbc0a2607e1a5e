#include "ui/report_charts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <QImage>
#include <QSet>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QStackedBarSeries>

#include "tests/test_support.h"
#include "tests/ui/report_fixtures.h"

namespace rgbd::ui {
namespace {

using QtCharts::QLineSeries;

class ReportChartsTest : public ::testing::Test {
 protected:
  void SetUp() override { report = test::MakeSmallReport(dir.path()); }
  test::TempDir dir;
  tracking::EvalReport report;
};

TEST_F(ReportChartsTest, SuccessPlotHasTheCurveOfEachTracker) {
  auto chart = MakeSuccessPlot(report, ReportSubset::kAll);
  ASSERT_EQ(chart->series().size(), 2);
  for (int t = 0; t < 2; ++t) {
    auto* series = qobject_cast<QLineSeries*>(chart->series().at(t));
    ASSERT_NE(series, nullptr);
    ASSERT_EQ(series->count(), tracking::kNumSuccessThresholds);
    const std::vector<double> curve = report.trackers[t].all.SuccessCurve();
    for (int k = 0; k < tracking::kNumSuccessThresholds; ++k) {
      EXPECT_DOUBLE_EQ(series->at(k).y(), curve[k]);
      EXPECT_DOUBLE_EQ(series->at(k).x(), k / 100.0);
    }
    EXPECT_TRUE(series->name().startsWith(QString::fromStdString(report.trackers[t].name)));
  }
  // "late" has no box on frames 0-2 of each sequence: on "occ" that misses
  // frames 0 and 1 but is right on frame 2 (no ground truth), so 4 of 6
  // succeed; on "free" 2 of 5. Pooled: 6 of 11, at every threshold.
  const auto* late = report.FindTracker("late");
  ASSERT_NE(late, nullptr);
  EXPECT_DOUBLE_EQ(late->all.Success(), 6.0 / 11.0);
}

TEST_F(ReportChartsTest, SuccessLegendIsBestFirstAndColoursStayDistinct) {
  // The report lists "late" first: the legend still starts with "exact"
  // (higher AUC), which keeps the colour of its place in the report.
  tracking::EvalReport reversed = report;
  std::reverse(reversed.trackers.begin(), reversed.trackers.end());
  auto chart = MakeSuccessPlot(reversed, ReportSubset::kAll);
  ASSERT_EQ(chart->series().size(), 2);
  auto* first = qobject_cast<QLineSeries*>(chart->series().at(0));
  auto* second = qobject_cast<QLineSeries*>(chart->series().at(1));
  EXPECT_TRUE(first->name().startsWith("exact")) << first->name().toStdString();
  EXPECT_TRUE(second->name().startsWith("late"));
  const auto unreversed = MakeSuccessPlot(report, ReportSubset::kAll);
  EXPECT_EQ(first->pen().color(),
            qobject_cast<QLineSeries*>(unreversed->series().at(1))->pen().color());

  // Thirteen trackers: twelve distinct colours, the thirteenth dashed.
  tracking::EvalReport many = report;
  many.trackers.clear();
  for (int i = 0; i < 13; ++i) {
    tracking::TrackerEvaluation t = report.trackers[0];
    t.name = "t" + std::to_string(i);
    many.trackers.push_back(t);
  }
  auto crowded = MakeSuccessPlot(many, ReportSubset::kAll);
  ASSERT_EQ(crowded->series().size(), 13);
  QSet<QRgb> colours;
  for (int i = 0; i < 13; ++i) {
    const QPen pen = qobject_cast<QLineSeries*>(crowded->series().at(i))->pen();
    if (i < 12) colours.insert(pen.color().rgb());
    EXPECT_EQ(pen.style(), i < 12 ? Qt::SolidLine : Qt::DashLine) << i;
  }
  EXPECT_EQ(colours.size(), 12);
}

TEST_F(ReportChartsTest, OcclusionSubsetsPoolOnlyTheirSequences) {
  const auto* late = report.FindTracker("late");
  // occ: frames 0 and 1 missed (Type III), 2 and 3 correct "no box": 4 of 6.
  EXPECT_DOUBLE_EQ(SubsetCounts(*late, ReportSubset::kOcclusion).Success(), 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(SubsetCounts(*late, ReportSubset::kNoOcclusion).Success(), 2.0 / 5.0);
}

TEST_F(ReportChartsTest, TypeErrorChartStacksTheThreeTypes) {
  auto chart = MakeTypeErrorChart(report, ReportSubset::kAll);
  ASSERT_EQ(chart->series().size(), 1);
  auto* bars = qobject_cast<QtCharts::QStackedBarSeries*>(chart->series().at(0));
  ASSERT_NE(bars, nullptr);
  ASSERT_EQ(bars->count(), 3);
  const int late = report.FindTracker("late") - report.trackers.data();
  const tracking::TypeErrors e = report.trackers[late].all.Errors();
  EXPECT_DOUBLE_EQ(bars->barSets().at(2)->at(late), e.type3);
  EXPECT_DOUBLE_EQ(e.type3, 5.0 / 11.0);  // 2 frames of occ, 3 of free
  EXPECT_DOUBLE_EQ(bars->barSets().at(0)->at(late), 0.0);
}

TEST_F(ReportChartsTest, CentreErrorHasGapsWhereItIsUndefined) {
  const int occ = report.FindSequence("occ");
  auto chart = MakeCenterErrorChart(report, occ);
  // "exact": frames 0-1 and 4-5 (two runs); "late": frames 4-5 (one run).
  ASSERT_EQ(chart->series().size(), 3);
  int points = 0;
  for (auto* s : chart->series()) points += qobject_cast<QLineSeries*>(s)->count();
  EXPECT_EQ(points, 6);
}

TEST_F(ReportChartsTest, RendersToPngAndSvg) {
  auto chart = MakeSuccessPlot(report, ReportSubset::kOcclusion);
  const QString png = QString::fromStdString((dir.path() / "plot.png").string());
  ASSERT_TRUE(SaveChartPng(*chart, png, QSize(400, 300)));
  const QImage image(png);
  ASSERT_EQ(image.size(), QSize(400, 300));
  int dark = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) dark += qGray(image.pixel(x, y)) < 128;
  }
  EXPECT_GT(dark, 500);  // axes, labels and lines were drawn
  const QByteArray svg = ChartToSvg(*chart, QSize(400, 300), "plot");
  EXPECT_TRUE(svg.contains("<svg"));
  EXPECT_TRUE(svg.contains("exact"));
  // A sequence's name is the title: markup in it stays text (the hostile
  // input audit made the report run a folder's name as HTML).
  const QByteArray hostile = ChartToSvg(*chart, QSize(400, 300), "<img src=x onerror=alert(1)>");
  EXPECT_TRUE(hostile.contains("<title>&lt;img src=x onerror=alert(1)&gt;</title>")) << hostile.left(600).toStdString();
  EXPECT_FALSE(hostile.contains("<img"));
}

}  // namespace
}  // namespace rgbd::ui
