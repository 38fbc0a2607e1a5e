#include "ui/report_charts.h"

#include <QBuffer>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>
#include <QFont>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QStackedBarSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

namespace rgbd::ui {

using QtCharts::QBarCategoryAxis;
using QtCharts::QBarSet;
using QtCharts::QChart;
using QtCharts::QLineSeries;
using QtCharts::QStackedBarSeries;
using QtCharts::QValueAxis;

namespace {

// Distinct line colours: Okabe & Ito's colour-blind-friendly eight, then
// four more; past twelve the colours repeat with a dashed line.
QColor TrackerColor(int i) {
  static const QColor kColors[] = {QColor(0, 114, 178),   QColor(213, 94, 0),
                                   QColor(0, 158, 115),   QColor(204, 121, 167),
                                   QColor(230, 159, 0),   QColor(86, 180, 233),
                                   QColor(0, 0, 0),       QColor(240, 228, 66),
                                   QColor(117, 112, 179), QColor(166, 86, 40),
                                   QColor(128, 128, 128), QColor(231, 41, 138)};
  return kColors[i % 12];
}

QPen TrackerPen(int i) {
  QPen pen(TrackerColor(i));
  pen.setWidthF(2.0);
  if (i >= 12) pen.setStyle(Qt::DashLine);
  return pen;
}

std::unique_ptr<QChart> NewChart(const QString& title) {
  auto chart = std::make_unique<QChart>();
  chart->setTitle(title);
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setBackgroundBrush(Qt::white);
  chart->legend()->setAlignment(Qt::AlignRight);
  return chart;
}

QValueAxis* NewAxis(const QString& title, double min, double max, int ticks) {
  auto* axis = new QValueAxis;
  axis->setTitleText(title);
  axis->setRange(min, max);
  axis->setTickCount(ticks);
  return axis;
}

}  // namespace

const char* ToString(ReportSubset subset) {
  switch (subset) {
    case ReportSubset::kNoOcclusion:
      return "no occlusion";
    case ReportSubset::kOcclusion:
      return "occlusion";
    case ReportSubset::kAll:
      return "all";
  }
  return "?";
}

const tracking::SuccessCounts& SubsetCounts(const tracking::TrackerEvaluation& tracker,
                                            ReportSubset subset) {
  switch (subset) {
    case ReportSubset::kNoOcclusion:
      return tracker.Category("no_occlusion");
    case ReportSubset::kOcclusion:
      return tracker.Category("occlusion");
    case ReportSubset::kAll:
      break;
  }
  return tracker.all;
}

std::unique_ptr<QChart> MakeSuccessPlot(const tracking::EvalReport& report, ReportSubset subset) {
  auto chart = NewChart(QString("Success rate, %1 sequences").arg(ToString(subset)));
  // Ticks every 0.2 on the x axis: with a legend beside it, 11 labels
  // would not fit and Qt would elide them all.
  auto* x = NewAxis("overlap threshold r_t", 0.0, 1.0, 6);
  auto* y = NewAxis("success rate", 0.0, 1.0, 11);
  x->setLabelFormat("%.1f");
  y->setLabelFormat("%.1f");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  // The legend lists the trackers best first (by AUC); each keeps its
  // colour (its place in the report) in every subset's plot.
  std::vector<size_t> order(report.trackers.size());
  for (size_t t = 0; t < order.size(); ++t) order[t] = t;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return SubsetCounts(report.trackers[a], subset).Auc() >
           SubsetCounts(report.trackers[b], subset).Auc();
  });
  if (order.size() > 10) {
    QFont font = chart->legend()->font();
    font.setPointSizeF(font.pointSizeF() * 10.0 / static_cast<double>(order.size()));
    chart->legend()->setFont(font);
  }
  for (const size_t t : order) {
    const tracking::SuccessCounts& counts = SubsetCounts(report.trackers[t], subset);
    if (counts.frames == 0) continue;
    auto* series = new QLineSeries;
    series->setName(QString("%1 [%2]")
                        .arg(QString::fromStdString(report.trackers[t].name))
                        .arg(counts.Auc(), 0, 'f', 3));
    const std::vector<double> curve = counts.SuccessCurve();
    for (int k = 0; k < tracking::kNumSuccessThresholds; ++k) {
      series->append(tracking::SuccessThreshold(k), curve[k]);
    }
    series->setPen(TrackerPen(static_cast<int>(t)));
    chart->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
  }
  return chart;
}

