#include "ui/report_charts.h"

#include <gtest/gtest.h>

#include <QImage>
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
}

}  // namespace
}  // namespace rgbd::ui