std::unique_ptr<QChart> MakeTypeErrorChart(const tracking::EvalReport& report,
                                           ReportSubset subset) {
  auto chart = NewChart(QString("Error types at r_t = %1, %2 sequences")
                            .arg(report.options.threshold)
                            .arg(ToString(subset)));
  // Type I: a box far from the visible target; II: a box while the target is
  // invisible; III: no box while it is visible.
  auto* type1 = new QBarSet("Type I");
  auto* type2 = new QBarSet("Type II");
  auto* type3 = new QBarSet("Type III");
  type1->setColor(QColor(0, 114, 178));
  type2->setColor(QColor(230, 159, 0));
  type3->setColor(QColor(213, 94, 0));
  QStringList names;
  double highest = 0.0;
  for (const tracking::TrackerEvaluation& tracker : report.trackers) {
    const tracking::SuccessCounts& counts = SubsetCounts(tracker, subset);
    const tracking::TypeErrors e = counts.frames ? counts.Errors() : tracking::TypeErrors{};
    *type1 << e.type1;
    *type2 << e.type2;
    *type3 << e.type3;
    highest = std::max(highest, e.Total());
    names << QString::fromStdString(tracker.name);
  }
  auto* series = new QStackedBarSeries;
  series->append(type1);
  series->append(type2);
  series->append(type3);
  chart->addSeries(series);
  auto* x = new QBarCategoryAxis;
  x->append(names);
  // Qt Charts cuts a name wider than its bar slot to "m...": smaller
  // labels for many trackers.
  if (names.size() > 6) {
    QFont font = x->labelsFont();
    font.setPointSizeF(std::max(5.0, font.pointSizeF() * 6.0 / names.size()));
    x->setLabelsFont(font);
  }
  auto* y = NewAxis("error rate", 0.0, std::min(1.0, std::ceil(highest * 10.0 + 0.5) / 10.0), 6);
  y->setLabelFormat("%.2f");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  chart->legend()->setAlignment(Qt::AlignBottom);
  return chart;
}

std::unique_ptr<QChart> MakeCenterErrorChart(const tracking::EvalReport& report,
                                             int sequence_index) {
  const tracking::EvalSequence& sequence = report.sequences.at(sequence_index);
  auto chart = NewChart(QString("Centre error, %1").arg(QString::fromStdString(sequence.name)));
  double highest = 1.0;
  int frames = 1;
  std::vector<QLineSeries*> all_series;
  for (size_t t = 0; t < report.trackers.size(); ++t) {
    const tracking::FrameScores& scores = report.trackers[t].sequences.at(sequence_index).frames;
    frames = std::max(frames, scores.Size());
    // One series per run of defined values, so that undefined frames are gaps.
    QLineSeries* series = nullptr;
    bool named = false;
    for (int i = 0; i < scores.Size(); ++i) {
      const double e = scores.center_errors[i];
      if (!std::isfinite(e)) {
        series = nullptr;
        continue;
      }
      if (!series) {
        series = new QLineSeries;
        QPen pen = TrackerPen(static_cast<int>(t));
        pen.setWidthF(1.5);
        series->setPen(pen);
        series->setName(QString::fromStdString(report.trackers[t].name));
        all_series.push_back(series);
        chart->addSeries(series);
        // One legend entry per tracker, however many gaps its line has.
        if (named) chart->legend()->markers(series).front()->setVisible(false);
        named = true;
      }
      series->append(i + 1, e);
      highest = std::max(highest, e);
    }
  }
  auto* x = NewAxis("frame", 1, frames, 6);
  x->setLabelFormat("%d");
  auto* y = NewAxis("centre error (pixels)", 0.0, highest * 1.05, 6);
  y->setLabelFormat("%.0f");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (QLineSeries* series : all_series) {
    series->attachAxis(x);
    series->attachAxis(y);
  }
  return chart;
}

namespace {

// Lays the chart out at `size` in a scene, as a view would.
void Layout(QChart& chart, const QSize& size) {
  chart.resize(size);
  chart.setPos(0, 0);
}

void Paint(QChart& chart, QPainter& painter, const QSize& size) {
  QGraphicsScene scene;
  scene.addItem(&chart);
  Layout(chart, size);
  scene.setSceneRect(0, 0, size.width(), size.height());
  painter.setRenderHint(QPainter::Antialiasing);
  scene.render(&painter, QRectF(0, 0, size.width(), size.height()),
               QRectF(0, 0, size.width(), size.height()));
  scene.removeItem(&chart);  // the caller owns the chart
}

}  // namespace

bool SaveChartPng(QChart& chart, const QString& file, const QSize& size) {
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    Paint(chart, painter, size);
  }
  return image.save(file, "PNG");
}

QByteArray ChartToSvg(QChart& chart, const QSize& size, const QString& title) {
  QByteArray svg;
  QBuffer buffer(&svg);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator generator;
  generator.setOutputDevice(&buffer);
  generator.setSize(size);
  generator.setViewBox(QRect(QPoint(0, 0), size));
  // QSvgGenerator writes the title into <title> as it is: a sequence named
  // "<img src=x onerror=...>" would be markup in the report's inline SVG.
  generator.setTitle(title.toHtmlEscaped());
  {
    QPainter painter(&generator);
    Paint(chart, painter, size);
  }
  return svg;
}

}  // namespace rgbd::ui
